#!/usr/bin/env python3
"""Converts every .cgp preset of a libretro common-shaders checkout to slang
and to RetroArch GLSL with cgvk-convert and checks the results: each slang
preset with cgvk-slang-check (glslang as RetroArch runs it, and the slang
specification's interface rules), each GLSL stage with glslangValidator,
and with --retroarch each GLSL preset in Debian's RetroArch against
cgvk-preset's picture of the original (scripts/retroarch-compare.sh).

  scripts/convert-coverage.py COMMON_SHADERS [--build DIR] [--out DIR] [--retroarch]
                              [--jobs N] [--json FILE] [--table FILE] [--only SUBSTRING]

Prints a summary; --table writes the per-preset Markdown table of
docs/libretro-convert.md, --json every result.
"""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import time


def run(cmd, timeout=300, env=None):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return 124, "", "timed out after %d s" % timeout


def first_error(text):
    for line in text.splitlines():
        if "error" in line and "warning:" not in line[:9]:
            return line.strip()
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[-1].strip() if lines else ""


def short(text, corpus):
    return text.replace(corpus + "/", "")[:220]


def glsl_check(path):
    """Both stages of a RetroArch .glsl file through glslangValidator, as the GL driver defines them."""
    for stage, define in (("vert", "VERTEX"), ("frag", "FRAGMENT")):
        rc, out, err = run(["glslangValidator", "-l", "-S", stage, "-D" + define, "-DPARAMETER_UNIFORM", path])
        if rc != 0:
            return "%s: %s" % (stage, first_error(out + err))
    return ""


def convert(args, cgp):
    rel = os.path.relpath(cgp, args.corpus)
    name = os.path.splitext(os.path.basename(cgp))[0]
    r = {"preset": rel}
    outdir = os.path.join(args.out, "slang", os.path.dirname(rel))
    rc, out, err = run([args.convert, cgp, "--slang", "-o", outdir, "--quiet"])
    if rc != 0:
        r["slang"] = "no: " + short(first_error(err), args.corpus)
    else:
        slangp = os.path.join(outdir, name + ".slangp")
        if args.checker:
            rc, out, err = run([args.checker, "--quiet", slangp])
            r["slang"] = "yes" if rc == 0 else "checker: " + short(first_error(out + err), args.out)
        else:
            r["slang"] = "written"
    outdir = os.path.join(args.out, "glsl", os.path.dirname(rel))
    rc, out, err = run([args.convert, cgp, "--glsl", "-o", outdir, "--quiet"])
    if rc != 0:
        r["glsl"] = "no: " + short(first_error(err), args.corpus)
        return r
    glslp = os.path.join(outdir, name + ".glslp")
    problems = []
    passdir = os.path.join(outdir, name)
    for f in sorted(os.listdir(passdir)):
        if f.endswith(".glsl"):
            why = glsl_check(os.path.join(passdir, f))
            if why:
                problems.append(f + ": " + why)
    r["glsl"] = "yes" if not problems else "glslang: " + short(problems[0], args.out)
    r["glslp"] = glslp
    return r


def compare(args, r, cgp):
    if r.get("glsl") != "yes":
        return
    rc, out, err = run(["bash", args.compare, "--frames", str(args.frames), cgp, r["glslp"]], timeout=400)
    line = next((l for l in out.splitlines() if l.startswith(os.path.splitext(os.path.basename(cgp))[0] + ":")), "")
    verdict = line.split(":", 1)[1].strip() if line else "harness: " + first_error(out + err)
    r["retroarch"] = verdict


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("corpus")
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="/tmp/cgvk-convert-coverage")
    ap.add_argument("--retroarch", action="store_true")
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--json")
    ap.add_argument("--table")
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    args.corpus = os.path.abspath(args.corpus)
    args.convert = os.path.join(args.build, "bin", "cgvk-convert")
    checker = os.path.join(args.build, "bin", "cgvk-slang-check")
    args.checker = checker if os.path.exists(checker) else None
    args.compare = os.path.join(os.path.dirname(os.path.abspath(__file__)), "retroarch-compare.sh")
    presets = []
    for root, _, files in os.walk(args.corpus):
        for f in files:
            if f.endswith(".cgp") and args.only in os.path.join(root, f):
                presets.append(os.path.join(root, f))
    presets.sort()
    start = time.time()
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(lambda p: convert(args, p), presets))
    convert_time = time.time() - start
    if args.retroarch:
        env_jobs = 1  # RetroArch and Xvfb: one at a time
        for r, p in zip(results, presets):
            compare(args, r, p)
    slang_ok = sum(r["slang"] == "yes" for r in results)
    slang_written = sum(r["slang"] in ("yes", "written") or r["slang"].startswith("checker") for r in results)
    glsl_ok = sum(r.get("glsl") == "yes" for r in results)
    print("%d presets: slang written %d, passing the checker %d%s; GLSL written and compiled %d (%.1f s to convert and check)"
          % (len(results), slang_written, slang_ok, "" if args.checker else " (no checker built)", glsl_ok, convert_time))
    if args.retroarch:
        match = sum(r.get("retroarch", "").startswith("match") for r in results)
        print("RetroArch: %d of %d GLSL presets match cgvk-preset's picture" % (match, glsl_ok))
    for r in results:
        bad = [k for k in ("slang", "glsl") if r.get(k) != "yes"]
        if bad or (args.retroarch and not r.get("retroarch", "").startswith("match")):
            print("  %s: slang %s; glsl %s%s" % (r["preset"], r["slang"], r.get("glsl"),
                                                 "; retroarch " + r.get("retroarch", "-") if args.retroarch else ""))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)
    if args.table:
        with open(args.table, "w") as f:
            f.write("| preset | slang | glsl | RetroArch |\n|---|---|---|---|\n")
            for r in results:
                cell = lambda s: (s or "-").replace("|", "\\|")
                f.write("| `%s` | %s | %s | %s |\n" % (r["preset"], cell(r["slang"]), cell(r.get("glsl")),
                                                      cell(r.get("retroarch"))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
