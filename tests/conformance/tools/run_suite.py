#!/usr/bin/env python3
"""run_suite.py: runs the conformance suite with lit and writes its summary.

    run_suite.py --bin BUILD/bin --out BUILD/conformance [--lit LIT] [--param NAME=PATH...] [-j N] [lit paths or options...]

What `ctest -L conformance` runs. Writes OUT/summary.md (tests per area:
passed, failed, known failures, unexpected passes; the execution tests'
count; the worst error of each standard-library function against its
Vulkan bound) and OUT/results.json (lit's own record). Exits with lit's
status: non-zero when a test fails or a known failure passes.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SUITE = os.path.dirname(HERE)
# lit as Debian's llvm-14-tools installs it, where --lit (CMake's find) names none.
LIT = '/usr/lib/llvm-14/build/utils/lit/lit.py'


def count_device_tests():
    """Test files whose RUN lines run a program on the device (cgvk-run, directly or through a runner)."""
    device, total = 0, 0
    for path in glob.glob(os.path.join(SUITE, '*', '*.cg')):
        total += 1
        with open(path, encoding='utf-8') as f:
            text = f.read()
        runs = re.findall(r'//\s*RUN:(.*)', text)
        # A peer check runs on the device only with --run; otherwise it compiles and validates.
        if any(re.search(r'%exec|%cgvk-run|%render|%(roundtrip|differential) --run', r) for r in runs):
            device += 1
    return device, total


def count_peer_runs():
    """RUN lines of each kind of peer check and the fragment execution tests' files, from the sources."""
    counts = {'differential': 0, 'roundtrip': 0, 'fragment': 0, 'compile-only': 0, 'render files': 0}
    for path in glob.glob(os.path.join(SUITE, '*', '*.cg')):
        with open(path, encoding='utf-8') as f:
            runs = re.findall(r'//\s*RUN:(.*)', f.read())
        counts['render files'] += any('%render' in r for r in runs)
        for r in runs:
            m = re.search(r'%(roundtrip|differential)( --run)?( --fragment)?', r)
            if not m:
                continue
            if not m.group(2):
                counts['compile-only'] += 1
                continue
            counts[m.group(1)] += 1
            counts['fragment'] += bool(m.group(3))
    return counts


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--bin', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--lit', default=LIT)
    ap.add_argument('-j', default='2')
    # NAME=PATH for lit, as CMake passes the tools it found (tests/lit/tool_paths.py).
    ap.add_argument('--param', action='append', default=[])
    ap.add_argument('rest', nargs='*')
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    records = os.path.join(out, 'precision')
    for old in glob.glob(os.path.join(records, '*.json')):
        os.unlink(old)
    results = os.path.join(out, 'results.json')
    paths = [a for a in args.rest if not a.startswith('-')] or [SUITE]
    options = [a for a in args.rest if a.startswith('-')]
    start = time.time()
    cmd = [sys.executable, args.lit, '-s', '-j', args.j, '-o', results,
           '--param', 'bin=' + os.path.abspath(args.bin), '--param', 'out=' + out] + ['--param=' + p for p in args.param] + options + paths
    status = subprocess.call(cmd)
    elapsed = time.time() - start
    write_summary(out, results, records, elapsed)
    print('conformance summary: %s' % os.path.join(out, 'summary.md'))
    return status


def write_summary(out, results, records, elapsed):
    try:
        with open(results, encoding='utf-8') as f:
            tests = json.load(f)['tests']
    except (OSError, ValueError, KeyError):
        tests = []
    areas = {}
    failed = []
    for t in tests:
        name = t['name'].split(' :: ', 1)[-1]
        area = name.split('/', 1)[0]
        a = areas.setdefault(area, {'tests': 0, 'PASS': 0, 'FAIL': 0, 'XFAIL': 0, 'XPASS': 0, 'other': 0})
        a['tests'] += 1
        code = t['code']
        if code in a:
            a[code] += 1
        else:
            a['other'] += 1
        if code in ('FAIL', 'XPASS', 'UNRESOLVED', 'TIMEOUT'):
            failed.append('%s (%s)' % (name, code))
    device, total = count_device_tests()
    peer = count_peer_runs()
    lines = ['# Conformance suite summary', '',
             'Ran %d tests in %.0f s; %d test files, %d of them run programs on the device.' % (
                 len(tests), elapsed, total, device), '',
             'Peers on the device (`peer/`): %d differential runs (glslang reading the source as HLSL) and %d round '
             'trips (cgc\'s GLSL compiled back by glslang), %d of them of fragment programs compared pixel by pixel; '
             '%d more peer checks compile and validate only. Fragment execution: %d test files draw with '
             '`cgvk-run --fragment` and check every pixel against host references (`%%render`).' % (
                 peer['differential'], peer['roundtrip'], peer['fragment'], peer['compile-only'],
                 peer['render files']), '',
             '| area | tests | passed | failed | known failures | unexpected passes | other |',
             '|---|---:|---:|---:|---:|---:|---:|']
    tot = {'tests': 0, 'PASS': 0, 'FAIL': 0, 'XFAIL': 0, 'XPASS': 0, 'other': 0}
    for area in sorted(areas):
        a = areas[area]
        for k in tot:
            tot[k] += a[k]
        lines.append('| %s | %d | %d | %d | %d | %d | %d |' % (area, a['tests'], a['PASS'], a['FAIL'], a['XFAIL'],
                                                            a['XPASS'], a['other']))
    lines.append('| **all** | %d | %d | %d | %d | %d | %d |' % (tot['tests'], tot['PASS'], tot['FAIL'], tot['XFAIL'],
                                                                tot['XPASS'], tot['other']))
    if failed:
        lines += ['', '## Failed', ''] + ['- ' + f for f in sorted(failed)]
    known = {}
    with open(os.path.join(SUITE, 'known-failures.txt'), encoding='utf-8') as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith('#'):
                name, _, reason = line.partition(' ')
                known[name] = reason.strip()
    if known:
        lines += ['', '## Known failures (known-failures.txt: compiler and runtime bugs)', '']
        lines += ['- `%s`: %s%s' % (name, reason, '' if os.path.exists(os.path.join(SUITE, name)) else
                                  ' **(stale: no such test)**') for name, reason in sorted(known.items())]
    recs = []
    for path in sorted(glob.glob(os.path.join(records, '*.json'))):
        with open(path, encoding='utf-8') as f:
            recs.append(json.load(f))
    if recs:
        lines += ['', '## Standard library precision', '',
                  'Worst error of each function over its sweep, against double-precision references; every '
                  'test checks each component against the Vulkan bound of its function. \"of bound\" is the '
                  'largest error as a fraction of what the bound allows there (for exact functions, of half an '
                  'ULP); absolute errors are large where the values are.', '',
                  '| function | test | vertices | within bound | worst of bound | worst error (ULP) | at expected | got | worst absolute error |',
                  '|---|---|---:|---|---:|---:|---:|---:|---:|']
        for r in sorted(recs, key=lambda r: (r['function'], r['test'])):
            lines.append('| %s | %s | %d | %s | %.3g | %.3g | %s | %s | %.3g |' % (
                r['function'], r['test'], r['vertices'], 'yes' if r['passed'] else '**no**',
                r.get('worst_of_bound', 0.0), r['worst_ulp'],
                '%.9g' % r['worst_ulp_at'] if r['worst_ulp_at'] is not None else '-',
                '%.9g' % r['worst_ulp_got'] if r['worst_ulp_got'] is not None else '-', r['worst_abs']))
    with open(os.path.join(out, 'summary.md'), 'w', encoding='utf-8') as f:
        f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    sys.exit(main())
