"""Naming the loops that reach the edge of an event's window, without following them.

In a window the surface's walls are cut by the edge into pieces.  Each piece
is a path of walls between the cells of a component P of the cross-section
and the cells of an empty region V.  The walls between P and V form one
loop when no vertex of that loop has two covered cells meeting only at a
corner: P's outer loop if V surrounds P, else the loop of the hole of P that
holds V.  Whichever surrounds the other reaches further west (or as far,
and further south), so the lowest corners of P (the lowest corner of its
rectangles) and of V (:class:`~reeb_scad.sweep.voids.Voids`) say which loop
it is, and give its key: the outer loop's lowest corner is P's, a hole's is
V's.  A loop through a vertex where two covered cells meet only at a corner
borders an empty cell there that lies in V; where there is none, the loop
has no such vertex.

Labelling a layer's empty regions costs milliseconds, more as the layer
grows.  A cell's region is first tried along a straight line out, then told
by the layer labelled last where the boxes gained and lost since allow
(:class:`LastVoids`), then by the rectangles in a window around the event's
(:class:`~reeb_scad.sweep.voids.WindowVoids`), whose cost does not grow with
the layer; only what none of these tell is labelled.
"""

from __future__ import annotations

import numpy as np

from reeb_scad.connectivity import UnionFind
from reeb_scad.sweep.fans import NE, NW, SE, SW
from reeb_scad.sweep.levels import Level
from reeb_scad.sweep.voids import Voids, WindowVoids, carried_region

WIDER_WINDOW = 1.0  # regions are told in the event's window widened by this many sizes a side
WINDOW_VOIDS_FROM = 300  # rectangles in a layer: smaller layers are cheaper to label whole

NE_MASK = 4  # an outer loop's lowest corner bounds the north-east cell only
HOLE_MASK = 0b1011  # a hole's lowest corner bounds the three cells but the north-east one


class LastVoids:
    """The empty regions of the layer labelled last, to tell regions of the next layers.

    Layers are sorted arrays of box numbers into ``rects``.  Consecutive
    layers of a big group differ by a few boxes, and what the last labelling
    tells of a layer (:func:`~reeb_scad.sweep.voids.carried_region`) often
    spares labelling it.
    """

    def __init__(self, rects: np.ndarray) -> None:
        self.rects = rects
        self.last: tuple[int, np.ndarray, Voids] | None = None  # (serial, boxes, voids)

    def add(self, boxes: np.ndarray, voids: Voids) -> None:
        self.last = (self.last[0] + 1 if self.last else 0, boxes, voids)

    def region(self, boxes: np.ndarray, x: float, y: float, quadrant: int, changes: dict):
        """What the last labelling tells of the region of layer ``boxes`` holding the
        empty cell at ``quadrant`` of (x, y): ``(True, its lowest corner)``, the
        corner ``None`` for the unbounded region, or ``(False, None)``.

        ``changes`` keeps the rectangles lost and gained since the layer
        labelled last (by its serial number), for the next cell of the same
        layer.
        """
        if self.last is None:
            return False, None
        serial, other, voids = self.last
        if serial not in changes:
            changes[serial] = (
                self.rects[_minus(other, boxes)].reshape(-1, 4).tolist(),
                self.rects[_minus(boxes, other)].reshape(-1, 4).tolist(),
            )
        lost, gained = changes[serial]
        return carried_region(voids, lost, gained, x, y, quadrant)


