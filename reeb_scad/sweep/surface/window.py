"""The boundary of a cross-section inside a window, just below and just above a height.

The surface sweep looks at a height t only inside windows around the boxes
that start or end there.  Inside a window ``(lo, hi)``, on the grid of the
coordinates of the rectangles clipped to it, the walls just below t and
just above t are traced into *chains*: oriented paths of boundary segments,
with the covered side on the left, that run from one point of the window's
edge to another, or closed loops.  Where two covered cells meet at a corner
alone a chain turns round its own cell (left first), so the two are separate
loops, as the semantics ask.  The window's edge lies on no coordinate of a
rectangle touching it, so chains cross it, never run along it.

The faces at t (cells covered on one side only) and the walls meeting them
are joined into level components as :mod:`reeb_scad.sweep.surface.fans` says; each
chain belongs to one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.connectivity import label_components
from reeb_scad.sweep.surface.fans import ABOVE_SLOT, BELOW_SLOT, FAN_TABLE, E, N, S, W


@dataclass
class Chain:
    """A path of the boundary inside a window, covered side on the left.

    ``points`` are its vertices in order (corners, and the window's edge at
    either end); ``start`` and ``end`` are the points where it crosses the
    window's edge, both None for a closed loop (then the last point is the
    first).  ``side`` is 0 below t, 1 above; ``component`` its level component.
    """

    side: int
    points: list[tuple[float, float]]
    start: tuple[float, float] | None
    end: tuple[float, float] | None
    component: int


@dataclass
class WindowLevel:
    """What a height looks like inside one window."""

    chains: list[Chain] = field(default_factory=list)
    faced: set[int] = field(default_factory=set)  # level components with a face at t
    points: dict[int, tuple[float, float]] = field(default_factory=dict)  # a face's centre each


# Direction of travel along a wall: east, north, west, south; turning left adds one.
_STEP = ((1, 0), (0, 1), (-1, 0), (0, -1))
_PREFERENCE = (1, 0, 3)  # left, straight on, right

ATLAS_CELLS = 1_000_000  # grid cells computed together (about 30 MB of work arrays)


def window_level(below: np.ndarray, above: np.ndarray, lo, hi) -> WindowLevel:
    """Chains and level components in the window ``(lo, hi)``.

    ``below`` and ``above`` are the rectangles (k, 2, 2) present just below
    and just above t, clipped to the window; the window's edge lies on none
    of their coordinates but its own.
    """
    return window_levels([(below, above, lo, hi)])[0]


def window_levels(windows: list[tuple]) -> list[WindowLevel]:
    """:func:`window_level` of many windows ``(below, above, lo, hi)``, computed together."""
    below = [np.asarray(w[0], np.float64).reshape(-1, 2, 2) for w in windows]
    above = [np.asarray(w[1], np.float64).reshape(-1, 2, 2) for w in windows]
    count = len(windows)
    sizes = [len(r) for r in below + above]
    return levels_of(
        np.concatenate(below + above) if count else np.empty((0, 2, 2)),
        np.repeat(np.r_[np.zeros(count, bool), np.ones(count, bool)], sizes),
        np.repeat(np.r_[np.arange(count), np.arange(count)], sizes),
        np.array([w[2] for w in windows], np.float64).reshape(count, 2),
        np.array([w[3] for w in windows], np.float64).reshape(count, 2),
    )


def levels_of(rects, side, owner, lo, hi) -> list[WindowLevel]:
    """The levels of windows ``lo``, ``hi`` (k, 2) holding ``rects`` clipped to them.

    Rectangle i is in window ``owner[i]``, below t if not ``side[i]``, else
    above.  Level component labels are distinct across all windows.  Each
    window's grid is a block of rows of one array (an atlas) as wide as its
    widest window: windows are sorted by size so that blocks of a similar
    width share, and atlases are kept to :data:`ATLAS_CELLS`.
    """
    count = len(lo)
    results: list = [None] * count
    width = (2 * np.bincount(owner, minlength=count) + 4).tolist()
    order = sorted(range(count), key=width.__getitem__)
    chunk_of = np.empty(count, np.int64)
    chunks: list[list[int]] = [[]]
    rows = 0
    for index in order:
        if chunks[-1] and (rows + width[index]) * width[index] > ATLAS_CELLS:
            chunks.append([])
            rows = 0
        chunk_of[index] = len(chunks) - 1
        chunks[-1].append(index)
        rows += width[index]
    rect_chunk = chunk_of[owner]
    by_chunk = np.argsort(rect_chunk, kind="stable")
    bounds = np.searchsorted(rect_chunk[by_chunk], np.arange(len(chunks) + 1))
    base = 0
    for c, chunk in enumerate(chunks):
        if not chunk:
            continue
        local = np.empty(count, np.int64)
        local[chunk] = np.arange(len(chunk))
        mine = by_chunk[bounds[c] : bounds[c + 1]]
        levels, base = _atlas(
            rects[mine], side[mine], local[owner[mine]], lo[chunk], hi[chunk], base
        )
        for g, index in enumerate(chunk):
            results[index] = levels[g]
    return results


def _ranks(values: np.ndarray, group: np.ndarray, count: int):
    """Distinct values per group: (sorted values, first index per group, rank of each value)."""
    order = np.lexsort((values, group))
    v, g = values[order], group[order]
    new = np.r_[True, (v[1:] != v[:-1]) | (g[1:] != g[:-1])]
    uid = np.empty(len(values), np.int64)
    uid[order] = np.cumsum(new) - 1
    first = np.searchsorted(g[new], np.arange(count + 1))
    return v[new], first, uid - first[group]


@dataclass
class _Grid:
    """An atlas' grid: the distinct coordinates of each window (``xs[x_first[k]:
    x_first[k + 1]]`` for window k, likewise y), and each window's block of rows.

    Window k has ``nx[k]`` by ``ny[k]`` cells, padded by one on every side, in
    rows ``row0[k]`` to ``row0[k] + nx[k] + 1``; the atlas is ``rows`` by ``cols``.
    """

    xs: np.ndarray
    ys: np.ndarray
    x_first: np.ndarray
    y_first: np.ndarray
    row0: np.ndarray
    nx: np.ndarray
    ny: np.ndarray
    rows: int
    cols: int

    def block_of(self, row: np.ndarray) -> np.ndarray:
        """The window whose block holds each atlas row."""
        return np.searchsorted(self.row0, row, side="right") - 1


@dataclass
class _Walls:
    """A layer's walls inside the windows: window, start vertex (row, column),
    direction of travel (an index of ``_STEP``) and slot id."""

    block: np.ndarray
    row: np.ndarray
    col: np.ndarray
    direction: np.ndarray
    slot: np.ndarray


def _atlas(rects, side, owner, lo, hi, base: int):
    """The levels of windows numbered as ``owner`` says, labels from ``base`` on;
    and the next free label."""
    grid, cells = _grid(rects, owner, lo, hi)
    up = side.astype(bool)
    i0, i1, j0, j1 = cells
    below = _cover(i0[~up], i1[~up], j0[~up], j1[~up], grid.rows, grid.cols)
    above = _cover(i0[up], i1[up], j0[up], j1[up], grid.rows, grid.cols)
    ids, labels = _label_slots(grid, below, above, base)

    def label_of(slot_ids: np.ndarray) -> np.ndarray:
        return labels[np.searchsorted(ids, slot_ids)]

    levels = [WindowLevel() for _ in range(len(lo))]
    _add_faces(grid, below, above, label_of, levels)
    cells_count = grid.rows * grid.cols
    geometry = _Geometry.of(grid)
    for layer, cover in ((0, below), (1, above)):
        o_v = cells_count * (1 + 2 * layer)  # the layer's vertical wall slots
        walls = _walls(cover, grid, o_v, o_v + cells_count)
        _trace(layer, walls, label_of(walls.slot).tolist(), geometry, levels)
    return levels, (int(labels.max()) + 1 if len(labels) else base)


def _grid(rects, owner, lo, hi) -> tuple[_Grid, tuple[np.ndarray, ...]]:
    """The atlas' grid, and each rectangle's padded cell ranges (i0, i1, j0, j1)."""
    count = len(lo)
    blocks = np.arange(count)
    group = np.concatenate([np.repeat(owner, 2), blocks, blocks])
    xs, x_first, x_rank = _ranks(
        np.concatenate([rects[:, :, 0].ravel(), lo[:, 0], hi[:, 0]]), group, count
    )
    ys, y_first, y_rank = _ranks(
        np.concatenate([rects[:, :, 1].ravel(), lo[:, 1], hi[:, 1]]), group, count
    )
    nx, ny = np.diff(x_first) - 1, np.diff(y_first) - 1  # cells per block
    row0 = np.r_[0, np.cumsum(nx + 2)[:-1]]
    grid = _Grid(xs, ys, x_first, y_first, row0, nx, ny, int((nx + 2).sum()), int(ny.max()) + 2)
    m = len(rects)
    xr, yr = x_rank[: 2 * m].reshape(m, 2), y_rank[: 2 * m].reshape(m, 2)
    cells = (row0[owner] + xr[:, 0] + 1, row0[owner] + xr[:, 1] + 1, yr[:, 0] + 1, yr[:, 1] + 1)
    return grid, cells


def _label_slots(grid: _Grid, below: np.ndarray, above: np.ndarray, base: int):
    """Level components of the faces and walls met at the vertices that change.

    Slots: padded cells, then walls on lines of constant x and of constant y,
    below t and above t.  Vertex (r, c) lies between cell rows r and r + 1
    and cell columns c and c + 1; the wall up from it is vertical (r, c + 1),
    the wall east of it horizontal (r + 1, c).  Returns the slot ids met
    (sorted) and their component labels, from ``base`` on.
    """
    rows, cols = grid.rows, grid.cols
    code_a = below[:-1, :-1] | below[1:, :-1] << 1 | below[1:, 1:] << 2 | below[:-1, 1:] << 3
    code_b = above[:-1, :-1] | above[1:, :-1] << 1 | above[1:, 1:] << 2 | above[:-1, 1:] << 3
    busy = (code_a != code_b) | ((code_a != 0) & (code_a != 15))
    vr, vc = np.nonzero(busy)
    codes = code_a[vr, vc] | code_b[vr, vc] << 4
    v_block = grid.block_of(vr)
    vi = vr - grid.row0[v_block]
    o_vb = rows * cols
    o_hb, o_va, o_ha = o_vb + rows * cols, o_vb + 2 * rows * cols, o_vb + 3 * rows * cols
    total = o_vb + 4 * rows * cols
    slots = np.empty((len(vr), 12), np.int64)
    here = vr * cols + vc
    slots[:, 0] = here  # SW
    slots[:, 1] = here + cols  # SE
    slots[:, 2] = here + cols + 1  # NE
    slots[:, 3] = here + 1  # NW
    for o_v, o_h, first in ((o_vb, o_hb, 4), (o_va, o_ha, 8)):
        slots[:, first + 0] = o_v + here  # S
        slots[:, first + 1] = o_h + here + cols  # E
        slots[:, first + 2] = o_v + here + 1  # N
        slots[:, first + 3] = o_h + here  # W
    fans = FAN_TABLE[codes].astype(np.int64)
    # Walls along a window's edge are the padding's, not the surface's.
    on_x = (vi == 0) | (vi == grid.nx[v_block])
    on_y = (vc == 0) | (vc == grid.ny[v_block])
    fans[np.ix_(on_x, [slot[h] for slot in (BELOW_SLOT, ABOVE_SLOT) for h in (S, N)])] = -1
    fans[np.ix_(on_y, [slot[h] for slot in (BELOW_SLOT, ABOVE_SLOT) for h in (E, W)])] = -1
    keep = fans >= 0
    joints = total + 12 * np.arange(len(vr))[:, None] + fans
    pairs = np.stack([slots[keep], joints[keep]], axis=1)
    ids, inverse = np.unique(pairs, return_inverse=True)
    return ids, label_components(len(ids), inverse.reshape(-1, 2)) + base


def _add_faces(grid: _Grid, below, above, label_of, levels: list[WindowLevel]) -> None:
    """The level components with a face at t, each with one face's centre."""
    fp, fc = np.nonzero(below != above)
    faced, first = np.unique(label_of(fp * grid.cols + fc), return_index=True)
    fp, fc = fp[first], fc[first]  # one face of each faced component
    f_block = grid.block_of(fp)
    xs, ys, x_first, y_first, row0 = grid.xs, grid.ys, grid.x_first, grid.y_first, grid.row0
    fx = xs[x_first[f_block] + fp - row0[f_block] - 1]
    fx1 = xs[x_first[f_block] + fp - row0[f_block]]
    fy, fy1 = ys[y_first[f_block] + fc - 1], ys[y_first[f_block] + fc]
    for k, comp, x, y in zip(
        f_block.tolist(),
        faced.tolist(),
        ((fx + fx1) / 2).tolist(),
        ((fy + fy1) / 2).tolist(),
    ):
        levels[k].faced.add(comp)
        levels[k].points[comp] = (x, y)


