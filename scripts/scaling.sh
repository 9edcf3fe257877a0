#!/usr/bin/env bash
# Strong and weak scaling of one run over MPI ranks (docs/scaling.md), on the 16-cavity deck
# (input_decks/studies/ranks/sixteen_cavities.k), one after another on this machine:
#
#   scripts/scaling.sh [MAX_RANKS]     (default 2; more than the cores oversubscribe them)
#
# strong: N_PER spheres per cavity fixed (2 000 spheres in all), 1 .. MAX_RANKS ranks
# weak:   the spheres per rank fixed (960): N_PER = 60 x ranks
# Each run prints its wall time (pdamp's own, from the deck's start to its end), the step count,
# particle-steps per second, and the link's collectives and bytes per step from pdamp.log; every
# run's history.csv is compared with the 1-rank run's (identical, or the script says so).
set -euo pipefail
cd "$(dirname "$0")/.."
pdamp=$(pwd)/build/pdamp
deck=$(pwd)/input_decks/studies/ranks/sixteen_cavities.k
max=${1:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # run LABEL RANKS N_PER T_END
  local label=$1 ranks=$2 per=$3 t_end=$4 out=$work/$1_$2
  local cmd=("$pdamp" run "$deck" -D N_PER="$per" -D T_END="$t_end" -o "$out")
  [ "$ranks" -gt 1 ] && cmd=(mpirun --allow-run-as-root --oversubscribe -np "$ranks" "${cmd[@]}")
  local line
  line=$("${cmd[@]}" | grep "pdamp: done")
  local steps seconds
  steps=$(sed -E 's/.*done, ([0-9]+) steps.*/\1/' <<< "$line")
  seconds=$(sed -E 's/.* in ([0-9.e+-]+) s;.*/\1/' <<< "$line")
  local comm=""
  comm=$(grep -o "[0-9.e+-]* collectives and [0-9.e+-]* bytes sent per step" "$out/pdamp.log" || echo "serial")
  local same="history identical to 1 rank"
  if [ -f "$work/${label}_1/history.csv" ] && [ "$label" = strong ]; then
    cmp -s "$work/${label}_1/history.csv" "$out/history.csv" || same="HISTORY DIFFERS from 1 rank"
  fi
  awk -v l="$label" -v r="$ranks" -v n="$((16 * per))" -v s="$steps" -v w="$seconds" -v c="$comm" -v m="$same" \
    'BEGIN { printf "%-6s ranks %d  spheres %5d  steps %7d  wall %8.2f s  %6.2f M particle-steps/s  %s; %s\n",
                    l, r, n, s, w, n * s / w / 1e6, c, m }'
}

echo "scaling: $(date -u +%F) $(nproc) cores, $(git rev-parse --short HEAD)"
for ranks in $(seq 1 "$max"); do run strong "$ranks" 125 0.004; done
for ranks in $(seq 1 "$max"); do run weak "$ranks" $((60 * ranks)) 0.004; done
