#!/usr/bin/env bash
# Formats every C++ source with the repository's .clang-format (clang-format 14 from Debian).
#   scripts/format.sh          rewrite the files in place
#   scripts/format.sh --check  change nothing; exit 1 and list the files that are not formatted
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$tool" ]; then
  echo "format.sh: clang-format not found (apt-get install clang-format-14)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.h' 'viz/*.cpp' 'viz/*.h' 'tests/*.cpp' 'tests/*.h')
if [ "${1:-}" = "--check" ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$tool" --style=file "$f" | cmp -s - "$f"; then
      echo "not formatted: $f"
      bad=1
    fi
  done
  exit $bad
fi
"$tool" --style=file -i "${files[@]}"
