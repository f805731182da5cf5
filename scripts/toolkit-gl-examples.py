#!/usr/bin/env python3
"""Builds the Cg Toolkit's examples/OpenGL/basic programs unchanged against an
installed cgvk, runs each under Xvfb on Mesa's software GL and takes a frame.

  scripts/toolkit-gl-examples.py OUT_DIR [--build build | --prefix DIR]
      [--examples DIR] [--frames 3] [--timeout 20] [--only 05_texture_sampling ...]
      [--thumbnails DIR]

--build installs the package from that build folder (cmake --install) into
OUT_DIR/prefix; --prefix takes an installed one. Each example's sources are
those its Makefile.NN names (C_SOURCE, CPP_SOURCE), compiled as the Makefile
does (-Wall, the Toolkit's GLEW from ../../glew with -DGLEW_STATIC) against
the prefix's Cg/cg.h and Cg/cgGL.h, and linked with cgvk's libraries where
the Makefile has -lCgGL -lCg (cgvk installs no libraries under NVIDIA's names
yet), then freeglut, GLU, GL and libm. Each runs in its own folder (it reads
its .cg and data files by relative path) with scripts/toolkit-gl-capture.c
preloaded, which writes the back buffer at the given frame and exits.

OUT_DIR gets NN_name.png for each program that drew, build/ and logs/, and
summary.txt: the counts and each failure with its reason and output's tail.
A failure is a build error, a timeout, an exit without a frame (a Cg error the
program printed, a crash), or a picture of one colour. A frame is not
compared with any reference here: look at the pictures.
"""
import argparse
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
DEFAULT_EXAMPLES = "/work/corpora/toolkit/examples/OpenGL/basic"


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def tail(text, lines=12):
    return "\n".join(text.rstrip().splitlines()[-lines:])


def install(build, prefix):
    r = run(["cmake", "--install", build, "--prefix", prefix])
    if r.returncode:
        sys.exit("cmake --install failed:\n" + tail(r.stdout))


def link_flags(prefix):
    """cgvk's libraries in place of NVIDIA's -lCgGL -lCg: cgvk-cggl, then
    cgvk.pc's Libs (the C API and its static dependencies), then cgGL's GL
    loader and EGL."""
    pcs = [os.path.join(root, f) for root, _, files in os.walk(prefix) for f in files if f == "cgvk.pc"]
    if len(pcs) != 1:
        sys.exit("expected one cgvk.pc under %s, found %s" % (prefix, pcs))
    env = dict(os.environ, PKG_CONFIG_PATH=os.path.dirname(pcs[0]))
    libdir = run(["pkg-config", "--variable=libdir", "cgvk"], env=env).stdout.strip()
    cg = run(["pkg-config", "--libs", "cgvk"], env=env)
    gl = run(["pkg-config", "--libs", "epoxy", "egl"])
    if cg.returncode or gl.returncode:
        sys.exit("pkg-config failed:\n" + cg.stdout + gl.stdout)
    return ["-L" + libdir, "-lcgvk-cggl"] + cg.stdout.split() + gl.stdout.split()


def makefile_sources(folder):
    """C_SOURCE and CPP_SOURCE of the example's own Makefile.NN_name."""
    name = os.path.basename(folder)
    text = open(os.path.join(folder, "Makefile." + name)).read()
    sources = {}
    for var in ("C_SOURCE", "CPP_SOURCE"):
        m = re.search(r"^%s\s*:=\s*(.*)$" % var, text, re.M)
        sources[var] = m.group(1).split() if m else []
    return sources["C_SOURCE"], sources["CPP_SOURCE"]


def build_example(folder, work, include, glew, libs):
    """Returns (binary, None, "") or (None, reason, the compiler's output)."""
    name = os.path.basename(folder)
    out = os.path.join(work, name)
    os.makedirs(out, exist_ok=True)
    c_sources, cpp_sources = makefile_sources(folder)
    flags = ["-Wall", "-I" + os.path.join(glew, "include"), "-DGLEW_STATIC", "-I" + include]
    objects = []
    for src, compiler in [(s, "gcc") for s in c_sources] + [(s, "g++") for s in cpp_sources]:
        obj = os.path.join(out, os.path.splitext(src)[0] + ".o")
        r = run([compiler] + flags + ["-c", os.path.join(folder, src), "-o", obj])
        if r.returncode:
            return None, "compile %s: %s" % (src, first_error(r.stdout)), r.stdout
        objects.append(obj)
    binary = os.path.join(out, name)
    linker = "g++" if cpp_sources else "gcc"
    r = run([linker] + objects + [os.path.join(work, "glew.o"), "-o", binary] + libs
            + ["-lglut", "-lGLU", "-lGL", "-lX11", "-lm", "-lpthread"])
    if r.returncode:
        return None, "link: " + first_error(r.stdout), r.stdout
    return binary, None, ""


def first_error(output):
    errors = [l for l in output.splitlines() if "error" in l]
    return (errors or output.splitlines() or ["?"])[0].split("/")[-1]


def read_ppm(path):
    data = open(path, "rb").read()
    m = re.match(rb"P6\s+(\d+)\s+(\d+)\s+255\s", data)
    w, h = int(m.group(1)), int(m.group(2))
    return w, h, data[m.end():m.end() + w * h * 3]


