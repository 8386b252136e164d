"""The exact Reeb graph of the boundary surface, by a sweep over critical heights.

In an open slab between critical heights the level set of the surface is the
set of boundary loops of the cross-section; at a critical height t it is the
horizontal faces at t together with the walls meeting them.  Each loop is an
arc, from the level component it leaves to the one it reaches.

A box that shares area with no other is a surface of its own, a sphere: it
is not swept.  The others are swept with the loops of the cross-section kept
from one height to the next (:mod:`reeb_scad.sweep.boundary`).  At a height
the cross-section changes only under the boxes that start or end there: each
gets a window a little larger than itself, windows that touch are merged,
and inside them the chains below and above t and the level components at t
are found on a small grid (:mod:`reeb_scad.sweep.window`), the windows of
many heights together.  The rectangles a window needs are found in grids of
buckets sized to them.  Only the loops that meet a face at t are cut and
joined again; every other loop goes through unchanged, however long it is.
A box that touches no other rectangle where it starts or ends just adds or
drops the loop round it.  A level component with one loop below and one
above is regular and passes the arc on.
"""

from __future__ import annotations

import gc
import math

import numpy as np

from reeb_scad.connectivity import label_components, ranges
from reeb_scad.contacts import touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.boundary import Boundary
from reeb_scad.sweep.solid import add_lone_boxes, by_level
from reeb_scad.sweep.window import levels_of

PROGRESS_EVERY = 2000  # heights between calls of a progress callback

BATCH_RECTS = 20_000  # rectangles of the windows computed together

WINDOW_MARGIN = 0.1  # a window reaches past its box by this share of the box's size


