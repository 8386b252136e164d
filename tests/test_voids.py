"""Empty regions outside a layer of rectangles, against labelling the cells of a grid."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from reeb_scad.connectivity import label_components
from reeb_scad.sweep.fans import NE, NW, SE, SW
from reeb_scad.sweep.voids import Voids, WindowVoids, carried_region


def _grid_holes(rects):
    """Per cell of the grid of distinct coordinates (with a ring outside): hole corner or None."""
    xs, ys = np.unique(rects[:, :, 0]), np.unique(rects[:, :, 1])
    nx, ny = len(xs) + 1, len(ys) + 1  # cell i spans xs[i - 1] .. xs[i]
    covered = np.zeros((nx, ny), bool)
    for (x0, y0), (x1, y1) in rects:
        i0, i1 = np.searchsorted(xs, [x0, x1])
        j0, j1 = np.searchsorted(ys, [y0, y1])
        covered[i0 + 1 : i1 + 1, j0 + 1 : j1 + 1] = True
    ids = np.arange(nx * ny).reshape(nx, ny)
    pairs = []
    for a, b in ((ids[:-1], ids[1:]), (ids[:, :-1], ids[:, 1:])):
        keep = ~covered.ravel()[a.ravel()] & ~covered.ravel()[b.ravel()]
        pairs.append(np.stack([a.ravel()[keep], b.ravel()[keep]], 1))
    labels = label_components(nx * ny, np.concatenate(pairs)).reshape(nx, ny)
    holes = {}
    for i in range(nx):
        for j in range(ny):
            if covered[i, j]:
                continue
            outside = i in (0, nx - 1) or j in (0, ny - 1)
            corner = None if outside else (float(xs[i - 1]), float(ys[j - 1]))
            holes.setdefault(labels[i, j], []).append(corner)
    result = np.full((nx, ny), None, object)
    for i in range(nx):
        for j in range(ny):
            if covered[i, j]:
                result[i, j] = False
            else:
                cells = holes[labels[i, j]]
                result[i, j] = None if None in cells else min(cells)
    return xs, ys, result


@st.composite
def layers(draw):
    count = draw(st.integers(1, 14))
    rects = []
    for _ in range(count):
        x, y = draw(st.integers(0, 8)), draw(st.integers(0, 8))
        w, h = draw(st.integers(1, 5)), draw(st.integers(1, 5))
        rects.append(((x, y), (x + w, y + h)))
    return np.array(rects, float) / draw(st.sampled_from([1, 2, 3]))


@settings(max_examples=300)
@given(layers())
def test_every_cell_finds_its_hole_and_lowest_corner(rects):
    voids = Voids(rects)
    xs, ys, expected = _grid_holes(rects)
    for i, j, x, y, quadrant in _cells_and_vertices(xs, ys):
        assert voids.lowest_corner(x, y, quadrant) == expected[i, j], (i, j, quadrant)


def _cells_and_vertices(xs, ys):
    """Each cell of the grid with a ring outside, asked through a vertex of each
    kind and through its middle (on no coordinate of the grid)."""
    nx, ny = len(xs) + 1, len(ys) + 1
    for i in range(nx):
        for j in range(ny):
            # Cell (i, j) is north-east of vertex (xs[i-1], ys[j-1]), south-west
            # of (xs[i], ys[j]), and so on.
            x_lo = xs[i - 1] if i > 0 else xs[0] - 1
            x_hi = xs[i] if i < nx - 1 else xs[-1] + 1
            y_lo = ys[j - 1] if j > 0 else ys[0] - 1
            y_hi = ys[j] if j < ny - 1 else ys[-1] + 1
            asked = [(x_lo, y_lo, NE), (x_hi, y_hi, SW), (x_lo, y_hi, SE), (x_hi, y_lo, NW)]
            asked += [((x_lo + x_hi) / 2, (y_lo + y_hi) / 2, q) for q in (SW, SE, NE, NW)]
            for x, y, quadrant in asked:
                yield i, j, float(x), float(y), quadrant


@st.composite
def changed_layers(draw):
    """A layer, and the rectangles it loses and gains to make a second one."""
    pool = draw(layers())
    count = len(pool)
    first = draw(st.sets(st.integers(0, count - 1), min_size=1))
    flips = draw(st.sets(st.integers(0, count - 1), max_size=3))
    second = first ^ flips or first
    return pool, sorted(first), sorted(second)


@settings(max_examples=300)
@given(changed_layers())
def test_a_region_carried_from_another_layer_is_the_region_there(case):
    pool, first, second = case
    lost = pool[sorted(set(first) - set(second))].reshape(-1, 4).tolist()
    gained = pool[sorted(set(second) - set(first))].reshape(-1, 4).tolist()
    voids = Voids(pool[first])
    xs, ys, expected = _grid_holes(pool[second])
    for i, j, x, y, quadrant in _cells_and_vertices(xs, ys):
        if expected[i, j] is False:
            continue  # only empty cells are asked
        told, corner = carried_region(voids, lost, gained, x, y, quadrant)
        if told:
            assert corner == expected[i, j], (i, j, quadrant)
        else:  # nothing changed near a region of the first layer: it is told
            assert lost or gained, (i, j, quadrant)


@settings(max_examples=150, deadline=None)
@given(layers(), st.sampled_from([0.3, 0.7, 1.5, 3.0]))
def test_a_region_told_in_a_window_is_the_region_of_the_whole_layer(rects, reach):
    xs, ys, expected = _grid_holes(rects)
    windows: dict = {}  # one window around each point asked
    outside = 0
    for i, j, x, y, quadrant in _cells_and_vertices(xs, ys):
        if expected[i, j] is False:
            continue  # only empty cells are asked
        if (x, y) not in windows:
            windows[x, y] = WindowVoids(rects, [x - reach, y - reach], [x + reach, y + reach])
        told, corner = windows[x, y].region(x, y, quadrant)
        if told:
            assert corner == expected[i, j], (i, j, quadrant)
            outside += corner is None
    # Cells of the ring outside every rectangle let a straight line out.
    assert outside


def test_regions_meeting_only_outside_the_window_are_apart():
    # A hole closed at (2, 2) by two rectangles meeting corner to corner; the
    # window around that corner sees the hole and the outside, both at its edge.
    rects = np.array(
        [[[0, 0], [2, 1]], [[0, 0], [1, 2]], [[2, 0], [3, 2]], [[0, 2], [2, 3]]], float
    )
    window = WindowVoids(rects, [1.7, 1.7], [2.3, 2.3])
    assert window.region(2.0, 2.0, SW) == (False, None)  # walled in beyond the window
    assert window.region(2.0, 2.0, NE) == (True, None)  # a line runs out north-east
    assert WindowVoids(rects, [0.5, 0.5], [2.5, 2.5]).region(2.0, 2.0, SW) == (True, (1.0, 1.0))


def test_a_region_at_the_window_edge_with_no_way_out_is_not_told():
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    window = WindowVoids(np.array(ring, float), [1.5, 1.5], [2.5, 2.5])
    assert window.region(2.0, 2.0, NE) == (False, None)  # the hole is wider than the window
    assert WindowVoids(np.array(ring, float), [0.5, 0.5], [4.5, 3.5]).region(2.0, 2.0, NE) == (
        True,
        (1.0, 1.0),
    )


def test_a_hole_cut_in_two_keeps_the_part_holding_the_cell():
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    voids = Voids(np.array(ring, float))
    bar = [2.0, 1.0, 3.0, 3.0]  # splits the hole (1..4, 1..3) into two
    assert carried_region(voids, [], [bar], 3.5, 2.0, NE) == (True, (3.0, 1.0))
    assert carried_region(voids, [], [bar], 1.5, 2.0, NE) == (True, (1.0, 1.0))
    # A lost wall may open the hole: not told.
    assert carried_region(voids, [[4.0, 1.0, 5.0, 3.0]], [], 1.5, 2.0, NE) == (False, None)


def test_a_hole_is_cut_in_two_across_a_narrow_neck():
    # Slabs 1..2 and 3..4 are alike, with a narrower one between: not one cell.
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    voids = Voids(np.array(ring + [[[2, 2], [3, 3]]], float))
    neck = [2.0, 1.0, 3.0, 2.0]
    assert carried_region(voids, [], [neck], 3.5, 2.0, NE) == (True, (3.0, 1.0))
    assert carried_region(voids, [], [neck], 1.5, 2.0, NE) == (True, (1.0, 1.0))


def test_parts_of_a_cut_hole_meeting_at_a_point_are_apart():
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    voids = Voids(np.array(ring, float))
    cuts = [[2.0, 1.0, 3.0, 2.0], [1.0, 2.0, 2.0, 3.0]]  # leave (1..2, 1..2) alone
    assert carried_region(voids, [], cuts, 1.5, 1.5, NE) == (True, (1.0, 1.0))
    assert carried_region(voids, [], cuts, 3.5, 2.5, NE) == (True, (2.0, 2.0))


def test_a_cut_hole_is_cornered_at_its_lowest_cell_in_its_leftmost_column():
    # The hole's leftmost column has a wide cell low down and a narrow one above.
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    walls = [[[1, 1.5], [2, 2]], [[2, 1.5], [3, 1.75]]]
    voids = Voids(np.array(ring + walls, float))
    cells, _ = voids.cells(voids.region(1.5, 1.2, NE))
    assert [1.0, 1.0, 3.0, 1.5] in cells and [1.0, 2.0, 2.0, 3.0] in cells
    told = carried_region(voids, [], [[3.5, 2.5, 4.0, 3.0]], 3.2, 1.2, NE)
    assert told == (True, (1.0, 1.0))


def test_the_outside_stays_unbounded_unless_a_rectangle_gained_meets_it():
    ring = [[[0, 0], [5, 1]], [[0, 3], [5, 4]], [[0, 1], [1, 3]], [[4, 1], [5, 3]]]
    voids = Voids(np.array(ring, float))
    assert carried_region(voids, [[0.0, 0.0, 5.0, 1.0]], [], -1.0, 2.0, NE) == (True, None)
    assert carried_region(voids, [], [[2.0, 2.0, 3.0, 3.0]], -1.0, 2.0, NE) == (True, None)
    assert carried_region(voids, [], [[-3.0, 0.0, 0.0, 4.0]], -3.5, 2.0, NE) == (False, None)


def test_a_frame_has_one_hole_cornered_inside_it():
    frame = np.array(
        [[[0, 0], [3, 1]], [[0, 2], [3, 3]], [[0, 1], [1, 2]], [[2, 1], [3, 2]]], float
    )
    voids = Voids(frame)
    assert voids.lowest_corner(1.0, 1.0, NE) == (1.0, 1.0)
    assert voids.lowest_corner(-1.0, 0.5, NE) is None
    assert voids.lowest_corner(0.0, 0.0, NE) is False


def test_a_pinwheel_closes_a_hole():
    rects = np.array(
        [[[0, 0], [2, 1]], [[2, 0], [3, 2]], [[1, 2], [3, 3]], [[0, 1], [1, 3]]], float
    )
    voids = Voids(rects)
    assert voids.lowest_corner(1.0, 1.0, NE) == (1.0, 1.0)
    assert voids.lowest_corner(2.0, 2.0, SW) == (1.0, 1.0)


def test_empty_cells_meeting_at_a_covered_corner_are_apart():
    # A ring whose hole is cut in two by squares meeting corner to corner.
    ring = [[[0, 0], [4, 1]], [[0, 3], [4, 4]], [[0, 1], [1, 3]], [[3, 1], [4, 3]]]
    rects = np.array(ring + [[[1, 1], [2, 2]], [[2, 2], [3, 3]]], float)
    voids = Voids(rects)
    assert voids.lowest_corner(1.0, 2.0, NE) == (1.0, 2.0)
    assert voids.lowest_corner(2.0, 1.0, NE) == (2.0, 1.0)
