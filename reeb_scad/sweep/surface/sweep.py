"""The exact Reeb graph of the boundary surface, by a sweep over critical heights.

In an open slab between critical heights the level set of the surface is the
set of boundary loops of the cross-section; at a critical height t it is the
horizontal faces at t together with the walls meeting them.  Each loop is an
arc, from the level component it leaves to the one it reaches.

A box that shares area with no other is a surface of its own, a sphere: it
is not swept.  The others are swept with the loops of the cross-section kept
from one height to the next (:mod:`~reeb_scad.sweep.surface.boundary`).  At a height
the cross-section changes only under the boxes that start or end there: each
gets a window a little larger than itself, windows that touch are merged,
and inside them the chains below and above t and the level components at t
are found on a small grid (:mod:`~reeb_scad.sweep.surface.window`), the windows of
many heights together.  The rectangles a window needs are found in grids of
buckets sized to them.  Only the loops that meet a face at t are cut and
joined again; every other loop goes through unchanged, however long it is.
A box that touches no other rectangle where it starts or ends just adds or
drops the loop round it.  A level component with one loop below and one
above is regular and passes the arc on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.connectivity import label_components, ranges
from reeb_scad.contacts import Contacts, touching_pairs
from reeb_scad.gcpause import paused_gc
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.events import add_lone_boxes, by_height
from reeb_scad.sweep.surface.boundary import Boundary
from reeb_scad.sweep.surface.buckets import Buckets, meets
from reeb_scad.sweep.surface.window import levels_of

PROGRESS_EVERY = 2000  # heights between calls of a progress callback

BATCH_RECTS = 20_000  # rectangles of the windows computed together

WINDOW_MARGIN = 0.1  # a window reaches past its box by this share of the box's size


def sweep_surface(
    boxes: np.ndarray, axis: int = 2, *, contacts: Contacts | None = None, progress=None
) -> RawGraph:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring.

    ``contacts`` are :func:`~reeb_scad.contacts.touching_pairs` of the boxes,
    when the caller has them already.

    Examples
    --------
    A square frame lying flat: as a surface, its outer and inner rims are two
    parallel arcs (a loop).

    >>> frame = np.array([[[0, 0, 0], [3, 1, 1]], [[0, 2, 0], [3, 3, 1]],
    ...                   [[0, 0, 0], [1, 3, 1]], [[2, 0, 0], [3, 3, 1]]], float)
    >>> raw = sweep_surface(frame)
    >>> sorted(np.asarray(raw.heights).tolist()), len(raw.arcs)
    ([0.0, 1.0], 2)
    """
    with paused_gc():  # many small objects, no reference cycles
        boxes = np.asarray(boxes, dtype=np.float64)
        pairs, dims = touching_pairs(boxes) if contacts is None else contacts
        # A box sharing area with no other is a surface of its own, a sphere:
        # a minimum, a maximum and one arc, made with numpy.  (Edge and
        # corner contacts join no surfaces.)  The others are swept.
        touched = np.zeros(len(boxes), bool)
        touched[pairs[dims >= 2].ravel()] = True
        raw = _Sweep(boxes[touched], axis).run(progress) if touched.any() else RawGraph()
        add_lone_boxes(raw, boxes[~touched], axis)
        return raw


@dataclass
class _Height:
    """A height waiting in a batch: its windows, or the one box that touches nothing."""

    t: float
    windows: int = 0
    lone: int | None = None  # a rectangle touching nothing: its loop begins or ends


@dataclass
class _Batch:
    """The windows of many heights, computed together: they do not depend on the
    loops.  The rectangles near each window are listed one window after another."""

    heights: list[_Height] = field(default_factory=list)
    near: list[int] = field(default_factory=list)
    counts: list[int] = field(default_factory=list)
    t: list[float] = field(default_factory=list)
    lo: list = field(default_factory=list)
    hi: list = field(default_factory=list)

    def add_window(self, t: float, lo, hi, near: list[int]) -> None:
        self.near.extend(near)
        self.counts.append(len(near))
        self.t.append(t)
        self.lo.append(lo)
        self.hi.append(hi)


