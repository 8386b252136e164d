"""Context managers that force one path of a two-path algorithm, so tests cover both."""

from __future__ import annotations

from contextlib import contextmanager

from reeb_scad.csg import boolean


@contextmanager
def numpy_booleans():
    """Every union, difference and intersection of box sets by numpy, as for large operands.

    (Below a size, they are computed by Python on tuples instead.)
    """
    saved = boolean.SMALL, boolean.SMALL_PAIRS
    boolean.SMALL, boolean.SMALL_PAIRS = -1, -1
    try:
        yield
    finally:
        boolean.SMALL, boolean.SMALL_PAIRS = saved
