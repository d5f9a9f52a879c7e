#!/usr/bin/env bash
# Dockings as three processes over DDS (`mdock child`, `mdock mother`, `mdock world`),
# one JSON line per run: the world's summary, the robots' counts (the mother's has the
# features' one-way latency) and the link's.
#
#   --link loopback  all three on this machine's loopback (the default configuration).
#   --link netns     across a real (virtual) network link: two network namespaces joined
#                    by a veth pair, the child (and the world, which stands in for its
#                    camera and wheels) in one, the mother in the other, and LOSS % of the
#                    UDP packets arriving at the mother dropped by an nftables rule; the
#                    link's nftables counters (packets and bytes each way, drops) reported.
#
#   tools/dds_docking.sh [--link loopback|netns (loopback)] [--mdock BIN] [--loss PCT (0)] [--runs N]
#                        [--seed S] [--child X,Y,YAW] [--config FILE] [--out FILE]
#
# --out FILE is overwritten. ROS_DOMAIN_ID comes from the environment, else one of 100..199
# from the process id (not 0, a ROS 2 system's default).
#
# netns needs root (CAP_NET_ADMIN), iproute2 and nftables; it exits 77 with a message on
# stderr when namespaces cannot be made here (as ctest's SKIP_RETURN_CODE).
set -euo pipefail

mdock=build/apps/mdock/mdock
link=loopback
loss=0
runs=1
seed=1
child_pose=-1.6,0.6,160
config=config/world.yaml
out=/dev/stdout
while [ $# -gt 0 ]; do
  case "$1" in
    --link) link=$2; shift 2 ;;
    --mdock) mdock=$2; shift 2 ;;
    --loss) loss=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --child) child_pose=$2; shift 2 ;;
    --config) config=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "dds_docking.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
case "$loss" in ''|*[!0-9]*) echo "dds_docking.sh: --loss must be an integer percentage, got '$loss'" >&2; exit 2 ;; esac
[ "$loss" -le 100 ] || { echo "dds_docking.sh: --loss must be at most 100, got $loss" >&2; exit 2; }
case "$runs" in ''|*[!0-9]*|0) echo "dds_docking.sh: --runs must be a positive integer, got '$runs'" >&2; exit 2 ;; esac
[ -x "$mdock" ] || { echo "dds_docking.sh: --mdock $mdock: not an executable" >&2; exit 2; }
[ -r "$config" ] || { echo "dds_docking.sh: --config $config: cannot read" >&2; exit 2; }
case "$link" in loopback|netns) ;; *) echo "dds_docking.sh: --link must be loopback or netns, got '$link'" >&2; exit 2 ;; esac
[ "$link" = netns ] || [ "$loss" -eq 0 ] || { echo "dds_docking.sh: --loss needs --link netns" >&2; exit 2; }
mdock=$(readlink -f "$mdock")
source "$(dirname "${BASH_SOURCE[0]}")/process_lib.sh"
prepare_out "$out"
config=$(readlink -f "$config")
work=$(mktemp -d /tmp/mdock_dds.XXXXXX)
pids=()
ns_child=""
ns_mother=""
root_veth=""
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  if [ -n "$root_veth" ]; then ip link del "$root_veth" 2>/dev/null || true; fi
  if [ -n "$ns_child" ]; then ip netns del "$ns_child" 2>/dev/null || true; fi
  if [ -n "$ns_mother" ]; then ip netns del "$ns_mother" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

# in_child / in_mother CMD...: become CMD, run where that robot lives (called in a
# subshell or in the background, so that signals reach CMD itself).
in_child() { exec "$@"; }
in_mother() { exec "$@"; }
counters() { echo null; }
reset_counters() { :; }

if [ "$link" = netns ]; then

