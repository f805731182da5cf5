#!/usr/bin/env python3
"""Measures how many of the programs inside the Cg Toolkit's CgFX effects compile with cgc.

Usage: scripts/toolkit-effects-coverage.py EXAMPLES_DIR [CGC] [--json FILE] [--out DIR]

EXAMPLES_DIR is the examples folder of a Cg Toolkit checkout (FrozenStormInteractive/Cg-Toolkit);
CGC defaults to build/bin/cgc. Every .cgfx file under it is read with
`CGC -reflect FX.json -I<its folder> FILE.cgfx` (docs/cgc.md, "Effects"); each of its compile
statements (those passes assign and those of program arrays passes index, each once) is then
compiled with `CGC -po program=K -I<its folder> FILE.cgfx -o OUT.spv` and succeeds when cgc
exits 0 and `spirv-val --target-env vulkan1.0` accepts the module ($SPIRV_VAL, default
spirv-val). A program whose profile cgvk has no counterpart for (tessellation, until its
profiles exist) is counted as refused by profile. Where the effect itself does not read, its
programs (counted from the text's `= compile` statements) fail with the effect's first error.

Prints the figure, every failure with its reason, and the failures grouped by cause; --json
writes one object per program. Not part of CI (the Toolkit cannot be committed).
"""
import argparse
import collections
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile


def first_error(text):
    for line in text.splitlines():
        if 'error' in line:
            return line.strip()
    lines = [l for l in text.splitlines() if l.strip()]
    return lines[0].strip() if lines else ''


def cause(reason):
    """The reason without file, line and names, for grouping."""
    r = re.sub(r'^.*?\(\d+\) : ', '', reason)
    r = re.sub(r"'[^']*'", "'…'", r)
    return r[:110]


def run(cmd, cwd=None):
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, timeout=300)
    return p.returncode, p.stdout, p.stderr


def measure(fx, cgc, spirv_val, work, rel):
    folder = str(fx.parent)
    out = os.path.join(work, re.sub(r'[^A-Za-z0-9]+', '_', rel))
    rc, _, err = run([cgc, '-quiet', '-reflect', out + '.json', '-I' + folder, str(fx)])
    if not os.path.exists(out + '.json'):
        text = fx.read_text(errors='replace')
        n = len(re.findall(r'\bcompile\s+\w+', re.sub(r'//[^\n]*', '', text)))
        reason = 'the effect does not read: ' + first_error(err)
        return [dict(file=rel, where=None, entry=None, profile=None, domain=None, ok=False,
                     refused=False, error=reason) for _ in range(n)]
    doc = json.load(open(out + '.json'))
    # Where each compile statement is used: the passes' programs and program arrays.
    used = {}
    for tech in doc['techniques']:
        for n, p in enumerate(tech['passes']):
            where = '%s/%s' % (tech['name'], p['name'] if p['name'] else n)
            for s in p['states']:
                for k in s.get('choices', []) + ([s['program']] if 'program' in s else []):
                    used.setdefault(k, where)
    results = []
    for prog in doc['programs']:
        k = prog['index']
        r = dict(file=rel, where=used.get(k, '(no pass)'), entry=prog['entry'], profile=prog['profile'],
                 domain=prog['domain'], ok=False, refused=False, error='')
        results.append(r)
        if prog['target'] is None:
            r['refused'] = True
            r['error'] = 'refused by profile: ' + prog.get('error', '')
            continue
        spv = out + '.%d.spv' % k
        rc, _, err = run([cgc, '-quiet', '-po', 'program=%d' % k, '-I' + folder, str(fx), '-o', spv])
        if rc != 0:
            r['error'] = first_error(err) or 'cgc exited %d' % rc
            continue
        rc, vout, verr = run([spirv_val, '--target-env', 'vulkan1.0', spv])
        if rc != 0:
            r['error'] = 'spirv-val: ' + first_error(vout + verr)
            continue
        r['ok'] = True
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('examples')
    ap.add_argument('cgc', nargs='?', default='build/bin/cgc')
    ap.add_argument('--json')
    ap.add_argument('--out')
    a = ap.parse_args()
    spirv_val = os.environ.get('SPIRV_VAL', 'spirv-val')
    root = pathlib.Path(a.examples)
    files = sorted(root.rglob('*.cgfx'))
    work = a.out or tempfile.mkdtemp(prefix='cgfx-coverage-')
    os.makedirs(work, exist_ok=True)
    results = []
    for fx in files:
        results += measure(fx, os.path.abspath(a.cgc), spirv_val, work, str(fx.relative_to(root)))
    ok = sum(r['ok'] for r in results)
    refused = sum(r['refused'] for r in results)
    print('%d effects, %d compile statements: %d compile to valid SPIR-V, %d refused by profile, %d fail'
          % (len(files), len(results), ok, refused, len(results) - ok - refused))
    distinct = collections.defaultdict(list)
    for r in results:
        distinct[(r['file'], r['entry'], r['domain'])].append(r['ok'])
    print('  %d distinct programs (file, entry, domain): %d compile' % (len(distinct),
                                                                   sum(all(v) for v in distinct.values())))
    by_domain = collections.Counter((r.get('domain') or '?', r['ok']) for r in results)
    for d in sorted({k[0] for k in by_domain}):
        print('  %-24s %d of %d' % (d, by_domain[(d, True)], by_domain[(d, True)] + by_domain[(d, False)]))
    print('\nfailures:')
    for r in results:
        if not r['ok']:
            print('  %s [%s] %s (%s): %s' % (r['file'], r['where'], r['entry'], r['profile'], r['error']))
    print('\nby cause:')
    for c, n in collections.Counter(cause(r['error']) for r in results if not r['ok']).most_common():
        print('  %4d  %s' % (n, c))
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(results, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
