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
components at t (:mod:`reeb_scad.sweep.fans` says how faces join).

Loops are carried from one event to the next by a key that does not depend on
which boxes were around when the loop was found: its lowest corner (in x,
then y) and the inside cells it bounds there.  A loop belongs to one solid
component, whose boxes are all in the group whenever the loop is looked at
again, so the key found below t is the key that was stored above the event
that made the loop.  A level component with one loop below and one above is
regular and passes the arc on.

In a big group most loops do not meet the faces at t; the group is first
computed in a window around the boxes that start or end there, which is
exact when every loop meeting those faces closes inside it, and computed
whole otherwise.
"""

from __future__ import annotations

import gc

import numpy as np

from reeb_scad.connectivity import label_components
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.fans import CORNER_TABLE, FAN_TABLE, LAYER_TABLE

PROGRESS_EVERY = 50_000  # heights between calls of a progress callback

NE_MASK = 4  # a rectangle's lowest corner has the rectangle in its north-east cell


def sweep_surface(boxes: np.ndarray, axis: int = 2, *, progress=None) -> RawGraph:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring."""
    paused = gc.isenabled()
    gc.disable()  # many small objects, no reference cycles
    try:
        return _sweep(np.asarray(boxes, dtype=np.float64), axis, progress)
    finally:
        if paused:
            gc.enable()


