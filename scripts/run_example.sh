#!/usr/bin/env bash
# Sets up pdamp, runs the main shipped deck (the paper's Table 1 ring-down with 80 spheres) and
# renders its frames. Outputs outside the source tree, in $PDAMP_RUNS/table1/ (default
# ~/pdamp_runs/table1/): pdamp.log, history.csv, energy.csv, frames/ (VTK, opens in ParaView
# through frames.pvd) and render/ (PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/table1
build/pdamp run input_decks/table1/table1.k -D CONFIG=7 -o "$out"
build/pdamp render "$out" --every 2
echo "run_example: outputs in $out"
