#!/usr/bin/env python3
"""The firmware's link check: fails (exit 1, one line per finding) when an image holds
exception or RTTI code, or when an allocator can be reached from a per-frame function.

  firmware_link_check.py [--objdump PROG] [--nm PROG] IMAGE.elf [--root NAME]...

Exception and RTTI: any symbol of the C++ exception ABI or the unwinder (__cxa_throw,
__gxx_personality_v0, _Unwind_*, ...) or any type_info (_ZTI*, _ZTS*). Heap after start-up:
the direct call graph of the disassembly from each --root (a demangled name, without
parameters: every overload) must not reach malloc, calloc, realloc, _malloc_r, _sbrk or
operator new. Calls through a register cannot be followed; their count is printed.
"""
import argparse
import re
import sys

from firmware_elf import Image

FORBIDDEN = re.compile(
    r"^(__cxa_(throw|rethrow|begin_catch|end_catch|allocate_exception|free_exception|"
    r"call_unexpected|get_exception_ptr)|__gxx_personality_v0|_Unwind_\w+|__aeabi_unwind_\w+|"
    r"_ZTI\w+|_ZTS\w+)$")
ALLOCATORS = re.compile(
    r"^(__wrap_|__real_)?(malloc|calloc|realloc|_malloc_r|_calloc_r|_realloc_r|_sbrk|_Znwj|_Znaj|"
    r"_ZnwjRKSt9nothrow_t|_ZnajRKSt9nothrow_t)$")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("image")
    ap.add_argument("--root", action="append", default=[])
    ap.add_argument("--objdump", default="arm-none-eabi-objdump")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    args = ap.parse_args()
    image = Image(args.image, args.objdump, args.nm)

    problems = [f"exception/RTTI symbol {s}" for s in image.symbols if FORBIDDEN.match(s)]
    roots = []
    for r in args.root:
        found = image.find(r)
        if not found:
            problems.append(f"root {r} not found in the image")
        roots += found
    seen, stack = set(), [(r, [r]) for r in roots]
    while stack:
        fn, path = stack.pop()
        if fn in seen:
            continue
        seen.add(fn)
        if ALLOCATORS.match(fn):
            problems.append("heap after start-up: " + " -> ".join(image.name(p) for p in path))
            continue
        stack += [(callee, path + [callee]) for callee in image.calls.get(fn, ())]
    blind = sum(image.indirect.get(fn, 0) for fn in seen)

    for p in problems:
        print(f"firmware_link_check: {args.image}: {p}", file=sys.stderr)
    if problems:
        return 1
    print(f"firmware_link_check: {args.image}: no exception or RTTI symbol; "
          f"{len(seen)} functions reachable from {len(roots)} per-frame roots, none allocates "
          f"({blind} calls through a register not followed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
