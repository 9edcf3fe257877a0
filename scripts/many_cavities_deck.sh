#!/usr/bin/env bash
# A deck of C box dampers of K spheres each on one frame, for scaling runs and the MPI tests
# (docs/scaling.md, tests/mpi/test_ranks.sh): a frame node on a grounded spring carries C cavity
# nodes on springs of slightly different stiffness, shaken by a sine load; C + 1 structural nodes.
#
#   scripts/many_cavities_deck.sh C K STEPS > deck.k
set -euo pipefail
[ $# = 3 ] || { echo "usage: scripts/many_cavities_deck.sh CAVITIES SPHERES_EACH STEPS > deck.k" >&2; exit 2; }
set -- "$1" "$2" "$3"
awk -v C="$1" -v K="$2" -v S="$3" 'BEGIN {
    print "*KEYWORD\n*TITLE\n" C " box dampers of " K " spheres on one frame (scripts/scaling.sh)"
    print "*NODE\n1, 0.0, 0.0, 0.0"; for (k = 0; k < C; ++k) printf "%d, %.3f, %.3f, 0.0\n", k + 2, 0.03 * (k % 100), 0.03 * int(k / 100)
    print "*ELEMENT_MASS\n1, 1, 0.2"; for (k = 0; k < C; ++k) printf "%d, %d, 0.02\n", k + 2, k + 2
    print "*ELEMENT_SPRING_GROUND\n1, 1, 3, 4.0e4, 2.0\n*ELEMENT_SPRING"
    for (k = 0; k < C; ++k) printf "%d, 1, %d, 3, %.1f, 0.5\n", k + 2, k + 2, 2.0e4 + 5.0 * k
    print "*BOUNDARY_SPC_NODE"; for (k = 0; k <= C; ++k) printf "%d, 0, 1, 1, 0, 1, 1, 1\n", k + 1
    print "*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n*MAT_RIGID\n2, 7860.0"
    print "*PART\nballs\n1, 0, 1\n*PART\nwalls\n2, 0, 2\n*CAVITY_BOX"
    for (k = 0; k < C; ++k) { x = 0.03 * (k % 100); y = 0.03 * int(k / 100)
      printf "%d, %d, 2, %.3f, %.3f, 0, %.3f, %.3f, 0.02\n", k + 1, k + 2, x, y, x + 0.01, y + 0.01 }
    print "*PARTICLE_GENERATE"; for (k = 0; k < C; ++k) printf "1, %d, %d, 0.001, %d\n", k + 1, K, 11 + k
    print "*CONTACT_PARTICLE\n0.3, 0.3, 3, 0.0, 2, 0.3\n*LOAD_BODY_GRAVITY\n0, 0, -100.0"
    print "*LOAD_NODE_SINE\n1, 3, 2.0, 60.0\n*CONTROL_TERMINATION\n1.0, " S "\n*DATABASE_GLSTAT\n1.0e-3\n*END" }'
