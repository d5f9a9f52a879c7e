#!/usr/bin/env bash
# tools/plot_experiment.py on small inputs of each experiment type (repeatability,
# comparison, precision, trajectory, interference): the PNGs are written, valid, the same
# bytes when run again, and bad inputs stop it with one line naming the file.
# Usage: plot_experiment_test.sh PROJECT_SOURCE_DIR
set -euo pipefail

src_dir=${1:?usage: plot_experiment_test.sh PROJECT_SOURCE_DIR}
script="$src_dir/tools/plot_experiment.py"
source "$src_dir/tests/plot_test_lib.sh"

HEADER=index,seed,experiment,group,group_value,mode,profile,start_x_m,start_y_m,start_yaw_deg,success,failure,time_s,child_path_m,mother_rotation_rad,entered_directed,final_dxe_cm,final_dalpha_deg,retries,c4_events,frames

write_mode_run() {  # write_mode_run DIR MODE [JUMP]: write_run, the independent path for MODE independent
  local d=$1 mode=$2 jump=${3:-}
  write_run "$d" "$mode"
  if [ "$mode" != coordinated ]; then
    cat >"$d/trajectory.csv" <<'EOF'
t_s,child_x_m,child_y_m,child_yaw_rad,mother_yaw_rad,child_v_mps,child_omega_radps,mother_omega_radps,platform_raised
0.0,-1.60,0.80,2.50,0.00,0.00,0.00,0.00,0
1.0,-1.60,0.80,0.60,0.00,0.00,-1.20,0.00,0
2.0,-1.40,0.95,0.40,0.00,0.25,-0.20,0.00,0
3.0,-1.10,1.00,-0.60,0.00,0.25,-0.90,0.00,0
4.0,-0.95,0.60,-1.50,0.00,0.25,-0.40,0.00,0
5.0,-1.05,0.20,-2.40,0.00,0.20,-0.60,0.00,0
6.0,-0.95,0.00,0.00,0.00,0.15,0.90,0.00,0
7.0,-0.64,0.00,0.00,0.00,0.00,0.00,0.00,1
EOF
  fi
  if [ -n "$jump" ]; then  # moved by hand between 2.0 s and 3.0 s (experiment II)
    sed -i 's/^3.0,-0.98,0.25,-0.30,/3.0,-1.50,-0.60,2.80,/' "$d/trajectory.csv"
    grep -q '^3.0,-1.50,' "$d/trajectory.csv" || fail "write_run: jump not written"
  fi
}

write_trials() {  # write_trials DIR EXPERIMENT: a few trials, one never entering directed
  local d=$1 e=$2
  mkdir -p "$d"
  cat >"$d/trials.csv" <<EOF
$HEADER
0,101,$e,0,0.5,coordinated,realistic,-0.45,0.20,170.0,1,none,6.20,0.41,0.52,1,0.12,-0.40,0,0,93
1,102,$e,0,0.5,coordinated,realistic,0.10,-0.50,35.0,1,none,8.93,0.55,1.10,1,-0.35,1.20,0,0,134
2,103,$e,1,0.8,coordinated,realistic,-0.70,0.35,-60.0,0,not_found,60.00,0.00,0.00,0,nan,nan,0,0,900
3,104,$e,1,0.8,independent,realistic,-0.60,-0.50,120.0,1,none,12.40,1.05,0.00,1,0.95,-2.10,1,1,186
4,105,$e,2,1.1,independent,realistic,-1.10,0.20,10.0,1,none,14.07,1.40,0.00,1,-0.05,3.00,0,0,211
EOF
}

