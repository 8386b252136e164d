"""Booleans of box sets on the rank grid, against a dense grid of cells."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from paths import numpy_booleans

from reeb_scad.csg import boolean
from reeb_scad.csg.boolean import BoxSet, difference, intersection, overlapping, union


def _both_ways(operation, a, b):
    """The operation by Python on tuples and by numpy: the two results."""
    small = operation(BoxSet.of_rows(a.rows), BoxSet.of_rows(b.rows))
    with numpy_booleans():
        large = operation(BoxSet(a.lo, a.hi, a.source), BoxSet(b.lo, b.hi, b.source))
    return small, large


def _dense(boxes: BoxSet, size: int = 8) -> np.ndarray:
    grid = np.zeros((size, size, size), bool)
    for lo, hi in zip(boxes.lo.tolist(), boxes.hi.tolist()):
        grid[lo[0] : hi[0], lo[1] : hi[1], lo[2] : hi[2]] = True
    return grid


def _disjoint(boxes: BoxSet) -> bool:
    return _dense(boxes).sum() == boxes.volume()


@st.composite
def box_sets(draw, max_boxes: int = 6):
    rows = []
    for _ in range(draw(st.integers(0, max_boxes))):
        lo = [draw(st.integers(0, 6)) for _ in range(3)]
        rows.append(lo + [a + draw(st.integers(1, 8 - a)) for a in lo])
    return BoxSet.of(rows) if rows else BoxSet.empty()


@settings(max_examples=500)
@given(box_sets(), box_sets())
def test_difference_is_the_cells_of_a_not_in_b(a, b):
    for result in _both_ways(difference, a, b):
        assert (_dense(result) == (_dense(a) & ~_dense(b))).all()
        assert (result.lo < result.hi).all()
        assert set(result.source.tolist()) <= set(a.source.tolist())
        assert _disjoint(result) or not _disjoint(a)


@settings(max_examples=500)
@given(box_sets(), box_sets())
def test_intersection_is_the_cells_in_both(a, b):
    for result in _both_ways(intersection, a, b):
        assert (_dense(result) == (_dense(a) & _dense(b))).all()
        assert (result.lo < result.hi).all()
        assert set(result.source.tolist()) <= set(a.source.tolist())


def test_pieces_of_one_box_are_disjoint():
    plate = BoxSet.of([[0, 0, 0, 7, 7, 1]])
    holes = BoxSet.of([[1, 1, 0, 2, 2, 1], [3, 3, 0, 6, 4, 1], [5, 0, 0, 6, 7, 1]])
    pieces = difference(plate, holes)
    assert _disjoint(pieces) and pieces.volume() == 49 - 1 - 3 - 7 + 1


def test_touching_boxes_cut_nothing_and_meet_in_nothing():
    a = BoxSet.of([[0, 0, 0, 2, 2, 2]])
    for touching in ([2, 0, 0, 3, 2, 2], [2, 2, 2, 3, 3, 3], [0, 2, 0, 2, 3, 2]):
        b = BoxSet.of([touching])
        assert [d.volume() for d in _both_ways(difference, a, b)] == [8, 8]
        assert [len(i) for i in _both_ways(intersection, a, b)] == [0, 0]
        assert len(overlapping(a, b)[0]) == 0


def test_coincident_cuts_leave_no_skin():
    a = BoxSet.of([[0, 0, 0, 2, 2, 2]])
    assert [len(d) for d in _both_ways(difference, a, a)] == [0, 0]
    for top in _both_ways(difference, a, BoxSet.of([[0, 0, 0, 2, 2, 1]])):
        assert top.lo.tolist() == [[0, 0, 1]] and top.hi.tolist() == [[2, 2, 2]]


def test_rows_and_arrays_are_one_set():
    a = BoxSet.of([[0, 0, 0, 1, 2, 3], [4, 5, 6, 7, 8, 9]], [3, 1])
    assert a.rows == [(0, 0, 0, 1, 2, 3, 3), (4, 5, 6, 7, 8, 9, 1)]
    b = BoxSet.of_rows(a.rows)
    assert (b.lo == a.lo).all() and (b.hi == a.hi).all() and b.source.tolist() == [3, 1]
    assert len(BoxSet.empty()) == 0 and BoxSet.empty().lo.shape == (0, 3)


def test_small_unions_are_tuples_and_large_ones_arrays():
    cubes = [BoxSet.of_rows([(k, 0, 0, k + 1, 1, 1, k)]) for k in range(boolean.SMALL + 1)]
    small = union(cubes[:-1])
    assert small._rows is not None and small._lo is None
    large = union([small, cubes[-1]])
    assert large._lo is not None and large.source.tolist() == list(range(boolean.SMALL + 1))


def test_a_plate_with_a_grid_of_holes_is_output_sensitive():
    """10^4 holes: O(10^4) pieces, and only the 10^4 plate-hole pairs are ever tested."""
    k = 100
    plate = BoxSet.of([[0, 0, 0, 2 * k + 1, 2 * k + 1, 1]])
    holes = BoxSet.of(
        [[2 * i + 1, 2 * j + 1, 0, 2 * i + 2, 2 * j + 2, 1] for i in range(k) for j in range(k)]
    )
    assert len(overlapping(plate, holes)[0]) == k * k
    pieces = difference(plate, holes)
    assert pieces.volume() == (2 * k + 1) ** 2 - k * k
    assert len(pieces) <= 2 * k * k


def test_union_keeps_every_box_in_order():
    a, b = BoxSet.of([[0, 0, 0, 1, 1, 1]], [5]), BoxSet.of([[0, 0, 0, 2, 2, 2]], [7])
    both = union([a, BoxSet.empty(), b])
    assert both.source.tolist() == [5, 7] and both.volume() == 9
