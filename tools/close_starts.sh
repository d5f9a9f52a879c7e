#!/bin/bash
# Single-child dockings from random starts close to the mother, with `mdock simulate`.
# Usage: tools/close_starts.sh N SEED RMIN RMAX [simulate options...]
#   N starts, the centre RMIN..RMAX m from hers, any bearing and heading, drawn from SEED;
#   starts `simulate` refuses (overlapping her or the room) are drawn again. Run i uses
#   --seed i. Prints "docked/N" and each failure.
set -euo pipefail
cd "$(dirname "$0")/.."
MDOCK=${MDOCK:-build/apps/mdock/mdock}
/usr/bin/python3 - "$MDOCK" "$@" <<'PY'
import json, math, random, subprocess, sys
mdock, n, seed, rmin, rmax = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
extra = sys.argv[6:]
rng = random.Random(seed)
ok = tried = 0
fails = []
while tried < n:
    r = rng.uniform(rmin, rmax); b = rng.uniform(-math.pi, math.pi); h = rng.uniform(-180, 180)
    start = "%.3f,%.3f,%.1f" % (r * math.cos(b), r * math.sin(b), h)
    p = subprocess.run([mdock, "simulate", "--child=" + start, "--json", "--seed", str(tried + 1)] + extra,
                       capture_output=True, text=True)
    if p.returncode == 2:
        continue
    tried += 1
    d = json.loads(p.stdout)
    if d["success"]:
        ok += 1
    else:
        fails.append((start, tried, d["failure"], d.get("failure_detail", "")))
print("%d/%d docked" % (ok, tried))
for f in fails:
    print("  --child=%s --seed %d: %s (%s)" % f)
PY
