"""The built-in functions of OpenSCAD 2021.01.

Each takes the interpreter, the call's evaluated arguments as ``(name,
value)`` pairs, the call itself (for warnings) and the scope, and returns a
value.  Results are exact where OpenSCAD's are: ``abs``, ``sign``, ``min``,
``max``, ``floor``, ``round``, ``ceil``, ``concat``, ``lookup`` between exact
points, ``cross``; ``sqrt`` and ``norm`` of perfect squares; ``sin`` and
``cos`` at multiples of 30 degrees and ``tan`` at multiples of 45, where the
value is rational (OpenSCAD computes these with degree-exact code too).  The
rest are doubles.  ``rands`` with a seed gives OpenSCAD's numbers: the same
Mersenne Twister and the same way of making a double from it.
"""

from __future__ import annotations

import math
import random
from fractions import Fraction

from reeb_scad import values as v

VERSION = (2021, 1, 0)


def _numbers(arguments):
    return [value for _, value in arguments]


def _one(arguments):
    return arguments[0][1] if arguments else None


def _warn(interpreter, call, message: str) -> None:
    interpreter.warn(message, call.pos)


# -- trigonometry in degrees ----------------------------------------------------------------

_EXACT_SIN = {
    0: 0,
    30: Fraction(1, 2),
    90: 1,
    150: Fraction(1, 2),
    180: 0,
    210: Fraction(-1, 2),
    270: -1,
    330: Fraction(-1, 2),
}
_SQRT3_4 = math.sqrt(3) / 2


def _turn(x) -> float | None:
    """``x`` degrees brought into [0, 360) as a double; ``None`` for nan and infinities."""
    x = v.to_float(x)
    if not math.isfinite(x):
        return None
    x = math.fmod(x, 360.0)
    return x + 360.0 if x < 0 else x


def sin_degrees(x):
    """sin of ``x`` degrees as OpenSCAD computes it: exact at multiples of 30 and 45.

    Exact numbers give exact results where the sine is rational; otherwise
    this is OpenSCAD's own reduction to the first octant, bit for bit.
    """
    if type(x) is not float:
        exact = _EXACT_SIN.get(x % 360)
        if exact is not None:
            return exact
    x = _turn(x)
    if x is None:
        return math.nan
    oppose = x >= 180.0
    if oppose:
        x -= 180.0
    if x > 90.0:
        x = 180.0 - x
    if x < 45.0:
        y = 0.5 if x == 30.0 else math.sin(math.radians(x))
    elif x == 45.0:
        y = math.sqrt(0.5)
    elif x == 60.0:
        y = _SQRT3_4
    else:
        y = math.cos(math.radians(90.0 - x))
    return -y if oppose else y


def cos_degrees(x):
    """cos of ``x`` degrees as OpenSCAD computes it; see :func:`sin_degrees`."""
    if type(x) is not float:
        exact = _EXACT_SIN.get((x + 90) % 360)
        if exact is not None:
            return exact
    x = _turn(x)
    if x is None:
        return math.nan
    oppose = False
    if x >= 180.0:
        x -= 180.0
        oppose = True
    if x > 90.0:
        x = 180.0 - x
        oppose = not oppose
    if x > 45.0:
        y = 0.5 if x == 60.0 else math.sin(math.radians(90.0 - x))
    elif x == 45.0:
        y = math.sqrt(0.5)
    elif x == 30.0:
        y = _SQRT3_4
    else:
        y = math.cos(math.radians(x))
    return -y if oppose else y


#: OpenSCAD's exact tangents of 30 and 60 degrees (its ``M_SQRT1_3`` and ``M_SQRT3``).
_SQRT1_3 = 0.57735026918962573106
_SQRT3 = 1.73205080756887719318


def tan_degrees(x: float) -> float:
    """tan of ``x`` degrees as OpenSCAD's ``tan_degrees`` computes it on doubles: exact
    at multiples of 30 and 45, infinite at odd multiples of 90."""
    if not math.isfinite(x):
        return math.nan
    cycles = math.floor(x / 180.0)
    if not 0.0 <= x < 180.0:
        x -= 180.0 * cycles
    oppose = x > 90.0
    if oppose:
        x = 180.0 - x
    if x == 0.0:
        y = 0.0 if cycles % 2 == 0 else -0.0
    elif x == 30.0:
        y = _SQRT1_3
    elif x == 45.0:
        y = 1.0
    elif x == 60.0:
        y = _SQRT3
    elif x == 90.0:
        y = math.inf if cycles % 2 == 0 else -math.inf
    else:
        y = math.tan(math.radians(x))
    return -y if oppose else y


