#!/usr/bin/env python3
"""The side-by-side pictures of docs/libretro-convert.md: for each preset,
cgvk-preset's picture of the Cg preset (left) and Debian's RetroArch's
screenshot of cgvk-convert's GLSL preset (right), one PNG each.

  scripts/convert-pictures.py COMMON_SHADERS OUT_DIR PRESET... [--build DIR] [--size WxH]

Each PRESET is a path inside COMMON_SHADERS without .cgp ("crt/crt-geom").
Converts it with cgvk-convert --glsl, runs scripts/retroarch-compare.sh
--keep on the pair, and writes OUT_DIR/NAME.png (the two pictures with a
4-pixel gap); prints the harness's line for each.
"""
import argparse
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def read_png(path):
    data = open(path, "rb").read()
    at, idat, w, h, ct = 8, b"", 0, 0, 2
    while at < len(data):
        n, kind = struct.unpack(">I4s", data[at:at + 8])
        chunk = data[at + 8:at + 8 + n]
        at += 12 + n
        if kind == b"IHDR":
            w, h, depth, ct = struct.unpack(">IIBB", chunk[:10])
            if depth != 8 or ct not in (2, 6):
                raise ValueError("%s: only 8-bit RGB and RGBA" % path)
        elif kind == b"IDAT":
            idat += chunk
    raw, bpp = zlib.decompress(idat), 3 if ct == 2 else 4
    stride, rows, prev, o = w * bpp, [], bytearray(w * bpp), 0
    for _ in range(h):
        f, line = raw[o], bytearray(raw[o + 1:o + 1 + stride])
        o += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line[i] for i in range(stride) if i % bpp < 3))
        prev = line
    return w, h, rows


def write_png(path, w, h, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + r for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("corpus")
    ap.add_argument("out")
    ap.add_argument("presets", nargs="+")
    ap.add_argument("--build", default="build")
    ap.add_argument("--size", help="the pictures' size (default: the harness's, 4 times the input)")
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for rel in args.presets:
            name = os.path.basename(rel)
            cgp = os.path.join(args.corpus, rel + ".cgp")
            conv = os.path.join(tmp, "glsl", os.path.dirname(rel))
            subprocess.run([os.path.join(args.build, "bin", "cgvk-convert"), cgp, "--glsl", "-o", conv, "--quiet"],
                           check=True, capture_output=True)
            keep = os.path.join(tmp, "keep")
            size = ["--size", args.size] if args.size else []
            r = subprocess.run(["bash", os.path.join(here, "retroarch-compare.sh"), "--keep", keep] + size +
                               [cgp, os.path.join(conv, name + ".glslp")], capture_output=True, text=True,
                               env=dict(os.environ, BUILD_DIR=args.build))
            print(r.stdout.splitlines()[0] if r.stdout else name + ": " + r.stderr.strip())
            w, h, left = read_png(os.path.join(keep, name, "cgvk.png"))
            w2, h2, right = read_png(os.path.join(keep, name, "ra.png"))
            gap = bytes([255] * 12)
            rows = [left[y] + gap + (right[y] if y < h2 else bytes(3 * w2)) for y in range(h)]
            write_png(os.path.join(args.out, name + ".png"), w + 4 + w2, h, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