@dataclass
class _Geometry:
    """The grid as lists, for tracing chains one wall at a time."""

    xs: list[float]
    ys: list[float]
    x_first: list[int]
    y_first: list[int]
    row0: list[int]
    nx: list[int]
    ny: list[int]

    @classmethod
    def of(cls, grid: _Grid) -> _Geometry:
        return cls(
            grid.xs.tolist(),
            grid.ys.tolist(),
            grid.x_first.tolist(),
            grid.y_first.tolist(),
            grid.row0.tolist(),
            grid.nx.tolist(),
            grid.ny.tolist(),
        )


def _cover(i0, i1, j0, j1, rows: int, cols: int) -> np.ndarray:
    """Which cells of the atlas the rectangles (given by padded cell ranges) cover."""
    diff = np.zeros((rows + 1, cols + 1), np.int32)
    np.add.at(diff, (i0, j0), 1)
    np.add.at(diff, (i1, j0), -1)
    np.add.at(diff, (i0, j1), -1)
    np.add.at(diff, (i1, j1), 1)
    return (diff.cumsum(0).cumsum(1)[:rows, :cols] > 0).astype(np.uint8)


def _walls(cover, grid: _Grid, o_v: int, o_h: int) -> _Walls:
    """A layer's walls inside the windows (``o_v``, ``o_h``: its slot offsets)."""
    row0, nx, ny, cols = grid.row0, grid.nx, grid.ny, grid.cols
    # Vertical walls on line r, cell column c: west cell (r, c), east (r + 1, c);
    # only lines 1 .. nx - 1 of a block are inside its window.
    vr, vc = np.nonzero(cover[:-1] != cover[1:])
    v_block = grid.block_of(vr)
    i = vr - row0[v_block]
    keep = (i >= 1) & (i < nx[v_block])
    vr, vc, v_block = vr[keep], vc[keep], v_block[keep]
    north = cover[vr, vc] == 1  # covered on the west: going north
    v_start_c = np.where(north, vc - 1, vc)
    v_dir = np.where(north, 1, 3)
    v_slot = o_v + vr * cols + vc
    # Horizontal walls on line c, cell row p: south cell (p, c), north (p, c + 1).
    hp, hc = np.nonzero(cover[:, :-1] != cover[:, 1:])
    h_block = grid.block_of(hp)
    keep = (hc >= 1) & (hc < ny[h_block])
    hp, hc, h_block = hp[keep], hc[keep], h_block[keep]
    east = cover[hp, hc + 1] == 1  # covered on the north: going east
    h_start_r = np.where(east, hp - 1, hp)
    h_dir = np.where(east, 0, 2)
    h_slot = o_h + hp * cols + hc
    return _Walls(
        np.concatenate([v_block, h_block]),
        np.concatenate([vr, h_start_r]),
        np.concatenate([v_start_c, hc]),
        np.concatenate([v_dir, h_dir]),
        np.concatenate([v_slot, h_slot]),
    )


