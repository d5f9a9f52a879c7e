#!/usr/bin/env bash
# make sanitize: the unit and integration tests (every ctest test) under AddressSanitizer,
# LeakSanitizer and UndefinedBehaviorSanitizer: the asan preset (-O1 -g, assertions on,
# -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all) in build-asan.
# Third-party reports are suppressed by tools/sanitizers/ (each entry says what and why);
# our own code never is. Fails on a failed test and on any ASan or LSan report, also from a
# process a test started whatever its exit status (each report is a file in
# build-asan/sanitizer-reports/, printed here); a UBSan report kills its process (no
# recovery), which fails the test that ran it. Prints the elapsed time and the load.
# Usage: tools/sanitize.sh [ctest arguments, e.g. -R Detector]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
jobs=${JOBS:-$(nproc)}
started=$(date +%s)
echo "make sanitize: load $(cut -d' ' -f1-3 /proc/loadavg) at the start, $jobs jobs"
cmake --preset asan >/dev/null
cmake --build "$build" -j "$jobs"
built=$(date +%s)

supp=$PWD/tools/sanitizers
reports=$PWD/$build/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# ASan and LSan write each report to sanitizer-reports/report.<program>.<pid> (UBSan ignores
# log_path and writes to stderr). check_initialization_order: also the static
# initialisation order across translation units. The suppressions files of
# tools/sanitizers/ when there are any (its README says what each file is for); UBSan has
# none, since it ignores them for checks that do not recover.
suppressions() { [ ! -f "$supp/$1" ] || echo ":suppressions=$supp/$1"; }
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:log_path=$reports/report:log_exe_name=1$(suppressions asan.supp)"
export LSAN_OPTIONS="print_suppressions=0$(suppressions lsan.supp)"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# The environment of tools/sanitizers/environment (third-party reports no suppressions file
# can name; each line says why).
set -a
# shellcheck source=sanitizers/environment
. "$supp/environment"
set +a
# The tests' guards against a hung run (tests/apps/cli_runner.hpp) four times as long: a
# simulation runs 20 to 30 times slower than in the release build. No test asserts a time
# through them; the real-time tests keep theirs.
export MDOCK_TEST_TIME_SCALE=4

rc=0
ctest --test-dir "$build" -j "$jobs" --output-on-failure "$@" || rc=$?
log=$build/Testing/Temporary/LastTest.log

found=$(find "$reports" -type f | wc -l)
if [ "$found" -ne 0 ]; then
  echo "make sanitize: $found sanitizer report(s):" >&2
  for f in "$reports"/*; do
    echo "--- $f" >&2
    head -n 80 "$f" >&2
  done
fi
ubsan=$(grep -c "runtime error:" "$log" 2>/dev/null || true)
if [ "${ubsan:-0}" -ne 0 ]; then
  echo "make sanitize: UBSan reports in $log:" >&2
  grep -A 8 "runtime error:" "$log" | head -n 80 >&2
fi
now=$(date +%s)
printf 'make sanitize: build %d s, tests %d s, %d s in all; load %s; %s reports\n' \
  "$((built - started))" "$((now - built))" "$((now - started))" "$(cut -d' ' -f1-3 /proc/loadavg)" \
  "$((found + ${ubsan:-0}))"
if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ] || [ "${ubsan:-0}" -ne 0 ]; then
  echo "make sanitize: FAILED (ctest exit $rc; reports in $reports)" >&2
  exit 1
fi
echo "make sanitize: passed, no sanitizer report"
