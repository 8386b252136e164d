"""Loops and level components at one height, from the rectangles just below and above.

For each group of the surface sweep: the cells of the grid of the group's
own coordinates, covered or not just below and just above the height; the
walls (boundary faces) of each layer joined into loops across vertical
edges, and all faces joined through the points they share at the height
into level components (:mod:`reeb_scad.sweep.fans` says how faces join).
Each loop gets its key, the lowest corner and the inside cells it bounds
there.  Many groups are computed at once: each is a block of rows of one
cell array (an atlas), with an empty border between blocks.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.connectivity import label_components
from reeb_scad.sweep.fans import CORNER_TABLE, FAN_TABLE, LAYER_TABLE, E, N, S, W

ATLAS_CELLS = 2_000_000  # cells per atlas (about 60 MB of work arrays)

# Four times a 2x2 block's share of the Euler characteristic of the inside
# cells, which connect through edges only: one cell inside (a convex corner)
# +1, three (a concave corner) -1, two diagonal ones (two convex corners) +2.
EULER_WEIGHT = np.array([0, 1, 1, 0, 1, 2, 0, -1, 1, 0, 2, -1, 0, -1, -1, 0], np.int64)


@dataclass
class Level:
    """The loops and level components of one group at one height.

    ``keys[s]`` are the keys of the loops below (s = 0) and above (s = 1);
    ``components`` maps a level component's label to ``[indices of its loops
    below, of its loops above, a point of it]`` (no point yet while only
    loops that reach a window's edge are known).  In a window, only loops meeting the faces are
    listed, and those reaching the window's edge are in ``crossing`` instead,
    as ``(side, component label, key found in the window)``: the window does
    not show which loop they are.  ``euler_change`` is the Euler
    characteristic of the cross-section above minus that below.
    """

    keys: tuple[list, list] = field(default_factory=lambda: ([], []))
    components: dict = field(default_factory=dict)
    crossing: list = field(default_factory=list)
    euler_change: int = 0


def level_structure(below: np.ndarray, above: np.ndarray):
    """Loops below and above a height, and the level components there.

    ``below`` and ``above`` are rectangles (k, 2, 2) present just below and
    just above.  Returns ``(below_keys, above_keys, components)``: a key per
    loop, and per level component the indices of its loops below, of its loops
    above, and a point of it in the plane.
    """
    level = level_structures([(below, above, None)])[0]
    return level.keys[0], level.keys[1], list(level.components.values())


def level_structures(groups: list[tuple]) -> list[Level]:
    """The :class:`Level` of many groups ``(below, above, window)``, computed together.

    With a window ``(lo, hi)`` the rectangles are clipped to it: only the level
    components with faces are returned.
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
    euler4 = np.bincount(
        vertex_group, EULER_WEIGHT[code_b] - EULER_WEIGHT[code_a], minlength=count
    ).astype(np.int64)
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

    # A window's edge lies on no coordinate of its group, so walls along it
    # are the clipping's, not the surface's: they join nothing.
    on_x = (x == window_lo[vertex_group, 0]) | (x == window_hi[vertex_group, 0])
    on_y = (y == window_lo[vertex_group, 1]) | (y == window_hi[vertex_group, 1])
    on_edge = on_x | on_y
    vertex = np.arange(m)
    fans = FAN_TABLE[code_a | code_b << 4].astype(np.int64)
    for first in (4, 8):
        fans[np.ix_(on_x, [first + S, first + N])] = -1
        fans[np.ix_(on_y, [first + E, first + W])] = -1
    level_label = _Labels(slots, total + 8 * vertex[:, None] + fans, fans >= 0)

    sides = []
    for code, walls in ((code_a, slots[:, 4:8]), (code_b, slots[:, 8:12])):
        layer = LAYER_TABLE[code].astype(np.int64)
        layer[np.ix_(on_x, [S, N])] = -1
        layer[np.ix_(on_y, [E, W])] = -1
        loop_label = _Labels(walls, total + 2 * vertex[:, None] + layer, layer >= 0)
        sides.append(
            _loops(code, walls, layer, loop_label, level_label, x, y, vertex_group, on_edge)
        )
    faced = set(level_label[slots[:, :4][fans[:, :4] >= 0]].tolist())

    levels = [Level(euler_change=int(e) // 4) for e in euler4.tolist()]
    windowed = [groups[i][2] is not None for i in chunk]
    for s, (loop_keys, loop_level, loop_group, loop_edge) in enumerate(sides):
        for key, comp, g, edge in zip(
            loop_keys, loop_level.tolist(), loop_group.tolist(), loop_edge.tolist()
        ):
            level = levels[g]
            if windowed[g]:
                if comp not in faced:
                    continue  # a loop no face meets: it goes through t unchanged
                if edge:
                    level.components.setdefault(comp, [[], [], None])
                    level.crossing.append((s, comp, key))
                    continue
            entry = level.components.setdefault(comp, [[], [], None])
            entry[2] = entry[2] or key[:2]
            entry[s].append(len(level.keys[s]))
            level.keys[s].append(key)
    for g, index in enumerate(chunk):
        results[index] = levels[g]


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

    Also whether the loop reaches its group's window edge.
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
