"""The exact Reeb graph of the boundary surface, by a sweep over critical heights.

In an open slab between critical heights the level set of the surface is the
set of boundary loops of the cross-section; at a critical height t it is the
horizontal faces at t together with the walls meeting them.  Each loop is an
arc, from the level component it leaves to the one it reaches.

A box that shares area with no other is a surface of its own, a sphere: it
is not swept.  Of the others, only what an event touches is examined.  At
height t the boxes that start or end there, and everything connected to them
at t (through area, below, above or across the plane t), form a *group*;
every other component of the cross-section goes through t unchanged, and so
do its loops.  For a group the two layers of cells just below and just above
t, on the grid of the group's own coordinates, give the loops below, the
loops above and the level components at t (:mod:`reeb_scad.sweep.levels`).
A big group is kept, less the boxes that end, until an event touches it
again; a search that reaches it takes it whole.  It may by then hold several
components, and the loops of those the event does not touch go through.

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
reaches the window's edge is named without being followed
(:mod:`reeb_scad.sweep.crossing`): it is the outer loop of a component of
the cross-section or the loop of one of its holes, and the lowest corners of
that component and of the empty region beside the loop tell which, and give
its key.  Only where cells of that component meet at a corner alone is the
group computed whole.
"""

from __future__ import annotations

import gc

import numpy as np

from reeb_scad.connectivity import label_components, ranges
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.crossing import NE_MASK, LastVoids, Layer, corner_ties, name_crossing
from reeb_scad.sweep.levels import ATLAS_CELLS, Level, level_structures
from reeb_scad.sweep.solid import add_lone_boxes, by_level
from reeb_scad.sweep.voids import clipped_to_window, edges_off_coordinates

PROGRESS_EVERY = 200  # heights between calls of a progress callback (each costs far more here)

RECENT_LAYERS = 4  # layers kept for the events that follow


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
        area = pairs[dims >= 2]
        touched = np.zeros(len(boxes), bool)
        touched[area.ravel()] = True
        number = np.cumsum(touched) - 1
        raw = _sweep(boxes[touched], axis, number[area], progress) if touched.any() else RawGraph()
        add_lone_boxes(raw, boxes[~touched], axis)
        return raw
    finally:
        if paused:
            gc.enable()


