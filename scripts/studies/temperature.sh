#!/usr/bin/env bash
# The temperature study (docs/studies.md): the ring-down of a host with eight epoxy spheres
# (Maxwell-3 properties from *MAT_ADD_TEMPERATURE_CURVES, Tg 120 degC) at the temperatures of
# input_decks/studies/temperature/temperatures.csv; zeta (Hilbert ring-down of the host) and the
# energy dissipated by mechanism against T. Outputs in build/studies/temperature/, figures copied
# to docs/figures/. JOBS (default 2) runs at once.
set -euo pipefail
cd "$(dirname "$0")/../.."
scripts/setup.sh > /dev/null
out=build/studies/temperature
figures=docs/figures
mkdir -p "$figures"
build/pdamp batch input_decks/studies/temperature/ring_down_vs_temperature.k \
  --table input_decks/studies/temperature/temperatures.csv -o "$out" -j "${JOBS:-2}"
# The rows whose ring-down gave a zeta (summary.csv says why for the others).
col=$(head -1 "$out/summary.csv" | tr ',' '\n' | grep -nx zeta | cut -d: -f1)
{ head -1 "$out/summary.csv"; tail -n +2 "$out/summary.csv" | awk -F, -v c="$col" '$c != ""'; } > "$out/summary_zeta.csv"
build/pdamp plot "$out/summary_zeta.csv" --x T --y zeta --points --title "Epoxy-sphere damper: damping against temperature" \
  --x-label "temperature (degC)" --y-label "damping ratio zeta of the ring-down (-)" -o "$figures/temperature_zeta.png"
build/pdamp plot "$out/summary.csv" --x T --y e_pp_normal --y e_pp_friction --y e_pw_normal --y e_pw_friction --y e_dissipated --points \
  --label "particle-particle impacts" --label "particle-particle friction" --label "particle-wall impacts" \
  --label "particle-wall friction" --label "all mechanisms" --legend top-left --title "Epoxy-sphere damper: energy dissipated by mechanism" \
  --x-label "temperature (degC)" --y-label "energy dissipated in 1 s (J)" -o "$figures/temperature_energy.png"
cut -d, -f3,"$col" "$out/summary.csv"
