#!/usr/bin/env bash
# Soak runs (issue 12 item 7, docs/reliability.md); outputs in $PDAMP_RUNS/soak (default ~/pdamp_runs).
#
#   scripts/soak.sh run [STEPS]
#       The 64-sphere damper of Figure 6(c) for about STEPS steps (default 1e8: 30 dwells of the
#       sweep, about 11 s simulated), its resident memory sampled every 5 s (memory.csv); prints
#       the resident memory near the start and at the end, the peak, and the ledger's e_balance.
#   scripts/soak.sh batch [ROWS] [KILLS] [SEED]
#       A batch of ROWS rows (default 50) of input_decks/studies/soak/shaken_box.k, killed with
#       kill -9 KILLS times (default 8) at random moments and run again each time until it ends, against
#       the same batch undisturbed: every row's outputs and summary.csv must be the same bytes, and
#       every row must have run to its end exactly once over all the invocations.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh > /dev/null
pdamp=$PWD/build/pdamp
root=${PDAMP_RUNS:-${HOME:-/tmp}/pdamp_runs}/soak
mkdir -p "$root"

rss_kb() { awk '/^VmRSS/ {print $2}' "/proc/$1/status" 2>/dev/null || true; }

soak_run() {
  local steps=${1:-1e8} out="$root/run"
  # The Figure 6(c) step is about 1.09e-7 s (docs/benchmarks.md): 30 dwells of DWELL seconds.
  local dwell
  dwell=$(awk -v s="$steps" 'BEGIN { printf "%.6g", s * 1.09e-7 / 30 }')
  echo "soak run: Figure 6(c), 64 spheres, DWELL $dwell s (about $steps steps) into $out"
  "$pdamp" run input_decks/paper/figure6c_64_spheres.k -D DWELL="$dwell" -o "$out" > "$root/run.txt" 2>&1 &
  local pid=$! start_s=$SECONDS
  echo "seconds,rss_kb" > "$root/memory.csv"
  while kill -0 "$pid" 2> /dev/null; do
    local rss
    rss=$(rss_kb "$pid")
    [ -n "$rss" ] && echo "$((SECONDS - start_s)),$rss" >> "$root/memory.csv"
    sleep 5
  done
  wait "$pid"
  tail -1 "$root/run.txt"
  # The first sample after 5 s, when the run has built its lists and opened its outputs.
  awk -F, 'NR > 1 && (first == "" || $1 <= 5) {first = $2; t0 = $1} NR > 1 {last = $2; t1 = $1; if ($2 > peak) peak = $2}
           END {printf "resident memory: %d KiB at %d s, %d KiB at %d s (the end), peak %d KiB\n", first, t0, last, t1, peak}' \
    "$root/memory.csv"
  grep -E "^  (steps|e_balance|wall time)" "$out/pdamp.log"
}

soak_batch() {
  local rows=${1:-50} kills=${2:-8} seed=${3:-1}
  local deck=input_decks/studies/soak/shaken_box.k table="$root/rows.csv"
  { echo "G"; for k in $(seq 1 "$rows"); do echo "-$((400 + 40 * k))"; done; } > "$table"
  rm -rf "$root/calm" "$root/killed" "$root/invocations"
  mkdir -p "$root/invocations"
  echo "soak batch: $rows rows, undisturbed first"
  local calm_start calm_seconds
  calm_start=$(date +%s.%N)
  "$pdamp" batch "$deck" --table "$table" -j 2 -o "$root/calm" > "$root/calm.txt"
  calm_seconds=$(awk -v a="$calm_start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  echo "undisturbed: $calm_seconds s"
  RANDOM=$seed
  local k=0 done_kills=0 status
  while [ "$done_kills" -lt "$kills" ]; do
    k=$((k + 1))
    "$pdamp" batch "$deck" --table "$table" -j 2 -o "$root/killed" > "$root/invocations/$k.txt" 2>&1 &
    local pid=$!
    # A random moment within the first quarter of what the undisturbed batch took.
    sleep "$(awk -v r=$RANDOM -v t="$calm_seconds" 'BEGIN { printf "%.2f", 0.05 + 0.25 * t * r / 32767 }')"
    kill -9 "$pid" 2> /dev/null || true
    wait "$pid" && status=0 || status=$?
    echo "invocation $k: status $status, rows ended so far: $(ls "$root"/killed/row_*/batch_row.txt 2> /dev/null | wc -l)"
    [ "$status" = 0 ] && break
    done_kills=$((done_kills + 1))
  done
  if [ "${status:-1}" != 0 ]; then
    k=$((k + 1))
    "$pdamp" batch "$deck" --table "$table" -j 2 -o "$root/killed" > "$root/invocations/$k.txt"
    echo "invocation $k: ran to its end"
  fi
  echo "killed $done_kills times with kill -9"
  local bad=0
  cmp -s "$root/calm/summary.csv" "$root/killed/summary.csv" || { echo "summary.csv differs"; bad=1; }
  for dir in "$root"/calm/row_*; do
    local row
    row=$(basename "$dir")
    for f in history.csv energy.csv; do
      cmp -s "$dir/$f" "$root/killed/$row/$f" || { echo "$row/$f differs"; bad=1; }
    done
  done
  # Each row's run ended once: one "ok, N s" line over all invocations (kept rows say "kept").
  local twice
  twice=$(cat "$root"/invocations/*.txt | grep -oE "^row [0-9]+ \(row_[0-9]+\): ok, [0-9.e+-]+ s" |
    awk '{print $2}' | sort | uniq -c | awk -v n="$rows" '$1 != 1 {print} END {}' | wc -l)
  local ran
  ran=$(cat "$root"/invocations/*.txt | grep -oE "^row [0-9]+ \(row_[0-9]+\): ok, [0-9.e+-]+ s" | awk '{print $2}' | sort -u | wc -l)
  echo "rows that ran to their end: $ran of $rows; rows run more than once: $twice"
  [ "$ran" = "$rows" ] && [ "$twice" = 0 ] || bad=1
  [ "$bad" = 0 ] && echo "soak batch: every row identical to the undisturbed batch, none lost or run twice"
  return "$bad"
}

case "${1:-}" in
  run) shift; soak_run "$@" ;;
  batch) shift; soak_batch "$@" ;;
  *) echo "usage: scripts/soak.sh run [STEPS] | batch [ROWS] [KILLS] [SEED]" >&2; exit 2 ;;
esac
