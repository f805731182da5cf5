#!/usr/bin/env python3
"""run_render.py: runs one fragment execution test of the conformance suite on the device.

    run_render.py --cgvk-run PATH TEST.cg -entry VERTEX -fentry FRAGMENT [-DX=1 ...]

TEST.cg holds both programs. The runner draws them with `cgvk-run --fragment`
into a float target (--pixels, so values are compared as the fragment
program wrote them, not rounded to 8 bits) and checks every pixel:

    // JOB: {...}                 cgvk-run's render job (uniforms, inputs, indices, textures, clear);
                                  without "inputs" the job draws the full-screen quad: POSITION at the
                                  clip-space corners (z 0, w 1) and TEXCOORD0 from (0, 0) at the bottom
                                  left to (1, 1) at the top right, as two triangles
    // SIZE: WxH                  the target (default 8x8)
    // LET: NAME = EXPR           a per-pixel value the expectations may use (evaluated in order)
    // EXPECT-PIXEL: EXPR [~ TOLERANCE]
                                  the RGBA value of every pixel, evaluated per pixel by cgref in double
                                  precision with x, y (the pixel, top row 0), W, H, u, v (the quad's
                                  TEXCOORD0 at the pixel's centre: ((x + 0.5) / W, 1 - (y + 0.5) / H)),
                                  the job's uniforms by name, and `clear` (the clear colour)

Several EXPECT-PIXEL lines are allowed: each pixel must pass the first
whose optional guard `[COND]` (a Python expression before the value,
`// EXPECT-PIXEL: [u < 0.5] vec(1, 0, 0, 1)`) holds. TOLERANCE is run_exec's
(exact, abs=X, rel=X, ulp=X, `;` for either); interpolated varyings are
computed by the rasterizer in float, so values read from them need a
tolerance. Exit status: 0 pass, 1 mismatch or failure of cgvk-run.
"""
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cgref  # noqa: E402
import run_exec  # noqa: E402
from run_exec import TestError  # noqa: E402

DIRECTIVE = re.compile(r'^\s*//\s*(JOB|SIZE|LET|EXPECT-PIXEL):\s?(.*)$')
QUAD = {
    'inputs': {'POSITION': [[-1, -1, 0, 1], [1, -1, 0, 1], [1, 1, 0, 1], [-1, 1, 0, 1]],
               'TEXCOORD0': [[0, 0], [1, 0], [1, 1], [0, 1]]},
    'indices': [0, 1, 2, 0, 2, 3],
}


def parse(path):
    job_text, expects, lets, size = [], [], [], (8, 8)
    for lineno, key, body in run_exec.directives(path, DIRECTIVE):
        body = body.strip()
        if key == 'JOB':
            job_text.append(body)
        elif key == 'LET':
            name, sep, expr = body.partition('=')
            if not sep or not name.strip().isidentifier():
                raise TestError('line %d: LET needs NAME = EXPR' % lineno)
            lets.append((name.strip(), expr.strip(), lineno))
        elif key == 'SIZE':
            w, sep, h = body.partition('x')
            if not sep or not w.isdigit() or not h.isdigit():
                raise TestError('line %d: SIZE needs WxH' % lineno)
            size = (int(w), int(h))
        else:
            guard = None
            if body.startswith('['):
                guard, _, body = body[1:].partition(']')
            expr, tol = body, None
            if ' ~ ' in body:
                expr, tol = body.rsplit(' ~ ', 1)
            expects.append({'guard': guard, 'expr': expr.strip(), 'tol': tol, 'line': lineno})
    if not expects:
        raise TestError('no EXPECT-PIXEL lines: a fragment test must check its pixels')
    job = json.loads(' '.join(job_text)) if job_text else {}
    if 'inputs' not in job:
        for key, value in QUAD.items():
            job.setdefault(key, value)
    if job.get('textures'):  # texture files are named relative to the test's folder
        folder = os.path.dirname(os.path.abspath(path))
        # A file, or a list of them (slices, cube faces, layers).
        job['textures'] = {k: [os.path.join(folder, f) for f in v] if isinstance(v, list) else os.path.join(folder, v)
                           for k, v in job['textures'].items()}
    return job, expects, lets, size