def write_png(path, w, h, rgb):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    rows = b"".join(b"\0" + rgb[y * w * 3:(y + 1) * w * 3] for y in range(h))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def downscale(w, h, rgb, most):
    """Box-filtered to at most `most` pixels on the longer side."""
    f = max(1, -(-max(w, h) // most))
    ow, oh = w // f, h // f
    out = bytearray()
    for y in range(oh):
        for x in range(ow):
            for c in range(3):
                s = sum(rgb[((y * f + j) * w + x * f + i) * 3 + c] for j in range(f) for i in range(f))
                out.append(s // (f * f))
    return ow, oh, bytes(out)


def run_example(folder, binary, shim, out_dir, frames, timeout):
    """Returns (None, log) when a picture was taken, else (reason, log)."""
    name = os.path.basename(folder)
    ppm = os.path.join(out_dir, "build", name, name + ".ppm")
    if os.path.exists(ppm):
        os.remove(ppm)
    env = dict(os.environ, LD_PRELOAD=shim, LIBGL_ALWAYS_SOFTWARE="1", CAPTURE_PPM=ppm,
               CAPTURE_FRAMES=str(frames))
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 640x480x24", binary]
    try:
        r = run(cmd, cwd=folder, env=env, timeout=timeout)
        log, code = r.stdout, r.returncode
    except subprocess.TimeoutExpired as e:
        log = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return "timeout: no frame %d within %d s" % (frames, timeout), log
    open(os.path.join(out_dir, "logs", name + ".log"), "w").write(log)
    if not os.path.exists(ppm):
        if re.search(r"^%s: .*: " % re.escape(name), log, re.M) or "CG ERROR" in log.upper():
            return "Cg error (exit %d): %s" % (code, cg_error_line(log, name)), log
        x = re.search(r"X Error of failed request:\s*(\S+)\s+Major opcode of failed request:\s*(.*)", log)
        if x:
            return "X error %s (%s), exit %d" % (x.group(1), x.group(2).strip(), code), log
        if code < 0:
            return "killed by signal %d" % -code, log
        return "exit %d without a frame" % code, log
    w, h, rgb = read_ppm(ppm)
    write_png(os.path.join(out_dir, name + ".png"), w, h, rgb)
    if len({rgb[i:i + 3] for i in range(0, len(rgb), 3)}) == 1:
        return "blank: every pixel is %s" % (tuple(rgb[:3]),), log
    return None, log


def cg_error_line(log, name):
    for line in log.splitlines():
        if line.startswith(name + ":"):
            return line[len(name) + 1:].strip()
    return tail(log, 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir")
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--build", help="build folder to install from (cmake --install)")
    src.add_argument("--prefix", help="an installed cgvk prefix")
    ap.add_argument("--examples", default=DEFAULT_EXAMPLES)
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--timeout", type=int, default=20)
    ap.add_argument("--only", nargs="*", default=[])
    ap.add_argument("--thumbnails", help="also write <=128 px PNGs of the pictures here")
    a = ap.parse_args()

    out = os.path.abspath(a.out_dir)
    for sub in ("build", "logs"):
        os.makedirs(os.path.join(out, sub), exist_ok=True)
    prefix = os.path.abspath(a.prefix) if a.prefix else os.path.join(out, "prefix")
    if a.build:
        install(a.build, prefix)
    include = os.path.join(prefix, "include")
    libs = link_flags(prefix)
    glew = os.path.join(os.path.dirname(os.path.abspath(a.examples)), "glew")
    work = os.path.join(out, "build")
    r = run(["gcc", "-DGLEW_STATIC", "-I" + os.path.join(glew, "include"), "-c",
             os.path.join(glew, "src", "glew.c"), "-o", os.path.join(work, "glew.o")])
    shim = os.path.join(work, "capture.so")
    r2 = run(["gcc", "-Wall", "-shared", "-fPIC", os.path.join(HERE, "toolkit-gl-capture.c"), "-o", shim,
              "-ldl", "-lGL", "-lglut"])
    if r.returncode or r2.returncode:
        sys.exit("GLEW or the capture shim did not build:\n" + r.stdout + r2.stdout)

    examples = sorted(d for d in os.listdir(a.examples) if re.match(r"\d\d_", d)
                      and os.path.isdir(os.path.join(a.examples, d)))
    if a.only:
        examples = [e for e in examples if e in a.only]
    failures = []
    for name in examples:
        folder = os.path.join(a.examples, name)
        binary, reason, log = build_example(folder, work, include, glew, libs)
        if binary:
            reason, log = run_example(folder, binary, shim, out, a.frames, a.timeout)
        print("%-32s %s" % (name, reason.splitlines()[0] if reason else "frame"), flush=True)
        if reason:
            failures.append((name, reason, log))
        elif a.thumbnails:
            os.makedirs(a.thumbnails, exist_ok=True)
            w, h, rgb = read_ppm(os.path.join(work, name, name + ".ppm"))
            write_png(os.path.join(a.thumbnails, name + ".png"), *downscale(w, h, rgb, 128))

    lines = ["%d of %d programs built, ran and gave a picture of more than one colour (frame %d%s)"
             % (len(examples) - len(failures), len(examples), a.frames, ", unchanged"), ""]
    for name, reason, log in failures:
        lines += ["## " + name, reason, "output tail:", tail(log) or "(none)", ""]
    open(os.path.join(out, "summary.txt"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
