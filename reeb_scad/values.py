"""OpenSCAD values, and the operators on them as OpenSCAD 2021.01 defines them.

A value is ``None`` (undef), a ``bool``, a number, a ``str``, a ``tuple``
(a vector), a :class:`Range` or a :class:`Function`.  Numbers are exact
where OpenSCAD's are exact: literals are rationals (``int`` or
``Fraction``) and stay so through ``+ - * /`` and exact powers;
transcendental functions give ``float``.  A value is rounded to a double
once, when geometry or text needs it (:func:`to_float`).  Because ``bool``
is an ``int`` in Python, every type test here asks ``type(x) is bool``
first.

Operators return ``None`` where OpenSCAD's give undef, and say why through
the warning callback, with OpenSCAD's words ("undefined operation (bool +
number)").

>>> show(add(Fraction(1, 10), Fraction(2, 10)))
'0.3'
>>> add(Fraction(1, 10), Fraction(2, 10)) == Fraction(3, 10)
True
>>> show((Fraction(1, 3), "s", True, None, Range(0, 1, 2)))
'[0.333333, "s", true, undef, [0 : 1 : 2]]'
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

Warn = Callable[[str], None]

EXACT = (int, Fraction)


@dataclass(frozen=True, slots=True)
class Range:
    """``[start : step : end]``: a lazy sequence of numbers."""

    start: object
    step: object
    end: object

    def __iter__(self):
        start, step = self.start, self.step
        for k in range(self.size()):
            yield normalized(start + k * step)

    def size(self) -> int:
        """How many numbers the range holds (0 unless its bounds and step are numbers)."""
        start, step, end = self.start, self.step, self.end
        if not (is_number(start) and is_number(step) and is_number(end)) or step == 0:
            return 0
        steps = (end - start) / step
        if steps != steps or steps < 0:
            return 0
        if steps == math.inf:  # OpenSCAD counts such a range as 2^32 - 1 numbers
            return 2**32 - 1
        return int(math.floor(steps)) + 1


@dataclass(frozen=True, slots=True, eq=False)
class Function:
    """A function value: parameters, a body and the scope it was made in."""

    parameters: tuple
    body: object
    scope: object


def is_number(value) -> bool:
    kind = type(value)
    return kind is int or kind is float or kind is Fraction


def normalized(value):
    """An exact number as an ``int`` when it is whole (faster, and printed alike)."""
    if type(value) is Fraction and value.denominator == 1:
        return value.numerator
    return value


def to_float(value) -> float:
    """A number as a double: the one rounding of exact values."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def type_name(value) -> str:
    """OpenSCAD's name for the type of a value, as its warnings say it."""
    if value is None:
        return "undefined"
    kind = type(value)
    if kind is bool:
        return "bool"
    if kind is int or kind is float or kind is Fraction:
        return "number"
    if kind is str:
        return "string"
    if kind is tuple:
        return "vector"
    if kind is Range:
        return "range"
    return "function"


def truthy(value) -> bool:
    """OpenSCAD's truth: false, 0, "", [] and undef are false; nan and ranges are true."""
    if value is None:
        return False
    kind = type(value)
    if kind is bool:
        return value
    if kind is int or kind is Fraction:
        return value != 0
    if kind is float:
        return value != 0.0
    if kind is str or kind is tuple:
        return len(value) > 0
    return True


# -- printing ------------------------------------------------------------------------

_MAX_LEADING_ZEROS = 5  # 0.00001 prints as it is, 0.000001 as 1e-6


