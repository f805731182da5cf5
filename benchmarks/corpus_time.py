#!/usr/bin/env python3
"""corpus_time.py: the time to compile a whole corpus, cgc against glslang.

    benchmarks/corpus_time.py --libretro COMMON_SHADERS [--toolkit EXAMPLES] [--cgc CGC]
                              [--glslang GLSLANG] [--repeats N]

Compiles every program of each corpus as a whole process, once with cgc
(SPIR-V, -O1, as cgc runs by default) and once with glslangValidator's HLSL
front end (-D -V), and prints one line per corpus: the programs both accept,
and the summed wall time of those compiles for each compiler, with the
ratio. A program is a (file, entry, stage):

- libretro common-shaders: each .cg file with main_vertex and main_fragment,
  both stages, with -DPARAMETER_UNIFORM and -I the file's folder, as
  scripts/libretro-coverage.sh compiles them. glslang gets
  -Dtexture=cg_texture_ (a Cg identifier that is an HLSL keyword there).
- the Cg Toolkit's examples: the vertex and fragment programs their C
  sources load (scripts/toolkit-coverage.py finds them).

Each compile runs REPEATS times (default 3) and counts its median. Programs
run one after another on one core; note the machine's load beside the
figures (docs/performance.md). Not part of CI: the corpora cannot be
committed.
"""
import argparse
import importlib.util
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def timed(cmd, repeats):
    """(exit status of the first run, median wall seconds)."""
    times, status = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
        if status is None:
            status = proc.returncode
        if proc.returncode != 0:
            break  # a failure is not timed further
    return status, statistics.median(times)


def libretro_programs(root):
    for folder, _, files in os.walk(root):
        for name in sorted(files):
            if not name.endswith('.cg'):
                continue
            path = os.path.join(folder, name)
            with open(path, encoding='utf-8', errors='replace') as f:
                text = f.read()
            if 'main_vertex' not in text or 'main_fragment' not in text:
                continue
            for entry, stage in (('main_vertex', 'vertex'), ('main_fragment', 'fragment')):
                yield path, entry, stage, ['-DPARAMETER_UNIFORM', '-I' + folder]


def toolkit_programs(examples, cgc):
    spec = importlib.util.spec_from_file_location('toolkit_coverage', os.path.join(ROOT, 'scripts', 'toolkit-coverage.py'))
    tk = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tk)
    with tempfile.TemporaryDirectory() as tmp:
        json_path = os.path.join(tmp, 'tk.json')
        subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'toolkit-coverage.py'), examples, cgc,
                        '--json', json_path], stdout=subprocess.DEVNULL, check=False)
        import json
        with open(json_path) as f:
            programs = json.load(f)
    for p in programs:
        path = os.path.join(examples, p['file'])
        if p['stage'] not in ('vertex', 'fragment') or not os.path.isfile(path):
            continue  # geometry and tessellation have no cgvk profile; source strings are not files
        yield path, p['entry'], p['stage'], list(p.get('args', [])) + ['-I' + os.path.dirname(path)]


def measure(name, programs, cgc, glslang, repeats, out):
    both = 0
    cgc_total = glslang_total = 0.0
    count = 0
    for path, entry, stage, args in programs:
        count += 1
        profile, shader = ('spirvv', 'vert') if stage == 'vertex' else ('spirvf', 'frag')
        s1, t1 = timed([cgc, '-quiet', '-profile', profile, '-entry', entry] + args + [path, '-o', out + '.a.spv'], repeats)
        s2, t2 = timed([glslang, '-D', '-V', '-S', shader, '-e', entry, '-Dtexture=cg_texture_'] + args +
                       [path, '-o', out + '.b.spv'], repeats)
        if s1 == 0 and s2 == 0:
            both += 1
            cgc_total += t1
            glslang_total += t2
    ratio = cgc_total / glslang_total if glslang_total else float('nan')
    print('%-22s %4d programs, %4d both accept: cgc %7.2f s, glslang %7.2f s, ratio %.3f' %
          (name, count, both, cgc_total, glslang_total, ratio))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--libretro')
    ap.add_argument('--toolkit')
    ap.add_argument('--cgc', default=os.path.join(ROOT, 'build', 'bin', 'cgc'))
    ap.add_argument('--glslang', default='glslangValidator')
    ap.add_argument('--repeats', type=int, default=3)
    a = ap.parse_args(argv)
    if not a.libretro and not a.toolkit:
        ap.error('give --libretro and/or --toolkit')
    print('machine: %d cores, load %s' % (os.cpu_count(), ' '.join(open('/proc/loadavg').read().split()[:3])))
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, 'm')
        if a.libretro:
            measure('libretro common-shaders', libretro_programs(a.libretro), a.cgc, a.glslang, a.repeats, out)
        if a.toolkit:
            measure('Cg Toolkit examples', toolkit_programs(a.toolkit, a.cgc), a.cgc, a.glslang, a.repeats, out)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
