"""The empty regions of a layer of rectangles: which one a point is in, and its lowest corner.

The plane outside a union of closed rectangles falls into components: the
unbounded one, and holes.  Each slab between consecutive distinct x values
is cut by the rectangles spanning it into intervals of y, covered or empty;
empty intervals of neighbouring slabs that overlap in more than a point are
connected (a point where two rectangles meet corner to corner is covered, so
the empty cells on either side of it are apart).  A hole's lowest corner (x,
then y) is the lower end of its lowest interval in its leftmost slab.  The
work is in the rectangles' spans over the slabs, not in the cells of a grid.

:class:`WindowVoids` labels only the rectangles in a window, and tells what
that shows of the whole layer's regions.
"""

from __future__ import annotations

import numpy as np

from reeb_scad.connectivity import label_components, ranges
from reeb_scad.sweep.fans import NW, SE, SW

WEST, SOUTH = (SW, NW), (SW, SE)  # the quadrants on each side of a vertex


class Voids:
    """The empty components of the plane outside ``rects`` ((k, 2, 2): lower, upper corners)."""

    def __init__(self, rects: np.ndarray) -> None:
        xs = np.unique(rects[:, :, 0])
        ys = np.unique(rects[:, :, 1])
        self.xs, self.ys = xs, ys
        self._cells: dict[int, tuple] = {}
        stride = len(ys) + 2  # one slab's keys: (slab + 1) * stride + (rank + 1)
        self.stride = stride
        r0, r1 = np.searchsorted(ys, rects[:, 0, 1]), np.searchsorted(ys, rects[:, 1, 1])
        by_low = np.argsort(r0, kind="stable")  # so that a stable sort by slab gives (slab, low)
        r0, r1 = r0[by_low], r1[by_low]
        i0 = np.searchsorted(xs, rects[by_low, 0, 0])
        counts = np.searchsorted(xs, rects[by_low, 1, 0]) - i0
        slab = ranges(i0, counts)
        low, high = np.repeat(r0, counts), np.repeat(r1, counts)
        small = slab.astype(np.int16) if len(xs) < 2**15 else slab  # a radix sort
        order = np.argsort(small, kind="stable")
        slab, low, high = slab[order], low[order], high[order]
        # Within a slab the rectangles sorted by their lower ends: an empty
        # interval starts wherever the next lower end passes every upper end
        # so far.  Keys of one slab exceed every key of the slabs before it.
        reach = np.maximum.accumulate((slab + 1) * stride + high + 1) - (slab + 1) * stride - 1
        first = np.r_[True, slab[1:] != slab[:-1]]
        last = np.r_[slab[1:] != slab[:-1], True]
        gap = ~first & (low > np.r_[0, reach[:-1]])
        # Empty intervals (slab, lower rank, upper rank); -1 and len(ys) stand
        # for minus and plus infinity.  Slabs run from -1 (left of all) to
        # len(xs) - 1 (right of all); slabs no rectangle spans are empty.
        spanned = np.zeros(len(xs) + 1, bool)
        spanned[slab + 1] = True
        bare = np.flatnonzero(~spanned) - 1
        top = len(ys)
        i_slab = np.concatenate([slab[first], slab[gap], slab[last], bare])
        i_low = np.concatenate(
            [
                np.full(first.sum(), -1),
                np.r_[0, reach[:-1]][gap],
                reach[last],
                np.full(len(bare), -1),
            ]
        )
        i_high = np.concatenate(
            [low[first], low[gap], np.full(last.sum(), top), np.full(len(bare), top)]
        )
        keys = (i_slab + 1) * stride + i_low + 1
        order = np.argsort(keys)
        self.slab, self.low, self.high = i_slab[order], i_low[order], i_high[order]
        self.low_keys = keys[order]
        high_keys = (self.slab + 1) * stride + self.high + 1
        # Intervals of slab s + 1 overlapping one of slab s: from the first
        # whose upper end is above its lower end to the last whose lower end
        # is below its upper end.
        start = np.searchsorted(high_keys, self.low_keys + stride, side="right")
        stop = np.searchsorted(self.low_keys, high_keys + stride, side="left")
        counts = np.maximum(stop - start, 0)
        mine = np.repeat(np.arange(len(self.slab)), counts)
        other = ranges(start, counts)
        self.label = label_components(len(self.slab), np.stack([mine, other], axis=1))
        count = int(self.label.max()) + 1 if len(self.label) else 0
        unbounded = np.zeros(count, bool)
        outer = (
            (self.low == -1) | (self.high == top) | (self.slab == -1) | (self.slab == len(xs) - 1)
        )
        unbounded[self.label[outer]] = True
        self.unbounded = unbounded
        lowest = np.argsort(self.label, kind="stable")  # by label, then slab, then low
        firsts = lowest[np.r_[True, self.label[lowest][1:] != self.label[lowest][:-1]]]
        self.corner = np.full((count, 2), np.nan)
        bounded = ~unbounded[self.label[firsts]]
        chosen = firsts[bounded]
        self.corner[self.label[chosen]] = np.stack(
            [xs[self.slab[chosen]], ys[self.low[chosen]]], axis=1
        )

    def region(self, x: float, y: float, quadrant: int) -> int | None:
        """The label of the empty region holding the cell at ``quadrant`` of the vertex (x, y).

        ``None`` when the cell is covered.
        """
        if quadrant in WEST:
            slab = int(np.searchsorted(self.xs, x, side="left")) - 1
        else:
            slab = int(np.searchsorted(self.xs, x, side="right")) - 1
        if quadrant in SOUTH:
            rank = int(np.searchsorted(self.ys, y, side="left")) - 1
        else:
            rank = int(np.searchsorted(self.ys, y, side="right")) - 1
        at = int(np.searchsorted(self.low_keys, (slab + 1) * self.stride + rank + 1, "right")) - 1
        if at < 0 or self.slab[at] != slab or self.high[at] <= rank:
            return None
        return int(self.label[at])

    def hole_corner(self, region: int) -> tuple[float, float] | None:
        """The lowest corner of an empty region; ``None`` for the unbounded one."""
        if self.unbounded[region]:
            return None
        cx, cy = self.corner[region]
        return float(cx), float(cy)

    def cells(self, region: int) -> tuple[list, tuple[float, float, float, float]]:
        """A bounded region as rectangles (x0, y0, x1, y1), and its bounding box.

        The rectangles are its intervals, those alike in neighbouring slabs
        made one; they meet only along vertical sides.
        """
        if region not in self._cells:
            slab, low, high = self._intervals(region)
            order = np.lexsort((slab, high, low))
            slab, low, high = slab[order], low[order], high[order]
            first = np.r_[
                True, (low[1:] != low[:-1]) | (high[1:] != high[:-1]) | (slab[1:] != slab[:-1] + 1)
            ]
            last = np.r_[first[1:], True]
            xs, ys = self.xs, self.ys
            cells = np.stack(
                [xs[slab[first]], ys[low[first]], xs[slab[last] + 1], ys[high[first]]], 1
            )
            box = (
                float(cells[:, 0].min()),
                float(cells[:, 1].min()),
                float(cells[:, 2].max()),
                float(cells[:, 3].max()),
            )
            self._cells[region] = (cells.tolist(), box)
        return self._cells[region]

    def touches(self, region: int, rects: np.ndarray) -> bool:
        """Whether any of ``rects`` ((k, 4): x0, y0, x1, y1, closed) meets a region."""
        slab, low, high = self._intervals(region)
        # The region's intervals, open, with -inf and +inf at the ends.
        xs = np.r_[-np.inf, self.xs, np.inf]
        ys = np.r_[-np.inf, self.ys, np.inf]
        x0, x1, y0, y1 = xs[slab + 1], xs[slab + 2], ys[low + 1], ys[high + 1]
        r = rects[:, :, None]
        return bool(((r[:, 0] < x1) & (r[:, 2] > x0) & (r[:, 1] < y1) & (r[:, 3] > y0)).any())

    def _intervals(self, region: int):
        """A region's intervals: their slabs, lower and upper ranks."""
        mine = self.label == region
        return self.slab[mine], self.low[mine], self.high[mine]

    def lowest_corner(self, x: float, y: float, quadrant: int):
        """The lowest corner of the hole holding the cell at ``quadrant`` of the vertex (x, y).

        ``None`` for the unbounded region; ``False`` when the cell is covered.
        """
        region = self.region(x, y, quadrant)
        return False if region is None else self.hole_corner(region)


