#!/usr/bin/env bash
# The docking across two network namespaces with 10 % of the packets arriving at the
# mother dropped (tools/dds_docking.sh): it still docks, every process exits cleanly,
# and the link's statistics show the loss (nftables' drop counter, Cyclone's retransmits).
# Skipped (exit 77) where namespaces cannot be made.
set -euo pipefail
mdock=$1
source_dir=$2
out=$(mktemp /tmp/mdock_netns_test.XXXXXX)
trap 'rm -f "$out"' EXIT
rc=0
bash "$source_dir/tools/dds_docking.sh" --link netns --mdock "$mdock" --config "$source_dir/config/world.yaml" \
  --loss 10 --runs 1 --out "$out" || rc=$?
[ "$rc" -eq 77 ] && exit 77
[ "$rc" -eq 0 ] || { echo "FAIL: dds_docking.sh exited $rc"; exit 1; }
/usr/bin/python3 - "$out" <<'PY'
import json, sys
r = json.loads(open(sys.argv[1]).readline())
missing = [k for k in ("world", "child", "mother", "link") if not r.get(k)]
if missing:
    print("FAIL: no %s report (see the processes' stderr)" % ", ".join(missing))
    sys.exit(1)
w, link = r["world"], r["link"]
problems = []
if r["exit_codes"] != {"world": 0, "child": 0, "mother": 0}:
    problems.append("exit codes %s" % r["exit_codes"])
if not w["success"]:
    problems.append("not docked: %s (%s)" % (w["failure"], w["failure_detail"]))
arrived, dropped = link["arrived"]["packets"], link["dropped"]["packets"]
# 10 % of a few hundred packets: far from zero, far from all.
if not (0.04 * arrived <= dropped <= 0.2 * arrived):
    problems.append("dropped %d of %d packets, not about 10 %%" % (dropped, arrived))
if r["child"]["features_writer"].get("rexmit_bytes", 0) <= 0:
    problems.append("no retransmission of features despite the loss")
if r["mother"]["latency_ms"]["count"] < 100:
    problems.append("the mother took only %d features messages" % r["mother"]["latency_ms"]["count"])
print("docked in %.2f s; mother side: %d packets arrived, %d dropped (%.1f %%); child retransmitted %d bytes of features; features latency median %.2f ms, p99 %.1f ms"
      % (w["time_s"], arrived, dropped, 100.0 * dropped / max(arrived, 1),
         r["child"]["features_writer"]["rexmit_bytes"], r["mother"]["latency_ms"]["median"],
         r["mother"]["latency_ms"]["p99"]))
if problems:
    print("FAIL: " + "; ".join(problems))
    sys.exit(1)
PY
