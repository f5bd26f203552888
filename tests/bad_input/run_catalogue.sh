#!/usr/bin/env bash
# Runs every case of catalogue.txt through `pace render` and checks that it fails as it must:
# exit code 2, exactly one line on stderr containing the expected text (and, for scene cases, the
# scene file's name), no frame file written, no crash. Usage: run_catalogue.sh PACE_BINARY
set -uo pipefail
pace=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A hostile case made here rather than checked in: a 65 MiB scene file.
{ printf '{"objects": [], "pad": "'; head -c $((65 << 20)) /dev/zero | tr '\0' 'x'; printf '"}\n'; } > "$work/huge_file.json"

failures=0
cases=0
check_case() {
  local scene=$1 args=$2 expected=$3
  local out="$work/out.$cases"
  mkdir -p "$out"
  args=${args//\{tmp\}/$out}
  local output_args=(-o "$out/frame.####.png")
  [[ " $args " == *" -o "* ]] && output_args=()
  # shellcheck disable=SC2086
  (cd "$here/scenes" && "$pace" render "$scene" $args "${output_args[@]}" --quiet) >"$work/stdout" 2>"$work/stderr"
  local code=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  local problem=""
  if [ "$code" -ne 2 ]; then problem="exit code $code, expected 2"
  elif [ "$lines" -ne 1 ]; then problem="$lines lines on stderr, expected 1"
  elif ! grep -qF -- "$expected" "$work/stderr"; then problem="stderr lacks: $expected"
  elif [ -z "$args" ] && ! grep -qF -- "$scene" "$work/stderr"; then problem="stderr does not name $scene"
  elif [ -n "$(find "$out" -type f | head -n 1)" ]; then problem="files were written: $(find "$out" -type f | head -n 3 | tr '\n' ' ')"
  fi
  cases=$((cases + 1))
  if [ -n "$problem" ]; then
    failures=$((failures + 1))
    echo "FAIL $scene $args: $problem"
    sed 's/^/    stderr: /' "$work/stderr" | head -n 5
  else
    echo "ok   $scene $args: $(cat "$work/stderr")"
  fi
}

while IFS="|" read -r scene args expected; do
  [[ -z "$scene" || "$scene" == \#* ]] && continue
  scene=$(echo "$scene" | xargs); args=$(echo "$args" | xargs)
  expected=${expected# }
  check_case "$scene" "$args" "$expected"
done <"$here/catalogue.txt"
check_case "$work/huge_file.json" "" "larger than the 64 MiB a scene file may have"

echo "$((cases - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
