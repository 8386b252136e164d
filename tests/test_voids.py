"""Empty regions outside a layer of rectangles, against labelling the cells of a grid."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from reeb_scad.connectivity import label_components
from reeb_scad.sweep.fans import NE, NW, SE, SW
from reeb_scad.sweep.voids import Voids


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
    nx, ny = expected.shape
    for i in range(nx):
        for j in range(ny):
            # Cell (i, j) is north-east of vertex (xs[i-1], ys[j-1]), south-west
            # of (xs[i], ys[j]), and so on; ask through a vertex of each kind.
            x_lo = xs[i - 1] if i > 0 else xs[0] - 1
            x_hi = xs[i] if i < nx - 1 else xs[-1] + 1
            y_lo = ys[j - 1] if j > 0 else ys[0] - 1
            y_hi = ys[j] if j < ny - 1 else ys[-1] + 1
            for x, y, quadrant in (
                (x_lo, y_lo, NE),
                (x_hi, y_hi, SW),
                (x_lo, y_hi, SE),
                (x_hi, y_lo, NW),
            ):
                assert voids.lowest_corner(x, y, quadrant) == expected[i, j], (i, j, quadrant)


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
