#!/usr/bin/env bash
# Per-phase profile of every deck in input_decks/paper/ (issue 11, docs/benchmarks.md): each deck
# runs a short span (the -D settings below), one after another on one core; the report gives the
# log's time per phase and, when `perf` is installed (Debian: linux-perf), the hottest functions
# from `perf record -e cpu-clock`. Run it on a quiet machine.
#   scripts/profile_decks.sh [PDAMP] [OUTDIR]      defaults: build/pdamp, build/profile
# The report is OUTDIR/profile.md; each run's outputs and perf data stay in OUTDIR/<deck>/.
set -euo pipefail
cd "$(dirname "$0")/.."
pdamp=$(realpath "${1:-build/pdamp}")
out=${2:-build/profile}
mkdir -p "$out"
report="$out/profile.md"

# deck name -> the -D settings that shorten it (the model and its step are the deck's own)
declare -A short=(
  [centrifugal_blade]="-D T_END=0.02"
  [figure3_settling]="-D T_END=0.1"
  [figure6a_bare_beam]="-D DWELL=0.2"
  [figure6b_one_sphere]="-D DWELL=0.05"
  [figure6c_64_spheres]="-D F1=26.6 -D F2=27.4 -D NSTEP=3 -D DWELL=0.1"
  [figure6d_added_mass]="-D DWELL=0.2"
)
have_perf=no
if command -v perf > /dev/null && perf record -e cpu-clock -o /dev/null true > /dev/null 2>&1; then have_perf=yes; fi

{
  echo "# Per-phase profile of the paper decks"
  echo
  # The commit is the source tree's the binary was built from, when it lies in a git work tree.
  commit=$(git -C "$(dirname "$pdamp")" rev-parse --short HEAD 2>/dev/null || echo '?')
  echo "$(date -u '+%Y-%m-%d %H:%M UTC'), $pdamp (commit $commit), $("$pdamp" --version 2>&1 | head -1),"
  echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), perf: $have_perf"
} > "$report"

for deck in centrifugal_blade figure3_settling figure6a_bare_beam figure6b_one_sphere figure6c_64_spheres figure6d_added_mass; do
  dir="$out/$deck"
  rm -rf "$dir"
  # shellcheck disable=SC2086  # the settings are words
  if [ $have_perf = yes ]; then
    perf record -q -e cpu-clock -o "$out/$deck.perf.data" "$pdamp" run "input_decks/paper/$deck.k" ${short[$deck]} -o "$dir" > /dev/null 2>&1
  else
    "$pdamp" run "input_decks/paper/$deck.k" ${short[$deck]} -o "$dir" > /dev/null
  fi
  log="$dir/pdamp.log"
  {
    echo
    echo "## $deck (${short[$deck]})"
    echo
    echo '```'
    sed -n '/^== Performance ==/,$p' "$log" | sed '1d'
    if [ $have_perf = yes ]; then
      echo "  hottest functions (perf, cpu-clock samples):"
      perf report -i "$out/$deck.perf.data" --no-children --stdio --sort symbol 2> /dev/null |
        grep -E '^ +[0-9.]+%' | head -8 | sed -E 's/ +/ /g; s/\(.*//; s/ - - *$//' | cut -c1-110 | sed 's/^/   /' || true
    fi
    echo '```'
  } >> "$report"
  echo "profile: $deck done" >&2
done
echo "profile: report in $report" >&2