def _trace(side: int, walls: _Walls, comps: list, geometry: _Geometry, levels: list) -> None:
    """The walls of one layer joined into chains (left turns first at a pinch)."""
    xs, ys, x_first, y_first = geometry.xs, geometry.ys, geometry.x_first, geometry.y_first
    row0, nx, ny = geometry.row0, geometry.nx, geometry.ny
    block, rs, cs = walls.block.tolist(), walls.row.tolist(), walls.col.tolist()
    dirs = walls.direction.tolist()
    out: dict[tuple[int, int], dict[int, int]] = {}  # vertex -> direction -> wall
    for w, (r, c, d) in enumerate(zip(rs, cs, dirs)):
        out.setdefault((r, c), {})[d] = w
    used = [False] * len(dirs)

    def follow(w: int) -> Chain:
        k = block[w]
        r0, last_i, last_j, fx, fy = row0[k], nx[k], ny[k], x_first[k], y_first[k]
        r, c = rs[w], cs[w]

        def at(r: int, c: int) -> tuple[float, float]:
            return (xs[fx + r - r0], ys[fy + c])

        i = r - r0
        start = at(r, c) if i == 0 or i == last_i or c == 0 or c == last_j else None
        points = [at(r, c)]
        d = dirs[w]
        while True:
            used[w] = True
            dr, dc = _STEP[d]
            r, c = r + dr, c + dc
            i = r - r0
            if i == 0 or i == last_i or c == 0 or c == last_j:
                points.append(at(r, c))
                return Chain(side, points, start, points[-1], comps[w])
            choices = out[(r, c)]
            for turn in _PREFERENCE:
                nd = (d + turn) % 4
                if nd in choices:
                    break
            else:  # pragma: no cover - a wall always goes on
                raise AssertionError("a boundary chain stops inside its window")
            w = choices[nd]
            if nd != d:
                points.append(at(r, c))
            if used[w]:  # back at the first wall: a closed loop
                if points[-1] != points[0]:
                    points.append(points[0])
                return Chain(side, points, None, None, comps[w])
            d = nd

    for w in range(len(dirs)):
        if not used[w]:
            i = rs[w] - row0[block[w]]
            if i == 0 or i == nx[block[w]] or cs[w] == 0 or cs[w] == ny[block[w]]:
                levels[block[w]].chains.append(follow(w))
    for w in range(len(dirs)):
        if not used[w]:
            levels[block[w]].chains.append(follow(w))
