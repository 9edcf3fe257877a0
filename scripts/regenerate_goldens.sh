#!/usr/bin/env bash
# Reruns every case of tests/regression/cases.txt with a pdamp binary and compares its
# history.csv and energy.csv byte for byte (cmp) with tests/regression/goldens/<case>/.
#
#   scripts/regenerate_goldens.sh [BINARY]           rewrite the goldens (after saying, per case
#                                                    and file, whether the new output is
#                                                    byte-identical to the old golden)
#   scripts/regenerate_goldens.sh --check [BINARY]   compare only, write nothing; exit 1 on any
#                                                    difference, missing golden or failed run
#
# BINARY defaults to build/pdamp in the repository root (a BINARY given relative is taken from
# the current directory). Nothing is built; the runs use scratch folders that are removed.
# Exit status: 0 done (--check: all identical), 1 a difference or a failed run, 2 bad usage.
set -euo pipefail

usage() {
  sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
}

check=0
binary=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --check) check=1 ;;
    -h | --help) usage; exit 0 ;;
    -*) echo "regenerate_goldens.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *)
      if [[ -n "$binary" ]]; then
        echo "regenerate_goldens.sh: one binary only ('$binary' and '$1')" >&2; exit 2
      fi
      binary="$1" ;;
  esac
  shift
done

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[[ -n "$binary" ]] || binary="$root/build/pdamp"
# A relative binary is taken relative to the current directory; the runs happen in the root.
[[ "$binary" = /* ]] || binary="$PWD/$binary"
if [[ ! -x "$binary" ]]; then
  echo "regenerate_goldens.sh: no executable pdamp at '$binary'" >&2; exit 2
fi

cases_file="$root/tests/regression/cases.txt"
goldens="$root/tests/regression/goldens"
files=(history.csv energy.csv)

work="$(mktemp -d "${TMPDIR:-/tmp}/pdamp_goldens.XXXXXX")"
trap 'rm -rf "$work"' EXIT

if [[ $check -eq 1 ]]; then
  echo "checking goldens against $binary"
else
  echo "regenerating goldens with $binary"
fi

status=0
n_cases=0
n_same=0
declare -A listed=()
line_no=0
while IFS= read -r line || [[ -n "$line" ]]; do
  line_no=$((line_no + 1))
  line="${line%$'\r'}"
  [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
  read -r -a tok <<<"$line"
  if [[ ${#tok[@]} -lt 2 ]]; then
    echo "cases.txt:$line_no: needs NAME and DECK: '$line'" >&2; exit 2
  fi
  name="${tok[0]}"
  deck="${tok[1]}"
  args=("${tok[@]:2}")
  if [[ ! "$name" =~ ^[A-Za-z0-9_.-]+$ ]]; then
    echo "cases.txt:$line_no: case name '$name' may hold only letters, digits, _ - ." >&2; exit 2
  fi
  if [[ -n "${listed[$name]:-}" ]]; then
    echo "cases.txt:$line_no: case '$name' given twice" >&2; exit 2
  fi
  listed[$name]=1
  for ((i = 0; i < ${#args[@]}; i += 2)); do
    if [[ "${args[i]}" != "-D" || $((i + 1)) -ge ${#args[@]} || ! "${args[i + 1]}" =~ ^[A-Za-z_][A-Za-z0-9_]*=.+$ ]]; then
      echo "cases.txt:$line_no: case '$name': arguments must be '-D NAME=VALUE' pairs" >&2; exit 2
    fi
  done
  if [[ ! -f "$root/$deck" ]]; then
    echo "cases.txt:$line_no: case '$name': no deck '$deck'" >&2; exit 2
  fi
  n_cases=$((n_cases + 1))

  out="$work/$name"
  start=$(date +%s.%N)
  if ! (cd "$root" && "$binary" run "$deck" -o "$out" "${args[@]}") </dev/null >"$work/$name.log" 2>&1; then
    echo "$name: RUN FAILED ($binary run $deck -o OUTDIR ${args[*]})"
    tail -n 5 "$work/$name.log" | sed 's/^/    /'
    status=1
    continue
  fi
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')

  verdicts=()
  case_same=1
  for f in "${files[@]}"; do
    if [[ ! -f "$out/$f" ]]; then
      verdicts+=("$f NOT WRITTEN")
      case_same=0
      status=1
    elif [[ ! -f "$goldens/$name/$f" ]]; then
      verdicts+=("$f new (no golden)")
      case_same=0
      [[ $check -eq 1 ]] && status=1
    elif cmp -s "$out/$f" "$goldens/$name/$f"; then
      verdicts+=("$f identical")
    else
      first=$(cmp "$out/$f" "$goldens/$name/$f" 2>&1 | head -n 1 | sed 's/.* differ: /first at /' || true)
      verdicts+=("$f DIFFERS ($first)")
      case_same=0
      [[ $check -eq 1 ]] && status=1
    fi
  done
  [[ $case_same -eq 1 ]] && n_same=$((n_same + 1))
  printf '%-26s %6ss  %s\n' "$name" "$seconds" "$(IFS=';'; echo "${verdicts[*]}" | sed 's/;/; /g')"

  if [[ $check -eq 0 ]]; then
    all_written=1
    for f in "${files[@]}"; do [[ -f "$out/$f" ]] || all_written=0; done
    if [[ $all_written -eq 1 ]]; then
      mkdir -p "$goldens/$name"
      for f in "${files[@]}"; do cp "$out/$f" "$goldens/$name/$f"; done
    fi
  fi
done <"$cases_file"

# Golden folders that no case names any more: reported, never deleted.
if [[ -d "$goldens" ]]; then
  for d in "$goldens"/*/; do
    [[ -d "$d" ]] || continue
    d="${d%/}"
    d="${d##*/}"
    [[ -n "${listed[$d]:-}" ]] || echo "note: goldens/$d is not a case in cases.txt (left alone)"
  done
fi

if [[ $check -eq 1 ]]; then
  if [[ $status -eq 0 ]]; then
    echo "all $n_cases cases byte-identical to the goldens"
  else
    echo "$n_same of $n_cases cases byte-identical to the goldens: DIFFERENCES (see above)"
  fi
else
  echo "$n_same of $n_cases cases were byte-identical; goldens rewritten in tests/regression/goldens"
  [[ $status -eq 0 ]] || echo "some runs FAILED (see above): their goldens were left as they were"
fi
exit $status
