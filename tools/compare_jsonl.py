#!/usr/bin/env python3
"""Two JSON Lines outputs, line by line and key by key: every key equal, except those
given --close KEY=TOL (numbers within TOL) and --ignore KEY (not compared).

  compare_jsonl.py A.jsonl B.jsonl [--ignore KEY]... [--close KEY=TOL]...

Prints "equal=N close=M differ=K of T" (equal: every compared key identical; close: a
--close key differs within its tolerance), then one line per differing line. Exit 1 when
any line differs beyond the tolerances, or the files have different numbers of lines.
"""
import argparse
import json
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--ignore", action="append", default=[])
    ap.add_argument("--close", action="append", default=[])
    args = ap.parse_args()
    close = {k: float(t) for k, t in (c.split("=") for c in args.close)}
    with open(args.a) as fa, open(args.b) as fb:
        a_lines, b_lines = fa.read().splitlines(), fb.read().splitlines()
    equal = near = 0
    differ = []
    for i, (la, lb) in enumerate(zip(a_lines, b_lines)):
        ja, jb = json.loads(la), json.loads(lb)
        keys = (set(ja) | set(jb)) - set(args.ignore)
        bad, within = [], False
        for k in sorted(keys):
            va, vb = ja.get(k), jb.get(k)
            if va == vb and type(va) == type(vb):
                continue
            numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (va, vb))
            if k in close and numbers and abs(va - vb) <= close[k]:
                within = within or va != vb
                continue
            bad.append(f"{k}: {va!r} vs {vb!r}")
        if bad:
            differ.append(f"line {i + 1} ({ja.get('file', '?')}): " + "; ".join(bad))
        elif within:
            near += 1
        else:
            equal += 1
    total = max(len(a_lines), len(b_lines))
    print(f"equal={equal} close={near} differ={len(differ) + total - min(len(a_lines), len(b_lines))} of {total}")
    for d in differ:
        print(d)
    return 1 if differ or len(a_lines) != len(b_lines) else 0


if __name__ == "__main__":
    sys.exit(main())
