#!/usr/bin/env python3
"""The firmware's worst stack, statically: the deepest path of the direct call graph from
a root, each function's frame from the compiler (-fcallgraph-info=su: its .ci files) or,
for library code built without it, from its prologue in the disassembly; plus the
exception frames of the interrupts that may nest on it.

  stack_budget.py IMAGE.elf --ci-dir DIR --root NAME... [--interrupt NAME]... [--objdump P] [--nm P]

Prints one line per root: "ROOT worst_stack_bytes=N path=a>b>c", and on stderr what it
could not bound (calls through a register are counted; recursion, as in newlib's printf
through assert, is cut at the repeat; dynamic frames are named).
"""
import argparse
import os
import re
import sys

from firmware_elf import Image

CI_NODE = re.compile(r'node: \{ title: "([^"]+)" label: "[^"]*\\n(\d+) bytes \((static|dynamic|dynamic,bounded)\)"')
# An exception entry pushes 8 words, or 26 with the FPU's lazy context (Armv7-M B1.5.7).
EXCEPTION_FRAME_BYTES = 104


def ci_frames(ci_dir):
    frames = {}
    for root, _, files in os.walk(ci_dir):
        for f in files:
            if f.endswith(".ci"):
                with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fh:
                    for m in CI_NODE.finditer(fh.read()):
                        frames[m.group(1)] = (int(m.group(2)), m.group(3) == "static")
    return frames


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("image")
    ap.add_argument("--ci-dir", required=True)
    ap.add_argument("--root", action="append", required=True)
    ap.add_argument("--interrupt", action="append", default=[])
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    args = ap.parse_args()
    image = Image(args.image, args.objdump, args.nm)
    compiled = ci_frames(args.ci_dir)
    unbounded = []

    def frame(fn):
        if fn in compiled:
            size, static = compiled[fn]
            if not static:
                unbounded.append(f"dynamic frame in {image.name(fn)}")
            return size
        if image.frame.get(fn) is None:
            unbounded.append(f"dynamic frame in {image.name(fn)}")
            return 0
        return image.frame[fn]

    memo, active = {}, set()

    def deepest(fn):  # (bytes, path)
        if fn in memo:
            return memo[fn]
        if fn in active:
            unbounded.append(f"recursion through {image.name(fn)}")
            return (0, [])
        active.add(fn)
        best = (0, [])
        for callee in image.calls.get(fn, ()):
            if callee in image.calls:
                best = max(best, deepest(callee), key=lambda t: t[0])
        active.discard(fn)
        memo[fn] = (frame(fn) + best[0], [fn] + best[1])
        return memo[fn]

    irq = 0
    for name in args.interrupt:
        for s in image.find(name):
            irq = max(irq, EXCEPTION_FRAME_BYTES + deepest(s)[0])
    for root in args.root:
        found = image.find(root)
        if not found:
            print(f"stack_budget: {root} not in {args.image}", file=sys.stderr)
            return 1
        memo.clear()
        depth, path = max((deepest(r) for r in found), key=lambda t: t[0])
        blind = sum(image.indirect.get(fn, 0) for fn in memo)
        short = ">".join(image.name(p).split("(")[0].split("::")[-1] for p in path)
        print(f"{root} worst_stack_bytes={depth + irq} calls={depth} interrupt={irq} "
              f"indirect_calls_not_followed={blind} path={short}")
    for u in sorted(set(unbounded)):
        print(f"stack_budget: {u}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