def sweep_surface(boxes: np.ndarray, axis: int = 2, *, contacts=None, progress=None) -> RawGraph:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring.

    ``contacts`` is :func:`~reeb_scad.contacts.touching_pairs` of the boxes,
    when the caller has it already.
    """
    paused = gc.isenabled()
    gc.disable()  # many small objects, no reference cycles
    try:
        boxes = np.asarray(boxes, dtype=np.float64)
        pairs, dims = touching_pairs(boxes) if contacts is None else contacts
        # A box sharing area with no other is a surface of its own, a sphere:
        # a minimum, a maximum and one arc, made with numpy.  (Edge and
        # corner contacts join no surfaces.)  The others are swept.
        touched = np.zeros(len(boxes), bool)
        touched[pairs[dims >= 2].ravel()] = True
        raw = _sweep(boxes[touched], axis, progress) if touched.any() else RawGraph()
        add_lone_boxes(raw, boxes[~touched], axis)
        return raw
    finally:
        if paused:
            gc.enable()


def _sweep(boxes: np.ndarray, axis: int, progress) -> RawGraph:
    n = len(boxes)
    plane = [a for a in range(3) if a != axis]
    rects = np.ascontiguousarray(boxes[:, :, plane])
    low_a, high_a = boxes[:, 0, axis], boxes[:, 1, axis]
    low = low_a.tolist()
    corners = rects.tolist()
    levels = np.unique(np.concatenate([low_a, high_a]))
    heights = levels.tolist()
    order, bounds = by_level(
        np.concatenate([np.searchsorted(levels, low_a), np.searchsorted(levels, high_a)]),
        len(levels),
    )
    order = [i % n for i in order]
    buckets = Buckets(rects)
    boundary = Boundary()
    raw = RawGraph()
    live: dict[int, int] = {}  # loop number -> the node its arc leaves from

    def point(x: float, y: float, t: float) -> tuple[float, float, float]:
        p = [0.0, 0.0, 0.0]
        p[plane[0]], p[plane[1]], p[axis] = x, y, t
        return (p[0], p[1], p[2])

    # The windows of many heights are computed together (they do not depend
    # on the loops), then the heights are applied in turn.
    pending: list[tuple[float, int, int]] = []  # (height, windows, a lone box or -1)
    near_boxes: list[int] = []  # the rectangles near each window, one after another
    near_counts: list[int] = []
    window_t: list[float] = []
    window_lo: list = []
    window_hi: list = []

    def flush() -> None:
        seen = _levels(
            rects, low_a, high_a, near_boxes, near_counts, window_t, window_lo, window_hi
        )
        at = 0
        for t, count, lone in pending:
            if lone >= 0:  # a rectangle touching nothing: its loop begins or ends
                (x0, y0), (x1, y1) = corners[lone]
                centre = point((x0 + x1) / 2, (y0 + y1) / 2, t)
                if low[lone] == t:
                    live[boundary.add_rectangle(x0, y0, x1, y1)] = raw.add_node(t, centre)
                else:
                    loop = boundary.remove_rectangle(x0, y0, x1, y1)
                    raw.arcs.append((live.pop(loop), raw.add_node(t, centre)))
                continue
            for ended, begun, (x, y) in boundary.change(seen[at : at + count]):
                if len(ended) == 1 and len(begun) == 1:
                    live[begun[0]] = live.pop(ended[0])
                    continue
                node = raw.add_node(t, point(x, y, t))
                raw.arcs.extend((live.pop(loop), node) for loop in ended)
                for loop in begun:
                    live[loop] = node
            at += count
        for batch in (pending, near_boxes, near_counts, window_t, window_lo, window_hi):
            batch.clear()

    for level, t in enumerate(heights):
        if progress is not None and level % PROGRESS_EVERY == 0:
            progress(level, len(heights))
        changed = order[bounds[level] : bounds[level + 1]]
        buckets.add([box for box in changed if low[box] == t])
        if len(changed) == 1:
            found = [window_of(corners[changed[0]], buckets)]
        else:
            found = windows(rects, changed, buckets)
        if len(changed) == 1 and _alone(corners, changed[0], found[0][2]):
            pending.append((t, 0, changed[0]))
        else:
            pending.append((t, len(found), -1))
            for lo, hi, near in found:
                near_boxes.extend(near)
                near_counts.append(len(near))
                window_t.append(t)
                window_lo.append(lo)
                window_hi.append(hi)
        buckets.remove([box for box in changed if low[box] != t])
        if len(near_boxes) > BATCH_RECTS:
            flush()
    flush()
    if live:
        raise AssertionError(f"{len(live)} loops never ended")
    return raw


def _levels(rects, low, high, near, counts, t, lo, hi):
    """The levels of a batch of windows, from the rectangles near each."""
    if not counts:
        return []
    near = np.array(near, np.int64)
    owner = np.repeat(np.arange(len(counts)), counts)
    lo, hi = np.array(lo, np.float64), np.array(hi, np.float64)
    t = np.array(t)[owner]
    r = rects[near]
    w_lo, w_hi = lo[owner], hi[owner]
    inside = ((r[:, 0] < w_hi) & (r[:, 1] > w_lo)).all(axis=1)
    clipped = np.stack([np.maximum(r[:, 0], w_lo), np.minimum(r[:, 1], w_hi)], axis=1)
    below, above = inside & (low[near] < t), inside & (high[near] > t)
    return levels_of(
        np.concatenate([clipped[below], clipped[above]]),
        np.repeat([False, True], [int(below.sum()), int(above.sum())]),
        np.concatenate([owner[below], owner[above]]),
        lo,
        hi,
    )


def _alone(corners: list, box: int, near: list[int]) -> bool:
    """Whether no rectangle but the box's own among ``near`` touches it."""
    lo, hi = corners[box]
    return not any(other != box and _meets(corners[other], lo, hi) for other in near)


def _meets(rect, lo, hi) -> bool:
    """Whether the closed rectangle ``rect`` meets the closed window ``(lo, hi)``."""
    (x0, y0), (x1, y1) = rect
    return x0 <= hi[0] and x1 >= lo[0] and y0 <= hi[1] and y1 >= lo[1]


def window_of(rect, buckets: Buckets):
    """The window round one changed rectangle, as :func:`windows` makes them."""
    (x0, y0), (x1, y1) = rect
    margin = WINDOW_MARGIN * max(x1 - x0, y1 - y0)
    return _settled([x0 - margin, y0 - margin], [x1 + margin, y1 + margin], buckets)


def windows(rects: np.ndarray, changed: list[int], buckets: Buckets):
    """Disjoint windows around the rectangles ``changed``, and the rectangles near each.

    Each is ``(lo, hi, numbers of the rectangles touching it)``.  Every changed
    rectangle lies inside one window, away from its edge; no two windows
    touch; and a window's edge lies on no coordinate of a rectangle touching
    it, so the boundary crosses the edge and never runs along it.
    """
    own = rects[changed]
    margin = WINDOW_MARGIN * (own[:, 1] - own[:, 0]).max(axis=1, keepdims=True)
    lo, hi = _merged(own[:, 0] - margin, own[:, 1] + margin)
    while True:
        found = [_settled(lo[k].tolist(), hi[k].tolist(), buckets) for k in range(len(lo))]
        settled_lo = np.array([w[0] for w in found])
        settled_hi = np.array([w[1] for w in found])
        lo, hi = _merged(settled_lo, settled_hi)
        if len(lo) == len(found):  # widening made none touch
            return found