def _sweep(boxes: np.ndarray, axis: int, area: np.ndarray, progress) -> RawGraph:
    """The surface sweep of ``boxes`` that share area as the pairs ``area`` say."""
    n = len(boxes)
    indptr, neighbours = adjacency(n, area)
    ptr, nb = indptr.tolist(), neighbours.tolist()
    plane = [a for a in range(3) if a != axis]
    rects = boxes[:, :, plane]
    low_a, high_a = boxes[:, 0, axis], boxes[:, 1, axis]
    low, high = low_a.tolist(), high_a.tolist()
    corner = rects[:, 0, :].tolist()
    middle = rects.mean(axis=1).tolist()
    tied = corner_ties(rects)  # only these boxes can meet another at a corner alone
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
    seen = [-1] * n  # the level at which a box was last put in a group
    # Big groups are kept, less the boxes that end, until an event touches
    # them again: each is a union of whole components of the boxes present,
    # so a search reaching one takes it whole instead of walking it.
    kept: dict[int, set[int]] = {}  # id -> the group's boxes present since
    owner = [-1] * n  # the kept group a present box is in
    taken: dict[int, int] = {}  # kept group id -> the level it was last taken at

    def point(x: float, y: float, t: float) -> tuple[float, float, float]:
        p = [0.0, 0.0, 0.0]
        p[plane[0]], p[plane[1]], p[axis] = x, y, t
        return (p[0], p[1], p[2])

    # Events are gathered until their groups fill an atlas; then the level
    # structures of all those groups are computed together and the arcs
    # made, event by event.
    events: list[tuple[float, int | None, int]] = []  # (height, lone box, group index)
    groups: list[tuple] = []  # (rectangles below, above, window or None)
    whole: dict[int, tuple] = {}  # a windowed group's rectangles whole, and its boxes below, above
    local = np.full(n, -1)  # a box's index among the boxes of one layer of a group
    recent: dict[bytes, Layer] = {}  # layers by their boxes, oldest first
    last_voids = LastVoids(rects)  # the empty regions labelled last
    work = 0

    def flush() -> None:
        structures = level_structures(groups)
        for t, seed, index in events:
            if seed is not None:  # a box on its own: a rectangle's loop starts or ends
                x, y = corner[seed]
                key = (x, y, NE_MASK)
                node = raw.add_node(t, point(*middle[seed], t))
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
        """A windowed group's level with every loop named, or the group computed whole."""
        full, below, above = whole[index]
        layers = (in_plane(below), in_plane(above))
        return name_crossing(level, layers, groups[index][2]) or level_structures([full])[0]

    def in_plane(boxes: np.ndarray) -> Layer:
        """The layer of rectangles of ``boxes``, with their pieces (through area).

        The layer above one event is often the layer below the next, so the
        last few are kept.
        """
        boxes = np.sort(boxes)
        key = boxes.tobytes()
        if key in recent:
            return recent[key]
        local[boxes] = np.arange(len(boxes))
        starts, counts = indptr[boxes], indptr[boxes + 1] - indptr[boxes]
        other = local[neighbours[ranges(starts, counts)]]
        local[boxes] = -1
        mine = np.repeat(np.arange(len(boxes)), counts)
        keep = other >= 0
        pairs = np.stack([mine[keep], other[keep]], 1)
        labels = label_components(len(boxes), pairs)
        layer = recent[key] = Layer(rects[boxes], labels, tied[boxes], boxes, last_voids)
        if len(recent) > RECENT_LAYERS:
            del recent[next(iter(recent))]
        return layer

    for level, t in enumerate(heights):
        if progress is not None and level % PROGRESS_EVERY == 0:
            progress(level, len(heights))
        starting = [box for box in at[level] if low[box] == t]
        for seed in at[level]:
            if seen[seed] == level or taken.get(owner[seed]) == level:
                continue
            seen[seed] = level
            if owner[seed] in kept:  # a box of a kept group ends here
                group, hit = [], [owner[seed]]
            else:
                group, hit = [seed], []  # and the kept groups reached
            done = 0
            while True:
                while done < len(group):  # breadth first over contacts present at t
                    box = group[done]
                    done += 1
                    for other in nb[ptr[box] : ptr[box + 1]]:
                        if seen[other] != level and low[other] <= t <= high[other]:
                            if owner[other] in kept:
                                if owner[other] not in hit:
                                    hit.append(owner[other])
                                continue
                            seen[other] = level
                            group.append(other)
                # Boxes starting here may touch a kept group only.
                for box in starting if hit else ():
                    if seen[box] != level and any(
                        owner[other] in hit and low[other] <= t <= high[other]
                        for other in nb[ptr[box] : ptr[box + 1]]
                    ):
                        seen[box] = level
                        group.append(box)
                if done == len(group):
                    break
            for index in hit:
                taken[index] = level
                group.extend(kept.pop(index))
            if len(group) == 1:
                events.append((t, seed, -1))
                continue
            members = np.array(group)
            g_low, g_high = low_a[members], high_a[members]
            below, above = members[g_low < t], members[g_high > t]
            if hit or len(group) >= WINDOW_FROM:
                index = len(taken)
                kept[index] = set(above.tolist())
                taken[index] = level
                for box in kept[index]:
                    owner[box] = index
            full = (rects[below], rects[above], None)
            windowed = (
                _windowed(rects[members], g_low, g_high, t) if len(group) >= WINDOW_FROM else None
            )
            if windowed is not None:
                whole[len(groups)] = (full, below, above)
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


WINDOW_MARGIN = 0.1  # the window around an event's boxes, in multiples of their extent
WINDOW_FROM = 24  # boxes in a group: smaller groups are cheaper to compute whole


def _windowed(rects: np.ndarray, low: np.ndarray, high: np.ndarray, t: float):
    """A group's rectangles clipped to a window around the boxes that start or end at t.

    Everything that changes at t (the faces at t) lies inside the window,
    away from its edge, and the edge lies on none of the group's
    coordinates, so no wall of the surface runs along it.  Loops that meet
    those faces and close inside the window are found exactly there.
    ``None`` when the window would hold the whole group.
    """
    changing = rects[(low == t) | (high == t)]
    lo, hi = changing[:, 0].min(axis=0), changing[:, 1].max(axis=0)
    margin = WINDOW_MARGIN * float((hi - lo).max())
    lo, hi = edges_off_coordinates(rects, lo - margin, hi + margin)
    return _clipped(rects, low, high, t, lo, hi)


def _clipped(rects, low, high, t, lo, hi):
    """A group's rectangles clipped to the window ``(lo, hi)``; None if it holds them all."""
    inside, clipped = clipped_to_window(rects, lo, hi)
    if inside.all() and (rects[:, 0] >= lo).all() and (rects[:, 1] <= hi).all():
        return None
    below, above = inside & (low < t), inside & (high > t)
    return clipped[below], clipped[above], (lo, hi)
