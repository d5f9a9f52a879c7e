#!/usr/bin/env bash
# mdock-detect on bad input: one line on stderr naming the file or the option, exit 2;
# and a good frame: one JSON line, exit 0.
set -uo pipefail
exe=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
expect() {  # expect "what" "needle" args...
  local what=$1 needle=$2
  shift 2
  local err rc
  err=$("$exe" "$@" 2>&1 >/dev/null)
  rc=$?
  if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || [[ "$err" != *"$needle"* ]]; then
    echo "FAIL $what: exit $rc, stderr: $err"
    fail=1
  fi
}
printf 'P6\n4 2\n255\n' >"$dir/short.ppm"
head -c 5 /dev/zero >>"$dir/short.ppm"
printf 'P3\n1 1\n255\n0 0 0\n' >"$dir/ascii.ppm"
printf 'P6\n0 2\n255\n' >"$dir/zero.ppm"
head -c 100 /dev/zero >"$dir/raw.bin"
expect "missing file" "$dir/none.ppm: cannot open" "$dir/none.ppm"
expect "short ppm" "bytes of pixels, 24 needed" "$dir/short.ppm"
expect "ascii ppm" "not a binary PPM" "$dir/ascii.ppm"
expect "zero width" "bad width" "$dir/zero.ppm"
expect "raw size" "100 bytes, a 8x8 rgb565 frame is 128" --raw rgb565:8x8 "$dir/raw.bin"
expect "raw spec" "--raw: expected FORMAT:WxH" --raw rgb565 "$dir/raw.bin"
expect "odd yuyv" "--raw: yuyv:7x8:" --raw yuyv:7x8 "$dir/raw.bin"
expect "format" "--as: 'rgb' is not" --as rgb "$dir/short.ppm"
expect "option" "unknown option '--x'" --x
expect "nothing" "no frames given"
# A good frame: grey, nothing found, one JSON line.
{ printf 'P6\n8 8\n255\n'; head -c 192 /dev/zero | tr '\0' '\200'; } >"$dir/grey.ppm"
out=$("$exe" "$dir/grey.ppm")
rc=$?
if [ "$rc" -ne 0 ] || [[ "$out" != *'"found":false'* ]] || [ "$(printf '%s\n' "$out" | wc -l)" -ne 1 ]; then
  echo "FAIL good frame: exit $rc, stdout: $out"
  fail=1
fi
exit $fail