def render(cmd, job, size):
    """Runs `cmd` (cgvk-run with its programs) on `job` into a WxH float target; returns the pixels
    (top row first) or raises TestError with cgvk-run's messages."""
    work = tempfile.mkdtemp()
    job_path, pixels_path = os.path.join(work, 'job.json'), os.path.join(work, 'pixels.json')
    with open(job_path, 'w') as f:
        json.dump(job, f)
    proc = subprocess.run(cmd + ['--job', job_path, '--pixels', pixels_path, '--size', '%dx%d' % size],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise TestError('%s exited with %d:\n%s' % (' '.join(cmd), proc.returncode, proc.stderr))
    sys.stderr.write(proc.stderr)
    with open(pixels_path, encoding='utf-8') as f:
        return json.load(f)['pixels']


def pixel_namespace(job, lets, x, y, w, h):
    ns = cgref.namespace()
    for name, value in job.get('uniforms', {}).items():
        ns[name] = cgref.wrap(value)
    ns.update({'x': x, 'y': y, 'W': w, 'H': h, 'u': (x + 0.5) / w, 'v': 1 - (y + 0.5) / h,
               'clear': cgref.wrap(job.get('clear', [0, 0, 0, 0]))})
    for name, expr, line in lets:
        ns[name] = run_exec.evaluate(expr, ns, 'line %d pixel (%d, %d)' % (line, x, y))
    return ns


def check(job, expects, lets, pixels, w, h):
    failures = []
    for y in range(h):
        for x in range(w):
            ns = pixel_namespace(job, lets, x, y, w, h)
            where = 'pixel (%d, %d)' % (x, y)
            item = next((e for e in expects if e['guard'] is None or
                         run_exec.evaluate(e['guard'], ns, 'line %d %s' % (e['line'], where))), None)
            if item is None:
                raise TestError('%s: no EXPECT-PIXEL guard holds' % where)
            want = run_exec.flatten(run_exec.evaluate(item['expr'], ns, 'line %d %s' % (item['line'], where)))
            if len(want) != 4:
                raise TestError('line %d: the value has %d components; a pixel has 4' % (item['line'], len(want)))
            got = [run_exec.number(c) for c in pixels[y * w + x]]
            for k, (g, e) in enumerate(zip(got, want)):
                e = float(e)
                if math.isnan(e) or math.isinf(e):
                    ok = g == e or (math.isnan(e) and math.isnan(g))
                elif math.isnan(g) or math.isinf(g):
                    ok = False
                else:
                    ok, _ = run_exec.tolerance_ok(item['tol'], g, e, k, ns, 'line %d' % item['line'])
                if not ok:
                    failures.append((x, y, k, e, g, item['line']))
    return failures


def main(argv):
    if len(argv) < 3 or argv[0] != '--cgvk-run':
        sys.stderr.write('usage: run_render.py --cgvk-run PATH TEST.cg -entry V -fentry F [options]\n')
        return 2
    cgvk_run, test, extra = argv[1], argv[2], argv[3:]
    try:
        job, expects, lets, (w, h) = parse(test)
    except (TestError, ValueError) as e:
        sys.stderr.write('%s: %s\n' % (test, e))
        return 1
    try:
        pixels = render([cgvk_run, test, '--fragment', test] + extra, job, (w, h))
        failures = check(job, expects, lets, pixels, w, h)
    except TestError as e:
        sys.stderr.write('%s: %s\n' % (test, e))
        return 1
    if failures:
        sys.stderr.write('%s: %d component(s) differ\n' % (test, len(failures)))
        for x, y, k, e, g, line in failures[:20]:
            sys.stderr.write('  pixel (%d, %d) component %d (line %d): expected %r, got %r (error %.3g)\n'
                             % (x, y, k, line, e, g, abs(g - e)))
        return 1
    sys.stdout.write('%s: %d pixels match\n' % (test, w * h))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
