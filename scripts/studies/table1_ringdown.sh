#!/usr/bin/env bash
# The Table 1 ring-down study (docs/studies.md): each of the paper's eight configurations held at
# U0 = 0.2 cm for 0.3 s while the spheres settle, then released (input_decks/studies/table1/
# configs.csv), then zeta of the whole decay and zeta against amplitude (dB re 1 g, the
# paper's Figure 12) from the tip's displacement (amplitudes as the mode's acceleration, w^2 |u|). Outputs in $PDAMP_RUNS/studies/table1/, figures copied
# to docs/figures/. JOBS (default 2) rows run at once; SKIP_RUNS=1 analyses the runs already there.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/table1
figures=docs/figures
mkdir -p "$figures"
[ "${SKIP_RUNS:-0}" = 1 ] || build/pdamp batch input_decks/table1/table1.k --table input_decks/studies/table1/configs.csv -o "$out" -j "${JOBS:-2}"
labels=(equivalent-mass "1 x 0.635 cm" "2 x 0.556 cm" "3 x 0.476 cm" "5 x 0.397 cm" "10 x 0.318 cm"
        "24 x 0.238 cm" "80 x 0.159 cm")
: > "$out/zeta.txt"
for c in 0 1 2 3 4 5 6 7; do
  if build/pdamp ringdown "$out/config$c" --node 1 --dof 3 --signal u --g 981 --t0 0.3 --trim 2 --window 5 > "$out/config$c/ringdown.txt" 2>&1; then
    echo "config$c ${labels[$c]}: $(grep -E '^(zeta|frequency|r_squared):' "$out/config$c/ringdown.txt" | tr '\n' ' ')" >> "$out/zeta.txt"
  else
    echo "config$c ${labels[$c]}: $(cat "$out/config$c/ringdown.txt")" >> "$out/zeta.txt"
  fi
done
args=()
for c in 1 2 3 4 5 6 7; do args+=(--label "${labels[$c]}"); done
build/pdamp plot "$out"/config{1,2,3,4,5,6,7}/damping_vs_amplitude.csv --x amplitude_db --y zeta "${args[@]}" \
  --title "Table 1 ring-downs: damping against amplitude" --x-label "tip acceleration amplitude (dB re 1 g)" \
  --y-label "damping ratio zeta (-)" --points --legend top-left -o "$figures/table1_zeta_vs_amplitude.png"
cp "$out/config7/ringdown.png" "$figures/table1_config7_ringdown.png"
cp "$out/config0/ringdown.png" "$figures/table1_config0_ringdown.png"
cat "$out/zeta.txt"