def atan2_degrees(y: float, x: float) -> float:
    """atan2 in degrees as OpenSCAD's ``atan2_degrees``: a whole degree when within 3e-14."""
    degrees = math.degrees(math.atan2(y, x))
    whole = _rounding("round")(degrees)  # C's round, as OpenSCAD's
    return whole if abs(degrees - whole) < 3.0e-14 else degrees


def _tan(x):
    if type(x) is not float:
        turn = x % 180
        if turn == 0:
            return 0
        if turn == 45:
            return 1
        if turn == 135:
            return -1
    return math.tan(math.radians(v.to_float(x)))


def _numeric(name: str, function, arities=(1,)):
    """A built-in of numbers, warning as OpenSCAD does on a wrong count or type."""

    def call(interpreter, arguments, expr, scope):
        values = _numbers(arguments)
        if len(values) not in arities:
            _warn(interpreter, expr, f"{name}() number of parameters does not match")
            return None
        if not all(v.is_number(x) for x in values):
            _warn(interpreter, expr, f"{name}() parameter could not be converted")
            return None
        try:
            return function(*values)
        except (ValueError, OverflowError, ZeroDivisionError):
            return math.nan

    return call


def _degrees_of(function):
    return lambda x: math.degrees(function(v.to_float(x)))


def _atan2(y, x):
    return math.degrees(math.atan2(v.to_float(y), v.to_float(x)))


def exact_sqrt(x):
    """The square root of an exact number when it is exact, else ``None``."""
    if type(x) is float or x < 0:
        return None
    fraction = Fraction(x)
    top, bottom = math.isqrt(fraction.numerator), math.isqrt(fraction.denominator)
    if top * top == fraction.numerator and bottom * bottom == fraction.denominator:
        return v.normalized(Fraction(top, bottom))
    return None


def _sqrt(x):
    exact = exact_sqrt(x)
    if exact is not None:
        return exact
    f = v.to_float(x)
    return math.sqrt(f) if f >= 0 else math.nan


def _sign(x):
    if x != x:
        return math.nan
    return 1 if x > 0 else -1 if x < 0 else 0


def _rounding(kind: str):
    def rounded(x):
        if type(x) is float and not math.isfinite(x):
            return x
        if kind == "floor":
            return math.floor(x)
        if kind == "ceil":
            return math.ceil(x)
        if type(x) is float:  # halves away from zero, as C's round()
            return math.copysign(math.floor(abs(x) + 0.5), x)
        half = Fraction(1, 2)
        return math.floor(x + half) if x >= 0 else -math.floor(-x + half)

    return rounded


def _logarithm(*values):
    if len(values) == 2:
        base, x = (v.to_float(y) for y in values)
        return math.log(x) / math.log(base)
    return _log_of(values[0], math.log10)


def _log_of(x, function):
    f = v.to_float(x)
    return function(f) if f > 0 else (-math.inf if f == 0 else math.nan)


def _exp(x):
    try:
        return math.exp(v.to_float(x))
    except OverflowError:
        return math.inf


def _extreme(pick):
    name = pick.__name__
    order = ">" if pick is max else "<"

    def call(interpreter, arguments, expr, scope):
        values = _numbers(arguments)
        if not values:
            _warn(interpreter, expr, f"{name}() number of parameters does not match")
            return None
        if len(values) == 1 and type(values[0]) is tuple and values[0]:
            # OpenSCAD keeps the first item, then each later one that compares
            # greater (less) with what it keeps, silently: max([true, 0]) is true.
            best = values[0][0]
            for item in values[0][1:]:
                if v.less(order, item, best):
                    best = item
            return best
        if len(values) == 1 and type(values[0]) is tuple:
            numbers = []
        elif all(v.is_number(x) for x in values):
            numbers = values
        else:
            numbers = []
        if not numbers:
            _warn(interpreter, expr, f"{name}() parameter could not be converted")
            return None
        return pick(numbers)

    return call


def _rands(interpreter, arguments, expr, scope):
    values = _positional(arguments, _RANDS, 4)
    if values[3] is None:
        values = values[:3]
    if len(values) < 3 or not all(v.is_number(x) for x in values[:3]):
        return None
    low, high, count = (v.to_float(x) for x in values[:3])
    low, high = min(low, high), max(low, high)
    if len(values) > 3 and v.is_number(values[3]):
        draw = _Mt19937(_seed(v.to_float(values[3]))).canonical
    else:
        draw = random.random
    return tuple(low + (high - low) * draw() for _ in range(max(0, int(count))))


