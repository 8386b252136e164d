"""Corners in bulk equal the corners summed one cube at a time, exactly, and round alike."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from reeb_scad.csg.corners import Column, box_columns
from reeb_scad.values import normalized

# Numbers as models make them: small integers, decimals, thirds, floats from
# trigonometry, and integers and denominators too large for int64.
numbers = st.one_of(
    st.integers(-50, 50),
    st.builds(Fraction, st.integers(-5000, 5000), st.sampled_from([2, 4, 10, 100, 1000, 3])).map(
        normalized
    ),
    st.floats(-100, 100, allow_nan=False),
    st.sampled_from([2**61, -(2**62), 3**40, Fraction(1, 3**30), Fraction(7, 2**45)]),
)
positive = st.one_of(
    st.integers(1, 20),
    st.builds(Fraction, st.integers(1, 5000), st.sampled_from([4, 10, 1000])).map(normalized),
    st.floats(0.5, 10),
)
triple = st.tuples(numbers, numbers, numbers)
terms = st.tuples(
    triple,
    st.one_of(st.just((0, 0, 0)), triple),
    st.tuples(*[st.builds(lambda s, neg: -s if neg else s, positive, st.booleans())] * 3),
)
corners = st.tuples(*[numbers] * 6)


def _by_hand(entry) -> list[tuple]:
    """Per axis (lower, upper), added in the order Affine.cube adds them."""
    if len(entry) == 6:
        return [(entry[a], entry[a + 3]) for a in range(3)]
    shift, lower, size = entry
    out = []
    for a in range(3):
        one = (
            normalized(lower[a] + shift[a])
            if shift[a] != 0 or type(shift[a]) is not int
            else lower[a]
        )
        two = normalized(one + size[a])
        out.append((one, two) if size[a] > 0 else (two, one))
    return out


def _double(value) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(terms, corners), max_size=12))
def test_bulk_corners_are_the_corners_summed_one_by_one(entries):
    columns = box_columns(entries)
    expected = [_by_hand(entry) for entry in entries]
    for axis, (lower, upper) in enumerate(columns):
        want_lo = [e[axis][0] for e in expected]
        want_hi = [e[axis][1] for e in expected]
        assert lower.exact() == want_lo and upper.exact() == want_hi
        assert [type(v) for v in lower.exact()] == [type(v) for v in want_lo]
        assert lower.rounded().tolist() == [_double(v) for v in want_lo]
        assert upper.rounded().tolist() == [_double(v) for v in want_hi]
        distinct, rank = Column.joined(lower, upper).distinct()
        both = want_lo + want_hi
        assert distinct.exact() == sorted(set(both))
        assert [distinct.exact()[k] for k in rank.tolist()] == both


def test_integer_columns_stay_in_int64():
    entries = [(0, 0, 0, 1, 2, 3), ((5, 0, 0), (0, 0, 0), (1, -1, 1))]
    (x0, x1), (y0, y1), _ = box_columns(entries)
    assert x1.numerators.tolist() == [1, 6] and x1.denominator == 1
    assert y0.numerators.tolist() == [0, -1] and y1.numerators.tolist() == [2, 0]


def test_decimals_share_one_denominator():
    entries = [((Fraction(1, 10), 0, 0), (0, 0, 0), (Fraction(2, 10), 1, 1))]
    (x0, x1), _, _ = box_columns(entries)
    assert (x0.denominator, x1.numerators.tolist()) == (10, [3])
    assert x1.exact() == [Fraction(3, 10)] and x1.rounded().tolist() == [0.3]


def test_large_numerators_round_once():
    big = Fraction(2**55 + 1, 10)
    (x0, _), _, _ = box_columns([((big, 0, 0), (0, 0, 0), (1, 1, 1))])
    assert x0.numerators is not None
    assert x0.rounded().tolist() == [float(big)]


def test_a_float_sends_its_axis_to_python():
    (x0, x1), (y0, y1), _ = box_columns([((0.1, 0, 0), (0, 0, 0), (Fraction(1, 5), 1, 1))])
    assert x0.numerators is None and x1.exact() == [0.1 + Fraction(1, 5)]
    assert y0.numerators is not None


def test_overflow_is_an_infinity():
    (x0, x1), _, _ = box_columns([(0, 0, 0, 10**400, 1, 1)])
    assert x1.rounded().tolist() == [math.inf]
    assert np.isfinite(x0.rounded()).all()
