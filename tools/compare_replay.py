#!/usr/bin/env python3
"""A replay's outputs against the recording's (robot/child_replay.hpp's outputs.txt):
every step's frame use, state, transition and found flag equal, wheel commands within
--tolerance (default 1e-9).

  compare_replay.py RECORDED.txt REPLAYED.txt [--tolerance T]

Prints "steps=N transitions=T same=S max_dv=... max_domega=..."; the first differing steps
after it. Exit 1 on any difference or a different number of steps.
"""
import argparse
import struct
import sys


def double(hex16):
    return struct.unpack(">d", bytes.fromhex(hex16))[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("recorded")
    ap.add_argument("replayed")
    ap.add_argument("--tolerance", type=float, default=1e-9)
    args = ap.parse_args()
    with open(args.recorded) as f:
        a = [l.split() for l in f if l.strip()]
    with open(args.replayed) as f:
        b = [l.split() for l in f if l.strip()]
    bad, same, transitions, max_dv, max_dw = [], 0, 0, 0.0, 0.0
    for x, y in zip(a, b):
        dv = abs(double(x[6]) - double(y[6]))
        dw = abs(double(x[7]) - double(y[7]))
        max_dv, max_dw = max(max_dv, dv), max(max_dw, dw)
        transitions += x[3] == "1"
        if x[:6] != y[:6] or x[8:] != y[8:] or dv > args.tolerance or dw > args.tolerance:
            bad.append(f"step {x[0]}: recorded {' '.join(x)} / replayed {' '.join(y)}")
        else:
            same += 1
    print(f"steps={len(a)} transitions={transitions} same={same} max_dv={max_dv:.3g} "
          f"max_domega={max_dw:.3g}")
    for line in bad[:5]:
        print(line)
    if len(a) != len(b):
        print(f"{len(a)} steps recorded, {len(b)} replayed")
    return 1 if bad or len(a) != len(b) else 0


if __name__ == "__main__":
    sys.exit(main())
