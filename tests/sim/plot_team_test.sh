#!/usr/bin/env bash
# tools/plot_team.py on a tiny mission: both PNGs are written, and the gantt's colours read
# as the outcomes: docked and done green, failed red, every other state neither.
# Usage: plot_team_test.sh PROJECT_SOURCE_DIR
set -euo pipefail

src_dir=${1:?usage: plot_team_test.sh PROJECT_SOURCE_DIR}
script="$src_dir/tools/plot_team.py"
source "$src_dir/tests/plot_test_lib.sh"

run="$tmp/team"
mkdir -p "$run"
cat >"$run/trajectory.csv" <<'CSV'
t_s,id,x_m,y_m,yaw_rad,mother_yaw_rad,v_mps,omega_radps,on_floor
0.0,1,1.2,-1.7,1.1,0.0,0.0,0.6,1
0.0,2,0.8,2.1,1.2,0.0,0.0,0.6,1
5.0,1,-0.9,0.0,0.0,0.5,0.1,0.0,1
5.0,2,0.7,2.0,1.3,0.5,0.0,0.0,1
10.0,1,-0.6,0.0,0.0,0.5,0.0,0.0,0
10.0,2,0.7,2.0,1.3,0.5,0.0,0.0,1
CSV
cat >"$run/states.csv" <<'CSV'
t_s,id,state
0.0,1,"linking"
0.0,2,"linking"
0.0,0,"idle"
1.0,0,"serving 1: aligning"
2.0,1,"approaching"
4.0,1,"directed"
5.0,1,"docked"
5.0,0,"serving 1: lifting"
6.0,0,"stowing"
7.0,2,"waiting"
8.0,2,"failed"
9.0,0,"done"
CSV
"$py" "$script" "$run" || fail "plot_team.py failed"
for png in trajectories gantt; do
  is_png "$run/$png.png" || fail "$png.png is not a PNG"
done

"$py" - "$src_dir/tools" "$run" <<'PYEOF' || fail "the gantt's colours"
import sys
sys.path.insert(0, sys.argv[1])
import matplotlib.colors
import plot_team
_, colour_of = plot_team.gantt_figure(sys.argv[2], 10.0)
def rgb(name):
    return matplotlib.colors.to_rgb(colour_of[name])
def green(c):
    return c[1] > c[0] + 0.15 and c[1] > c[2] + 0.15
def red(c):  # not orange, pink or brown
    return c[0] > 0.6 and c[1] < 0.35 and c[2] < 0.35
assert set(colour_of) == {"linking", "idle", "aligning", "approaching", "directed", "docked",
                          "lifting", "stowing", "waiting", "failed", "done"}, colour_of
for name in ("docked", "done"):
    assert green(rgb(name)), (name, rgb(name))
assert red(rgb("failed")), rgb("failed")
for name in colour_of:
    if name not in ("docked", "done", "failed"):
        assert not green(rgb(name)) and not red(rgb(name)), (name, rgb(name))
PYEOF
echo "plot_team_test: all checks passed"
