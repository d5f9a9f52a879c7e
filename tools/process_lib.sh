# What tools/dds_docking.sh and tools/dds_team.sh share (sourced, not run).

# wait_exit PID SECONDS: its exit code; killed (137) if still running after SECONDS.
wait_exit() {
  for ((i = 0; i < $2 * 10; i++)); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$1" 2>/dev/null; then
    echo "${0##*/}: process $1 still running after $2 s: killed" >&2
    kill -KILL "$1" 2>/dev/null || true
  fi
  wait "$1"
}

# prepare_out FILE: FILE (unless /dev/stdout) emptied for this invocation's runs, or one
# line and exit 2; and a ROS domain of its own (100..199) unless ROS_DOMAIN_ID is given,
# not 0, a ROS 2 system's default.
prepare_out() {
  if [ "$1" != /dev/stdout ]; then
    { : >"$1"; } 2>/dev/null || { echo "${0##*/}: --out $1: cannot be written" >&2; exit 2; }
  fi
  export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-$((100 + $$ % 100))}
}
