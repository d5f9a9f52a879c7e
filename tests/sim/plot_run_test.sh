#!/usr/bin/env bash
# tools/plot_run.py on a tiny run: the three PNGs are written, valid, the same bytes when
# run again, and bad inputs stop it with one line naming the file.
# Usage: plot_run_test.sh PROJECT_SOURCE_DIR
set -euo pipefail

src_dir=${1:?usage: plot_run_test.sh PROJECT_SOURCE_DIR}
script="$src_dir/tools/plot_run.py"
source "$src_dir/tests/plot_test_lib.sh"

# 1. A good run gives three valid PNGs, and the same bytes a second time.
run="$tmp/good"
write_run "$run"
"$py" "$script" "$run" || fail "plot_run.py failed on a good run"
for png in trajectory features states; do
  [ -s "$run/$png.png" ] || fail "$png.png not written"
  is_png "$run/$png.png" || fail "$png.png is not a PNG"
done
sums1=$(cd "$run" && md5sum trajectory.png features.png states.png)
"$py" "$script" "$run" || fail "plot_run.py failed on the second run"
sums2=$(cd "$run" && md5sum trajectory.png features.png states.png)
[ "$sums1" = "$sums2" ] || fail "re-running gave different PNG bytes"

# 2. Without summary.json the defaults of world.hpp are used.
rm "$run/summary.json" "$run"/*.png
"$py" "$script" "$run" || fail "plot_run.py failed without summary.json"
is_png "$run/trajectory.png" || fail "trajectory.png not written without summary.json"

# report_error NAME FILE_IN_MESSAGE: plot_run.py on $tmp/NAME must fail with one line
# on stderr that names the file (expect_error), and the test says so.
report_error() {
  expect_error "$1" "$2"
  echo "ok $1: $(cat "$tmp/$1.err")"
}

# 3. A non-number in trajectory.csv.
write_run "$tmp/not_a_number"
sed -i '4s/-1.58/abc/' "$tmp/not_a_number/trajectory.csv"
report_error not_a_number "$tmp/not_a_number/trajectory.csv"
grep -qF "line 4" "$tmp/not_a_number.err" || fail "not_a_number: line number missing"

# 4. A row with a field missing in features.csv.
write_run "$tmp/short_row"
sed -i '3s/,0$//' "$tmp/short_row/features.csv"
report_error short_row "$tmp/short_row/features.csv"

# 5. A header without a required column in states.csv.
write_run "$tmp/bad_header"
sed -i '1s/m_state/mother_num/' "$tmp/bad_header/states.csv"
report_error bad_header "$tmp/bad_header/states.csv"

# 6. A missing file.
write_run "$tmp/missing"
rm "$tmp/missing/states.csv"
report_error missing "$tmp/missing/states.csv"

# 7. Broken summary.json.
write_run "$tmp/bad_json"
echo '{"success": tru' >"$tmp/bad_json/summary.json"
report_error bad_json "$tmp/bad_json/summary.json"

# 8. A header only, no rows.
write_run "$tmp/empty"
head -n 1 "$tmp/empty/trajectory.csv" >"$tmp/empty/t" && mv "$tmp/empty/t" "$tmp/empty/trajectory.csv"
report_error empty "$tmp/empty/trajectory.csv"

echo "plot_run_test: all checks passed"
