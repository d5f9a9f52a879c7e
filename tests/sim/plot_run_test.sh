#!/usr/bin/env bash
# tools/plot_run.py on a tiny run: the three PNGs are written, valid, the same bytes when
# run again, and bad inputs stop it with one line naming the file.
# Usage: plot_run_test.sh PROJECT_SOURCE_DIR
set -euo pipefail

src_dir=${1:?usage: plot_run_test.sh PROJECT_SOURCE_DIR}
script="$src_dir/tools/plot_run.py"
py=/usr/bin/python3

fail() { echo "FAIL: $*" >&2; exit 1; }

# tools/install-deps.sh installs python3-matplotlib, so its absence is a failure, not a skip.
[ -x "$py" ] || fail "$py not found (tools/install-deps.sh installs python3-matplotlib)"
"$py" -c 'import matplotlib, numpy' 2>/dev/null ||
  fail "$py lacks matplotlib/numpy (tools/install-deps.sh installs python3-matplotlib)"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

write_run() {  # write_run DIR: a plausible 8-sample run
  local d=$1
  mkdir -p "$d"
  cat >"$d/trajectory.csv" <<'EOF'
t_s,child_x_m,child_y_m,child_yaw_rad,mother_yaw_rad,child_v_mps,child_omega_radps,mother_omega_radps,platform_raised
0.0,-1.60,0.80,2.50,0.00,0.00,0.00,0.00,0
0.5,-1.60,0.80,1.90,0.00,0.00,-1.20,0.00,0
1.0,-1.58,0.78,0.90,0.05,0.10,-1.20,0.10,0
1.5,-1.45,0.62,-0.20,0.15,0.25,-0.90,0.20,0
2.0,-1.25,0.45,-0.35,0.30,0.25,-0.10,0.30,0
3.0,-0.98,0.25,-0.30,0.40,0.20,0.05,0.10,0
4.0,-0.82,0.15,-0.30,0.42,0.10,0.00,0.00,0
5.0,-0.64,0.05,-0.30,0.42,0.00,0.00,0.00,1
EOF
  cat >"$d/features.csv" <<'EOF'
t_s,frame,found,uh_px,vh_px,kh,su_px,ng,fit_rms_px,true_alpha_rad,true_xe_m,true_ye_m,model_in_view,model_uh_px,model_vh_px,model_kh,model_su_px
0.0,0,0,0,0,0,0,0,0,1.2,0.5,1.4,0,0,0,0,0
0.5,1,0,0,0,0,0,0,0,1.3,0.4,1.3,0,0,0,0,0
1.0,2,1,420.5,300.1,0.080,40,48,0.40,1.4,0.2,1.2,1,418.0,299.0,0.071,41.0
1.5,3,1,350.2,280.4,0.050,52,64,0.35,1.5,0.1,1.0,1,352.0,281.0,0.045,53.0
2.0,4,1,318.0,260.0,0.020,70,80,0.30,1.55,0.02,0.8,1,319.0,259.0,0.018,71.0
3.0,5,1,322.1,230.5,-0.010,110,96,0.25,1.57,0.01,0.5,1,320.0,230.0,-0.008,112.0
4.0,6,1,319.0,200.0,0.004,180,112,0.20,1.57,0.0,0.3,1,319.5,199.0,0.002,181.0
5.0,7,0,0,0,0,0,0,0,1.57,0.0,0.1,0,0,0,0,0
EOF
  cat >"$d/states.csv" <<'EOF'
t_s,child_state,mother_state,c_state,m_state
0.0,linking,linking,1,1
0.5,linking,linking,1,1
1.0,approaching,aligning,2,2
2.0,approaching,aligning,2,2
3.0,matching,directing,3,3
4.0,directed,directing,4,3
4.5,docked,lifting,0,0
5.0,docked,holding,0,0
EOF
  cat >"$d/summary.json" <<'EOF'
{"success": true, "failure": "", "time_s": 5.0, "mode": "coordinated",
 "world": {"body_length_m": 0.6, "body_width_m": 0.5, "station_depth_m": 0.26,
           "entrance_width_m": 0.19, "wall_thickness_m": 0.02,
           "child_length_m": 0.2, "child_width_m": 0.17}}
EOF
}

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }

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

# expect_error NAME FILE_IN_MESSAGE: plot_run.py on $tmp/NAME must fail with one line
# on stderr that names the file.
expect_error() {
  local name=$1 file=$2 rc=0
  "$py" "$script" "$tmp/$name" >"$tmp/$name.out" 2>"$tmp/$name.err" || rc=$?
  [ "$rc" -ne 0 ] || fail "$name: exit status 0"
  [ "$(wc -l <"$tmp/$name.err")" -eq 1 ] ||
    fail "$name: expected one line on stderr, got: $(cat "$tmp/$name.err")"
  grep -qF "$file" "$tmp/$name.err" || fail "$name: message does not name $file: $(cat "$tmp/$name.err")"
  echo "ok $name: $(cat "$tmp/$name.err")"
}

# 3. A non-number in trajectory.csv.
write_run "$tmp/not_a_number"
sed -i '4s/-1.58/abc/' "$tmp/not_a_number/trajectory.csv"
expect_error not_a_number "$tmp/not_a_number/trajectory.csv"
grep -qF "line 4" "$tmp/not_a_number.err" || fail "not_a_number: line number missing"

# 4. A row with a field missing in features.csv.
write_run "$tmp/short_row"
sed -i '3s/,0$//' "$tmp/short_row/features.csv"
expect_error short_row "$tmp/short_row/features.csv"

# 5. A header without a required column in states.csv.
write_run "$tmp/bad_header"
sed -i '1s/m_state/mother_num/' "$tmp/bad_header/states.csv"
expect_error bad_header "$tmp/bad_header/states.csv"

# 6. A missing file.
write_run "$tmp/missing"
rm "$tmp/missing/states.csv"
expect_error missing "$tmp/missing/states.csv"

# 7. Broken summary.json.
write_run "$tmp/bad_json"
echo '{"success": tru' >"$tmp/bad_json/summary.json"
expect_error bad_json "$tmp/bad_json/summary.json"

# 8. A header only, no rows.
write_run "$tmp/empty"
head -n 1 "$tmp/empty/trajectory.csv" >"$tmp/empty/t" && mv "$tmp/empty/t" "$tmp/empty/trajectory.csv"
expect_error empty "$tmp/empty/trajectory.csv"

echo "plot_run_test: all checks passed"