def format_number(value) -> str:
    """A number as OpenSCAD prints it: 6 significant digits, trailing zeros dropped.

    >>> [format_number(x) for x in (1e6, 100000, 1 / 3, 1e-5, 1e-6, 1e20, 2.5)]
    ['1e+6', '100000', '0.333333', '0.00001', '1e-6', '1e+20', '2.5']
    """
    x = to_float(value)
    if x != x:
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x == 0:
        return "0"
    sign = "-" if x < 0 else ""
    mantissa, exponent = f"{abs(x):.5e}".split("e")
    digits = mantissa.replace(".", "")
    exponent = int(exponent)
    point = exponent + 1  # digits before the decimal point
    if -point + 1 > _MAX_LEADING_ZEROS or point > 6:
        head, tail = digits[0], digits[1:].rstrip("0")
        number = head + ("." + tail if tail else "")
        return f"{sign}{number}e{'+' if exponent >= 0 else '-'}{abs(exponent)}"
    if point <= 0:
        number = "0." + "0" * -point + digits
    else:
        number = digits[:point] + "." + digits[point:]
    number = number.rstrip("0").rstrip(".") if "." in number else number
    return sign + number


def show(value) -> str:
    """A value as ``echo`` prints it: strings in quotes, as they are (OpenSCAD escapes nothing)."""
    if type(value) is str:
        return '"' + value + '"'
    return text(value)


def literal(value) -> str:
    r"""A value as OpenSCAD source that reads back as the same value: strings escaped.

    >>> print(literal(("q\"q", 1 / 3)))
    ["q\"q", 0.333333]
    """
    kind = type(value)
    if kind is str:
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if kind is tuple:
        return "[" + ", ".join(literal(item) for item in value) + "]"
    return show(value)


def text(value) -> str:
    """A value as ``str()`` makes it: strings as they are, the rest as ``echo``."""
    if value is None:
        return "undef"
    kind = type(value)
    if kind is bool:
        return "true" if value else "false"
    if kind is str:
        return value
    if kind is tuple:
        return "[" + ", ".join(show(item) for item in value) + "]"
    if kind is Range:
        return f"[{show(value.start)} : {show(value.step)} : {show(value.end)}]"
    if kind is Function:
        return "function"
    return format_number(value)


# -- operators -------------------------------------------------------------------------


def _undefined(op: str, a, b, warn: Warn | None):
    if warn is not None:
        warn(f"undefined operation ({type_name(a)} {op} {type_name(b)})")
    return None


def add(a, b, warn: Warn | None = None):
    if is_number(a) and is_number(b):
        return normalized(a + b)
    if type(a) is tuple and type(b) is tuple:
        return tuple(add(x, y, warn) for x, y in zip(a, b))
    return _undefined("+", a, b, warn)


def subtract(a, b, warn: Warn | None = None):
    if is_number(a) and is_number(b):
        return normalized(a - b)
    if type(a) is tuple and type(b) is tuple:
        return tuple(subtract(x, y, warn) for x, y in zip(a, b))
    return _undefined("-", a, b, warn)


def multiply(a, b, warn: Warn | None = None):
    if is_number(a):
        if is_number(b):
            return normalized(a * b)
        if type(b) is tuple:
            return tuple([multiply(a, y, warn) for y in b])
    elif type(a) is tuple:
        if type(b) is int:  # [i, j, k] * 2: whole items times a whole number at once
            return tuple([x * b if type(x) is int else multiply(x, b, warn) for x in a])
        if is_number(b):
            return tuple([multiply(x, b, warn) for x in a])
        if type(b) is tuple:
            return _vector_product(a, b, warn)
    return _undefined("*", a, b, warn)


def _vector_product(a: tuple, b: tuple, warn):
    """Dot product, matrix times vector, vector times matrix, matrix times matrix."""
    a_matrix = bool(a) and all(type(row) is tuple for row in a)
    b_matrix = bool(b) and all(type(row) is tuple for row in b)
    if not a_matrix and not b_matrix:
        if len(a) != len(b) or not all(is_number(x) for x in a + b):
            return _undefined("*", a, b, warn)
        return normalized(sum((x * y for x, y in zip(a, b)), 0))
    if a_matrix and not b_matrix:
        return tuple(_vector_product(row, b, warn) for row in a)
    columns = tuple(zip(*b)) if b_matrix and len({len(r) for r in b}) == 1 else None
    if columns is None or len(columns[0]) != len(a if not a_matrix else a[0]):
        return _undefined("*", a, b, warn)
    if not a_matrix:
        return tuple(_vector_product(a, column, warn) for column in columns)
    return tuple(tuple(_vector_product(row, column, warn) for column in columns) for row in a)