class _Sweep:
    """The sweep of boxes that each share area with another."""

    def __init__(self, boxes: np.ndarray, axis: int) -> None:
        n = len(boxes)
        self.axis = axis
        self.plane = plane_axes(axis)
        self.rects = np.ascontiguousarray(boxes[:, :, list(self.plane)])
        self.low_a, self.high_a = boxes[:, 0, axis], boxes[:, 1, axis]
        self.low = self.low_a.tolist()
        self.corners = self.rects.tolist()
        heights = np.unique(np.concatenate([self.low_a, self.high_a]))
        self.heights = heights.tolist()
        order, self.bounds = by_height(
            np.concatenate(
                [np.searchsorted(heights, self.low_a), np.searchsorted(heights, self.high_a)]
            ),
            len(heights),
        )
        self.order = [i % n for i in order]  # the boxes that start or end at each height
        self.boundary = Boundary()
        self.raw = RawGraph()
        self.live: dict[int, int] = {}  # loop number -> the node its arc leaves from

    def run(self, progress) -> RawGraph:
        buckets = Buckets(self.rects)
        low, corners, heights = self.low, self.corners, self.heights
        batch = _Batch()
        for k, t in enumerate(heights):
            if progress is not None and k % PROGRESS_EVERY == 0:
                progress(k, len(heights))
            changed = self.order[self.bounds[k] : self.bounds[k + 1]]
            buckets.add([box for box in changed if low[box] == t])
            if len(changed) == 1:
                found = [window_of(corners[changed[0]], buckets)]
            else:
                found = windows(self.rects, changed, buckets)
            if len(changed) == 1 and _alone(corners, changed[0], found[0][2]):
                batch.heights.append(_Height(t, lone=changed[0]))
            else:
                batch.heights.append(_Height(t, windows=len(found)))
                for lo, hi, near in found:
                    batch.add_window(t, lo, hi, near)
            buckets.remove([box for box in changed if low[box] != t])
            if len(batch.near) > BATCH_RECTS:
                self._apply(batch)
                batch = _Batch()
        self._apply(batch)
        if self.live:
            raise AssertionError(f"{len(self.live)} loops never ended")
        return self.raw

    def _point(self, x: float, y: float, t: float) -> tuple[float, float, float]:
        p = [0.0, 0.0, 0.0]
        p[self.plane[0]], p[self.plane[1]], p[self.axis] = x, y, t
        return (p[0], p[1], p[2])

    def _apply(self, batch: _Batch) -> None:
        """Compute a batch's windows, then apply its heights in turn."""
        seen = _levels(
            self.rects,
            self.low_a,
            self.high_a,
            batch.near,
            batch.counts,
            batch.t,
            batch.lo,
            batch.hi,
        )
        at = 0
        for height in batch.heights:
            if height.lone is not None:
                self._lone(height.lone, height.t)
                continue
            for ended, begun, (x, y) in self.boundary.change(seen[at : at + height.windows]):
                self._node(height.t, ended, begun, (x, y))
            at += height.windows

    def _lone(self, box: int, t: float) -> None:
        """The loop round a rectangle touching nothing begins or ends."""
        (x0, y0), (x1, y1) = self.corners[box]
        centre = self._point((x0 + x1) / 2, (y0 + y1) / 2, t)
        if self.low[box] == t:
            self.live[self.boundary.add_rectangle(x0, y0, x1, y1)] = self.raw.add_node(t, centre)
        else:
            loop = self.boundary.remove_rectangle(x0, y0, x1, y1)
            self.raw.arcs.append((self.live.pop(loop), self.raw.add_node(t, centre)))

    def _node(self, t: float, ended: list[int], begun: list[int], where) -> None:
        """A level component where loops end and begin: a node, unless it is regular."""
        live, raw = self.live, self.raw
        if len(ended) == 1 and len(begun) == 1:
            live[begun[0]] = live.pop(ended[0])
            return
        node = raw.add_node(t, self._point(*where, t))
        raw.arcs.extend((live.pop(loop), node) for loop in ended)
        for loop in begun:
            live[loop] = node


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
    return not any(other != box and meets(corners[other], lo, hi) for other in near)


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
