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

# figure_check DIR PYTHON: load_run(DIR) as run, then PYTHON (asserts on the figures that
# plot_run.py would save); the test fails on a failed assertion.
figure_check() {
  "$py" - "$src_dir/tools" "$1" "$2" <<'PYEOF' || fail "figure check failed on $1"
import sys
sys.path.insert(0, sys.argv[1])
import plot_run
run = plot_run.load_run(sys.argv[2])
def legend(fig):
    return [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
def ticks(ax):
    return [t.get_text() for t in ax.get_yticklabels()]
exec(sys.argv[3])
PYEOF
}

# 9. kh says which kh it is: raw (simulate, and a file without features_kh) with the
# roll-corrected kh_corrected beside it when recorded; roll-corrected alone (mdock world).
write_run "$tmp/kh"
figure_check "$tmp/kh" '
names = legend(plot_run.features_figure(run["features"], 640, run["kh_name"]))
assert "kh (raw, image)" in names, names
assert not any("roll-corrected" in n for n in names), names'
awk -F, -v OFS=, 'NR == 1 {print $0, "kh_corrected"; next} {print $0, $6 * 0.5}' \
  "$tmp/kh/features.csv" >"$tmp/kh/f" && mv "$tmp/kh/f" "$tmp/kh/features.csv"
sed -i 's/"time_s": 5.0,/"time_s": 5.0, "features_kh": "raw",/' "$tmp/kh/summary.json"
figure_check "$tmp/kh" '
names = legend(plot_run.features_figure(run["features"], 640, run["kh_name"]))
assert "kh (raw, image)" in names and "kh (roll-corrected), acted on" in names, names'
sed -i 's/"features_kh": "raw"/"features_kh": "roll_corrected"/' "$tmp/kh/summary.json"
figure_check "$tmp/kh" '
names = legend(plot_run.features_figure(run["features"], 640, run["kh_name"]))
assert "kh (roll-corrected)" in names and not any("raw" in n for n in names), names'
"$py" "$script" "$tmp/kh" || fail "plot_run.py failed on a roll-corrected kh"
sed -i 's/"features_kh": "roll_corrected"/"features_kh": "sideways"/' "$tmp/kh/summary.json"
report_error kh "$tmp/kh/summary.json"

# 10. Docked reads as success: the child's curve ends on "5 docked", the mother's on
# "5 holding", from states.csv's c_code and m_code or, without them, the state names.
write_run "$tmp/docked"
check_docked='
fig = plot_run.states_figure(run["states"])
child, mother = fig.axes
assert "5 docked" in ticks(child) and "4 lifting" in ticks(mother), (ticks(child), ticks(mother))
assert child.lines[0].get_ydata()[-1] == 5 and mother.lines[0].get_ydata()[-1] == 5
assert any(p.get_facecolor()[1] > 0.4 for p in child.patches), "no docked band"'
figure_check "$tmp/docked" "$check_docked"
awk -F, -v OFS=, 'NR == 1 {print $0, "c_code", "m_code"; next}
  {c = $4; m = $5; if ($2 == "docked") c = 5; if ($3 == "lifting") m = 4; if ($3 == "holding") m = 5
   print $0, c, m}' "$tmp/docked/states.csv" >"$tmp/docked/s" && mv "$tmp/docked/s" "$tmp/docked/states.csv"
figure_check "$tmp/docked" "$check_docked"
"$py" "$script" "$tmp/docked" || fail "plot_run.py failed with c_code and m_code"
sed -i '9s/,5,5$/,9,5/' "$tmp/docked/states.csv"
report_error docked "$tmp/docked/states.csv"
grep -qF "c_code" "$tmp/docked.err" || fail "docked: the bad column is not named"

echo "plot_run_test: all checks passed"