def divide(a, b, warn: Warn | None = None):
    if type(a) is int and type(b) is int and b:
        # exact: whole at once, else one Fraction made in lowest terms
        return a // b if not a % b else Fraction(a, b)
    if is_number(a) and is_number(b):
        if type(a) is not float and type(b) is not float and b != 0:
            return normalized(Fraction(a) / b)
        return _float_divide(to_float(a), to_float(b))
    if type(a) is tuple and is_number(b):
        return tuple(divide(x, b, warn) for x in a)
    if is_number(a) and type(b) is tuple:
        return tuple(divide(a, y, warn) for y in b)
    return _undefined("/", a, b, warn)


def _float_divide(a: float, b: float) -> float:
    if b != 0:
        return a / b
    if a == 0 or a != a:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


def modulo(a, b, warn: Warn | None = None):
    if is_number(a) and is_number(b):
        if type(a) is not float and type(b) is not float and b != 0:
            quotient = Fraction(a) / b
            whole = math.trunc(quotient)
            return normalized(a - b * whole)
        fa, fb = to_float(a), to_float(b)
        return math.fmod(fa, fb) if fb != 0 and math.isfinite(fa) else math.nan
    return _undefined("%", a, b, warn)


def power(a, b, warn: Warn | None = None):
    if is_number(a) and is_number(b):
        if type(b) is int and type(a) is not float and (b >= 0 or a != 0) and abs(b) <= 4096:
            return normalized(Fraction(a) ** b)
        try:
            return math.pow(to_float(a), to_float(b))
        except (ValueError, OverflowError):
            fa = to_float(a)
            return math.nan if fa < 0 else math.inf if abs(fa) > 1 else 0.0
    return _undefined("^", a, b, warn)


def negate(a, warn: Warn | None = None):
    if is_number(a):
        return -a
    if type(a) is tuple:
        return tuple(negate(x, warn) for x in a)
    if warn is not None:
        warn(f"undefined operation (-{type_name(a)})")
    return None


def equal(a, b) -> bool:
    """``==``: numbers by value, vectors element by element, never across types."""
    if is_number(a) and is_number(b):
        return a == b
    if type(a) is not type(b):
        return False
    if type(a) is tuple:
        return len(a) == len(b) and all(equal(x, y) for x, y in zip(a, b))
    return a == b


def less(op: str, a, b, warn: Warn | None = None):
    """``< <= > >=`` between two numbers, two strings or two booleans; undef otherwise.

    >>> less(">", True, False), less("<", 0, True)
    (True, None)
    """
    if (
        (is_number(a) and is_number(b))
        or (type(a) is str and type(b) is str)
        or (type(a) is bool and type(b) is bool)
    ):
        if op == "<":
            return a < b
        if op == "<=":
            return a <= b
        if op == ">":
            return a > b
        return a >= b
    if type(a) is tuple and type(b) is tuple:
        return _compare_vectors(op, a, b, warn)
    return _undefined(op, a, b, warn)


def _compare_vectors(op: str, a: tuple, b: tuple, warn):
    for x, y in zip(a, b):
        if not equal(x, y):
            return less(op, x, y, warn)
    if op == "<":
        return len(a) < len(b)
    if op == "<=":
        return len(a) <= len(b)
    if op == ">":
        return len(a) > len(b)
    return len(a) >= len(b)


# -- vectors -------------------------------------------------------------------------------


def index(target, i):
    """``target[i]``: an element of a vector, a character of a string, else undef.

    A range indexes as ``[begin, step, end]``, as in OpenSCAD 2021.01.
    """
    kind = type(target)
    if kind is Range:
        target, kind = (target.start, target.step, target.end), tuple
    if (kind is tuple or kind is str) and is_number(i) and type(i) is not bool:
        if i != i or i < 0 or i >= len(target):
            return None
        return target[int(i)]
    return None