def carried_region(
    voids: Voids, lost: list, gained: list, x: float, y: float, quadrant: int
) -> tuple[bool, tuple[float, float] | None]:
    """The region holding an empty cell in a layer that differs from the layer of
    ``voids`` by the rectangles ``lost`` and ``gained`` ((x0, y0, x1, y1) each),
    when ``voids`` tells it without labelling the layer.

    ``(True, lowest corner)`` (the corner ``None`` for the unbounded region),
    or ``(False, None)``.  Let R be the labelled region holding the cell.

    - R unbounded, and no gained rectangle meets it: R is empty in the layer
      too, so the cell's region there is unbounded.  (Lost rectangles only
      join regions.)
    - R a hole, and no lost rectangle touches its bounding box: every
      rectangle walling R in is in the layer, so the cell's region there is
      the part of R outside the gained rectangles that holds the cell.
    """
    region = voids.region(x, y, quadrant)
    if region is None:
        return False, None
    if voids.unbounded[region]:
        if gained and voids.touches(region, np.array(gained)):
            return False, None
        return True, None
    cells, box = voids.cells(region)
    if any(_meets(r, box) for r in lost):
        return False, None
    cuts = [r for r in gained if _meets(r, box)]
    if not cuts:
        return True, voids.hole_corner(region)
    corner = _cut_hole(cells, cuts, x, y, quadrant)
    return (False, None) if corner is None else (True, corner)


