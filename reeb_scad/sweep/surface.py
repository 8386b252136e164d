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
"""

from __future__ import annotations

import gc

import numpy as np

from reeb_scad.connectivity import label_components
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.fans import CORNER_MASKS, FAN_TABLE, LAYER_TABLE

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
            if len(group) == 1:  # a box on its own: a rectangle's loop starts or ends
                x, y = corner[seed]
                key = (x, y, NE_MASK)
                c = rects[seed].mean(axis=0)
                node = raw.add_node(t, point(float(c[0]), float(c[1]), t))
                if low[seed] == t:
                    live[key] = node
                else:
                    raw.arcs.append((live.pop(key), node))
                continue
            members = np.array(group)
            g_low, g_high = low_a[members], high_a[members]
            below_keys, above_keys, components = level_structure(
                rects[members[g_low < t]], rects[members[g_high > t]]
            )
            leaving = [live.pop(key) for key in below_keys]
            for below, above, (x, y) in components:
                if len(below) == 1 and len(above) == 1:
                    live[above_keys[above[0]]] = leaving[below[0]]
                    continue
                node = raw.add_node(t, point(x, y, t))
                raw.arcs.extend((leaving[b], node) for b in below)
                for a in above:
                    live[above_keys[a]] = node
    if live:
        raise AssertionError(f"{len(live)} loops never ended")
    return raw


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
    both = np.concatenate([below, above])
    xs, ys = np.unique(both[:, :, 0]), np.unique(both[:, :, 1])
    nx_, ny_ = len(xs) + 1, len(ys) + 1  # cells, with an empty border
    a = _cells(below, xs, ys, nx_, ny_)
    b = _cells(above, xs, ys, nx_, ny_)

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
    vp, vq = np.nonzero(busy)
    code_a, code_b = code_a[vp, vq], code_b[vp, vq]
    m = len(vp)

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
    level_label = _components(total + 8 * m, slots, total + 8 * vertex[:, None] + fans, fans >= 0)

    results = []
    for code, walls in ((code_a, slots[:, 4:8]), (code_b, slots[:, 8:12])):
        layer = LAYER_TABLE[code].astype(np.int64)
        loop_label = _components(
            total + 2 * m, walls, total + 2 * vertex[:, None] + layer, layer >= 0
        )
        results.append(_loops(code, walls, layer, loop_label, level_label, xs[vp], ys[vq]))
    (below_keys, below_level), (above_keys, above_level) = results

    count = 1 + max(below_level.max(initial=-1), above_level.max(initial=-1))
    components = [([], [], None) for _ in range(count)]
    for side, level_of in ((0, below_level), (1, above_level)):
        for loop, comp in enumerate(level_of.tolist()):
            components[comp][side].append(loop)
    components = [
        (down, up, _first_point(down, up, below_keys, above_keys))
        for down, up, _ in components
        if down or up
    ]
    return below_keys, above_keys, components


def _first_point(down, up, below_keys, above_keys):
    key = below_keys[down[0]] if down else above_keys[up[0]]
    return key[0], key[1]


def _cells(rects: np.ndarray, xs: np.ndarray, ys: np.ndarray, nx_: int, ny_: int) -> np.ndarray:
    """Which cells (with an empty border) the rectangles cover, as uint8."""
    diff = np.zeros((nx_ + 1, ny_ + 1), np.int32)
    if len(rects):
        i0 = np.searchsorted(xs, rects[:, 0, 0]) + 1
        i1 = np.searchsorted(xs, rects[:, 1, 0]) + 1
        j0 = np.searchsorted(ys, rects[:, 0, 1]) + 1
        j1 = np.searchsorted(ys, rects[:, 1, 1]) + 1
        np.add.at(diff, (i0, j0), 1)
        np.add.at(diff, (i1, j0), -1)
        np.add.at(diff, (i0, j1), -1)
        np.add.at(diff, (i1, j1), 1)
    return (diff.cumsum(0).cumsum(1)[:nx_, :ny_] > 0).astype(np.uint8)


def _components(size: int, faces: np.ndarray, joints: np.ndarray, keep: np.ndarray) -> dict:
    """Component label of each face joined to the joints it meets, as an array over ids."""
    pairs = np.stack([faces[keep], joints[keep]], axis=1)
    ids, inverse = np.unique(pairs, return_inverse=True)
    labels = label_components(len(ids), inverse.reshape(-1, 2))
    lookup = np.full(size, -1, np.int64)
    lookup[ids] = labels
    return lookup


def _loops(code, walls, layer, loop_label, level_label, x, y):
    """Each loop's key (lowest corner, cells bounded there) and its level component."""
    rows, labels, masks = [], [], []
    for label in (0, 1):
        with_label = layer == label
        has = with_label.any(axis=1) & np.isin(code, list(CORNER_MASKS))
        slot = with_label[has].argmax(axis=1)
        rows.append(np.nonzero(has)[0])
        labels.append(walls[has, slot])
        masks.append(np.array([CORNER_MASKS[c][label] for c in code[has].tolist()], np.int64))
    rows, wall, mask = np.concatenate(rows), np.concatenate(labels), np.concatenate(masks)
    loop = loop_label[wall]
    if len(loop) == 0:
        return [], np.empty(0, np.int64)
    _, loop = np.unique(loop, return_inverse=True)
    order = np.lexsort((mask, y[rows], x[rows], loop))
    first = order[np.r_[True, loop[order][1:] != loop[order][:-1]]]
    keys = list(zip(x[rows[first]].tolist(), y[rows[first]].tolist(), mask[first].tolist()))
    return keys, level_label[wall[first]]