write_repeatability() {
  local d=$1
  write_trials "$d" repeatability
  cat >"$d/summary.json" <<'EOF'
{"experiment": "repeatability", "trials": 240,
 "grades": [
  {"distance_m": 0.5, "trials": 30, "successes": 30, "rate": 1.0, "wilson_low": 0.8865, "wilson_high": 1.0, "mean_time_s": 7.1},
  {"distance_m": 0.8, "trials": 30, "successes": 29, "rate": 0.9667, "wilson_low": 0.8333, "wilson_high": 0.9941, "mean_time_s": 9.4},
  {"distance_m": 1.1, "trials": 30, "successes": 28, "rate": 0.9333, "wilson_low": 0.7868, "wilson_high": 0.9815, "mean_time_s": 11.8},
  {"distance_m": 1.4, "trials": 30, "successes": 27, "rate": 0.9, "wilson_low": 0.7438, "wilson_high": 0.9654, "mean_time_s": 13.0},
  {"distance_m": 1.7, "trials": 30, "successes": 26, "rate": 0.8667, "wilson_low": 0.7032, "wilson_high": 0.9469, "mean_time_s": 15.5},
  {"distance_m": 2.0, "trials": 30, "successes": 28, "rate": 0.9333, "wilson_low": 0.7868, "wilson_high": 0.9815, "mean_time_s": 17.2},
  {"distance_m": 2.3, "trials": 30, "successes": 27, "rate": 0.9, "wilson_low": 0.7438, "wilson_high": 0.9654, "mean_time_s": 19.9},
  {"distance_m": 2.6, "trials": 30, "successes": 0, "rate": 0.0, "wilson_low": 0.0, "wilson_high": 0.1135, "mean_time_s": null}]}
EOF
}

write_comparison() {
  local d=$1
  write_trials "$d" comparison
  write_mode_run "$d/runs/0" coordinated
  write_mode_run "$d/runs/3" independent
  {
    echo '{"experiment": "comparison", "trajectory_runs": {"coordinated": "runs/0", "independent": "runs/3"},'
    echo ' "locations": ['
    for i in 1 2 3 4 5 6 7 8 9 10; do
      sep=,; [ $i -eq 10 ] && sep=
      if [ $i -eq 9 ]; then
        echo "  {\"location\": $i, \"trials\": 3, \"coordinated_successes\": 3, \"independent_successes\": 0, \"coordinated_mean_time_s\": 12.5, \"independent_mean_time_s\": null}$sep"
      else
        echo "  {\"location\": $i, \"trials\": 3, \"coordinated_successes\": 3, \"independent_successes\": 3, \"coordinated_mean_time_s\": $((8 + i)).25, \"independent_mean_time_s\": $((14 + 2 * i)).5}$sep"
      fi
    done
    echo ']}'
  } >"$d/summary.json"
}

write_precision() {
  local d=$1
  write_trials "$d" precision
  cat >"$d/summary.json" <<'EOF'
{"experiment": "precision",
 "bounds": {"dxe_cm": 0.817, "dalpha_deg": 2.556, "eq8_lhs_cm": 9.49, "eq8_rhs_cm": 9.317}}
EOF
}

write_single() {  # write_single DIR EXPERIMENT [JUMP]
  local d=$1 e=$2
  write_trials "$d" "$e"
  sed -i '3,$d' "$d/trials.csv"
  write_mode_run "$d/runs/0" coordinated "${3:-}"
  echo "{\"experiment\": \"$e\", \"run\": \"runs/0\"}" >"$d/summary.json"
}


# check_plots DIR PNG...: the script writes each PNG, valid, and the same bytes again.
check_plots() {
  local d=$1; shift
  "$py" "$script" "$d" >"$d.out" 2>"$d.err" || fail "$d: failed: $(cat "$d.err")"
  local png sums1 sums2
  for png in "$@"; do
    [ -s "$d/$png" ] || fail "$d/$png not written"
    is_png "$d/$png" || fail "$d/$png is not a PNG"
  done
  sums1=$(cd "$d" && md5sum "$@")
  "$py" "$script" "$d" >/dev/null 2>&1 || fail "$d: failed on the second run"
  sums2=$(cd "$d" && md5sum "$@")
  [ "$sums1" = "$sums2" ] || fail "$d: re-running gave different PNG bytes"
  echo "ok $(basename "$d"): $*"
}

# 1. Every experiment type gives its PNGs, deterministically.
write_repeatability "$tmp/repeatability"
check_plots "$tmp/repeatability" repeatability.png

write_comparison "$tmp/comparison"
check_plots "$tmp/comparison" comparison_times.png comparison_trajectories.png

write_precision "$tmp/precision"
check_plots "$tmp/precision" precision.png

write_single "$tmp/trajectory" trajectory
check_plots "$tmp/trajectory" trajectory.png features.png states.png

write_single "$tmp/interference" interference jump
check_plots "$tmp/interference" trajectory.png features.png states.png
# The run's plots are plot_run.py's: the same bytes as plot_run.py writes into the run dir.
"$py" "$src_dir/tools/plot_run.py" "$tmp/interference/runs/0" ||
  fail "plot_run.py failed on the interference run"
for png in trajectory.png features.png states.png; do
  cmp -s "$tmp/interference/$png" "$tmp/interference/runs/0/$png" ||
    fail "interference: $png differs from plot_run.py's"