skip() { echo "dds_docking.sh: SKIPPED: $*" >&2; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root (CAP_NET_ADMIN); run as root to test the lossy link"
command -v ip >/dev/null || skip "ip (iproute2) is not installed"
command -v nft >/dev/null || skip "nft (nftables) is not installed"

tag=$$
ns_child_name=mdock_c_$tag
ns_mother_name=mdock_m_$tag
veth_child=mdc$tag
veth_mother=mdm$tag
net=10.$((200 + tag % 50)).$(((tag / 50) % 250)).
ip_child=${net}1
ip_mother=${net}2
ip netns add "$ns_child_name" 2>/dev/null || skip "cannot create a network namespace here (ip netns add failed)"
ns_child=$ns_child_name
ip netns add "$ns_mother_name" 2>/dev/null || skip "cannot create a second network namespace"
ns_mother=$ns_mother_name
ip link add "$veth_child" type veth peer name "$veth_mother" 2>/dev/null || skip "cannot create a veth pair"
root_veth=$veth_child  # deleted by the cleanup while it is still in this namespace
ip link set "$veth_child" netns "$ns_child"
root_veth=""  # goes with its namespace now
ip link set "$veth_mother" netns "$ns_mother"
ip -n "$ns_child" addr add "$ip_child/24" dev "$veth_child"
ip -n "$ns_mother" addr add "$ip_mother/24" dev "$veth_mother"
for ns in "$ns_child" "$ns_mother"; do ip -n "$ns" link set lo up; done
ip -n "$ns_child" link set "$veth_child" up
ip -n "$ns_mother" link set "$veth_mother" up

# The mother's side: count what arrives and what leaves, drop LOSS % of what arrives.
ip netns exec "$ns_mother" nft -f - <<EOF || skip "nftables rules cannot be loaded in the namespace"
table inet mdock {
  chain input {
    type filter hook input priority 0; policy accept;
    iifname "$veth_mother" meta l4proto udp counter name arrived
    iifname "$veth_mother" meta l4proto udp numgen random mod 100 < $loss counter name dropped drop
  }
  chain output {
    type filter hook output priority 0; policy accept;
    oifname "$veth_mother" meta l4proto udp counter name sent
  }
  counter arrived {}
  counter dropped {}
  counter sent {}
}
EOF

# Cyclone on the veth only, unicast discovery of both addresses.
cat >"$work/cyclone.xml" <<EOF
<CycloneDDS><Domain id="any"><General>
  <Interfaces><NetworkInterface name="$veth_child"/></Interfaces>
  <AllowMulticast>false</AllowMulticast></General>
  <Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>8</MaxAutoParticipantIndex>
  <Peers><Peer address="$ip_child"/><Peer address="$ip_mother"/></Peers></Discovery>
</Domain></CycloneDDS>
EOF
sed "s/$veth_child/$veth_mother/" "$work/cyclone.xml" >"$work/cyclone_mother.xml"

in_child() { exec env CYCLONEDDS_URI="file://$work/cyclone.xml" ip netns exec "$ns_child" "$@"; }
in_mother() { exec env CYCLONEDDS_URI="file://$work/cyclone_mother.xml" ip netns exec "$ns_mother" "$@"; }
reset_counters() { ip netns exec "$ns_mother" nft reset counters table inet mdock >/dev/null; }
counters() {
  ip netns exec "$ns_mother" nft -j list counters table inet mdock |
    /usr/bin/python3 -c '
import json, sys
c = {o["counter"]["name"]: o["counter"] for o in json.load(sys.stdin)["nftables"] if "counter" in o}
print(json.dumps({k: {"packets": v["packets"], "bytes": v["bytes"]} for k, v in c.items()}))'
}
fi


for ((run = 0; run < runs; run++)); do
  run_seed=$((seed + run))
  reset_counters
  in_child "$mdock" child --config "$config" --json >"$work/child.out" 2>"$work/child.err" &
  child_pid=$!
  in_mother "$mdock" mother --config "$config" --json >"$work/mother.out" 2>"$work/mother.err" &
  mother_pid=$!
  pids=("$child_pid" "$mother_pid")
  in_child "$mdock" world --config "$config" "--child=$child_pose" --seed "$run_seed" --json \
    >"$work/world.out" 2>"$work/world.err" &
  world_pid=$!
  pids=("$child_pid" "$mother_pid" "$world_pid")
  world_rc=0
  wait_exit "$world_pid" 300 || world_rc=$?
  link_counters=$(counters)
  kill -INT "$child_pid" "$mother_pid" 2>/dev/null || true
  child_rc=0; mother_rc=0
  wait_exit "$child_pid" 10 || child_rc=$?
  wait_exit "$mother_pid" 10 || mother_rc=$?
  pids=()
  if [ ! -s "$work/world.out" ]; then
    echo "dds_docking.sh: run $run: mdock world printed no summary (exit $world_rc): $(tail -n 3 "$work/world.err")" >&2
    exit 1
  fi
  WORLD="$work/world.out" CHILD="$work/child.out" MOTHER="$work/mother.out" LINK="$link_counters" \
  LOSS="$loss" RUN="$run" LINK_KIND="$link" RCS="$world_rc $child_rc $mother_rc" /usr/bin/python3 -c '
import json, os
world = json.loads(open(os.environ["WORLD"]).readline())
def robot(path):
    try:
        return json.loads(open(path).readline())
    except Exception:
        return None
rcs = [int(x) for x in os.environ["RCS"].split()]
print(json.dumps({"run": int(os.environ["RUN"]), "link_kind": os.environ["LINK_KIND"],
                  "loss_percent": int(os.environ["LOSS"]),
                  "exit_codes": {"world": rcs[0], "child": rcs[1], "mother": rcs[2]},
                  "world": world, "child": robot(os.environ["CHILD"]),
                  "mother": robot(os.environ["MOTHER"]), "link": json.loads(os.environ["LINK"])}))
' >>"$out"
done
