"""Exact box corners in bulk: sums over a common denominator in int64, Python's numbers otherwise.

A model of decimal coordinates has a ``Fraction`` in every corner, and
Python's rational addition costs microseconds.  So the tree walk does not
add: a translated cube is kept as its terms, ``(shift, lower, size)`` per
axis, and this module sums them for all cubes at once.  Where every number
on an axis is an ``int`` or a ``Fraction`` whose common denominator and
scaled numerators fit in int64, the sums are exact integer sums in numpy;
otherwise (a ``float`` from ``sin()``, a huge number) the axis is summed by
Python in the same order as :meth:`~reeb_scad.csg.boxes.Affine.cube` sums
it.  Either way each corner is the same exact number, rounded to float64
once.

A :class:`Column` holds exact numbers in either form.  It rounds them,
ranks them (distinct values in order, for the booleans' integer grid) and
gives them back as Python numbers.

>>> from fractions import Fraction as F
>>> entries = [((F(1, 10), 0, 0), (0, 0, 0), (F(2, 10), 1, 1)), (0, 0, 0, F(3, 10), 1, 1)]
>>> lower, upper = box_columns(entries)[0]
>>> upper.exact(), upper.numerators.tolist(), upper.denominator
([Fraction(3, 10), Fraction(3, 10)], [3, 3], 10)
>>> distinct, rank = Column.joined(lower, upper).distinct()
>>> distinct.exact(), rank.tolist()
([0, Fraction(1, 10), Fraction(3, 10)], [1, 0, 2, 2])
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from operator import attrgetter

import numpy as np

from reeb_scad.values import normalized, to_float

__all__ = ["Column", "box_columns"]

# Numerators are kept below this so that three of them sum without overflow.
_NUMERATOR_LIMIT = 2**60
# A denominator above this is not worth int64's range: the axis is summed by Python.
_DENOMINATOR_LIMIT = 2**40
_NUMERATOR, _DENOMINATOR = attrgetter("numerator"), attrgetter("denominator")
# Below this, a numerator and a denominator are exact doubles and their quotient is
# rounded once by the division, as Python's int / int rounds it.
_EXACT_DOUBLE = 2**53


@dataclass(frozen=True)
class Column:
    """Exact numbers: int64 ``numerators`` over one ``denominator``, or a list of ``values``."""

    numerators: np.ndarray | None = None
    denominator: int = 1
    values: list | None = None

    def __len__(self) -> int:
        return len(self.values) if self.numerators is None else len(self.numerators)

    def rounded(self) -> np.ndarray:
        """The numbers as float64, each rounded once (overflow gives an infinity)."""
        if self.numerators is None:
            return np.array([to_float(v) for v in self.values], np.float64)
        if self.denominator == 1:
            return self.numerators.astype(np.float64)  # int64 to double rounds to nearest
        if not len(self.numerators) or np.abs(self.numerators).max() < _EXACT_DOUBLE:
            return self.numerators / float(self.denominator)
        d = self.denominator
        return np.array([n / d for n in self.numerators.tolist()], np.float64)

    def exact(self) -> list:
        """The numbers as ``int`` and ``Fraction``, as the interpreter makes them."""
        if self.numerators is None:
            return list(self.values)
        if self.denominator == 1:
            return self.numerators.tolist()
        numerators, rank = np.unique(self.numerators, return_inverse=True)
        d = self.denominator  # one Fraction per distinct value
        values = [normalized(Fraction(n, d)) for n in numerators.tolist()]
        return [values[k] for k in rank.tolist()]

    def take(self, index: np.ndarray) -> Column:
        """The numbers at ``index``."""
        if self.numerators is None:
            values = self.values
            return Column(values=[values[k] for k in np.asarray(index).tolist()])
        return Column(self.numerators[index], self.denominator)

    def distinct(self) -> tuple[Column, np.ndarray]:
        """The distinct numbers in increasing order, and the rank of each number among them."""
        if self.numerators is not None:
            numerators, rank = np.unique(self.numerators, return_inverse=True)
            return Column(numerators, self.denominator), rank
        values = sorted(set(self.values))
        index = {value: k for k, value in enumerate(values)}
        return Column(values=values), np.array([index[v] for v in self.values], np.int64)

    @staticmethod
    def joined(first: Column, second: Column) -> Column:
        """The numbers of ``first`` then those of ``second`` (as integers if they share one)."""
        if (
            first.numerators is not None
            and second.numerators is not None
            and first.denominator == second.denominator
        ):
            return Column(np.concatenate([first.numerators, second.numerators]), first.denominator)
        return Column(values=first.exact() + second.exact())


def box_columns(entries: list[tuple]) -> list[tuple[Column, Column]]:
    """Per axis, the lower and upper corners of boxes given as corners or as terms.

    An entry is a box's corners ``(x0, y0, z0, x1, y1, z1)``, or its terms
    ``(shift, lower, size)`` (three triples): on each axis the box spans
    ``shift + lower`` to ``shift + lower + size``, in that order when
    ``size`` is positive and the other way round when it is negative.
    """
    if not any(len(entry) == 3 for entry in entries):
        whole = np.array(entries, dtype=object if not entries else None).reshape(-1, 6)
        if whole.dtype == np.int64 and _fits(whole):
            return [(Column(whole[:, a].copy()), Column(whole[:, a + 3].copy())) for a in range(3)]
    is_terms = np.array([len(entry) == 3 for entry in entries], bool)
    plain, summed = np.flatnonzero(~is_terms), np.flatnonzero(is_terms)
    boxes = [entry for entry in entries if len(entry) == 6]
    terms = [entry for entry in entries if len(entry) == 3]
    columns = []
    for a in range(3):
        lows, highs = [b[a] for b in boxes], [b[a + 3] for b in boxes]
        shifts, offsets = [t[0][a] for t in terms], [t[1][a] for t in terms]
        sizes = [t[2][a] for t in terms]
        columns.append(_axis(len(entries), plain, lows, highs, summed, shifts, offsets, sizes))
    return columns


def _axis(n: int, plain, lows: list, highs: list, summed, shifts: list, offsets: list, sizes: list):
    """One axis's (lower, upper) columns: integer sums where they fit, Python's otherwise."""
    scaled = _scaled(lows + highs + shifts + offsets + sizes)
    if scaled is not None:
        numerators, denominator = scaled
        p, m = len(lows), len(shifts)
        lower, upper = np.empty(n, np.int64), np.empty(n, np.int64)
        lower[plain], upper[plain] = numerators[:p], numerators[p : 2 * p]
        base = numerators[2 * p : 2 * p + m] + numerators[2 * p + m : 2 * p + 2 * m]
        size = numerators[2 * p + 2 * m :]
        lower[summed] = base + np.minimum(size, 0)
        upper[summed] = base + np.maximum(size, 0)
        return Column(lower, denominator), Column(upper, denominator)
    lower, upper = [None] * n, [None] * n
    for k, low, high in zip(plain.tolist(), lows, highs):
        lower[k], upper[k] = low, high
    for k, shift, offset, size in zip(summed.tolist(), shifts, offsets, sizes):
        one = _plus(offset, shift)
        two = _plus(one, size)
        lower[k], upper[k] = (one, two) if size > 0 else (two, one)
    return Column(values=lower), Column(values=upper)


def _plus(a, b):
    """``a + b``, in the order :meth:`~reeb_scad.csg.boxes.Affine.cube` adds them."""
    if type(b) is int and b == 0:
        return a
    return normalized(a + b)


def _scaled(column: list) -> tuple[np.ndarray, int] | None:
    """``(numerators, denominator)`` of exact numbers over one common denominator, as int64.

    None when a value is a float, or the denominator or a numerator is too large.
    """
    try:  # an int is its own numerator, over 1; a float has neither
        numerators = np.array(list(map(_NUMERATOR, column)), np.int64)
        denominators = np.array(list(map(_DENOMINATOR, column)), np.int64)
    except (AttributeError, OverflowError):
        return None
    if not len(column):
        return numerators, 1
    distinct = np.unique(denominators).tolist()
    common = math.lcm(*distinct)
    if common > _DENOMINATOR_LIMIT:
        return None
    if common > 1:
        factor = common // denominators
        if (np.abs(numerators) > _NUMERATOR_LIMIT // factor).any():
            return None
        numerators *= factor
    if not _fits(numerators):
        return None
    return numerators, common


def _fits(numerators: np.ndarray) -> bool:
    return not len(numerators) or (
        numerators.min() > -_NUMERATOR_LIMIT and numerators.max() < _NUMERATOR_LIMIT
    )
