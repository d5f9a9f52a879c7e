#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/) from real inputs.

detector: frames of `mdock synth` (PPM, benchmark in view and not) scaled to at most 128 px
a side, in each pixel format, after the target's 29-byte header (detector_fuzz.cpp).
config: the repository's own config/*.yaml, each after the byte that picks its loader.
image and dds_messages: written by the targets themselves (MDOCK_FUZZ_WRITE_SEEDS=DIR).
Usage: tools/make_fuzz_seeds.py HOST_BUILD_DIR   (the host build's mdock makes the frames)
conversions: a few fixed inputs here.
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n":
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    assert fields[0] == b"P6" and fields[3] == b"255", path
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[i + 1:i + 1 + 3 * w * h]


def scaled(w, h, rgb, side):
    """Nearest-neighbour scale so that the larger side is `side` px."""
    f = max(w, h) / side
    nw, nh = max(1, int(w / f)), max(1, int(h / f))
    nw += nw % 2  # YUYV needs an even width
    out = bytearray()
    for y in range(nh):
        sy = min(h - 1, int(y * f))
        for x in range(nw):
            sx = min(w - 1, int(x * f))
            out += rgb[3 * (sy * w + sx):3 * (sy * w + sx) + 3]
    return nw, nh, bytes(out)


def as_format(fmt, w, h, rgb):
    px = [rgb[i:i + 3] for i in range(0, len(rgb), 3)]
    if fmt == 0:
        return rgb
    if fmt == 1:
        return b"".join(bytes((p[2], p[1], p[0])) for p in px)
    if fmt == 2:
        return b"".join(struct.pack("<H", (p[0] >> 3) << 11 | (p[1] >> 2) << 5 | p[2] >> 3)
                        for p in px)
    out = bytearray()
    clamp = lambda v: max(0, min(255, v))
    for i in range(0, len(px), 2):
        (r0, g0, b0), (r1, g1, b1) = px[i], px[i + 1]
        y = lambda r, g, b: clamp(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16)
        r, g, b = (r0 + r1) // 2, (g0 + g1) // 2, (b0 + b1) // 2
        u = clamp(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128)
        v = clamp(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128)
        out += bytes((y(r0, g0, b0), u, y(r1, g1, b1), v))
    return bytes(out)


def detector_header(fmt, w, h):
    # format, width - 1, height - 1, layout (no padding, top-down), previous: not found,
    # uh, vh, kh as plain zeros (kind byte 255, value 0x7fffffff ~ 0), su 0, kh corrected.
    plain_zero = bytes((255,)) + struct.pack("<I", 0x7FFFFFFF)
    return (bytes((fmt, w - 1, h - 1, 0, 0)) + plain_zero * 3 + struct.pack("<I", 0) +
            plain_zero)


def fresh(name):
    path = os.path.join(CORPUS, name)
    if os.path.isdir(path):
        for f in os.listdir(path):
            if f.startswith("seed_"):
                os.remove(os.path.join(path, f))
    os.makedirs(path, exist_ok=True)
    return path


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_fuzz_seeds.py HOST_BUILD_DIR")
    mdock = os.path.join(sys.argv[1], "apps", "mdock", "mdock")
    tmp = tempfile.mkdtemp()
    try:
        subprocess.run([mdock, "synth", "--out", tmp + "/ppm", "--positives", "6",
                        "--negatives", "1", "--decoys", "1", "--seed", "7", "--format", "ppm"],
                       check=True, stdout=subprocess.DEVNULL)
        out = fresh("detector")
        frames = sorted(f for f in os.listdir(tmp + "/ppm") if f.endswith(".ppm"))
        for n, name in enumerate(frames):
            w, h, rgb = read_ppm(os.path.join(tmp, "ppm", name))
            sw, sh, small = scaled(w, h, rgb, 128)
            fmt = n % 4
            with open(os.path.join(out, "seed_%02d_%s" % (n, name[:-4])), "wb") as f:
                f.write(detector_header(fmt, sw, sh) + as_format(fmt, sw, sh, small))
        out = fresh("config")
        for loader, name in ((0, "paper.yaml"), (1, "world.yaml"), (2, "world.yaml"),
                             (3, "calibration.yaml"), (0, "child-m7.yaml")):
            with open(os.path.join(ROOT, "config", name), "rb") as f:
                text = f.read()
            with open(os.path.join(out, "seed_%d_%s" % (loader, name)), "wb") as f:
                f.write(bytes((loader,)) + text)
        out = fresh("conversions")
        for n, seconds in enumerate((1.5, 2147483648.25, 4294967296.0, -3.0)):
            with open(os.path.join(out, "seed_%d" % n), "wb") as f:
                f.write(bytes((0,)) + struct.pack("<d", seconds) + bytes(64))
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
