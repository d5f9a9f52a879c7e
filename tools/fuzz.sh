#!/usr/bin/env bash
# make fuzz SECONDS=N: builds the fuzz preset (clang, libFuzzer, ASan + UBSan, no recovery)
# and runs every target in tests/fuzz for N seconds on its seed corpus, then prints a table:
# target, executions, executions per second, coverage (libFuzzer's edges and features),
# findings. New inputs go to build-fuzz/corpus/<target> (the repository's corpus is only
# read); a finding (crash, sanitizer report, leak, timeout, out of memory) is kept in
# build-fuzz/findings/<target>/ and fails the run: copy it into tests/fuzz/corpus/<target>/
# once fixed, where every test build replays it (ctest -R fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
case $seconds in '' | *[!0-9]*) echo "make fuzz: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
build=build-fuzz
jobs=${JOBS:-$(nproc)}
cmake --preset fuzz >/dev/null
cmake --build "$build" -j "$jobs" --target fuzz_targets
started=$(date +%s)
targets=$(cd "$build/tests/fuzz" && ls fuzz_* | grep -v '_replay$' | sed 's/^fuzz_//' | sort)
rows=()
failed=0
total_runs=0
for t in $targets; do
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  log="$build/fuzz_$t.log"
  rc=0
  # UBSan and ASan stop at the first report (the preset's -fno-sanitize-recover=all).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$findings/" "$work" "tests/fuzz/corpus/$t" \
    >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 | sed 's/cov: \([0-9]*\) ft: \([0-9]*\)/\1 edges, \2 features/')
  found=$(find "$findings" -type f | wc -l)
  if [ "$rc" -ne 0 ] && [ "$found" -eq 0 ]; then found=1; fi  # a crash libFuzzer could not save
  [ "$found" -eq 0 ] || { failed=1; grep -E "ERROR|SUMMARY|fuzz: " "$log" | head -5 >&2; }
  total_runs=$((total_runs + ${runs:-0}))
  rows+=("$(printf '%-14s %12s %10s   %-28s %s' "$t" "${runs:-0}" "${rate:-0}" "${cov:-?}" "$found")")
done
printf '\n%-14s %12s %10s   %-28s %s\n' "target" "executions" "per second" "coverage" "findings"
printf '%s\n' "${rows[@]}"
printf '(%s s per target, %d executions in all, %d s; load %s; logs %s/fuzz_*.log)\n' "$seconds" \
  "$total_runs" "$(($(date +%s) - started))" "$(cut -d' ' -f1 /proc/loadavg)" "$build"
if [ "$failed" -ne 0 ]; then
  echo "make fuzz: findings in $build/findings/" >&2
  exit 1
fi