def _minus(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The numbers of sorted ``a`` not in sorted ``b`` (both without repeats)."""
    if not len(b):
        return a
    at = np.searchsorted(b, a)
    at[at == len(b)] = 0
    return a[b[at] != a]


class Layer:
    """A group's rectangles just below or just above an event, with their pieces.

    ``labels`` are the rectangles' components through area.  ``tied``, when
    given, marks the rectangles that may have a corner on another's opposite
    corner (:func:`corner_ties`): only those are tried for pinches.  With
    ``boxes`` (the rectangles' numbers, sorted) and ``last``, empty regions
    may be told from the layer labelled last before this one's are labelled.
    What naming loops needs of the layer is computed when first asked for.
    """

    def __init__(
        self,
        rects: np.ndarray,
        labels: np.ndarray,
        tied: np.ndarray | None = None,
        boxes: np.ndarray | None = None,
        last: LastVoids | None = None,
    ):
        self.rects, self.labels, self.tied = rects, labels, tied
        self.boxes, self.last = boxes, last
        self._changes: dict = {}  # the rectangles lost and gained since the last labelling
        self._lowest: list | None = None
        self._voids: Voids | None = None
        self._pinched: dict | None = None
        self._window: tuple | None = None  # (window, WindowVoids) last asked

    @property
    def pieces(self) -> int:
        return int(self.labels.max()) + 1 if len(self.labels) else 0

    @property
    def lowest(self) -> list:
        """Each piece's lowest corner (x, then y), by label."""
        if self._lowest is None:
            rects, labels = self.rects, self.labels
            order = np.lexsort((rects[:, 0, 1], rects[:, 0, 0], labels))
            first = order[np.r_[True, labels[order][1:] != labels[order][:-1]]]
            self._lowest = [tuple(p) for p in rects[first, 0].tolist()]
        return self._lowest

    @property
    def voids(self) -> Voids:
        if self._voids is None:
            self._voids = Voids(self.rects)
            if self.last is not None:
                self.last.add(self.boxes, self._voids)
        return self._voids

    def told_region(self, x: float, y: float, quadrant: int) -> tuple[bool, tuple | None]:
        """``(True, lowest corner)`` of the region holding an empty cell (``None`` for
        the unbounded one) if the layer labelled last tells it; else ``(False, None)``."""
        if self._voids is not None or self.last is None:
            return False, None
        return self.last.region(self.boxes, x, y, quadrant, self._changes)

    def window_region(self, x: float, y: float, quadrant: int, window) -> tuple[bool, tuple | None]:
        """``(True, lowest corner)`` of the region holding an empty cell if the
        rectangles in ``window`` widened tell it (:class:`~reeb_scad.sweep.voids.WindowVoids`);
        else ``(False, None)``.  Only big layers are tried: labelling a small
        one whole costs about as much as a window."""
        if self._voids is not None or len(self.rects) < WINDOW_VOIDS_FROM:
            return False, None
        lo, hi = window
        key = (*lo.tolist(), *hi.tolist())
        if self._window is None or self._window[0] != key:
            margin = WIDER_WINDOW * float((hi - lo).max())
            self._window = (key, WindowVoids(self.rects, lo - margin, hi + margin))
        return self._window[1].region(x, y, quadrant)

    @property
    def pinched(self) -> dict:
        """The vertices where two covered cells meet only at a corner, by the pieces there.

        Maps a piece's label to ``(x, y, empty quadrants)`` of each such
        vertex.  It is the north-east corner of one rectangle and the
        south-west corner of another (or north-west and south-east), so only
        those are tried.
        """
        if self._pinched is None:
            self._pinched = {}
            rects = self.rects
            tried_rects = rects if self.tied is None else rects[self.tied]
            if not len(tried_rects):
                return self._pinched
            (x0, y0), (x1, y1) = tried_rects[:, 0].T, tried_rects[:, 1].T
            tried = np.concatenate(
                [
                    np.intersect1d(x1 + 1j * y1, x0 + 1j * y0),
                    np.intersect1d(x0 + 1j * y1, x1 + 1j * y0),
                ]
            )
            for x, y in zip(tried.real.tolist(), tried.imag.tolist()):
                cover = [covering(rects, x, y, q) for q in (SW, SE, NE, NW)]
                sw, se, ne, nw = (bool(c.any()) for c in cover)
                if sw == ne != se == nw:
                    empty = (SE, NW) if sw else (SW, NE)
                    for label in set(
                        self.labels[cover[0] | cover[1] | cover[2] | cover[3]].tolist()
                    ):
                        self._pinched.setdefault(label, []).append((x, y, empty))
        return self._pinched


def corner_ties(rects: np.ndarray) -> np.ndarray:
    """Which of ``rects`` have a corner where another has the opposite corner.

    Only these can meet another rectangle at a corner alone (a covered cell's
    corner there is its rectangle's corner), so only these are tried for
    pinches; on models without exact ties there are none.
    """
    (x0, y0), (x1, y1) = rects[:, 0].T, rects[:, 1].T
    sw, ne, nw, se = x0 + 1j * y0, x1 + 1j * y1, x0 + 1j * y1, x1 + 1j * y0
    return np.isin(sw, ne) | np.isin(ne, sw) | np.isin(nw, se) | np.isin(se, nw)


def covering(rects: np.ndarray, x: float, y: float, quadrant: int) -> np.ndarray:
    """Which of ``rects`` cover the cell at ``quadrant`` of the vertex (x, y)."""
    column, row = _spanning(rects, x, y, quadrant)
    return column & row


def escapes(rects: np.ndarray, x: float, y: float, quadrant: int) -> bool:
    """Whether a straight line runs from the empty cell at ``quadrant`` of (x, y) to
    infinity (west, east, south or north) without meeting ``rects``: then the cell
    is in the unbounded empty region.  A quick test before labelling the empty regions.
    """
    column, row = _spanning(rects, x, y, quadrant)
    lo = rects[:, 0]
    # The rectangles across the cell's row lie west of it or east of it.
    west = lo[:, 0] < x if quadrant in (SW, NW) else lo[:, 0] <= x
    south = lo[:, 1] < y if quadrant in (SW, SE) else lo[:, 1] <= y
    return not (
        (row & west).any()
        and (row & ~west).any()
        and (column & south).any()
        and (column & ~south).any()
    )


def _spanning(rects: np.ndarray, x: float, y: float, quadrant: int):
    """Which of ``rects`` span the column, and which the row, of the cell at ``quadrant``."""
    lo, hi = rects[:, 0], rects[:, 1]
    if quadrant in (SW, NW):
        column = (lo[:, 0] < x) & (x <= hi[:, 0])
    else:
        column = (lo[:, 0] <= x) & (x < hi[:, 0])
    if quadrant in (SW, SE):
        row = (lo[:, 1] < y) & (y <= hi[:, 1])
    else:
        row = (lo[:, 1] <= y) & (y < hi[:, 1])
    return column, row


def name_crossing(level: Level, layers: tuple[Layer, Layer], window) -> Level | None:
    """``level`` with its loops that reach the window's edge named, or None.

    ``layers`` are the group's below and above the event; ``window`` is
    ``(lo, hi)``.  None when a loop may pass a vertex where two covered
    cells meet only at a corner, or when the count of holes the Euler
    characteristic gives is not met (a check): then the group is to be
    computed whole.
    """
    lo, hi = window
    joined = UnionFind()  # level components joined by the loops they share
    named: tuple[dict, dict] = ({}, {})  # per side: loop key -> a component it is in
    for side, comp, (x, y, mask) in level.crossing:
        east, west = bool(x < hi[0]), bool(x > lo[0])
        north, south = bool(y < hi[1]), bool(y > lo[1])
        inside = (west and south) | (east and south) << 1 | (east and north) << 2
        inside |= (west and north) << 3  # the vertex's quadrants in the window
        solid, empty = mask & inside, ~mask & inside
        if not solid or not empty:
            return None
        layer = layers[side]
        cover = np.flatnonzero(covering(layer.rects, x, y, _lowest_bit(solid)))
        if not len(cover):  # cannot happen: the cell is covered in the window
            return None
        label = int(layer.labels[cover[0]])
        quadrant = _lowest_bit(empty)
        pinches = layer.pinched.get(label, ())
        told, hole = False, None
        if not pinches:
            if escapes(layer.rects, x, y, quadrant):
                told = True  # the cell is in the unbounded region: an outer loop
            else:
                told, hole = layer.told_region(x, y, quadrant)
                if not told:
                    told, hole = layer.window_region(x, y, quadrant, window)
        if not told:
            voids = layer.voids
            region = voids.region(x, y, quadrant)
            if region is None:  # cannot happen: the cell is empty in the window
                return None
            # A loop through a pinch borders an empty cell there in its region.
            for px, py, quadrants in pinches:
                if any(voids.region(px, py, q) == region for q in quadrants):
                    return None
            hole = voids.hole_corner(region)
        piece = layer.lowest[label]
        if hole is None or hole < piece:
            key = (*piece, NE_MASK)
        elif hole > piece:
            key = (*hole, HOLE_MASK)
        else:
            return None
        if key in named[side]:
            joined.parent[joined.find(comp)] = joined.find(named[side][key])
        else:
            named[side][key] = comp

    # Loops no face meets are the same on both sides, so the loops listed
    # must account for the change in holes: pieces less Euler characteristic.
    holes = [sum(k[2] != NE_MASK for k in [*level.keys[s], *named[s]]) for s in (0, 1)]
    if holes[1] - holes[0] != layers[1].pieces - layers[0].pieces - level.euler_change:
        return None

    result = Level(keys=(list(level.keys[0]), list(level.keys[1])), euler_change=level.euler_change)
    for comp, (below, above, xy) in level.components.items():
        entry = result.components.setdefault(joined.find(comp), [[], [], xy])
        entry[0].extend(below)
        entry[1].extend(above)
        entry[2] = entry[2] or xy
    for side in (0, 1):
        for key, comp in named[side].items():
            entry = result.components[joined.find(comp)]
            entry[side].append(len(result.keys[side]))
            entry[2] = entry[2] or key[:2]
            result.keys[side].append(key)
    return result


def _lowest_bit(mask: int) -> int:
    """The first quadrant in a mask of quadrants."""
    return (mask & -mask).bit_length() - 1