def _seed(value: float) -> int:
    """The Mersenne Twister's seed OpenSCAD 2021.01 makes of a whole-number seed.

    Measured on the binary: the seed is taken modulo 2^31 - 1, keeping its sign,
    and wraps to 32 bits (-1 seeds as 4294967295).  A seed with a fraction
    seeds differently in OpenSCAD, in a way not reproduced here: the numbers
    are deterministic but not OpenSCAD's.
    """
    if not math.isfinite(value):
        return 0
    return int(math.fmod(math.trunc(value), 2147483647)) & 0xFFFFFFFF


_RANDS = ("min_value", "max_value", "value_count", "seed_value")


class _Mt19937:
    """``std::mt19937`` seeded by an integer, and libstdc++'s doubles from it."""

    def __init__(self, seed: int) -> None:
        state = [seed]
        for i in range(1, 624):
            state.append((1812433253 * (state[-1] ^ (state[-1] >> 30)) + i) & 0xFFFFFFFF)
        self.state, self.index = state, 624

    def next(self) -> int:
        if self.index >= 624:
            s = self.state
            for i in range(624):
                y = (s[i] & 0x80000000) | (s[(i + 1) % 624] & 0x7FFFFFFF)
                s[i] = s[(i + 397) % 624] ^ (y >> 1) ^ (0x9908B0DF if y & 1 else 0)
            self.index = 0
        y = self.state[self.index]
        self.index += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        return y ^ (y >> 18)

    def canonical(self) -> float:
        low = self.next()
        value = (low + self.next() * 4294967296.0) / 18446744073709551616.0
        return value if value < 1.0 else math.nextafter(1.0, 0.0)


# -- vectors and strings ----------------------------------------------------------------------


def _len(interpreter, arguments, expr, scope):
    x = _one(arguments)
    if type(x) in (tuple, str):
        return len(x)
    _warn(interpreter, expr, "len() parameter could not be converted")
    return None


def _str(interpreter, arguments, expr, scope):
    return "".join(v.text(value) for _, value in arguments)


def _chr(interpreter, arguments, expr, scope):
    def characters(value):
        if v.is_number(value):
            code = v.to_float(value)
            if code == code and 0 < code < 0x110000 and not 0xD800 <= code < 0xE000:
                return chr(int(code))
            return ""
        if type(value) in (tuple, v.Range):
            return "".join(characters(item) for item in value)
        return ""

    return "".join(characters(value) for _, value in arguments)


def _ord(interpreter, arguments, expr, scope):
    x = _one(arguments)
    if type(x) is str:  # OpenSCAD 2021.01 gives the first character's code point
        return ord(x[0]) if x else None
    _warn(interpreter, expr, f"ord() argument {v.show(x)} is not of type string")
    return None


def _concat(interpreter, arguments, expr, scope):
    items: list = []
    for _, value in arguments:
        if type(value) is tuple:
            items.extend(value)
        else:
            items.append(value)
    return tuple(items)


def _lookup(interpreter, arguments, expr, scope):
    key, table = (_numbers(arguments) + [None, None])[:2]
    if not v.is_number(key):
        _warn(interpreter, expr, f"lookup({v.show(key)}, ...) first argument is not a number")
        return None
    if type(table) is not tuple:
        return None
    points = [
        (row[0], row[1])
        for row in table
        if type(row) is tuple and len(row) >= 2 and v.is_number(row[0]) and v.is_number(row[1])
    ]
    if not points:
        return None
    low = min(points, key=lambda p: p[0])
    high = max(points, key=lambda p: p[0])
    if key <= low[0]:
        return low[1]
    if key >= high[0]:
        return high[1]
    below = max((p for p in points if p[0] <= key), key=lambda p: p[0])
    above = min((p for p in points if p[0] >= key), key=lambda p: p[0])
    if above[0] == below[0]:
        return below[1]
    t = v.divide(v.subtract(key, below[0]), v.subtract(above[0], below[0]))
    return v.add(below[1], v.multiply(t, v.subtract(above[1], below[1])))


def _search(interpreter, arguments, expr, scope):
    """``search(match_value, string_or_vector, num_returns_per_match, index_col_num)``."""
    needle, haystack, returns, column = _positional(arguments, _SEARCH, 4)
    returns = int(returns) if v.is_number(returns) else 1
    column = int(column) if v.is_number(column) else 0
    if type(haystack) not in (tuple, str):
        return ()

    def hits(term, whole: bool):
        found = []
        for position, entry in enumerate(haystack):
            if not whole and type(entry) is tuple:
                entry = entry[column] if column < len(entry) else _MISSING
            if entry is not _MISSING and v.equal(entry, term):
                found.append(position)
                if returns and len(found) >= returns:
                    break
        return found

    if type(needle) is str:
        if type(haystack) is tuple:
            for position, entry in enumerate(haystack):
                if type(entry) is not tuple or len(entry) <= column:
                    _warn(
                        interpreter,
                        expr,
                        f"Invalid entry in search vector at index {position}, required number "
                        f"of values in the entry: {column + 1}. Invalid entry: {v.show(entry)}",
                    )
                    return ()
        result = []
        for character in needle:
            found = hits(character, whole=False)
            if not found:
                _warn(interpreter, expr, f"search term not found: {v.show(character)}")
            if returns == 1:
                result.extend(found[:1])
            else:
                result.append(tuple(found))
        return tuple(result)
    if type(needle) is tuple:
        result = []
        for term in needle:
            found = hits(term, whole=type(term) is tuple)
            if returns == 1:
                result.append(found[0] if found else ())
            else:
                result.append(tuple(found))
        return tuple(result)
    return tuple(hits(needle, whole=False))


