#!/usr/bin/env bash
# make demo: one coordinated docking from a start facing away from the mother (the paper's
# experiment I), with its summary, plots and video under out/demo/; a team of three children
# retrieved, and a mission that deploys one and retrieves two; then the vision alone
# on the bundled example frames, and the precision analysis; then the same docking as three
# processes over DDS, when mdock was built with Cyclone DDS.
set -euo pipefail
build_dir=${1:-build}
out=out/demo
mkdir -p "$out"
mdock="$build_dir/apps/mdock/mdock"
echo "== mdock simulate: coordinated docking, experiment I's start (plots and video in $out/docking/)"
"$mdock" simulate --config config/world.yaml --child=-1.6,0.6,160 --seed 1 \
  --out "$out/docking" --video "$out/docking/docking.mp4"
echo
echo "== mdock team: three children retrieved through one entrance (plots and video in $out/team/)"
"$mdock" team --config config/world.yaml --children 3 --seed 1 --out "$out/team" \
  --video "$out/team/team.mp4"
echo
echo "== mdock team: child 1 deployed from its capsule, 2 and 3 retrieved (plots in $out/team_deploy/)"
"$mdock" team --config config/world.yaml --children 3 --deploy 1 --retrieve 2,3 \
  --child=2:1.4,0.6,-150 --child=3:0.5,-1.6,90 --seed 2 --out "$out/team_deploy"
echo
echo "== mdock features data/examples (overlays in $out/features/)"
"$mdock" features --overlay "$out/features" data/examples
echo
echo "== mdock precision (the default world and its calibration)"
"$mdock" precision --config config/world.yaml --calibration config/calibration.yaml
if "$mdock" world --help >/dev/null 2>&1; then
  echo
  # The robots as their own computers would run them: the robot-only programs (no OpenCV,
  # no simulator), the same as `mdock child` and `mdock mother`.
  robot_bin="$build_dir/apps/robot"
  child=("$robot_bin/mdock-child") mother=("$robot_bin/mdock-mother")
  [ -x "${child[0]}" ] || { child=("$mdock" child); mother=("$mdock" mother); }
  echo "== the same docking as three processes over DDS (${child[*]##*/}, ${mother[*]##*/}, mdock world; loopback, real time)"
  # A domain of its own, so that the demo neither sees nor disturbs a ROS 2 system nearby.
  export ROS_DOMAIN_ID=${MDOCK_DEMO_DOMAIN:-71}
  "${child[@]}" --config config/world.yaml 2>"$out/child.log" &
  child_pid=$!
  "${mother[@]}" --config config/world.yaml 2>"$out/mother.log" &
  mother_pid=$!
  trap 'kill -INT $child_pid $mother_pid 2>/dev/null || true' EXIT
  world_rc=0
  "$mdock" world --config config/world.yaml --child=-1.6,0.6,160 --seed 1 || world_rc=$?
  kill -INT "$child_pid" "$mother_pid"
  wait "$child_pid" "$mother_pid"
  trap - EXIT
  echo "  (the robots' logs: $out/child.log, $out/mother.log)"
  exit "$world_rc"
fi