def _settled(lo: list[float], hi: list[float], buckets: Buckets):
    """The window ``(lo, hi)`` widened by the least amount that puts its edge on no
    coordinate of a rectangle touching it, and those rectangles."""
    corners = buckets.corners
    while True:
        near = buckets.touching(lo, hi)
        moved = False
        for a in (0, 1):
            coords = {c[k][a] for c in (corners[box] for box in near) for k in (0, 1)}
            while lo[a] in coords:
                lo[a], moved = math.nextafter(lo[a], -math.inf), True
            while hi[a] in coords:
                hi[a], moved = math.nextafter(hi[a], math.inf), True
        if not moved:
            return lo, hi, near


def _merged(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Windows that touch, directly or through others, merged into their bounding box."""
    while len(lo) > 1:
        # Pairs whose spans in x meet, by a sweep over the sorted low ends.
        order = np.argsort(lo[:, 0], kind="stable")
        lo, hi = lo[order], hi[order]
        stop = np.searchsorted(lo[:, 0], hi[:, 0], side="right")
        counts = np.maximum(stop - np.arange(len(lo)) - 1, 0)
        first = np.repeat(np.arange(len(lo)), counts)
        second = first + 1 + ranges(np.zeros_like(counts), counts)
        meet = (lo[second, 1] <= hi[first, 1]) & (lo[first, 1] <= hi[second, 1])
        if not meet.any():
            break
        labels = label_components(len(lo), np.stack([first[meet], second[meet]], axis=1))
        count = int(labels.max()) + 1
        new_lo = np.full((count, 2), np.inf)
        new_hi = np.full((count, 2), -np.inf)
        np.minimum.at(new_lo, labels, lo)
        np.maximum.at(new_hi, labels, hi)
        lo, hi = new_lo, new_hi
    return lo, hi


class Buckets:
    """The rectangles present, filed in grids of square buckets.

    A rectangle goes to the grid whose buckets are at least as large as it
    (the median rectangle's size times a power of two), so it lies in at most
    two by two of them whatever its size: a base plate under small parts
    costs no more to file than the parts.
    """

    def __init__(self, rects: np.ndarray) -> None:
        self.corners = rects.tolist()
        extent = (rects[:, 1] - rects[:, 0]).max(axis=1)
        base = float(np.median(extent)) if len(extent) else 1.0
        level = np.maximum(0, np.ceil(np.log2(extent / base))).astype(np.int64)
        size = base * np.exp2(level)
        first = np.floor(rects[:, 0] / size[:, None]).astype(np.int64)
        last = np.floor(rects[:, 1] / size[:, None]).astype(np.int64)
        self.level = level.tolist()
        self.spans = np.concatenate([first, last], axis=1).tolist()
        self.sizes = {k: base * 2.0**k for k in set(self.level)}
        self.files: dict[int, dict[tuple[int, int], set[int]]] = {}

    @staticmethod
    def _cells(i0: int, j0: int, i1: int, j1: int):
        return ((i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1))

    def add(self, boxes: list[int]) -> None:
        for box in boxes:
            files = self.files.setdefault(self.level[box], {})
            for cell in self._cells(*self.spans[box]):
                files.setdefault(cell, set()).add(box)

    def remove(self, boxes: list[int]) -> None:
        for box in boxes:
            files = self.files[self.level[box]]
            for cell in self._cells(*self.spans[box]):
                filed = files[cell]
                filed.discard(box)
                if not filed:
                    del files[cell]

    def touching(self, lo, hi) -> list[int]:
        """The rectangles present that meet the closed window ``(lo, hi)``, sorted."""
        found: set[int] = set()
        for level, files in self.files.items():
            size = self.sizes[level]
            i0, j0 = math.floor(lo[0] / size), math.floor(lo[1] / size)
            i1, j1 = math.floor(hi[0] / size), math.floor(hi[1] / size)
            if (i1 - i0 + 1) * (j1 - j0 + 1) <= len(files):
                for cell in self._cells(i0, j0, i1, j1):
                    if cell in files:
                        found.update(files[cell])
            else:  # a window wider than what is filed: look at what is filed
                for (i, j), filed in files.items():
                    if i0 <= i <= i1 and j0 <= j <= j1:
                        found.update(filed)
        corners = self.corners
        return sorted(box for box in found if _meets(corners[box], lo, hi))
