#!/usr/bin/env bash
# Sets up and builds what is missing, then runs every test through ctest; then the same suite under
# ASan and UBSan and a short fuzz of the readers (scripts/test_sanitizers.sh; PDAMP_SANITIZERS=0
# skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest --output-on-failure -j 2)
if [ "${PDAMP_SANITIZERS:-1}" != 0 ]; then
  scripts/test_sanitizers.sh
fi
