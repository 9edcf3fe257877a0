#!/usr/bin/env bash
# The Figure 3 study (docs/studies.md): 64 spheres of 0.0625 in settling under gravity in the
# Table 1 cavity, 21 frames (t = 0 to 0.4 s) rendered headless; the kinetic energy's fall from
# energy.csv. Outputs in $PDAMP_RUNS/studies/figure3/, figures copied to docs/figures/.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/figure3
figures=docs/figures
mkdir -p "$figures"
build/pdamp run input_decks/paper/figure3_settling.k -o "$out"
build/pdamp render "$out" --size 960x720
for k in 000000 000002 000005 000020; do cp "$out/render/frame_$k.png" "$figures/figure3_frame_$k.png"; done
# The spheres start at rest: the first row's kinetic energy is 0, which a log axis cannot show.
# The filtered copy lives outside the run folder, which holds pdamp's files only.
moving=$(mktemp --suffix=.csv)
trap 'rm -f "$moving"' EXIT
awk -F, 'NR == 1 || $2 > 0' "$out/energy.csv" > "$moving"
build/pdamp plot "$moving" --x t --y ke_particles --log-y --title "Figure 3: 64 spheres settling" \
  --x-label "time (s)" --y-label "particle kinetic energy (lbf in)" -o "$figures/figure3_kinetic_energy.png"