_SEARCH = ("match_value", "string_or_vector", "num_returns_per_match", "index_col_num")
_MISSING = object()


def _positional(arguments, names: tuple[str, ...], count: int) -> list:
    """Arguments in parameter order, named ones put in their place."""
    values = [None] * count
    position = 0
    for name, value in arguments:
        if name is None:
            if position < count:
                values[position] = value
            position += 1
        elif name in names:
            values[names.index(name)] = value
    return values


def _norm(interpreter, arguments, expr, scope):
    x = _one(arguments)
    if type(x) is not tuple:
        return None
    if not all(v.is_number(c) for c in x):
        _warn(interpreter, expr, "Incorrect arguments to norm()")
        return None
    squares = sum((c * c for c in x), 0)
    exact = exact_sqrt(squares) if type(squares) is not float else None
    return exact if exact is not None else math.sqrt(v.to_float(squares))


def _cross(interpreter, arguments, expr, scope):
    if len(arguments) != 2:
        _warn(interpreter, expr, "Invalid number of parameters for cross()")
        return None
    a, b = _numbers(arguments)
    if not (type(a) is tuple and type(b) is tuple and len(a) == len(b) and len(a) in (2, 3)):
        _warn(interpreter, expr, "Invalid vector parameter for cross()")
        return None
    if not all(v.is_number(c) for c in a + b):
        _warn(interpreter, expr, "Invalid value in parameter vector for cross()")
        return None
    if len(a) == 2:
        return v.normalized(a[0] * b[1] - a[1] * b[0])
    return tuple(
        v.normalized(x)
        for x in (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    )


def _parent_module(interpreter, arguments, expr, scope):
    n = _one(arguments)
    n = 0 if n is None else n
    stack = interpreter.module_stack
    if not v.is_number(n) or n < 0:
        return None
    if n >= len(stack):
        _warn(
            interpreter,
            expr,
            f"Parent module index ({v.format_number(n)}) greater than the number of modules "
            "on the stack",
        )
        return None
    return stack[-1 - int(n)]


def _is(test):
    def call(interpreter, arguments, expr, scope):
        return test(_one(arguments))

    return call


FUNCTIONS = {
    "abs": _numeric("abs", abs),
    "sign": _numeric("sign", _sign),
    "rands": _rands,
    "min": _extreme(min),
    "max": _extreme(max),
    "sin": _numeric("sin", sin_degrees),
    "cos": _numeric("cos", cos_degrees),
    "tan": _numeric("tan", _tan),
    "asin": _numeric("asin", _degrees_of(math.asin)),
    "acos": _numeric("acos", _degrees_of(math.acos)),
    "atan": _numeric("atan", _degrees_of(math.atan)),
    "atan2": _numeric("atan2", _atan2, (2,)),
    "round": _numeric("round", _rounding("round")),
    "ceil": _numeric("ceil", _rounding("ceil")),
    "floor": _numeric("floor", _rounding("floor")),
    "pow": _numeric("pow", v.power, (2,)),
    "sqrt": _numeric("sqrt", _sqrt),
    "exp": _numeric("exp", _exp),
    "ln": _numeric("ln", lambda x: _log_of(x, math.log)),
    "log": _numeric("log", _logarithm, (1, 2)),
    "len": _len,
    "str": _str,
    "chr": _chr,
    "ord": _ord,
    "concat": _concat,
    "lookup": _lookup,
    "search": _search,
    "version": lambda i, a, e, s: VERSION,
    "version_num": lambda i, a, e, s: 20210100,
    "norm": _norm,
    "cross": _cross,
    "parent_module": _parent_module,
    "is_undef": _is(lambda x: x is None),
    "is_list": _is(lambda x: type(x) is tuple),
    "is_num": _is(lambda x: v.is_number(x) and x == x),
    "is_bool": _is(lambda x: type(x) is bool),
    "is_string": _is(lambda x: type(x) is str),
    "is_function": _is(lambda x: type(x) is v.Function),
}
