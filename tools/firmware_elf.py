"""What the firmware's checks read from an image: its symbols, its direct call graph and
each function's stack frame, from the toolchain's nm and objdump (no other dependency)."""
import re
import subprocess

HEAD = re.compile(r"^([0-9a-f]+) <(.+)>:$")
CALL = re.compile(r"\s(bl|blx|b\.w|b|b\.n|bcc|bcs|beq|bne)(\.w)?\s+[0-9a-f]+ <([^+>]+)(\+0x[0-9a-f]+)?>")
INDIRECT = re.compile(r"\s(blx|bx)\s+(r\d+|ip|lr)\b")
PUSH = re.compile(r"\s(push|stmdb)(\.w)?\s+(sp!,\s*)?\{([^}]*)\}")
VPUSH = re.compile(r"\svpush\s+\{([^}]*)\}")
SUB_SP = re.compile(r"\ssub(\.w|w)?\s+sp,\s*(sp,\s*)?#(\d+)")
SUB_SP_REG = re.compile(r"\ssub(\.w)?\s+sp,\s*(sp,\s*)?r\d+")


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def count_regs(reglist):
    n = 0
    for part in reglist.split(","):
        part = part.strip()
        m = re.match(r"([a-z]+)(\d+)-[a-z]+(\d+)", part)
        n += int(m.group(3)) - int(m.group(2)) + 1 if m else (1 if part else 0)
    return n


class Image:
    """Functions of an image: calls[f] (direct callees), indirect[f] (calls through a
    register), frame[f] (bytes its prologue reserves, None when dynamic)."""

    def __init__(self, path, objdump="arm-none-eabi-objdump", nm="arm-none-eabi-nm"):
        self.symbols = [line.split()[-1] for line in run([nm, path]).splitlines() if line.split()]
        self.calls, self.indirect, self.frame = {}, {}, {}
        current, prologue = None, True
        for line in run([objdump, "-d", "--no-show-raw-insn", path]).splitlines():
            m = HEAD.match(line)
            if m:
                current, prologue = m.group(2), True
                self.calls.setdefault(current, set())
                self.indirect[current] = 0
                self.frame[current] = 0
                continue
            if current is None or not line.strip():
                continue
            m = CALL.search(line)
            if m and m.group(3) != current:
                self.calls[current].add(m.group(3))
            elif INDIRECT.search(line) and not re.search(r"\sbx\s+lr\b", line):
                self.indirect[current] += 1
            if self.frame[current] is None:
                continue
            # The frame: pushes and sp adjustments before the first call or branch back.
            if prologue:
                m = PUSH.search(line)
                if m:
                    self.frame[current] += 4 * count_regs(m.group(4))
                m = VPUSH.search(line)
                if m:
                    self.frame[current] += 8 * count_regs(m.group(1).replace("d", "d"))
                m = SUB_SP.search(line)
                if m:
                    self.frame[current] += int(m.group(3))
                if SUB_SP_REG.search(line):
                    self.frame[current] = None
                if CALL.search(line):
                    prologue = False
        names = sorted(self.calls)
        self.demangled = dict(zip(names, run(["c++filt"] + names).splitlines())) if names else {}

    def name(self, symbol):
        return self.demangled.get(symbol, symbol)

    def find(self, demangled_name):
        """Every symbol whose demangled name (without its parameters) is this one."""
        return [s for s in self.calls if self.name(s).split("(")[0] == demangled_name or s == demangled_name]
