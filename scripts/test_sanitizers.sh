#!/usr/bin/env bash
# The whole test suite again under AddressSanitizer and UndefinedBehaviorSanitizer (GCC, build-asan/),
# then the fuzz targets (clang-14, build-fuzz/): every past crash input replayed, and a short fuzz of
# each target. scripts/test.sh runs this after the release suite; scripts/setup.sh installs the
# packages. FUZZ_SECONDS (default 30) is the fuzz budget per target, 0 to replay only.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

# Reports in our code stop the process (a failed test); the suppressions cover third-party leaks
# only, each with its reason (tests/sanitizers/).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

start=$SECONDS
if [ ! -f build-asan/build.ninja ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPDAMP_SANITIZE=ON
fi
cmake --build build-asan -j2
echo "sanitizers: build-asan built in $((SECONDS - start)) s"
start=$SECONDS
# Everything runs 2-5 times slower under the sanitizers: more time per test than ctest's default.
# The tests whose processes render (VTK through Mesa under Xvfb) end with 2 x 56 bytes leaked by the
# OpenGL driver that VTK loads and unloads again: LSan cannot name a module gone by exit, so no
# suppression can match it. They run with ASan and UBSan but without leak detection.
rendering='frf of a stepped sweep|ring-down of a linear free decay|^plot: |^plot command: (columns|pdamp frf)|^render: (with no display|--every)'
# Open MPI leaks about 120 KB between MPI_Init and MPI_Finalize in its own modules (some unloaded
# before exit, so no suppression can name them): every process started by mpirun runs with leak
# detection off too, ASan and UBSan still on, and the split-cavity cases over fewer steps
# (PDAMP_MPI_TEST_SHORT, tests/mpi/test_ranks.sh).
no_leak_check="$rendering|^mpi: |^batch: under mpirun"
ctest --test-dir build-asan --output-on-failure -j 2 --timeout 1500 -E "$no_leak_check"
PDAMP_MPI_TEST_SHORT=1 ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0 ctest --test-dir build-asan --output-on-failure -j 2 --timeout 1500 \
  -R "$no_leak_check"
echo "sanitizers: suite passed in $((SECONDS - start)) s"

start=$SECONDS
if [ ! -f build-fuzz/build.ninja ]; then
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
    -DCMAKE_CXX_COMPILER=clang++-14 -DPDAMP_FUZZ=ON -DPDAMP_TESTS=OFF
fi
cmake --build build-fuzz -j2 --target pdamp_fuzz_targets
echo "sanitizers: build-fuzz built in $((SECONDS - start)) s"
# libFuzzer's own options (scripts/fuzz.sh), not the suite's.
unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
ctest --test-dir build-fuzz --output-on-failure -j 2
seconds=${FUZZ_SECONDS:-30}
if [ "$seconds" -gt 0 ]; then
  FUZZ_CI=1 scripts/fuzz.sh all "$seconds"
fi
