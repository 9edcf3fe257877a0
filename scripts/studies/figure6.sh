#!/usr/bin/env bash
# The Figure 6 study (docs/studies.md): the beam's tip response through its first mode for the
# four configurations of the paper's Figure 6 - (a) bare beam, (b) one 0.25 in sphere, (c) 64
# spheres of 0.0625 in, (d) the particles' mass lumped on - each swept up and down in frequency,
# (b) and (c) also with friction (MU 0.3) and without. Outputs in $PDAMP_RUNS/studies/figure6/, figures
# copied to docs/figures/. JOBS (default 2) runs at once; SKIP_RUNS=1 analyses the runs already there.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/figure6
figures=docs/figures
mkdir -p "$figures"
tables=input_decks/studies/figure6
declare -A table=([a]=bare [b]=one_sphere [c]=particles [d]=bare)
declare -A deck=([a]=figure6a_bare_beam [b]=figure6b_one_sphere [c]=figure6c_64_spheres [d]=figure6d_added_mass)
for k in a d b c; do
  [ "${SKIP_RUNS:-0}" = 1 ] || build/pdamp batch "input_decks/paper/${deck[$k]}.k" --table "$tables/${table[$k]}.csv" -o "$out/$k" -j "${JOBS:-2}"
done
: > "$out/peaks.txt"
frf() {  # frf CONFIG UP DOWN: up and down overlaid, peaks noted
  build/pdamp frf "$out/$1/$2" "$out/$1/$3" | tee "$out/$1/$2/frf.txt"
  echo "($1) $2/$3: $(grep -E '^peak_(frequency|amplitude)(_2)?:' "$out/$1/$2/frf.txt" | tr '\n' ' ')" >> "$out/peaks.txt"
}
frf a up down
frf d up down
for k in b c; do
  frf $k up_fric0 down_fric0
  frf $k up_fric1 down_fric1
  build/pdamp plot "$out/$k"/{up_fric0,down_fric0,up_fric1,down_fric1}/frf.csv --x freq --y amplitude --log-y --points \
    --label "up, no friction" --label "down, no friction" --label "up, MU 0.3" --label "down, MU 0.3" \
    --title "Figure 6($k): sweeps up and down, with and without friction" --x-label "frequency (Hz)" \
    --y-label "tip amplitude (in) for 1.0e-3 lbf" -o "$figures/figure6${k}_friction.png"
done
build/pdamp plot "$out"/a/up/frf.csv "$out"/d/up/frf.csv "$out"/b/up_fric0/frf.csv "$out"/c/up_fric0/frf.csv \
  --x freq --y amplitude --log-y --points --label "(a) bare beam" --label "(d) particle mass added" \
  --label "(b) one 0.25 in sphere" --label "(c) 64 spheres of 0.0625 in" --legend top-left \
  --title "Figure 6: tip response, sweeps up, no friction" --x-label "frequency (Hz)" \
  --y-label "tip amplitude (in) for 1.0e-3 lbf" -o "$figures/figure6_configurations.png"
cat "$out/peaks.txt"