done

# 2. comparison without trajectory_runs: only the times.
write_comparison "$tmp/comparison_no_runs"
sed -i 's/"trajectory_runs": {[^}]*}, *//' "$tmp/comparison_no_runs/summary.json"
check_plots "$tmp/comparison_no_runs" comparison_times.png
[ ! -e "$tmp/comparison_no_runs/comparison_trajectories.png" ] ||
  fail "comparison_trajectories.png written without trajectory_runs"

# report_error NAME FILE_IN_MESSAGE: the script on $tmp/NAME must fail with one line on
# stderr that names the file (expect_error), and write no PNG.
report_error() {
  expect_error "$1" "$2"
  if ls "$tmp/$1"/*.png >/dev/null 2>&1; then fail "$1: a PNG was written"; fi
  echo "ok $1: $(cat "$tmp/$1.err")"
}

# 3. trials.csv without a column.
write_precision "$tmp/missing_column"
sed -i '1s/,final_dalpha_deg,/,final_dalpha,/' "$tmp/missing_column/trials.csv"
report_error missing_column "$tmp/missing_column/trials.csv"
grep -qF final_dalpha_deg "$tmp/missing_column.err" || fail "missing_column: column not named"

# 4. A non-number in trials.csv (and for another experiment type).
write_repeatability "$tmp/not_a_number"
sed -i '3s/,8.93,/,abc,/' "$tmp/not_a_number/trials.csv"
report_error not_a_number "$tmp/not_a_number/trials.csv"
grep -qF "line 3" "$tmp/not_a_number.err" || fail "not_a_number: line number missing"

# 5. A row with a field missing in trials.csv.
write_comparison "$tmp/short_row"
sed -i '4s/,900$//' "$tmp/short_row/trials.csv"
report_error short_row "$tmp/short_row/trials.csv"

# 6. success neither 0 nor 1.
write_single "$tmp/bad_flag" trajectory
sed -i '2s/,35.0,1,none,/,35.0,2,none,/;2s/,170.0,1,none,/,170.0,2,none,/' "$tmp/bad_flag/trials.csv"
report_error bad_flag "$tmp/bad_flag/trials.csv"

# 7. precision: a trial that entered directed without a final dxe.
write_precision "$tmp/nan_entered"
sed -i '2s/,1,0.12,-0.40,/,1,nan,-0.40,/' "$tmp/nan_entered/trials.csv"
report_error nan_entered "$tmp/nan_entered/trials.csv"

# 8. Missing inputs.
write_precision "$tmp/no_trials"
rm "$tmp/no_trials/trials.csv"
report_error no_trials "$tmp/no_trials/trials.csv"
write_precision "$tmp/no_summary"
rm "$tmp/no_summary/summary.json"
report_error no_summary "$tmp/no_summary/summary.json"

# 9. Malformed summary.json: broken JSON, an unknown experiment, a bad grade, no bounds.
write_precision "$tmp/bad_json"
echo '{"experiment": "precis' >"$tmp/bad_json/summary.json"
report_error bad_json "$tmp/bad_json/summary.json"
write_precision "$tmp/unknown_experiment"
echo '{"experiment": "experiment_iv"}' >"$tmp/unknown_experiment/summary.json"
report_error unknown_experiment "$tmp/unknown_experiment/summary.json"
write_repeatability "$tmp/bad_grade"
sed -i '0,/"rate": 1.0/s/"rate": 1.0/"rate": "high"/' "$tmp/bad_grade/summary.json"
report_error bad_grade "$tmp/bad_grade/summary.json"
grep -qF "grades[0].rate" "$tmp/bad_grade.err" || fail "bad_grade: key not named"
write_precision "$tmp/no_bounds"
echo '{"experiment": "precision"}' >"$tmp/no_bounds/summary.json"
report_error no_bounds "$tmp/no_bounds/summary.json"

# 10. A run directory that is missing, or has a bad file.
write_single "$tmp/no_run" trajectory
rm -r "$tmp/no_run/runs/0"
report_error no_run "$tmp/no_run/runs/0"
write_comparison "$tmp/bad_run"
sed -i '4s/^\([^,]*\),[^,]*,/\1,abc,/' "$tmp/bad_run/runs/3/trajectory.csv"
report_error bad_run "$tmp/bad_run/runs/3/trajectory.csv"

echo "plot_experiment_test: all checks passed"
