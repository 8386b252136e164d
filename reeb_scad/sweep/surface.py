"""The exact Reeb graph of the boundary surface, by a sweep over critical heights.

In an open slab between critical heights the level set of the surface is the
set of boundary loops of the cross-section; at a critical height t it is the
horizontal faces at t together with the walls meeting them.  Each loop is an
arc, from the level component it leaves to the one it reaches.

Only what an event touches is examined.  At height t the boxes that start or
end there, and everything connected to them at t (through area, below, above
or across the plane t), form a *group*; every other component of the
cross-section goes through t unchanged, and so do its loops.  For a group the
two layers of cells just below and just above t, on the grid of the group's
own coordinates, give the loops below, the loops above and the level
components at t (:mod:`reeb_scad.sweep.levels`).

Loops are carried from one event to the next by a key that does not depend on
which boxes were around when the loop was found: its lowest corner (in x,
then y) and the inside cells it bounds there.  A loop belongs to one solid
component, whose boxes are all in the group whenever the loop is looked at
again, so the key found below t is the key that was stored above the event
that made the loop.  A level component with one loop below and one above is
regular and passes the arc on.

In a big group most loops do not meet the faces at t; the group is first
computed in a window around the boxes that start or end there, which is
exact when every loop meeting those faces closes inside it.  A loop that
reaches the window's edge is named without being followed when it is the
outer loop of a component of the cross-section: that loop's lowest corner
is the lowest corner of the component's rectangles.  Holes are told apart
by their bounding boxes, kept for every live hole, and by the count of holes
the Euler characteristic gives; where a hole's loop may reach the edge, the
window grows round the holes' bounding boxes, and the group is computed
whole only when the window would hold it all.
"""

from __future__ import annotations

import gc

import numpy as np

from reeb_scad.connectivity import UnionFind, label_components
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.fans import NW, SE, SW
from reeb_scad.sweep.levels import ATLAS_CELLS, Level, level_structures
from reeb_scad.sweep.solid import by_level

PROGRESS_EVERY = 50_000  # heights between calls of a progress callback

NE_MASK = 4  # a rectangle's lowest corner has the rectangle in its north-east cell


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
        return _sweep(boxes, axis, pairs, dims, progress)
    finally:
        if paused:
            gc.enable()


