#!/usr/bin/env bash
# The Figure 6(c) study as the deck ships it (30 dwells of 1 s, 25 -> 30 Hz), swept up and down at
# once on two cores (pdamp batch -j 2), then `pdamp frf` of both (docs/studies.md, benchmarks.md).
#   scripts/studies/figure6c_sweeps.sh [OUTDIR]     default: $PDAMP_RUNS/studies/figure6c_sweeps
# SFS (default 0.1) and DTADAPT (default 1) are the deck's stiffness scaling and adaptive step: the
# settings that bring the two sweeps under 10 minutes on 2 cores; SFS=1 DTADAPT=0 is the reference
# (about 30 minutes). REF=DIR compares each dwell's amplitude with an earlier run's DIR/{up,down}.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/figure6c_sweeps}
sfs=${SFS:-0.1}
adapt=${DTADAPT:-1}
mkdir -p "$out"
table="$out/sweeps.csv"
printf 'name,DOWN,SFS,DTADAPT\nup,0,%s,%s\ndown,1,%s,%s\n' "$sfs" "$adapt" "$sfs" "$adapt" > "$table"
start=$(date +%s)
build/pdamp batch input_decks/paper/figure6c_64_spheres.k --table "$table" -o "$out/runs" -j 2
echo "figure6c_sweeps: SFS $sfs, DTADAPT $adapt: both sweeps in $(($(date +%s) - start)) s of wall time"
build/pdamp frf "$out/runs/up" "$out/runs/down" | tee "$out/frf.txt"

# Dwell by dwell against a reference: the change over the two runs' combined scatter.
if [ -n "${REF:-}" ]; then
  for sweep in up down; do
    paste -d, "$REF/$sweep/frf.csv" "$out/runs/$sweep/frf.csv" | awk -F, -v sweep=$sweep '
      NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = col[$k] ? col[$k] : k; n = NF / 2; next }
      { a = $col["amplitude"]; b = $(col["amplitude"] + n); sa = $col["scatter"]; sb = $(col["scatter"] + n)
        change = (b - a) / a; s = sqrt(sa * sa + sb * sb); ++rows
        if (change < 0) change = -change
        if (change <= s) ++within; if (change <= 2 * s) ++within2
        if (change > worst) { worst = change; at = $col["freq"] } }
      END { printf "%s: %d dwells, |change| within the combined scatter in %d, within twice it in %d; largest %.1f %% at %s Hz\n",
                   sweep, rows, within, within2, 100 * worst, at }'
  done
fi