def _sweep(boxes: np.ndarray, axis: int, progress) -> RawGraph:
    n = len(boxes)
    pairs, dims = touching_pairs(boxes)
    indptr, neighbours = adjacency(n, pairs[dims >= 2])
    ptr, nb = indptr.tolist(), neighbours.tolist()
    plane = [a for a in range(3) if a != axis]
    rects = boxes[:, :, plane]
    low_a, high_a = boxes[:, 0, axis], boxes[:, 1, axis]
    low, high = low_a.tolist(), high_a.tolist()
    corner = rects[:, 0, :].tolist()
    levels = np.unique(np.concatenate([low_a, high_a]))
    heights = levels.tolist()
    at = _boxes_by_level(np.searchsorted(levels, low_a), np.searchsorted(levels, high_a), levels)

    raw = RawGraph()
    live: dict[tuple, int] = {}  # loop key -> the node its arc leaves from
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
    whole: dict[int, tuple] = {}  # a windowed group's rectangles, in case the window fails
    work = 0

    def flush() -> None:
        structures = level_structures(groups)
        retry = [i for i, result in enumerate(structures) if result[3]]
        for i, result in zip(retry, level_structures([whole[i] for i in retry])):
            structures[i] = result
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
            below_keys, above_keys, components, _ = structures[index]
            leaving = [live.pop(key) for key in below_keys]
            for below, above, (x, y) in components:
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
                whole[len(groups)] = full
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

    Everything that changes at t (the faces at t) lies inside the window.
    Loops that meet those faces and close inside the window are found
    exactly there; if one reaches the window's edge, the whole group is
    computed instead.  ``None`` when the window would hold the whole group.
    """
    changing = rects[(low == t) | (high == t)]
    lo, hi = changing[:, 0].min(axis=0), changing[:, 1].max(axis=0)
    margin = WINDOW_MARGIN * float((hi - lo).max())
    lo, hi = lo - margin, hi + margin
    inside = ((rects[:, 0] < hi) & (rects[:, 1] > lo)).all(axis=1)
    if inside.all() and (rects[:, 0] >= lo).all() and (rects[:, 1] <= hi).all():
        return None
    clipped = np.stack([np.maximum(rects[:, 0], lo), np.minimum(rects[:, 1], hi)], axis=1)
    below, above = inside & (low < t), inside & (high > t)
    return clipped[below], clipped[above], (lo, hi)


def _boxes_by_level(start: np.ndarray, end: np.ndarray, levels: np.ndarray) -> list[list[int]]:
    """For each level, the boxes starting or ending there."""
    index = np.concatenate([start, end])
    box = np.concatenate([np.arange(len(start)), np.arange(len(end))])
    order = np.argsort(index, kind="stable")
    bounds = np.searchsorted(index[order], np.arange(len(levels) + 1))
    flat = box[order].tolist()
    b = bounds.tolist()
    return [flat[b[i] : b[i + 1]] for i in range(len(levels))]


def level_structure(below: np.ndarray, above: np.ndarray):
    """Loops below and above a height, and the level components there.

    ``below`` and ``above`` are rectangles (k, 2, 2) present just below and
    just above.  Returns ``(below_keys, above_keys, components)``: a key per
    loop, and per level component the indices of its loops below, of its loops
    above, and a point of it in the plane.
    """
    return level_structures([(below, above, None)])[0][:3]


def level_structures(groups: list[tuple]) -> list:
    """:func:`level_structure` of many groups ``(below, above, window)``, computed together.

    With a window ``(lo, hi)`` the rectangles are clipped to it: only the level
    components with faces are returned, and the fourth item of the result
    says whether one of them has a loop reaching the window's edge (then the
    result is not to be used).
    """
    results: list = [None] * len(groups)
    # Each group's cells form a block of rows of one array (an atlas) as wide
    # as its widest group: sort by width so that blocks of similar width share.
    width = [len(g[0]) + len(g[1]) for g in groups]
    order = sorted(range(len(groups)), key=width.__getitem__)
    chunk: list[int] = []
    rows = 0
    for index in order:
        need = 2 * width[index] + 2
        if chunk and (rows + need) * (2 * width[index] + 2) > ATLAS_CELLS:
            _atlas(groups, chunk, results)
            chunk, rows = [], 0
        chunk.append(index)
        rows += need
    if chunk:
        _atlas(groups, chunk, results)
    return results


ATLAS_CELLS = 2_000_000  # cells per atlas (about 60 MB of work arrays)


def _ranks(values: np.ndarray, group: np.ndarray, count: int):
    """Distinct values per group: (sorted values, first index per group, rank of each value)."""
    order = np.lexsort((values, group))
    v, g = values[order], group[order]
    new = np.r_[True, (v[1:] != v[:-1]) | (g[1:] != g[:-1])]
    uid = np.empty(len(values), np.int64)
    uid[order] = np.cumsum(new) - 1
    distinct = v[new]
    first = np.searchsorted(g[new], np.arange(count + 1))
    return distinct, first, uid - first[group]


def _atlas(groups, chunk: list[int], results: list) -> None:
    """Level structures of the groups in ``chunk``, stacked as blocks of rows."""
    count = len(chunk)
    below = [groups[i][0] for i in chunk]
    above = [groups[i][1] for i in chunk]
    window_lo = np.full((count, 2), np.nan)
    window_hi = np.full((count, 2), np.nan)
    for g, i in enumerate(chunk):
        if groups[i][2] is not None:
            window_lo[g], window_hi[g] = groups[i][2]
    rects = np.concatenate(below + above)
    side = np.concatenate(
        [np.zeros(sum(map(len, below)), bool), np.ones(sum(map(len, above)), bool)]
    )
    owner = np.concatenate(
        [
            np.repeat(np.arange(count), [len(r) for r in below]),
            np.repeat(np.arange(count), [len(r) for r in above]),
        ]
    )
    coord_owner = np.repeat(owner, 2)
    xs, x_first, x_rank = _ranks(rects[:, :, 0].ravel(), coord_owner, count)
    ys, y_first, y_rank = _ranks(rects[:, :, 1].ravel(), coord_owner, count)
    n_x, n_y = np.diff(x_first), np.diff(y_first)
    block = n_x + 1  # rows of cells per group, with an empty border
    row0 = np.r_[0, np.cumsum(block)[:-1]]
    nx_, ny_ = int(block.sum()), int(n_y.max()) + 1

    i0, i1 = (row0[owner] + x_rank.reshape(-1, 2)[:, k] + 1 for k in (0, 1))
    j0, j1 = (y_rank.reshape(-1, 2)[:, k] + 1 for k in (0, 1))
    a = _cells(i0[~side], i1[~side], j0[~side], j1[~side], nx_, ny_)
    b = _cells(i0[side], i1[side], j0[side], j1[side], nx_, ny_)

    # Face numbering: horizontal faces (cells), then walls on lines of
    # constant x and of constant y, below t and above t.
    o_vb = nx_ * ny_
    o_hb = o_vb + (nx_ - 1) * ny_
    o_va = o_hb + nx_ * (ny_ - 1)
    o_ha = o_va + (nx_ - 1) * ny_
    total = o_ha + nx_ * (ny_ - 1)

    code_a = a[:-1, :-1] | a[1:, :-1] << 1 | a[1:, 1:] << 2 | a[:-1, 1:] << 3
    code_b = b[:-1, :-1] | b[1:, :-1] << 1 | b[1:, 1:] << 2 | b[:-1, 1:] << 3
    busy = (code_a != code_b) | ((code_a != 0) & (code_a != 15))
    vp, vq = np.nonzero(busy)  # vertices between blocks or past a block's width are idle
    code_a, code_b = code_a[vp, vq], code_b[vp, vq]
    m = len(vp)
    vertex_group = np.searchsorted(row0, vp, side="right") - 1
    x = xs[x_first[vertex_group] + vp - row0[vertex_group]]
    y = ys[y_first[vertex_group] + vq]

    cell = vp * ny_ + vq
    wall_v = vp * ny_ + vq  # the wall south of the vertex on its line of constant x
    wall_h = vp * (ny_ - 1) + vq  # the wall west of the vertex on its line of constant y
    slots = np.empty((m, 12), np.int64)
    slots[:, 0] = cell  # SW
    slots[:, 1] = cell + ny_  # SE
    slots[:, 2] = cell + ny_ + 1  # NE
    slots[:, 3] = cell + 1  # NW
    for offset_v, offset_h, first in ((o_vb, o_hb, 4), (o_va, o_ha, 8)):
        slots[:, first + 0] = offset_v + wall_v  # S
        slots[:, first + 1] = offset_h + wall_h + (ny_ - 1)  # E
        slots[:, first + 2] = offset_v + wall_v + 1  # N
        slots[:, first + 3] = offset_h + wall_h  # W

    vertex = np.arange(m)
    fans = FAN_TABLE[code_a | code_b << 4].astype(np.int64)
    level_label = _Labels(slots, total + 8 * vertex[:, None] + fans, fans >= 0)

    on_edge = (
        (x == window_lo[vertex_group, 0])
        | (x == window_hi[vertex_group, 0])
        | (y == window_lo[vertex_group, 1])
        | (y == window_hi[vertex_group, 1])
    )
    sides = []
    for code, walls in ((code_a, slots[:, 4:8]), (code_b, slots[:, 8:12])):
        layer = LAYER_TABLE[code].astype(np.int64)
        loop_label = _Labels(walls, total + 2 * vertex[:, None] + layer, layer >= 0)
        sides.append(
            _loops(code, walls, layer, loop_label, level_label, x, y, vertex_group, on_edge)
        )
    faced = set(level_label[slots[:, :4][fans[:, :4] >= 0]].tolist())

    keys: list[list[list]] = [[[], []] for _ in range(count)]
    comps: list[dict] = [{} for _ in range(count)]
    failed = [False] * count
    windowed = [groups[i][2] is not None for i in chunk]
    for s, (loop_keys, loop_level, loop_group, loop_edge) in enumerate(sides):
        for key, comp, g, edge in zip(
            loop_keys, loop_level.tolist(), loop_group.tolist(), loop_edge.tolist()
        ):
            if windowed[g]:
                if comp not in faced:
                    continue  # a loop no face meets: it goes through t unchanged
                failed[g] = failed[g] or edge
            entry = comps[g].setdefault(comp, ([], [], key[:2]))
            entry[s].append(len(keys[g][s]))
            keys[g][s].append(key)
    for g, index in enumerate(chunk):
        results[index] = (keys[g][0], keys[g][1], list(comps[g].values()), failed[g])


def _cells(i0, i1, j0, j1, nx_: int, ny_: int) -> np.ndarray:
    """Which cells the rectangles (given by cell ranges) cover, as uint8."""
    diff = np.zeros((nx_ + 1, ny_ + 1), np.int32)
    np.add.at(diff, (i0, j0), 1)
    np.add.at(diff, (i1, j0), -1)
    np.add.at(diff, (i0, j1), -1)
    np.add.at(diff, (i1, j1), 1)
    return (diff.cumsum(0).cumsum(1)[:nx_, :ny_] > 0).astype(np.uint8)


class _Labels:
    """Component labels of the faces joined to the joints they meet (looked up by face id)."""

    def __init__(self, faces: np.ndarray, joints: np.ndarray, keep: np.ndarray) -> None:
        pairs = np.stack([faces[keep], joints[keep]], axis=1)
        self.ids, inverse = np.unique(pairs, return_inverse=True)
        self.labels = label_components(len(self.ids), inverse.reshape(-1, 2))

    def __getitem__(self, faces: np.ndarray) -> np.ndarray:
        return self.labels[np.searchsorted(self.ids, faces)]


def _loops(code, walls, layer, loop_label, level_label, x, y, vertex_group, on_edge):
    """Each loop's key (lowest corner, cells bounded there), level component and group.

    Also whether the loop has a corner on its group's window edge.
    """
    rows, labels, masks = [], [], []
    corner = CORNER_TABLE[code]
    for label in (0, 1):
        with_label = layer == label
        has = with_label.any(axis=1) & (corner[:, label] > 0)
        slot = with_label[has].argmax(axis=1)
        rows.append(np.nonzero(has)[0])
        labels.append(walls[has, slot])
        masks.append(corner[has, label])
    rows, wall, mask = np.concatenate(rows), np.concatenate(labels), np.concatenate(masks)
    if len(wall) == 0:
        none = np.empty(0, np.int64)
        return [], none, none, none.astype(bool)
    _, loop = np.unique(loop_label[wall], return_inverse=True)
    order = np.lexsort((mask, y[rows], x[rows], loop))
    first = order[np.r_[True, loop[order][1:] != loop[order][:-1]]]
    keys = list(zip(x[rows[first]].tolist(), y[rows[first]].tolist(), mask[first].tolist()))
    edge = np.zeros(len(first), bool)
    np.logical_or.at(edge, loop, on_edge[rows])
    return keys, level_label[wall[first]], vertex_group[rows[first]], edge
