#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in build-fuzz/ with clang-14 and fuzzes one of them, or
# each in turn, for SECONDS:
#
#   scripts/fuzz.sh TARGET SECONDS     TARGET: deck, restart, batch_table, measured_csv
#   scripts/fuzz.sh all SECONDS
#
# The corpus grows in build-fuzz/corpus/TARGET (kept between runs); the seeds are assembled afresh
# from the repository's decks and CSV files and a short run's restart files; crashes, leaks,
# time-outs and out-of-memory inputs land in build-fuzz/crashes/TARGET. Exits 1 when a target found
# any. FUZZ_KEEP_GOING=1 fuzzes on after a finding (libFuzzer's fork mode) instead of stopping.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

if [ $# -ne 2 ] || ! [[ $2 =~ ^[0-9]+$ ]]; then
  echo "usage: scripts/fuzz.sh TARGET|all SECONDS (TARGET: deck restart batch_table measured_csv)" >&2
  exit 2
fi
targets=("$1")
[ "$1" = all ] && targets=(deck restart batch_table measured_csv)
seconds=$2

build=build-fuzz
if [ ! -f $build/build.ninja ]; then
  cmake -S . -B $build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DPDAMP_FUZZ=ON -DPDAMP_TESTS=OFF
fi
cmake --build $build -j2 --target pdamp_fuzz_targets

# One seed folder per target, rebuilt every time so that it follows the repository.
seed_decks() {
  local out=$1 n=0 f
  while IFS= read -r -d '' f; do
    cp "$f" "$out/$(printf '%04d' $n)_$(basename "$f")"
    n=$((n + 1))
  # Not the memory benchmark: its million spheres take longer than -timeout under ASan by design.
  done < <(find input_decks tests/data tests/regression/decks -name '*.k' -not -name 'memory_*' -print0 | sort -z)
  # The deck snippets of the keyword manual: every code block with a keyword line, made a deck.
  awk -v out="$out" '
    /^```/ { if (inside) { if (keywords) { f = sprintf("%s/manual_%03d.k", out, ++k);
                                             if (!has_keyword) print "*KEYWORD" > f;
                                             printf "%s", text > f; close(f) } }
             inside = !inside; text = ""; keywords = 0; has_keyword = 0; next }
    inside { text = text $0 "\n"; if ($0 ~ /^\*/) keywords = 1; if ($0 ~ /^\*KEYWORD/) has_keyword = 1 }
  ' docs/keywords.md
}

# A short run of the output keywords' example writes restart files (and history/energy CSV files).
run_outputs=""
short_run() {
  [ -n "$run_outputs" ] && return 0
  local pdamp=${PDAMP_BINARY:-}
  for candidate in build/pdamp build-asan/pdamp; do
    [ -z "$pdamp" ] && [ -x $candidate ] && pdamp=$candidate
  done
  run_outputs=$build/seed_run
  rm -rf "$run_outputs"
  if [ -z "$pdamp" ]; then
    echo "fuzz: no pdamp binary (build/ or build-asan/; or set PDAMP_BINARY): no restart seeds" >&2
    mkdir -p "$run_outputs"
    return 0
  fi
  # The example runs 1 s of simulated time (minutes under ASan): 2 ms, a restart file every 0.5 ms.
  awk '/^\*/ { key = $1 } !/^[*$]/ && key != "" {
         if (key == "*CONTROL_TERMINATION") $0 = "0.002"; if (key == "*DATABASE_RESTART") $0 = "0.0005"; key = "" }
       { print }' input_decks/examples/outputs.k > "$build/seed_run.k"
  "$pdamp" run "$build/seed_run.k" -o "$run_outputs" > "$build/seed_run.log" 2>&1 ||
    echo "fuzz: the seed run failed (see $build/seed_run.log)" >&2
}

seed_csv() {
  local out=$1 n=0 f
  short_run
  while IFS= read -r -d '' f; do
    # A wide history.csv: its first rows are enough as a seed (libFuzzer trims inputs to -max_len).
    head -c 4096 "$f" > "$out/$(printf '%04d' $n)_$(basename "$f")"
    n=$((n + 1))
  done < <(find input_decks tests/data tests/regression "$run_outputs" -name '*.csv' -print0 | sort -z)
}

seed_restart() {
  local out=$1
  short_run
  find "$run_outputs" -name 'restart_*.h5' -exec cp {} "$out/" \;
}

status=0
for t in "${targets[@]}"; do
  binary=$build/fuzz/fuzz_$t
  [ -x "$binary" ] || { echo "fuzz: no target '$t' ($binary)" >&2; exit 2; }
  seeds=$build/seeds/$t corpus=$build/corpus/$t crashes=$build/crashes/$t
  rm -rf "$seeds"
  mkdir -p "$seeds" "$corpus" "$crashes"
  dict=()
  max_len=4096
  case $t in
    deck) seed_decks "$seeds"; dict=(-dict=tests/fuzz/deck.dict); max_len=16384 ;;
    batch_table | measured_csv) seed_csv "$seeds" ;;
    restart) seed_restart "$seeds"; max_len=$((256 * 1024)) ;;
  esac
  counted=(-type f)
  [ "${FUZZ_CI:-0}" = 1 ] && counted=(-type f -not -name 'timeout-*' -not -name 'oom-*' -not -name 'slow-unit-*')
  before=$(find "$crashes" "${counted[@]}" | wc -l)
  mode=()
  [ "${FUZZ_KEEP_GOING:-0}" = 1 ] && mode=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  # CI's short budget fails on crashes and sanitizer reports only: a slow or large input found by
  # chance on a busy machine is kept in $crashes and reported, for a longer run to judge.
  [ "${FUZZ_CI:-0}" = 1 ] && mode=(-fork=1 -ignore_ooms=1 -ignore_timeouts=1)
  echo "fuzz: $t for $seconds s ($(find "$seeds" -type f | wc -l) seeds, $(find "$corpus" -type f | wc -l) in the corpus)"
  log=$build/fuzz_$t.log
  # A timeout or out-of-memory input is a finding: extreme values must get an answer in bounded time.
  set +e
  asan=detect_leaks=1 lsan=""
  # libhdf5 checks its allocations: a damaged header's huge size is its error to report, not a crash.
  # Its leaks on damaged headers are suppressed (tests/fuzz/lsan_restart.supp says why).
  [ "$t" = restart ] && asan=detect_leaks=1:allocator_may_return_null=1:fast_unwind_on_malloc=0 &&
    lsan=suppressions=$root/tests/fuzz/lsan_restart.supp
  ASAN_OPTIONS=${ASAN_OPTIONS:-$asan} LSAN_OPTIONS=${LSAN_OPTIONS:-$lsan} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
    "$binary" "${mode[@]}" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=$max_len -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" "$seeds" > "$log" 2>&1
  rc=$?
  set -e
  after=$(find "$crashes" "${counted[@]}" | wc -l)
  # The last status line: executions, coverage (edges), features, corpus.
  grep -E '^#[0-9]+' "$log" | tail -1 || true
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^INFO: exiting|^Done' "$log" | tail -3 || true
  echo "fuzz: $t: exit $rc, corpus $(find "$corpus" -type f | wc -l) files, $((after - before)) new findings in $crashes (log $log)"
  if [ $rc -ne 0 ] || [ "$after" -gt "$before" ]; then
    grep -E 'ERROR: |runtime error|SUMMARY|Test unit written' "$log" | head -10 || true
    status=1
  fi
done
exit $status
