#!/usr/bin/env python3
"""convert_time.py: the time to convert every .cgp preset of libretro's
common-shaders with cgvk-convert (issue 37: all 602 in under a minute).

    benchmarks/convert_time.py COMMON_SHADERS [--convert BIN] [--jobs N] [--out DIR]

Runs `cgvk-convert PRESET --slang` and then `--glsl` on every preset, each a
whole process, JOBS at a time (default: the machine's cores), and prints the
wall time of each format's whole run, the presets converted and the time a
preset. Not part of CI: the corpus cannot be committed.
"""
import argparse
import concurrent.futures
import os
import subprocess
import sys
import time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("corpus")
    ap.add_argument("--convert", default="build/bin/cgvk-convert")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--out", default="/tmp/cgvk-convert-time")
    args = ap.parse_args()
    presets = sorted(os.path.join(r, f) for r, _, fs in os.walk(args.corpus) for f in fs if f.endswith(".cgp"))
    for fmt in ("slang", "glsl"):
        def one(p):
            rel = os.path.relpath(os.path.dirname(p), args.corpus)
            out = os.path.join(args.out, fmt, rel)
            return subprocess.run([args.convert, p, "--" + fmt, "-o", out, "--quiet"], capture_output=True).returncode == 0
        start = time.perf_counter()
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            ok = sum(pool.map(one, presets))
        wall = time.perf_counter() - start
        print("%-5s %d presets, %d converted: %.1f s wall with %d jobs (%.1f ms a preset)"
              % (fmt, len(presets), ok, wall, args.jobs, 1000 * wall / len(presets)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
