#!/usr/bin/env python3
"""Writes the component-wise half of the standard-library precision suite:
tests/conformance/stdlib/prec_<function>.cg, one test per function of
grammar/stdlib.def that works component by component. Each runs the float4
overload over a sweep of inputs (zero, negatives, large, small, edges), and
the scalar overload on the first component, and compares both with cgref's
double-precision reference within the Vulkan precision bound of the function
(Vulkan spec, "Precision and Operation of SPIR-V Instructions"). The vector
functions (dot, length, cross, mul, ...) have hand-written tests beside these.

Run it again after changing the table; the files are committed.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'stdlib')

PI = 3.14159265
GENERAL = [0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 0.1, -0.1, 2.0, -2.0, 3.7, -3.7, 10.25, -10.25, 100.5, -100.5,
           1e-3, -1e-3, 1e3, -1e3, 123456.7, -123456.7, 1e20, -1e20, 1e-20, -1e-20, 16777215.0, -16777215.0,
           0.999999, -0.999999, 1.000001, 7.0]
POSITIVE = [1e-30, 1e-10, 1e-3, 0.01, 0.1, 0.25, 0.5, 0.75, 0.999, 1.0, 1.001, 1.5, 2.0, 2.5, 3.0, 10.0, 17.3,
            100.0, 1000.0, 12345.6, 1e6, 1e10, 1e20, 1e30, 3e38, 0.6931, 1.4142, 7.389, 64.0, 0.0625, 1e-5, 4.0]
ANGLES = [0.0, -0.0, 0.1, -0.1, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5, 1.5707963, -1.5707963, 2.0, -2.0, 2.5, -2.5,
          3.0, -3.0, 3.14159, -3.14159, 0.785398, -0.785398, 1e-4, -1e-4, 0.3, -0.3, 2.9, -2.9, 1.2, -1.2, 0.7, -0.7]
UNIT = [0.0, -0.0, 0.1, -0.1, 0.25, -0.25, 0.5, -0.5, 0.7, -0.7, 0.9, -0.9, 0.99, -0.99, 1.0, -1.0, 1e-4, -1e-4,
        0.3, -0.3, 0.6, -0.6, 0.8, -0.8, 0.95, -0.95, 0.999, -0.999, 0.05, -0.05, 0.4, -0.4]
EXP_RANGE = [0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, -2.0, 5.0, -5.0, 10.0, -10.0, 20.0, -20.0, 30.0, -30.0, 0.1,
             -0.1, 1e-3, -1e-3, 3.3, -3.3, 7.7, -7.7, 15.0, -15.0, 40.0, -40.0, 60.0, -60.0, 80.0, -80.0]
HYP = [0.0, -0.0, 0.1, -0.1, 0.5, -0.5, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0, 5.0, -5.0, 8.0, -8.0, 1e-3, -1e-3,
       0.25, -0.25, 1.5, -1.5, 4.0, -4.0, 6.0, -6.0, 9.0, -9.0, 0.75, -0.75, 2.5, -2.5]
ROUNDING = [0.0, -0.0, 0.4, -0.4, 0.6, -0.6, 1.2, -1.2, 1.7, -1.7, 2.3, -2.3, 99.9, -99.9, 1e7 + 0.0, -1e7,
            2097151.25, -2097151.75, 1e20, -1e20, 0.001, -0.001, 0.999, -0.999, 3.0, -3.0, 4.25, -4.25, 12345.67,
            -12345.67, 0.75, -0.75]
SECOND = [1.0, 2.0, -1.0, -2.0, 0.5, 3.0, -0.75, 10.0, 0.3, -3.0, 7.0, 0.1, 4.0, -5.5, 2.5, -0.25, 1.5, 6.0,
          -7.0, 0.2, 100.0, -100.0, 9.0, 0.9, -1.5, 12.0, 5.0, -9.0, 0.125, 33.0, -0.6, 8.0]
FMOD_X = [5.3, -5.3, 7.9, -7.9, 0.7, -0.7, 10.6, -10.6, 1.1, -1.1, 100.3, -100.3, 3.2, -3.2, 0.0, -0.0, 9.1,
          -9.1, 2.6, -2.6, 51.7, -51.7, 6.6, -6.6, 0.33, -0.33, 13.7, -13.7, 4.4, -4.4, 22.2, -22.2]
FMOD_Y = [2.0, 2.0, -3.0, -3.0, 0.25, 0.25, 4.0, -4.0, 0.4, 0.4, 7.0, 7.0, 1.5, -1.5, 3.0, 3.0, 2.5, 2.5, 0.8,
          -0.8, 10.0, 10.0, 4.0, 4.0, 0.1, 0.1, 5.0, -5.0, 3.0, 3.0, 6.0, -6.0]

# function: (arguments, sweeps per argument, tolerance, note)
# Tolerances are run_exec.py's: `exact`, `ulp=`, `abs=`, `rel=`, alternatives joined by `;`.
LOG_BOUND = 'abs=2**-21 if 0.5 <= x <= 2 else 0; ulp=3'
TABLE = {
    'abs': (1, [GENERAL], 'exact', 'correctly rounded'),
    'ceil': (1, [ROUNDING], 'exact', 'exact'),
    'floor': (1, [ROUNDING], 'exact', 'exact'),
    'trunc': (1, [ROUNDING], 'exact', 'exact'),
    'round': (1, [ROUNDING], 'exact', 'exact (the sweep has no halves: their direction is the implementation'"'"'s)'),
    'frac': (1, [ROUNDING], 'ulp=1; abs=ulp(x)', 'inherited from x - floor(x)'),
    'sign': (1, [GENERAL], 'exact', 'exact'),
    'saturate': (1, [GENERAL], 'exact', 'exact'),
    'sqrt': (1, [POSITIVE + [0.0]], 'ulp=5', 'inherited from 1 / inversesqrt: 2 + 2.5 ULP'),
    'rsqrt': (1, [POSITIVE], 'ulp=2', '2 ULP'),
    'exp': (1, [EXP_RANGE], 'ulp=3 + 2 * abs(x)', '3 + 2|x| ULP'),
    'exp2': (1, [EXP_RANGE + [100.0, -100.0, 127.0, -126.0]], 'ulp=3 + 2 * abs(x)', '3 + 2|x| ULP'),
    'log': (1, [POSITIVE], LOG_BOUND, '3 ULP outside [0.5, 2], absolute 2^-21 inside'),
    'log2': (1, [POSITIVE], LOG_BOUND, '3 ULP outside [0.5, 2], absolute 2^-21 inside'),
    'log10': (1, [POSITIVE], 'abs=2**-21 if 0.5 <= x <= 2 else 0; ulp=5',
              'inherited from log2(x) * log10(2): the log2 bound plus a rounded multiply'),
    'sin': (1, [ANGLES], 'abs=2**-11', 'absolute 2^-11 on [-pi, pi]'),
    'cos': (1, [ANGLES], 'abs=2**-11', 'absolute 2^-11 on [-pi, pi]'),
    'tan': (1, [[a for a in ANGLES if abs(abs(a) - 1.5707963) > 0.1]],
            'abs=2**-11 * (1 + abs(math.tan(x))) / abs(math.cos(x)) + 3 * ulp(e)',
            'inherited from sin / cos'),
    'asin': (1, [UNIT], 'ulp=4096; abs=2**-20', 'inherited from atan2: 4096 ULP'),
    'acos': (1, [UNIT], 'ulp=4096; abs=2**-20', 'inherited from atan2: 4096 ULP'),
    'atan': (1, [GENERAL], 'ulp=4096', '4096 ULP'),
    'sinh': (1, [HYP], 'abs=(6 + 4 * abs(x)) * ulp(math.exp(abs(x)))', 'inherited from (exp(x) - exp(-x)) / 2'),
    'cosh': (1, [HYP], 'abs=(6 + 4 * abs(x)) * ulp(math.exp(abs(x)))', 'inherited from (exp(x) + exp(-x)) / 2'),
    'tanh': (1, [HYP], 'abs=(8 + 4 * abs(x)) * 2**-23', 'inherited from sinh / cosh'),
    'degrees': (1, [GENERAL], 'ulp=2', 'inherited from a multiply by a rounded constant'),
    'radians': (1, [GENERAL], 'ulp=2', 'inherited from a multiply by a rounded constant'),
    'atan2': (2, [GENERAL, SECOND], 'ulp=4096; abs=2**-22', '4096 ULP'),
    'pow': (2, [POSITIVE, [0.5, 2.0, 3.0, -1.0, 1.5, -0.5, 0.25, 1.0, 4.0, -2.0, 0.1, 2.5, 0.0, 1.0, 0.5, -1.5, 2.0,
                           0.3, 1.2, 0.8, 0.05, -0.05, 0.01, 0.02, 1.0, 0.7, 3.0, 1.0, -0.25, 0.5, 2.0, 1.0]],
            'rel=(3 + 2 * abs(y * math.log2(x))) * 2**-23 + abs(y) * math.log(2) * (2**-21 if 0.5 <= x <= 2 else '
            '3 * ulp(math.log2(x)))',
            'inherited from exp2(y * log2(x))'),
    'fmod': (2, [FMOD_X, FMOD_Y], 'abs=3 * ulp(x) + 2 * ulp(y)', 'inherited from x - y * trunc(x / y), sign of x'),
    'ldexp': (2, [[1.0, -1.0, 0.75, 3.0, 1.5, -0.5, 0.0, 1.25, 7.0, -7.0, 0.1, 100.0, 1e-3, 0.6, -2.5, 1.0,
                   1.0, 1.0, 2.0, 3.0, 0.5, -0.5, 9.0, 0.2, 5.0, -5.0, 1.75, 0.3, 4.0, -4.0, 1.0, 0.9],
                  [0.0, 1.0, 2.0, -1.0, 10.0, -3.0, 5.0, 20.0, -20.0, 4.0, 3.0, -6.0, 7.0, 100.0, 0.0, -100.0,
                   126.0, -126.0, 1.0, 2.0, 3.0, 4.0, -5.0, 8.0, 9.0, -9.0, 12.0, -12.0, 30.0, -30.0, 64.0, -64.0]],
              'exact', 'correctly rounded'),
    'max': (2, [GENERAL, SECOND], 'exact', 'exact'),
    'min': (2, [GENERAL, SECOND], 'exact', 'exact'),
    'step': (2, [SECOND, GENERAL], 'exact', 'exact: x >= a ? 1 : 0'),
    'clamp': (3, [GENERAL, [-1.0] * 16 + [0.0] * 16, [1.0] * 16 + [10.0] * 16], 'exact', 'exact'),
    'lerp': (3, [GENERAL, SECOND, [0.0, 1.0, 0.5, 0.25, 0.75, 0.1, 0.9, 2.0, -1.0, 0.3] * 3 + [0.6, 0.4]],
             'abs=4 * (ulp(a) + ulp(b)) * (1 + abs(w))', 'inherited from a + w * (b - a)'),
    'smoothstep': (3, [[0.0] * 16 + [-1.0] * 16, [1.0] * 16 + [3.0] * 16,
                       [-0.5, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.5, 0.05, 0.95, 0.33] * 2],
                   'abs=2**-20', 'inherited from the cubic Hermite t * t * (3 - 2 * t)'),
}
# The peer cannot compile these as HLSL: say why in the test.
NO_DIFFERENTIAL = {
    'ldexp': "glslang 12's HLSL ldexp with a float exponent emits Ldexp with a float Exp operand, "
             "which spirv-val rejects (a peer bug)",
}
NAMES = {1: ['x'], 2: ['x', 'y'], 3: ['a', 'b', 'w']}
CG_ARGS = {'lerp': ['a', 'b', 'w'], 'smoothstep': ['a', 'b', 'w'], 'clamp': ['x', 'a', 'b'], 'step': ['x', 'y']}


def write(fn, arity, sweeps, tol, note):
    names = NAMES[arity] if fn not in ('clamp',) else ['x', 'a', 'b']
    n = max(len(s) for s in sweeps)
    n = (n + 3) // 4 * 4
    cols = []
    for s in sweeps:
        s = list(s) + [s[i % len(s)] for i in range(n - len(s))]
        cols.append([s[i:i + 4] for i in range(0, n, 4)])
    inputs = {name: col for name, col in zip(names, cols)}
    sems = ['TEXCOORD%d' % i for i in range(arity)]
    params = ', '.join('float4 %s : %s' % (nm, sem) for nm, sem in zip(names, sems))
    call_v = '%s(%s)' % (fn, ', '.join(names))
    call_s = '%s(%s)' % (fn, ', '.join(nm + '.x' for nm in names))
    # tolerance expressions see per-vertex vectors; per component they need scalars
    tol_v = tol
    tol_s = tol
    for nm in names:
        tol_v = tol_v.replace(nm, nm)
    lines = ['// Precision of %s over a sweep (Vulkan bound: %s). Generated by tools/gen_stdlib.py.' % (fn, note),
             '// The float4 overload runs on every input; the scalar overload on the first component.',
             '// RUN: %exec %s',
             '// RUN: %roundtrip %s',
             '// PRECISION: ' + fn]
    if fn in NO_DIFFERENTIAL:
        lines.insert(4, '// (No glslang differential: %s.)' % NO_DIFFERENTIAL[fn])
    else:
        lines.insert(4, '// RUN: %differential %s')
    job = json.dumps({'inputs': inputs}, separators=(',', ':'))
    # split the job over several comment lines of reasonable length
    while job:
        cut = 110
        if len(job) > cut:
            k = job.rfind(',', 0, cut) + 1
            if k <= 0:
                k = cut
        else:
            k = len(job)
        lines.append('// JOB: ' + job[:k])
        job = job[k:]
    # Per-component reference and tolerance: run_exec evaluates per vertex, so the
    # tolerance's names are the vertex's vectors; `comp` picks the component.
    lines.append('// EXPECT-PY: rv = %s' % call_v + ' ~ ' + component_tol(tol, names))
    lines.append('// EXPECT-PY: rs = %s' % call_s + ' ~ ' + scalar_tol(tol, names))
    lines.append('void main(%s,' % params)
    lines.append('          out float4 rv : TEXCOORD0, out float rs : TEXCOORD1)')
    lines.append('{')
    lines.append('  rv = %s;' % call_v)
    lines.append('  rs = %s;' % call_s)
    lines.append('}')
    with open(os.path.join(OUT, 'prec_%s.cg' % fn), 'w') as f:
        f.write('\n'.join(lines) + '\n')


def component_tol(tol, names):
    # run_exec binds `k`, the component index, so `x` in a bound means x[k].
    return ' ; '.join(tol_part.strip() for tol_part in tol.split(';')).replace('__', '') if False else \
        _subst(tol, names, '[k]')


def scalar_tol(tol, names):
    return _subst(tol, names, '[0]')


def _subst(tol, names, index):
    import re
    out = tol
    for nm in names:
        out = re.sub(r'(?<![\w.])%s(?![\w(])' % nm, nm + index, out)
    return out


if __name__ == '__main__':
    os.makedirs(OUT, exist_ok=True)
    for fn, (arity, sweeps, tol, note) in TABLE.items():
        write(fn, arity, sweeps, tol, note)
    print('wrote %d tests' % len(TABLE))
