#!/usr/bin/env bash
# Team missions as processes over DDS on this machine's loopback: one `mdock child --id i`
# per child, `mdock mother` and `mdock world --children N`, beside the same mission in
# `mdock team` (same starts and seed). One JSON line per run: both summaries, the robots'
# counts and the exit codes.
#
#   tools/dds_team.sh [--mdock BIN] [--children N (2)] [--runs R (1)] [--seed S (1)]
#                     [--out FILE] [-- WORLD_OPTIONS...]
#
# Run r uses --seed S + r. WORLD_OPTIONS go to both `mdock world` and `mdock team` (e.g.
# --deploy 1 --retrieve 2, --policy nearest, --child=1:-1.2,0.5,170). ROS_DOMAIN_ID is
# taken from the environment, else one of 100..199 from the process id; --out FILE is
# overwritten.
set -euo pipefail

mdock=build/apps/mdock/mdock
children=2
runs=1
seed=1
out=/dev/stdout
while [ $# -gt 0 ]; do
  case "$1" in
    --mdock) mdock=$2; shift 2 ;;
    --children) children=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "dds_team.sh: unknown argument '$1' (world options go after --)" >&2; exit 2 ;;
  esac
done
case "$children" in [1-8]) ;; *) echo "dds_team.sh: --children must be 1..8, got '$children'" >&2; exit 2 ;; esac
case "$runs" in ''|*[!0-9]*|0) echo "dds_team.sh: --runs must be a positive integer, got '$runs'" >&2; exit 2 ;; esac
case "$seed" in ''|*[!0-9]*) echo "dds_team.sh: --seed must be a non-negative integer, got '$seed'" >&2; exit 2 ;; esac
[ -x "$mdock" ] || { echo "dds_team.sh: --mdock $mdock: not an executable" >&2; exit 2; }
mdock=$(readlink -f "$mdock")
source "$(dirname "${BASH_SOURCE[0]}")/process_lib.sh"
prepare_out "$out"
work=$(mktemp -d /tmp/mdock_team.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT


for ((run = 0; run < runs; run++)); do
  run_seed=$((seed + run))
  team_rc=0
  "$mdock" team --children "$children" --seed "$run_seed" --json "$@" >"$work/team.out" 2>"$work/team.err" || team_rc=$?
  if [ "$team_rc" -eq 2 ]; then
    echo "dds_team.sh: $(cat "$work/team.err")" >&2
    exit 2
  fi
  pids=()
  for ((id = 1; id <= children; id++)); do
    "$mdock" child --id "$id" --json >"$work/child$id.out" 2>"$work/child$id.err" &
    pids+=("$!")
  done
  "$mdock" mother --json >"$work/mother.out" 2>"$work/mother.err" &
  pids+=("$!")
  world_rc=0
  "$mdock" world --children "$children" --seed "$run_seed" --json "$@" >"$work/world.out" 2>"$work/world.err" &
  world_pid=$!
  wait_exit "$world_pid" 900 || world_rc=$?
  robot_rcs=()
  for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do rc=0; wait_exit "$p" 10 || rc=$?; robot_rcs+=("$rc"); done
  pids=()
  if [ ! -s "$work/world.out" ]; then
    echo "dds_team.sh: run $run: mdock world printed no summary (exit $world_rc): $(tail -n 3 "$work/world.err")" >&2
    exit 1
  fi
  WORK="$work" N="$children" RUN="$run" SEED="$run_seed" RCS="$world_rc $team_rc ${robot_rcs[*]}" /usr/bin/python3 -c '
import json, os
work, n = os.environ["WORK"], int(os.environ["N"])
def first(path):
    try:
        return json.loads(open(path).readline())
    except Exception:
        return None
rcs = [int(x) for x in os.environ["RCS"].split()]
print(json.dumps({"run": int(os.environ["RUN"]), "seed": int(os.environ["SEED"]),
                  "exit_codes": {"world": rcs[0], "team": rcs[1], "children": rcs[2:2 + n],
                                 "mother": rcs[2 + n]},
                  "world": first(work + "/world.out"), "team": first(work + "/team.out"),
                  "children": [first("%s/child%d.out" % (work, i)) for i in range(1, n + 1)],
                  "mother": first(work + "/mother.out")}))
' >>"$out"
done
