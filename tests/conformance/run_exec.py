#!/usr/bin/env python3
"""run_exec.py: runs one execution test of the conformance suite on the device.

    run_exec.py --cgvk-run PATH TEST.cg [cgvk-run options: -entry NAME -DX=1 ...]

Reads the directives in TEST.cg's comments, writes the job, runs cgvk-run,
and compares every output the program has with its expectation:

    // JOB: {"uniforms": {...}, "inputs": {...}}     (several JOB: lines concatenate)
    // EXPECT: NAME = VALUE [~ TOLERANCE]            a literal (one vertex, or one per vertex)
    // EXPECT-PY: NAME = EXPR [~ TOLERANCE]          evaluated per vertex by cgref (double)
    // EXPECT-IGNORE: NAME                           an output whose value is not checked
    // PRECISION: FUNCTION                           record the worst error under FUNCTION

NAME is an output's parameter path (oColor, return.pos) or its semantic
(COLOR0, POSITION). VALUE and EXPR are Python expressions over cgref's
library (nan, inf, sqrt, dot, mul, lerp, ...); EXPR also sees the job's
inputs (by the key the job gives them) and uniforms, float32-rounded, and
`vid`, the vertex index. TOLERANCE is one or more criteria separated by
`;`, a component passing if any holds; each is an expression that may use
the vertex's names, `e`, the expected component, and `k`, its index:
    exact       equal to the expected value rounded to float32 (the default)
    abs=X       |got - e| <= X
    rel=X       |got - e| <= X * |e|
    ulp=X       |got - e| <= X float32 ULPs of e
NaN expected matches only NaN; an infinity only the same infinity. Integer
and bool outputs compare exactly.
Exit status: 0 pass, 1 mismatch or failure of cgvk-run.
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
from runner_args import tool_and_test  # noqa: E402

DIRECTIVE = re.compile(r'^\s*//\s*(JOB|EXPECT|EXPECT-PY|EXPECT-IGNORE|PRECISION):\s?(.*)$')


class TestError(Exception):
    pass


def directives(path, pattern):
    """(line number, directive, text) of each comment line of the test that `pattern` matches."""
    with open(path, encoding='utf-8') as f:
        for lineno, line in enumerate(f, 1):
            m = pattern.match(line)
            if m:
                yield lineno, m.group(1), m.group(2).rstrip()


def parse(path, need_expect=True):
    """The test's job, expectations, ignored outputs and precision name; peer tests,
    which compare two modules, have no expectations (need_expect=False)."""
    job_text, expects, ignores, precision = [], [], [], None
    for lineno, key, body in directives(path, DIRECTIVE):
        if key == 'JOB':
            job_text.append(body)
        elif key == 'EXPECT-IGNORE':
            ignores.append(body.strip())
        elif key == 'PRECISION':
            precision = body.strip()
        else:
            name, sep, rest = body.partition('=')
            if not sep:
                raise TestError('line %d: %s needs NAME = VALUE' % (lineno, key))
            expr, tol = rest, None
            if ' ~ ' in rest:
                expr, tol = rest.rsplit(' ~ ', 1)
            expects.append({'kind': key, 'name': name.strip(), 'expr': expr.strip(), 'tol': tol, 'line': lineno})
    job = {}
    if job_text:
        try:
            job = json.loads(' '.join(job_text))
        except json.JSONDecodeError as e:
            raise TestError('the JOB is not valid JSON: %s' % e)
    if need_expect and not expects:
        raise TestError('no EXPECT lines: an execution test must check its outputs')
    return job, expects, ignores, precision


def depth(v):
    d = 0
    while isinstance(v, (list, tuple)):
        if not v:
            return d + 1
        v, d = v[0], d + 1
    return d


def flatten(v):
    if isinstance(v, (list, tuple)):
        out = []
        for c in v:
            out.extend(flatten(c))
        return out
    return [v]


def number(x):
    if isinstance(x, str):
        return {'nan': math.nan, 'inf': math.inf, '-inf': -math.inf}[x]
    if isinstance(x, float):
        # cgvk-run prints the shortest decimal that reads back as the float32.
        return cgref.f32(x)
    return x


def vertex_namespace(job, vid):
    ns = cgref.namespace()
    for name, value in job.get('uniforms', {}).items():
        ns[name] = cgref.wrap(value)
    for name, values in job.get('inputs', {}).items():
        ns[name] = cgref.wrap(values[vid])
    ns['vid'] = vid
    return ns


def evaluate(expr, ns, where):
    try:
        return eval(expr, ns)  # noqa: S307 - the tests are our own source
    except Exception as e:  # noqa: BLE001
        raise TestError('%s: cannot evaluate %r: %s: %s' % (where, expr, type(e).__name__, e))


def tolerance_ok(tol, got, e, k, ns, where):
    """Whether got passes; and the largest error the tolerance allows (0 for exact)."""
    if tol is None or tol.strip() == '' or tol.strip() == 'exact':
        return got == cgref.f32(e), 0.0
    ok, allowed = False, 0.0
    for crit in tol.split(';'):
        crit = crit.strip()
        if crit == 'exact':
            ok = ok or got == cgref.f32(e)
            continue
        kind, sep, x = crit.partition('=')
        if not sep or kind not in ('abs', 'rel', 'ulp'):
            raise TestError('%s: bad tolerance %r (exact, abs=X, rel=X, ulp=X)' % (where, crit))
        local = dict(ns)
        local['e'] = e
        local['k'] = k
        bound = evaluate(x, local, where)
        if kind == 'rel':
            bound = bound * abs(e)
        elif kind == 'ulp':
            bound = bound * cgref.ulp(e)
        allowed = max(allowed, bound)
        ok = ok or abs(got - e) <= bound
    return ok, allowed


def compare(exp_item, out, job, nverts, stats):
    name = exp_item['name']
    where = 'line %d (%s)' % (exp_item['line'], name)
    comps_per_vertex = len(flatten(out['values'][0])) if out['values'] else 0
    one_depth = depth(out['values'][0]) if out['values'] else 0
    integers = out['type'].startswith(('int', 'bool', 'uint', 'unsigned'))
    failures = []
    literal = None
    if exp_item['kind'] == 'EXPECT':
        literal = evaluate(exp_item['expr'], cgref.namespace(), where)
        d = depth(literal)
        if d == one_depth:
            literal = [literal] * nverts
        elif d != one_depth + 1:
            raise TestError('%s: the value has the shape of neither one vertex of %s nor a list of them'
                            % (where, out['type']))
        if len(literal) != nverts:
            raise TestError('%s: %d vertices expected, the program ran %d' % (where, len(literal), nverts))
    for vid in range(nverts):
        ns = vertex_namespace(job, vid)
        want = literal[vid] if literal is not None else evaluate(exp_item['expr'], ns, where + ' vertex %d' % vid)
        want = flatten(want)
        got = [number(x) for x in flatten(out['values'][vid])]
        if len(want) != comps_per_vertex:
            raise TestError('%s: %d components expected, the output %s has %d'
                            % (where, len(want), out['type'], comps_per_vertex))
        for k, (g, e) in enumerate(zip(got, want)):
            e = float(e)
            if integers:
                ok = g == e
            elif math.isnan(e):
                ok = isinstance(g, float) and math.isnan(g)
            elif math.isinf(e):
                ok = g == e
            elif isinstance(g, float) and (math.isnan(g) or math.isinf(g)):
                ok = False
            else:
                ok, allowed = tolerance_ok(exp_item['tol'], g, e, k, ns, where)
                err = abs(g - e)
                u = err / cgref.ulp(e)
                # the error as a fraction of what the bound allows (exact: of half an ULP)
                ratio = err / (allowed if allowed > 0 else cgref.ulp(e) / 2)
                if ratio > stats['ratio'][0]:
                    stats['ratio'] = (ratio, vid, k, e, g)
                if err > stats['abs'][0]:
                    stats['abs'] = (err, vid, k, e, g)
                if u > stats['ulp'][0]:
                    stats['ulp'] = (u, vid, k, e, g)
            if not ok:
                failures.append((vid, k, e, g))
    return failures


def find_output(outputs, name):
    for o in outputs:
        if o['name'] == name:
            return o
    for o in outputs:
        if o['semantic'].upper() == name.upper():
            return o
    return None


def main(argv):
    args = tool_and_test(argv, '--cgvk-run', 'CGVK_RUN', 'run_exec.py --cgvk-run PATH TEST.cg [cgvk-run options]')
    if not args:
        return 2
    cgvk_run, test, extra = args
    try:
        job, expects, ignores, precision = parse(test)
    except TestError as e:
        sys.stderr.write('%s: %s\n' % (test, e))
        return 1
    with tempfile.NamedTemporaryFile('w', suffix='.json', delete=False) as jf:
        json.dump(job, jf)
        job_path = jf.name
    try:
        proc = subprocess.run([cgvk_run, test, '--job', job_path] + extra, capture_output=True, text=True)
    finally:
        os.unlink(job_path)
    sys.stderr.write(proc.stderr)
    if proc.returncode != 0:
        sys.stderr.write('%s: cgvk-run exited with %d\n' % (test, proc.returncode))
        return 1
    try:
        result = json.loads(proc.stdout)
    except json.JSONDecodeError as e:
        sys.stderr.write('%s: cgvk-run printed no JSON: %s\n%s' % (test, e, proc.stdout))
        return 1
    outputs = result['outputs']
    nverts = len(outputs[0]['values']) if outputs else 0
    status = 0
    checked = set()
    stats = {key: (0.0, None, None, None, None) for key in ('abs', 'ulp', 'ratio')}
    try:
        for item in expects:
            out = find_output(outputs, item['name'])
            if out is None:
                sys.stderr.write('%s:%d: no output named %r (outputs: %s)\n' % (
                    test, item['line'], item['name'], ', '.join('%s:%s' % (o['name'], o['semantic']) for o in outputs)))
                status = 1
                continue
            checked.add(out['name'])
            fails = compare(item, out, job, nverts, stats)
            if fails:
                status = 1
                sys.stderr.write('%s:%d: %s: %d component(s) differ\n' % (test, item['line'], item['name'], len(fails)))
                for vid, k, e, g in fails[:20]:
                    extra_info = ''
                    if isinstance(g, (int, float)) and math.isfinite(g) and math.isfinite(e):
                        extra_info = '  (error %.3g, %.3g ulp)' % (abs(g - e), abs(g - e) / cgref.ulp(e))
                    sys.stderr.write('  vertex %d component %d: expected %r, got %r%s\n' % (vid, k, e, g, extra_info))
        for name in ignores:
            out = find_output(outputs, name)
            if out is None:
                sys.stderr.write('%s: EXPECT-IGNORE names no output %r\n' % (test, name))
                status = 1
            else:
                checked.add(out['name'])
        for o in outputs:
            if o['name'] not in checked:
                sys.stderr.write('%s: output %s (%s) has no EXPECT\n' % (test, o['name'], o['semantic']))
                status = 1
    except TestError as e:
        sys.stderr.write('%s: %s\n' % (test, e))
        return 1
    if precision:
        record = {'function': precision, 'test': os.path.basename(test), 'passed': status == 0,
                  'worst_abs': stats['abs'][0], 'worst_ulp': stats['ulp'][0],
                  'worst_ulp_at': stats['ulp'][3], 'worst_ulp_got': stats['ulp'][4],
                  'worst_of_bound': stats['ratio'][0], 'vertices': nverts}
        sys.stdout.write('PRECISION %s\n' % json.dumps(record))
        folder = os.environ.get('CGVK_CONF_RECORDS')
        if folder:
            os.makedirs(folder, exist_ok=True)
            with open(os.path.join(folder, os.path.basename(test) + '.json'), 'w') as f:
                json.dump(record, f)
    if status == 0:
        sys.stdout.write('%s: %d output(s) over %d vertices match\n' % (test, len(outputs), nverts))
    return status


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
