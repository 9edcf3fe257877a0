#!/usr/bin/env bash
# Strong and weak scaling of one run over MPI ranks (docs/scaling.md), on the 16-cavity deck
# (input_decks/studies/ranks/sixteen_cavities.k), one after another on this machine:
#
#   scripts/scaling.sh [MAX_RANKS [T_END]]   (default 2 and 0.02; more ranks than cores oversubscribe)
#
# strong: N_PER spheres per cavity fixed (1 600 spheres in all), 1 .. MAX_RANKS ranks
# weak:   16 cavities of 100 spheres per rank (a deck of 16 x ranks cavities, written by awk)
# many:   1 000 cavities of 4 spheres: the structure (1 001 nodes, split among the ranks) weighs
# one:    one cavity of 10 000 spheres settling (input_decks/bench/w1_settle_N10000.k, 20 000
#         steps), split in space over the ranks
# Each run prints its wall time (pdamp's own, from the deck's start to its end), the step count,
# particle-steps per second, and the link's collectives and bytes per step from pdamp.log; every
# run's history.csv is compared with the 1-rank run's (identical, or the script says so).
set -euo pipefail
cd "$(dirname "$0")/.."
pdamp=$(pwd)/build/pdamp
deck=$(pwd)/input_decks/studies/ranks/sixteen_cavities.k
max=${1:-2}
t_end=${2:-0.02}  # simulated seconds: the spheres fall for about 5 ms, then bounce and pile up
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() {  # run LABEL RANKS N_PER T_END
  local label=$1 ranks=$2 per=$3 t_end=$4 out=$work/$1_$2
  local cmd=("$pdamp" run "$deck" -D N_PER="$per" -D T_END="$t_end" -o "$out")
  [ "$label" != strong ] && cmd=("$pdamp" run "$deck" ${deck_args:-} -o "$out")
  [ "$ranks" -gt 1 ] && cmd=(env OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun --allow-run-as-root
    --oversubscribe -np "$ranks" "${cmd[@]}")
  local line
  line=$("${cmd[@]}" | grep "pdamp: done")
  local steps seconds
  steps=$(sed -E 's/.*done, ([0-9]+) steps.*/\1/' <<< "$line")
  seconds=$(sed -E 's/.* in ([0-9.e+-]+) s;.*/\1/' <<< "$line")
  local comm=""
  comm=$(grep -o "[0-9.e+-]* collectives and [0-9.e+-]* bytes sent per step" "$out/pdamp.log" || echo "serial")
  local same="-"
  if [ "$label" = strong ] && [ "$ranks" -gt 1 ]; then
    same="history identical to 1 rank's"
    cmp -s "$work/${label}_1/history.csv" "$out/history.csv" || same="HISTORY DIFFERS from 1 rank's"
  fi
  local spheres=$((16 * per))
  [ "$label" = weak ] && spheres=$((1600 * ranks))
  [ "$label" = many ] && spheres=4000
  [ "$label" = one ] && spheres=10000
  local slabs
  slabs=$(grep -o "[0-9]* own particles, [0-9]* ghosts.*each step; slab imbalance [0-9.]*" "$out/pdamp.log" || true)
  [ -n "$slabs" ] && same="rank 0: $slabs"
  awk -v l="$label" -v r="$ranks" -v n="$spheres" -v s="$steps" -v w="$seconds" -v c="$comm" -v m="$same" \
    'BEGIN { printf "%-6s ranks %d  spheres %5d  steps %7d  wall %8.2f s  %6.2f M particle-steps/s  %s; %s\n",
                    l, r, n, s, w, n * s / w / 1e6, c, m }'
}

echo "scaling: $(date -u +%F) $(nproc) cores, $(git rev-parse --short HEAD)"
for ranks in $(seq 1 "$max"); do run strong "$ranks" 100 "$t_end"; done
for ranks in $(seq 1 "$max"); do
  scripts/many_cavities_deck.sh $((16 * ranks)) 100 100000 > "$work/weak_$ranks.k"
  deck=$work/weak_$ranks.k run weak "$ranks" 0 0
done
scripts/many_cavities_deck.sh 1000 4 20000 > "$work/many.k"
for ranks in $(seq 1 "$max"); do
  deck=$work/many.k run many "$ranks" 0 0
done
for ranks in $(seq 1 "$max"); do
  deck=$(pwd)/input_decks/bench/w1_settle_N10000.k deck_args="-D NSTEPS=20000" run one "$ranks" 0 0
done