def _sweep(boxes: np.ndarray, axis: int, pairs, dims, progress) -> RawGraph:
    n = len(boxes)
    indptr, neighbours = adjacency(n, pairs[dims >= 2])
    ptr, nb = indptr.tolist(), neighbours.tolist()
    plane = [a for a in range(3) if a != axis]
    rects = boxes[:, :, plane]
    low_a, high_a = boxes[:, 0, axis], boxes[:, 1, axis]
    low, high = low_a.tolist(), high_a.tolist()
    corner = rects[:, 0, :].tolist()
    levels = np.unique(np.concatenate([low_a, high_a]))
    heights = levels.tolist()
    # The boxes starting or ending at each level (ends numbered n + box).
    order, bounds = by_level(
        np.concatenate([np.searchsorted(levels, low_a), np.searchsorted(levels, high_a)]),
        len(levels),
    )
    order = [i % n for i in order]
    at = [order[bounds[k] : bounds[k + 1]] for k in range(len(levels))]

    raw = RawGraph()
    live: dict[tuple, int] = {}  # loop key -> the node its arc leaves from
    hole_bounds = HoleBounds()  # of the live holes' loops
    seen = [-1] * n

    def point(x: float, y: float, t: float) -> tuple[float, float, float]:
        p = [0.0, 0.0, 0.0]
        p[plane[0]], p[plane[1]], p[axis] = x, y, t
        return (p[0], p[1], p[2])

    # Events are gathered until their groups fill an atlas; then the level
    # structures of all those groups are computed together and the arcs
    # made, event by event.
    events: list[tuple[float, int | None, int]] = []  # (height, lone box, group index)
    groups: list[tuple] = []  # (rectangles below, above, window or None)
    whole: dict[int, tuple] = {}  # a windowed group's rectangles whole, and its boxes
    local = np.full(n, -1)  # a box's index among the boxes of one layer of a group
    work = 0

    def flush() -> None:
        structures = level_structures(groups)
        for t, seed, index in events:
            if seed is not None:  # a box on its own: a rectangle's loop starts or ends
                x, y = corner[seed]
                key = (x, y, NE_MASK)
                c = rects[seed].mean(axis=0)
                node = raw.add_node(t, point(float(c[0]), float(c[1]), t))
                if low[seed] == t:
                    live[key] = node
                else:
                    raw.arcs.append((live.pop(key), node))
                continue
            level = structures[index]
            if level.crossing:
                level = settle(level, index, t)
            below_keys, above_keys = level.keys
            leaving = [live.pop(key) for key in below_keys]
            for key in below_keys:
                hole_bounds.discard(key)
            for key, bound in zip(above_keys, level.bounds[1]):
                if key[2] != NE_MASK:
                    hole_bounds.add(key, bound)
            for below, above, (x, y) in level.components.values():
                if len(below) == 1 and len(above) == 1:
                    live[above_keys[above[0]]] = leaving[below[0]]
                    continue
                node = raw.add_node(t, point(x, y, t))
                raw.arcs.extend((leaving[b], node) for b in below)
                for a in above:
                    live[above_keys[a]] = node
        events.clear()
        groups.clear()
        whole.clear()

    def settle(level: Level, index: int, t: float) -> Level:
        """A windowed group's level with every loop named: in its window, a wider one, or whole."""
        full, members = whole[index]
        window = groups[index][2]
        g_rects, g_low, g_high = rects[members], low_a[members], high_a[members]
        if len(hole_bounds.crossing(*window)):  # a hole's loop may leave the window
            window = _around_holes(window, hole_bounds, g_rects)
            clipped = None if window is None else _clipped(g_rects, g_low, g_high, t, *window)
            if clipped is None:
                return level_structures([full])[0]
            level = level_structures([clipped])[0]
            if not level.crossing:
                return level
        layers = [in_plane(members[g_low < t]), in_plane(members[g_high > t])]
        return _outer_loops(level, layers) or level_structures([full])[0]

    def in_plane(layer: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The rectangles of the boxes ``layer``, and their components (through area)."""
        local[layer] = np.arange(len(layer))
        starts, counts = indptr[layer], indptr[layer + 1] - indptr[layer]
        total = int(counts.sum())
        ranges = np.repeat(starts - np.cumsum(counts) + counts, counts) + np.arange(total)
        other = local[neighbours[ranges]]
        local[layer] = -1
        mine = np.repeat(np.arange(len(layer)), counts)
        keep = other >= 0
        return rects[layer], label_components(len(layer), np.stack([mine[keep], other[keep]], 1))

    for level, t in enumerate(heights):
        if progress is not None and level % PROGRESS_EVERY == 0:
            progress(level, len(heights))
        for seed in at[level]:
            if seen[seed] == level:
                continue
            seen[seed] = level
            group = [seed]
            for box in group:  # breadth first over contacts present at t
                for other in nb[ptr[box] : ptr[box + 1]]:
                    if seen[other] != level and low[other] <= t <= high[other]:
                        seen[other] = level
                        group.append(other)
            if len(group) == 1:
                events.append((t, seed, -1))
                continue
            members = np.array(group)
            g_low, g_high = low_a[members], high_a[members]
            full = (rects[members[g_low < t]], rects[members[g_high > t]], None)
            windowed = (
                _windowed(rects[members], g_low, g_high, t) if len(group) >= WINDOW_FROM else None
            )
            if windowed is not None:
                whole[len(groups)] = (full, members)
            groups.append(windowed or full)
            events.append((t, None, len(groups) - 1))
            work += (2 * len(groups[-1][0]) + 2 * len(groups[-1][1]) + 2) ** 2
        if work > ATLAS_CELLS:
            flush()
            work = 0
    flush()
    if live:
        raise AssertionError(f"{len(live)} loops never ended")
    return raw


WINDOW_MARGIN = 1.0  # the window around an event's boxes, in multiples of their extent
WINDOW_FROM = 24  # boxes in a group: smaller groups are cheaper to compute whole


def _windowed(rects: np.ndarray, low: np.ndarray, high: np.ndarray, t: float):
    """A group's rectangles clipped to a window around the boxes that start or end at t.

    Everything that changes at t (the faces at t) lies inside the window,
    away from its edge.  Loops that meet those faces and close inside the
    window are found exactly there.  ``None`` when the window would hold the
    whole group.
    """
    changing = rects[(low == t) | (high == t)]
    lo, hi = changing[:, 0].min(axis=0), changing[:, 1].max(axis=0)
    margin = WINDOW_MARGIN * float((hi - lo).max())
    return _clipped(rects, low, high, t, lo - margin, hi + margin)


def _clipped(rects, low, high, t, lo, hi):
    """A group's rectangles clipped to the window ``(lo, hi)``; None if it holds them all."""
    inside = ((rects[:, 0] < hi) & (rects[:, 1] > lo)).all(axis=1)
    if inside.all() and (rects[:, 0] >= lo).all() and (rects[:, 1] <= hi).all():
        return None
    clipped = np.stack([np.maximum(rects[:, 0], lo), np.minimum(rects[:, 1], hi)], axis=1)
    below, above = inside & (low < t), inside & (high > t)
    return clipped[below], clipped[above], (lo, hi)


class HoleBounds:
    """The bounding boxes ``(x0, y0, x1, y1)`` of live holes' loops, by loop key.

    Kept in one array (freed rows reused) so that a window is checked
    against all of them at once.
    """

    def __init__(self) -> None:
        self.rows: dict[tuple, int] = {}
        self.bounds = np.full((16, 4), np.nan)  # nan rows are free: every comparison fails
        self.free = list(range(len(self.bounds) - 1, -1, -1))

    def add(self, key: tuple, bound: tuple) -> None:
        if not self.free:
            grown = len(self.bounds)
            self.bounds = np.concatenate([self.bounds, np.full((grown, 4), np.nan)])
            self.free.extend(range(2 * grown - 1, grown - 1, -1))
        row = self.rows[key] = self.free.pop()
        self.bounds[row] = bound

    def discard(self, key: tuple) -> None:
        row = self.rows.pop(key, None)
        if row is not None:
            self.bounds[row] = np.nan
            self.free.append(row)

    def crossing(self, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        """The bounding boxes that meet the window ``(lo, hi)`` without lying inside it."""
        b = self.bounds
        meets = (b[:, :2] <= hi).all(axis=1) & (b[:, 2:] >= lo).all(axis=1)
        inside = (b[:, :2] > lo).all(axis=1) & (b[:, 2:] < hi).all(axis=1)
        return b[meets & ~inside]


def _around_holes(window, hole_bounds: HoleBounds, rects: np.ndarray):
    """The window grown until no live hole's bounding box crosses its edge, or None.

    None when it would hold all of ``rects``, the group's rectangles.
    """
    lo, hi = window
    pad = 0.01 * float((hi - lo).max())
    g_lo, g_hi = rects[:, 0].min(axis=0), rects[:, 1].max(axis=0)
    while True:
        crossing = hole_bounds.crossing(lo, hi)
        if not len(crossing):
            return lo, hi
        lo = np.minimum(lo, crossing[:, :2].min(axis=0) - pad)
        hi = np.maximum(hi, crossing[:, 2:].max(axis=0) + pad)
        if (lo <= g_lo).all() and (hi >= g_hi).all():
            return None


def _outer_loops(level: Level, layers) -> Level | None:
    """``level`` with its loops that reach the window's edge named, or None.

    Each such loop is taken for the outer loop of the component (in the
    plane) whose boundary it follows; that loop's key is the component's
    lowest corner, the lowest corner of its rectangles, found without the
    loop.  This is right when no hole's loop reaches the window's edge.
    Below t the caller has made sure of it: no live hole's bounding box
    crosses the edge.  Above t a hole taken for an outer loop would be
    missing from the count of holes, which is known exactly: a cross-section
    has as many holes as components less its Euler characteristic.  (A loop
    is a hole's when it bounds three cells at its lowest corner; an outer
    loop bounds only the north-east one.  Loops no face meets go through t
    unchanged and count on both sides, so the loops in ``level`` are
    enough.)  ``layers`` are the group's rectangles below and above t with
    their components; ``None`` when the count is wrong.
    """
    components = [int(labels.max()) + 1 if len(labels) else 0 for _, labels in layers]
    holes = [sum(key[2] != NE_MASK for key in keys) for keys in level.keys]
    if holes[1] - holes[0] != components[1] - components[0] - level.euler_change:
        return None

    lowest = []  # per side: each component's lowest corner
    for rects, labels in layers:
        order = np.lexsort((rects[:, 0, 1], rects[:, 0, 0], labels))
        first = order[np.r_[True, labels[order][1:] != labels[order][:-1]]]
        lowest.append(rects[first, 0].tolist())
    joined = UnionFind()  # level components joined by the outer loops they share
    outer: tuple[dict, dict] = ({}, {})  # per side: outer loop key -> a component it is in
    for side, comp, (x, y, mask) in level.crossing:
        rects, labels = layers[side]
        quadrant = (mask & -mask).bit_length() - 1  # a cell inside the loop at its corner
        if quadrant in (SW, NW):
            in_x = (rects[:, 0, 0] < x) & (x <= rects[:, 1, 0])
        else:
            in_x = (rects[:, 0, 0] <= x) & (x < rects[:, 1, 0])
        if quadrant in (SW, SE):
            in_y = (rects[:, 0, 1] < y) & (y <= rects[:, 1, 1])
        else:
            in_y = (rects[:, 0, 1] <= y) & (y < rects[:, 1, 1])
        covering = np.flatnonzero(in_x & in_y)
        if not len(covering):  # cannot happen: the cell is inside the loop, so covered
            return None
        cx, cy = lowest[side][labels[covering[0]]]
        key = (cx, cy, NE_MASK)
        if key in outer[side]:
            joined.parent[joined.find(comp)] = joined.find(outer[side][key])
        else:
            outer[side][key] = comp

    named = Level(keys=(list(level.keys[0]), list(level.keys[1])), euler_change=level.euler_change)
    named.bounds[0].extend(level.bounds[0])
    named.bounds[1].extend(level.bounds[1])
    for comp, (below, above, xy) in level.components.items():
        entry = named.components.setdefault(joined.find(comp), [[], [], xy])
        entry[0].extend(below)
        entry[1].extend(above)
        entry[2] = entry[2] or xy
    for side in (0, 1):
        for key, comp in outer[side].items():
            entry = named.components[joined.find(comp)]
            entry[side].append(len(named.keys[side]))
            entry[2] = entry[2] or key[:2]
            named.keys[side].append(key)
            named.bounds[side].append(None)
    return named
