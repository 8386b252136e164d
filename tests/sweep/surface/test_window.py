"""The boundary inside a window: chains below and above a height, and level components."""

import numpy as np

from reeb_scad.sweep.surface.window import window_level, window_levels

NONE = np.empty((0, 2, 2))
SQUARE = np.array([[[0, 0], [1, 1]]], float)
PLATE = np.array([[[0, 0], [3, 3]]], float)
FRAME = np.array([[[0, 0], [3, 1]], [[0, 2], [3, 3]], [[0, 1], [1, 2]], [[2, 1], [3, 2]]], float)


def _area(points):
    """Twice the signed area a closed chain bounds: positive when it runs anticlockwise."""
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:]))


def _corners(chain):
    return sorted(set(chain.points))


def test_a_square_appearing_is_one_anticlockwise_loop_with_its_face():
    level = window_level(NONE, SQUARE, (-1, -1), (2, 2))
    [chain] = level.chains
    assert chain.side == 1 and chain.start is None and chain.end is None
    assert chain.points[0] == chain.points[-1] and _area(chain.points) == 2
    assert _corners(chain) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert level.faced == {chain.component}
    assert level.points == {chain.component: (0.5, 0.5)}


def test_a_frame_on_a_plate():
    """The outer walls below and above meet at t with no face between: one level
    component, no face.  The plate's top in the hole is a face, with the hole's loop."""
    level = window_level(PLATE, FRAME, (-1, -1), (4, 4))
    below = [c for c in level.chains if c.side == 0]
    above = sorted((c for c in level.chains if c.side == 1), key=lambda c: _area(c.points))
    assert len(below) == 1 and len(above) == 2
    hole, outer = above
    assert _area(hole.points) == -2 and _area(outer.points) == 18 == _area(below[0].points)
    assert outer.component == below[0].component != hole.component
    assert level.faced == {hole.component}


def test_rectangles_meeting_at_a_corner_are_two_loops():
    pair = np.array([[[0, 0], [1, 1]], [[1, 1], [2, 2]]], float)
    mirrored = np.array([[[-1, 0], [0, 1]], [[-2, 1], [-1, 2]]], float)
    for rects in (pair, mirrored):  # both diagonals
        level = window_level(NONE, rects, (-3, -1), (3, 3))
        assert len(level.chains) == 2
        assert all(_area(c.points) == 2 and len(_corners(c)) == 4 for c in level.chains)
        assert len({c.component for c in level.chains}) == 2


def test_a_bar_across_a_window_is_cut_at_its_edge():
    """Chains run from edge to edge, covered side on the left; nothing changes."""
    bar = np.array([[[-1, 0], [1, 1]]], float)  # a long bar clipped to the window
    level = window_level(bar, bar, (-1, -1), (1, 2))
    by_side = {(c.side, c.start, c.end) for c in level.chains}
    assert by_side == {
        (0, (-1.0, 0.0), (1.0, 0.0)),  # the south side, going east
        (0, (1.0, 1.0), (-1.0, 1.0)),  # the north side, going west
        (1, (-1.0, 0.0), (1.0, 0.0)),
        (1, (1.0, 1.0), (-1.0, 1.0)),
    }
    assert not level.faced
    # Each side is one level component, its wall below and above meeting at t.
    for start in ((-1.0, 0.0), (1.0, 1.0)):
        assert len({c.component for c in level.chains if c.start == start}) == 1


def test_a_notch_cut_in_a_bar_joins_its_chain_to_a_face():
    bar = np.array([[[-1, 0], [1, 1]]], float)
    notched = np.array([[[-1, 0], [-0.25, 1]], [[0.25, 0], [1, 1]], [[-0.25, 0], [0.25, 0.5]]])
    level = window_level(bar, notched, (-1, -1), (1, 2))
    north = [c for c in level.chains if c.start == (1.0, 1.0)]
    assert [c.side for c in sorted(north, key=lambda c: c.side)] == [0, 1]
    assert len(north[1].points) == 6  # round the notch: four corners between the edges
    assert level.faced == {north[0].component} and north[0].component == north[1].component


def test_windows_computed_together_are_as_computed_alone():
    cases = [
        (NONE, SQUARE, (-1, -1), (2, 2)),
        (PLATE, FRAME, (-1, -1), (4, 4)),
        (PLATE * 5, PLATE * 5 + 1, (-1, -1), (21, 21)),
    ]
    together = window_levels(cases)
    labels = [c.component for level in together for c in level.chains]
    for alone, level in zip((window_level(*case) for case in cases), together):
        assert [(c.side, c.points, c.start, c.end) for c in alone.chains] == [
            (c.side, c.points, c.start, c.end) for c in level.chains
        ]
    # Labels are apart across windows.
    per_window = [{c.component for c in level.chains} for level in together]
    assert sum(map(len, per_window)) == len(set(labels))
