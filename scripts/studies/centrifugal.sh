#!/usr/bin/env bash
# The centrifugal study (docs/studies.md): the blade-tip damper of input_decks/paper/
# centrifugal_blade.k at centrifugal loads from 400 to 75 000 g, each at out-of-plane
# disturbances of 50, 100 and 200 g; the energy the particles dissipate over the second half of
# each run (25 disturbance cycles, past the start-up), against the load. Outputs in $PDAMP_RUNS/studies/centrifugal/, figures copied to
# docs/figures/. JOBS (default 2) runs at once.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/centrifugal
figures=docs/figures
mkdir -p "$figures"
build/pdamp batch input_decks/paper/centrifugal_blade.k --table input_decks/studies/centrifugal/levels.csv -o "$out" -j "${JOBS:-2}"
# One table per disturbance level for the plot (summary.csv holds all of them), keeping the
# rows with e_dissipated_second_half > 0: a damper that does nothing dissipates zero give or take
# round-off (|value| ~1e-11..1e-8 here), which a log axis cannot show (docs/studies.md lists them).
col=$(head -1 "$out/summary.csv" | tr ',' '\n' | grep -nx e_dissipated_second_half | cut -d: -f1)
for d in 50 100 200; do
  { head -1 "$out/summary.csv"; grep -E "^[0-9]+,g[0-9]+_d${d}," "$out/summary.csv" | awk -F, -v c="$col" '$c > 0'; } \
    > "$out/summary_d$d.csv"
done
build/pdamp plot "$out"/summary_d{50,100,200}.csv --x G_LEVEL --y e_dissipated_second_half --log-x --log-y --points --legend bottom-right \
  --label "disturbance 50 g" --label "disturbance 100 g" --label "disturbance 200 g" \
  --title "Blade-tip damper: energy dissipated in the last 25 disturbance cycles" --x-label "centrifugal load (g)" \
  --y-label "energy dissipated, t = 0.05-0.1 s (lbf in)" -o "$figures/centrifugal_dissipation.png"