def _meets(rect: list, box: tuple) -> bool:
    """Whether two closed rectangles (x0, y0, x1, y1) meet."""
    return rect[0] <= box[2] and rect[2] >= box[0] and rect[1] <= box[3] and rect[3] >= box[1]


def _cut_hole(cells: list, cuts: list, x: float, y: float, quadrant: int):
    """The lowest corner of the part of a hole outside ``cuts`` that holds the cell at
    ``quadrant`` of (x, y); ``None`` if a cut covers that cell.

    The hole is the union of ``cells`` (x0, y0, x1, y1), which meet only
    along vertical sides (:meth:`Voids.cells`).  Each cell is split at the x
    of every side of a cut, and each piece loses the y ranges of the cuts
    spanning it.  Pieces sharing a stretch of a vertical line are connected.
    """
    splits = sorted({c[0] for c in cuts} | {c[2] for c in cuts})
    pieces: list[tuple[float, float, float, float]] = []  # x0, x1, y0, y1
    for cx0, cy0, cx1, cy1 in cells:
        edges = [cx0, *(v for v in splits if cx0 < v < cx1), cx1]
        for sx0, sx1 in zip(edges, edges[1:]):
            spans = sorted(
                (c[1], c[3])
                for c in cuts
                if c[0] <= sx0 and c[2] >= sx1 and c[1] < cy1 and c[3] > cy0
            )
            bottom = cy0
            for lo, hi in spans:
                if lo > bottom:
                    pieces.append((sx0, sx1, bottom, lo))
                bottom = max(bottom, hi)
            if bottom < cy1:
                pieces.append((sx0, sx1, bottom, cy1))
    west, south = quadrant in WEST, quadrant in SOUTH
    start = next(
        (
            k
            for k, (sx0, sx1, py0, py1) in enumerate(pieces)
            if (sx0 < x <= sx1 if west else sx0 <= x < sx1)
            and (py0 < y <= py1 if south else py0 <= y < py1)
        ),
        None,
    )
    if start is None:
        return None
    by_left: dict[float, list[int]] = {}
    by_right: dict[float, list[int]] = {}
    for k, (sx0, sx1, _, _) in enumerate(pieces):
        by_left.setdefault(sx0, []).append(k)
        by_right.setdefault(sx1, []).append(k)
    seen = {start}
    frontier = [start]
    for k in frontier:
        sx0, sx1, py0, py1 = pieces[k]
        for m in (*by_left.get(sx1, ()), *by_right.get(sx0, ())):
            if m not in seen and min(py1, pieces[m][3]) > max(py0, pieces[m][2]):
                seen.add(m)
                frontier.append(m)
    return min((pieces[k][0], pieces[k][2]) for k in seen)


