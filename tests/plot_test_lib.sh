# Shared by the plot scripts' tests (tests/sim/plot_run_test.sh,
# tests/experiments/plot_experiment_test.sh): source it after setting `script`.
py=/usr/bin/python3

fail() { echo "FAIL: $*" >&2; exit 1; }

# tools/install-deps.sh installs python3-matplotlib, so its absence is a failure, not a skip.
[ -x "$py" ] || fail "$py not found (tools/install-deps.sh installs python3-matplotlib)"
"$py" -c 'import matplotlib, numpy' 2>/dev/null ||
  fail "$py lacks matplotlib/numpy (tools/install-deps.sh installs python3-matplotlib)"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }

# expect_error NAME FILE: the script on $tmp/NAME exits non-zero with one line naming FILE.
expect_error() {
  local name=$1 file=$2 rc=0
  "$py" "$script" "$tmp/$name" >"$tmp/$name.out" 2>"$tmp/$name.err" || rc=$?
  [ "$rc" -ne 0 ] || fail "$name: exit status 0"
  [ "$(wc -l <"$tmp/$name.err")" -eq 1 ] ||
    fail "$name: expected one line on stderr, got: $(cat "$tmp/$name.err")"
  grep -qF "$file" "$tmp/$name.err" || fail "$name: message does not name $file: $(cat "$tmp/$name.err")"
}

write_run() {  # write_run DIR [MODE]: a plausible 8-sample run in plot_run.py's formats
  local d=$1 mode=${2:-coordinated}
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
  cat >"$d/summary.json" <<EOF
{"success": true, "failure": "", "time_s": 5.0, "mode": "$mode",
 "world": {"body_length_m": 0.6, "body_width_m": 0.5, "station_depth_m": 0.26,
           "entrance_width_m": 0.19, "wall_thickness_m": 0.02,
           "child_length_m": 0.2, "child_width_m": 0.17}}
EOF
}

