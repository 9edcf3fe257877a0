#!/usr/bin/env bash
# The temperature study (docs/studies.md): the ring-down of a host with eight epoxy spheres
# (Maxwell-3 properties from *MAT_ADD_TEMPERATURE_CURVES, Tg 120 degC) at the temperatures of
# input_decks/studies/temperature/temperatures.csv; zeta (Hilbert ring-down of the host) and the
# energy dissipated by mechanism against T. Outputs in $PDAMP_RUNS/studies/temperature/, figures copied
# to docs/figures/. JOBS (default 2) runs at once.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/studies/temperature
figures=docs/figures
mkdir -p "$figures"
build/pdamp batch input_decks/studies/temperature/ring_down_vs_temperature.k \
  --table input_decks/studies/temperature/temperatures.csv -o "$out" -j "${JOBS:-2}"
# One table per sphere placement (SEED), keeping the rows whose ring-down gave a zeta (summary.csv
# says why for the others).
col=$(head -1 "$out/summary.csv" | tr ',' '\n' | grep -nx zeta | cut -d: -f1)
seed=$(head -1 "$out/summary.csv" | tr ',' '\n' | grep -nx SEED | cut -d: -f1)
for s in 31 7 1234; do
  { head -1 "$out/summary.csv"; tail -n +2 "$out/summary.csv" | awk -F, -v c="$col" -v k="$seed" -v s="$s" '$c != "" && $k == s'; } \
    > "$out/summary_seed$s.csv"
done
build/pdamp plot "$out"/summary_seed{31,7,1234}.csv --x T --y zeta --points --label "placement 1 (SEED 31)" \
  --label "placement 2 (SEED 7)" --label "placement 3 (SEED 1234)" --legend top-left \
  --title "Epoxy-sphere damper: damping against temperature" \
  --x-label "temperature (degC)" --y-label "damping ratio zeta of the ring-down (-)" -o "$figures/temperature_zeta.png"
build/pdamp plot "$out/summary_seed31.csv" --x T --y e_pp_normal --y e_pp_friction --y e_pw_normal --y e_pw_friction --y e_dissipated --points \
  --label "particle-particle impacts" --label "particle-particle friction" --label "particle-wall impacts" \
  --label "particle-wall friction" --label "all mechanisms" --legend top-left --title "Epoxy-sphere damper: energy dissipated by mechanism (SEED 31)" \
  --x-label "temperature (degC)" --y-label "energy dissipated in 1 s (J)" -o "$figures/temperature_energy.png"
cut -d, -f3,4,"$col" "$out/summary.csv"
