"""cgref: the host-side reference evaluator of the conformance suite.

Double-precision Python versions of Cg's values and standard library, written
from the Cg 3.1 specification (and ../shared/docs/cg-facts.md), never from
cgvk's code or output. `// EXPECT-PY:` expressions in a test are evaluated in
the namespace `namespace()` returns, with the job's inputs and uniforms bound
by name (rounded to float32 first, as the device sees them).

Values:
  V      a vector (a list of floats) with component-wise arithmetic, scalar
         smear, and swizzles (v.xyz, v.wzyx, v.rgba)
  M      a matrix: a list of row vectors (Cg matrices are row-major: m[i] is
         row i); mul(M, v), mul(v, M), mul(A, B) follow Cg
Helpers:
  f32(x)   x rounded to the nearest float32 (component-wise)
  ulp(x)   the float32 ULP at x: the gap between the two float32s around |x|
"""
import math
import struct

# ---------------------------------------------------------------- float32


def _f32(x):
    x = float(x)
    if math.isnan(x) or math.isinf(x):
        return x
    try:
        return struct.unpack('f', struct.pack('f', x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def f32(x):
    if isinstance(x, (list, tuple)):
        return _rewrap(x, [f32(c) for c in x])
    return _f32(x)


def ulp(x):
    """The float32 ULP at x (for |x| below the smallest normal, the denormal step)."""
    x = abs(float(x))
    if math.isinf(x) or math.isnan(x):
        return math.inf
    if x < 2.0 ** -126:
        return 2.0 ** -149
    e = math.frexp(x)[1]  # x = m * 2**e, 0.5 <= m < 1
    return 2.0 ** (e - 24)


# ---------------------------------------------------------------- vectors

_SWZ = {'x': 0, 'y': 1, 'z': 2, 'w': 3, 'r': 0, 'g': 1, 'b': 2, 'a': 3}


class V(list):
    """A Cg vector: component-wise arithmetic, scalar smear, swizzles."""

    def __getattr__(self, name):
        if name and all(c in _SWZ for c in name):
            idx = [_SWZ[c] for c in name]
            if len(idx) == 1:
                return self[idx[0]]
            return V(self[i] for i in idx)
        raise AttributeError(name)

    def _zip(self, other, op):
        if isinstance(other, (list, tuple)):
            if len(other) != len(self):
                raise ValueError('vector sizes differ: %d and %d' % (len(self), len(other)))
            return V(op(a, b) for a, b in zip(self, other))
        return V(op(a, other) for a in self)

    def _rzip(self, other, op):
        return V(op(other, a) for a in self)

    __add__ = lambda s, o: s._zip(o, lambda a, b: a + b)
    __radd__ = lambda s, o: s._rzip(o, lambda a, b: a + b)
    __sub__ = lambda s, o: s._zip(o, lambda a, b: a - b)
    __rsub__ = lambda s, o: s._rzip(o, lambda a, b: a - b)
    __mul__ = lambda s, o: s._zip(o, lambda a, b: a * b)
    __rmul__ = lambda s, o: s._rzip(o, lambda a, b: a * b)
    __truediv__ = lambda s, o: s._zip(o, _div)
    __rtruediv__ = lambda s, o: s._rzip(o, _div)
    __neg__ = lambda s: V(-a for a in s)
    __pos__ = lambda s: V(s)
    __abs__ = lambda s: V(abs(a) for a in s)


def _div(a, b):
    """IEEE division: x/0 is +-inf, 0/0 is NaN (Python raises instead)."""
    try:
        return a / b
    except ZeroDivisionError:
        if a == 0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)


class M(list):
    """A Cg matrix as a list of rows (each a V)."""

    def __init__(self, rows):
        super().__init__(V(r) for r in rows)

    @property
    def rows(self):
        return len(self)

    @property
    def cols(self):
        return len(self[0])

    def _map(self, other, op):
        if isinstance(other, M):
            return M([op(a, b) for a, b in zip(self, other)])
        return M([op(a, other) for a in self])

    __add__ = lambda s, o: s._map(o, lambda a, b: a + b)
    __radd__ = __add__
    __sub__ = lambda s, o: s._map(o, lambda a, b: a - b)
    __mul__ = lambda s, o: s._map(o, lambda a, b: a * b)
    __rmul__ = __mul__
    __neg__ = lambda s: M([-r for r in s])


def _rewrap(like, values):
    if isinstance(like, M):
        return M(values)
    if isinstance(like, V) or isinstance(like, (list, tuple)):
        return V(values)
    return values


def _cw(f, *args):
    """Applies scalar f component-wise with Cg's scalar smear."""
    shape = None
    for a in args:
        if isinstance(a, M):
            return M([_cw(f, *[x[i] if isinstance(x, M) else x for x in args]) for i in range(len(a))])
        if isinstance(a, (list, tuple)):
            shape = len(a)
    if shape is None:
        return f(*args)
    return V(f(*[a[i] if isinstance(a, (list, tuple)) else a for a in args]) for i in range(shape))


def vec(*parts):
    """A constructor: float4(v.xyz, 1) is vec(v.xyz, 1)."""
    out = V()
    for p in parts:
        if isinstance(p, M):
            for r in p:
                out.extend(r)
        elif isinstance(p, (list, tuple)):
            out.extend(p)
        else:
            out.append(float(p))
    return out


# ---------------------------------------------------------------- the Cg standard library

def _sign(x):
    if math.isnan(x):
        return x
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


def _fmod(x, y):
    # Cg fmod: x - y * trunc(x / y), the sign of x (C's fmod), not GLSL's mod.
    if y == 0 or math.isinf(x) or math.isnan(x) or math.isnan(y):
        return math.nan
    return math.fmod(x, y)


def _frac(x):
    return x - math.floor(x)


def _round(x):
    # Nearest integer; halves are not used by the suite's inputs (GLSL leaves
    # their direction to the implementation).
    return float(math.floor(x + 0.5))


def _smoothstep(a, b, x):
    t = min(max((x - a) / (b - a), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


def _log(f):
    def g(x):
        if x == 0:
            return -math.inf
        if x < 0 or math.isnan(x):
            return math.nan
        if math.isinf(x):
            return math.inf
        return f(x)
    return g


def _sqrt(x):
    if x < 0 or math.isnan(x):
        return math.nan
    return math.sqrt(x)


def _exp(x):
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def _exp2(x):
    try:
        return 2.0 ** x
    except OverflowError:
        return math.inf


def _pow(x, y):
    try:
        return math.pow(x, y)
    except (ValueError, ZeroDivisionError):
        return math.nan
    except OverflowError:
        return math.inf


def _rsqrt(x):
    if x == 0:
        return math.inf
    return 1.0 / _sqrt(x)


def _sinh(x):
    try:
        return math.sinh(x)
    except OverflowError:
        return math.copysign(math.inf, x)


def _cosh(x):
    try:
        return math.cosh(x)
    except OverflowError:
        return math.inf


def _ldexp(x, e):
    try:
        return math.ldexp(x, int(e))
    except OverflowError:
        return math.copysign(math.inf, x)


def dot(a, b):
    if not isinstance(a, (list, tuple)):
        return a * b
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return V([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def length(v):
    return math.sqrt(dot(v, v))


def distance(a, b):
    return length(_cw(lambda x, y: x - y, a, b))


def normalize(v):
    n = length(v)
    return _cw(lambda x: x / n, v)


def reflect(i, n):
    d = dot(n, i)
    return _cw(lambda a, b: a - 2.0 * d * b, i, n)


def refract(i, n, eta):
    d = dot(n, i)
    k = 1.0 - eta * eta * (1.0 - d * d)
    if k < 0:
        return _cw(lambda a: 0.0, i)
    return _cw(lambda a, b: eta * a - (eta * d + math.sqrt(k)) * b, i, n)


def faceforward(n, i, ng):
    return n if dot(ng, i) < 0 else _cw(lambda a: -a, n)


def lerp(a, b, w):
    return _cw(lambda x, y, t: x + t * (y - x), a, b, w)


def lit(ndotl, ndoth, m):
    spec = _pow(ndoth, m) if (ndotl > 0 and ndoth > 0) else 0.0
    return V([1.0, max(ndotl, 0.0), spec, 1.0])


def mul(a, b):
    """Cg mul: M*v (v a column), v*M (v a row), M*M."""
    if isinstance(a, M) and isinstance(b, M):
        return M([[sum(a[i][k] * b[k][j] for k in range(b.rows)) for j in range(b.cols)] for i in range(a.rows)])
    if isinstance(a, M):
        return V(dot(row, b) for row in a)
    if isinstance(b, M):
        return V(sum(a[k] * b[k][j] for k in range(b.rows)) for j in range(b.cols))
    return dot(a, b)


def transpose(m):
    return M([[m[i][j] for i in range(m.rows)] for j in range(m.cols)])


def determinant(m):
    n = m.rows
    if n == 1:
        return m[0][0]
    if n == 2:
        return m[0][0] * m[1][1] - m[0][1] * m[1][0]
    return sum(((-1) ** j) * m[0][j] * determinant(M([r[:j] + r[j + 1:] for r in m[1:]])) for j in range(n))


def modf(x):
    """(fractional part, integer part), both with the sign of x."""
    return _cw(lambda a: math.modf(a)[0], x), _cw(lambda a: math.modf(a)[1], x)


def frexp(x):
    """(mantissa in [0.5, 1), exponent)."""
    return _cw(lambda a: math.frexp(a)[0], x), _cw(lambda a: float(math.frexp(a)[1]), x)


def all_(x):
    return all(c != 0 for c in x) if isinstance(x, (list, tuple)) else x != 0


def any_(x):
    return any(c != 0 for c in x) if isinstance(x, (list, tuple)) else x != 0


def select(c, a, b):
    """Cg's component-wise ?: ."""
    return _cw(lambda k, x, y: x if k else y, c, a, b)


def _unary(f):
    return lambda x: _cw(f, x)


def _binary(f):
    return lambda x, y: _cw(f, x, y)


LIBRARY = {
    'V': V, 'M': M, 'vec': vec, 'f32': f32, 'ulp': ulp,
    'float2': vec, 'float3': vec, 'float4': vec,
    'abs': _unary(abs), 'acos': _unary(math.acos), 'asin': _unary(math.asin), 'atan': _unary(math.atan),
    'atan2': _binary(math.atan2), 'ceil': _unary(lambda x: float(math.ceil(x))),
    'clamp': lambda x, a, b: _cw(lambda v, lo, hi: min(max(v, lo), hi), x, a, b),
    'cos': _unary(math.cos), 'cosh': _unary(_cosh), 'cross': cross, 'degrees': _unary(math.degrees),
    'determinant': determinant, 'distance': distance, 'dot': dot, 'exp': _unary(_exp), 'exp2': _unary(_exp2),
    'faceforward': faceforward, 'floor': _unary(lambda x: float(math.floor(x))), 'fmod': _binary(_fmod),
    'frac': _unary(_frac), 'frexp': frexp, 'isfinite': _unary(lambda x: float(math.isfinite(x))),
    'isinf': _unary(lambda x: float(math.isinf(x))), 'isnan': _unary(lambda x: float(math.isnan(x))),
    'ldexp': _binary(_ldexp), 'length': length, 'lerp': lerp, 'lit': lit, 'log': _unary(_log(math.log)),
    'log10': _unary(_log(math.log10)), 'log2': _unary(_log(math.log2)),
    # Cg's max and min; with one iterable argument, Python's (for tolerance expressions).
    'max': lambda *a: max(*a) if len(a) == 1 else _cw(lambda x, y: max(x, y), *a),
    'min': lambda *a: min(*a) if len(a) == 1 else _cw(lambda x, y: min(x, y), *a), 'modf': modf, 'mul': mul,
    'normalize': normalize, 'pow': _binary(_pow), 'radians': _unary(math.radians), 'reflect': reflect,
    'refract': refract, 'round': _unary(_round), 'rsqrt': _unary(_rsqrt),
    'saturate': _unary(lambda x: min(max(x, 0.0), 1.0)), 'sign': _unary(_sign), 'sin': _unary(math.sin),
    'sinh': _unary(_sinh), 'smoothstep': lambda a, b, x: _cw(_smoothstep, a, b, x), 'sqrt': _unary(_sqrt),
    'step': _binary(lambda a, x: 1.0 if x >= a else 0.0), 'tan': _unary(math.tan), 'tanh': _unary(math.tanh),
    'transpose': transpose, 'trunc': _unary(lambda x: float(math.trunc(x))),
    'all_': all_, 'any_': any_, 'select': select,
    'pi': math.pi, 'e_': math.e, 'inf': math.inf, 'nan': math.nan, 'math': math,
}


def wrap(value):
    """A job value as the reference sees it: float32-rounded, lists as V, rows as M,
    structs as attribute objects, arrays of those as lists."""
    if isinstance(value, dict):
        return Struct({k: wrap(v) for k, v in value.items()})
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)):
        return f32(value)
    if isinstance(value, list):
        if value and all(isinstance(r, list) and r and all(isinstance(c, (int, float)) for c in r) for r in value):
            return M([[f32(c) for c in r] for r in value])
        if all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in value):
            return V(f32(c) for c in value)
        return [wrap(v) for v in value]
    return value


class Struct(dict):
    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name)


def namespace():
    ns = dict(LIBRARY)
    return ns
