#!/usr/bin/env bash
# Benchmarks: pdamp on the decks of input_decks/bench/ and, with --peers, LIGGGHTS 3.8 and LAMMPS
# 2022 (Debian packages liggghts, lammps) on the same workloads from ../shared/peers, one after
# another on one core. Prints particle-steps per second (N * steps / loop time) for each.
# With --threads, pdamp also runs each workload on 2 threads (`--threads 2`, recorded as pdamp-2t).
#   scripts/bench.sh [--peers] [--threads] [WORKLOAD ...]   e.g. scripts/bench.sh --peers w1b_settled_N1000
# Results also go to build/bench/results.tsv. Run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
peers=no
threads=no
while [ $# -gt 0 ]; do
  case $1 in
    --peers) peers=yes; shift ;;
    --threads) threads=yes; shift ;;
    *) break ;;
  esac
done
workloads=("$@")
[ ${#workloads[@]} -gt 0 ] || workloads=(w1_settle_N64 w1_settle_N1000 w1_settle_N10000 w1b_settled_N64
                                         w1b_settled_N1000 w1b_settled_N10000 w2_vibrated_N64 w2_vibrated_N1000)
out=build/bench
mkdir -p "$out"
results="$out/results.tsv"
printf 'workload\tcode\tparticles\tsteps\tloop_s\tparticle_steps_per_s\n' > "$results"

peer_dir=""
if [ $peers = yes ]; then
  command -v lmp >/dev/null && command -v liggghts >/dev/null ||
    { echo "bench: --peers needs: apt-get install -y --no-install-recommends liggghts lammps" >&2; exit 2; }
  peer_dir=$(mktemp -d)
  cp -r ../shared/peers/. "$peer_dir"
  chmod -R u+w "$peer_dir"
fi

record() { printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >> "$results"; printf '%-22s %-9s N=%-6s steps=%-7s loop %8.3f s  %10.3e particle-steps/s\n' "$@"; }

peer_run() {  # code input vars...
  local code=$1 input=$2; shift 2
  local exe=lmp; [ "$code" = liggghts ] && exe=liggghts
  (cd "$peer_dir" && $exe -nocite -log "log.$code" -in "$input" "$@" > "screen.$code" 2>&1)
  grep -m1 '^Loop time' "$peer_dir/log.$code" | awk '{print $4}'
}

for w in "${workloads[@]}"; do
  deck=input_decks/bench/$w.k
  [ -f "$deck" ] || { echo "bench: no deck $deck" >&2; exit 2; }
  codes=(pdamp)
  [ $threads = no ] || codes+=(pdamp-2t)
  for code in "${codes[@]}"; do
    count=1
    [ "$code" = pdamp ] || count=2
    build/pdamp run "$deck" -o "$out/$w" --threads $count > /dev/null
    n=$(awk '/^  particles:/ {print $2}' "$out/$w/pdamp.log")
    steps=$(awk '/^  steps:/ {print $2}' "$out/$w/pdamp.log")
    loop=$(awk '/^  wall time:/ {print $3}' "$out/$w/pdamp.log")
    record "$w" "$code" "$n" "$steps" "$loop" "$(awk -v n="$n" -v s="$steps" -v t="$loop" 'BEGIN {print n * s / t}')"
  done
  [ $peers = yes ] || continue
  N=${w##*_N}
  . "$peer_dir/data/box_N$N.env"
  case $w in
    w1_settle_*) data=rsa_N$N ;;
    w1b_settled_*) data=settled_N$N ;;
    w2_vibrated_*) data=w2snap_N$N ;;
  esac
  common=(-var data "data/$data.data" -var dt 2e-7 -var nsteps "$steps" -var thermo 5000)
  for code in lammps liggghts; do
    if [[ $w == w2_* ]]; then
      if [ $code = lammps ]; then
        loop=$(peer_run lammps lammps/in.w2 "${common[@]}" -var LX "$LX" -var LY "$LY" -var LZ "$LZ" -var Amp 0.0005 -var freq 100)
      else
        loop=$(peer_run liggghts liggghts/in.w2 "${common[@]}" -var stl "data/box_N$N.stl" -var Amp 0.0005 -var freq 100)
      fi
    else
      loop=$(peer_run $code $code/in.w1 "${common[@]}" -var LX "$LX" -var LY "$LY" -var LZ "$LZ")
    fi
    record "$w" "$code" "$N" "$steps" "$loop" "$(awk -v n="$N" -v s="$steps" -v t="$loop" 'BEGIN {print n * s / t}')"
  done
done
[ -z "$peer_dir" ] || rm -rf "$peer_dir"
echo "bench: results in $results"