def edges_off_coordinates(rects: np.ndarray, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """The window ``(lo, hi)`` widened by the least amount that puts its edge on no
    coordinate of ``rects``: then no side of a rectangle runs along it."""
    lo, hi = np.array(lo, np.float64), np.array(hi, np.float64)
    for a in (0, 1):
        coords = rects[:, :, a]
        while (coords == lo[a]).any():
            lo[a] = np.nextafter(lo[a], -np.inf)
        while (coords == hi[a]).any():
            hi[a] = np.nextafter(hi[a], np.inf)
    return lo, hi


def clipped_to_window(rects: np.ndarray, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """Which of ``rects`` share area with the window ``(lo, hi)``, and all of them
    clipped to it."""
    inside = ((rects[:, 0] < hi) & (rects[:, 1] > lo)).all(axis=1)
    clipped = np.stack([np.maximum(rects[:, 0], lo), np.minimum(rects[:, 1], hi)], axis=1)
    return inside, clipped


class WindowVoids:
    """What the rectangles in a window tell of the empty regions of a whole layer.

    The empty regions are labelled in the window ``(lo, hi)`` only, its edge
    moved off every coordinate, with a frame just outside it so that regions
    meeting only out there stay apart.  A region that stays away from the edge
    is a hole of the whole layer.  One that reaches the edge is in the
    unbounded region if from some stretch where it meets the edge a straight
    line runs out to infinity past every rectangle (the rectangles outside
    the window too).  Anything else is not told.
    """

    def __init__(self, rects: np.ndarray, lo, hi) -> None:
        lo, hi = edges_off_coordinates(rects, lo, hi)
        self.rects, self.lo, self.hi = rects, lo, hi
        near, clipped = clipped_to_window(rects, lo, hi)
        (x0, y0), (x1, y1) = lo, hi
        d = 1.0 + float(np.abs([*lo, *hi]).max())  # a width no rounding loses
        frame = np.array(
            [
                [[x0 - d, y0 - d], [x1 + d, y0]],
                [[x0 - d, y1], [x1 + d, y1 + d]],
                [[x0 - d, y0 - d], [x0, y1 + d]],
                [[x1, y0 - d], [x1 + d, y1 + d]],
            ]
        )
        self.voids = Voids(np.concatenate([clipped[near], frame]))
        self._told: dict[int, tuple[bool, tuple[float, float] | None]] = {}

    def region(self, x: float, y: float, quadrant: int) -> tuple[bool, tuple[float, float] | None]:
        """``(True, lowest corner)`` of the region holding the empty cell at ``quadrant``
        of (x, y), inside the window (the corner ``None`` for the unbounded
        region), or ``(False, None)`` when the window does not tell it."""
        region = self.voids.region(x, y, quadrant)
        if region is None or self.voids.unbounded[region]:
            return False, None  # covered, or outside the window
        if region not in self._told:
            self._told[region] = self._tell(region)
        return self._told[region]

    def _tell(self, region: int) -> tuple[bool, tuple[float, float] | None]:
        lo, hi, voids = self.lo, self.hi, self.voids
        slab, low, high = voids._intervals(region)
        x0, x1 = voids.xs[slab], voids.xs[slab + 1]
        y0, y1 = voids.ys[low], voids.ys[high]
        at_edge = (x0 == lo[0]) | (x1 == hi[0]) | (y0 == lo[1]) | (y1 == hi[1])
        if not at_edge.any():
            return True, voids.hole_corner(region)
        # From the middle of each stretch of the edge, a line straight out.
        x0, x1, y0, y1 = x0[at_edge], x1[at_edge], y0[at_edge], y1[at_edge]
        mx, my = (x0 + x1) / 2, (y0 + y1) / 2
        (rx0, ry0), (rx1, ry1) = self.rects[:, 0].T[:, :, None], self.rects[:, 1].T[:, :, None]
        rows = (ry0 <= my) & (my <= ry1)
        columns = (rx0 <= mx) & (mx <= rx1)
        west = (x0 == lo[0]) & ~(rows & (rx0 < lo[0])).any(axis=0)
        east = (x1 == hi[0]) & ~(rows & (rx1 > hi[0])).any(axis=0)
        south = (y0 == lo[1]) & ~(columns & (ry0 < lo[1])).any(axis=0)
        north = (y1 == hi[1]) & ~(columns & (ry1 > hi[1])).any(axis=0)
        return (True, None) if (west | east | south | north).any() else (False, None)
