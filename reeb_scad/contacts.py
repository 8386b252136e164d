"""Which boxes touch, found on a uniform grid of cells (never all pairs).

Two closed boxes intersect in a box; its dimension says how they touch:
3 (overlap in volume), 2 (a shared face patch), 1 (only an edge), 0 (only a
corner).  Boxes are *connected* when that dimension is at least 2; lower
contacts are reported to the user, since they look joined but are not.

>>> boxes = np.array([[[0, 0, 0], [1, 1, 1]], [[1, 0, 0], [2, 1, 1]],
...                   [[2, 1, 0], [3, 2, 1]]], float)
>>> contacts = touching_pairs(boxes)
>>> contacts.pairs.tolist(), contacts.dims.tolist()
([[0, 1], [1, 2]], [2, 1])
>>> contacts.connected.tolist()
[[0, 1]]
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import NamedTuple

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.connectivity import ranges
from reeb_scad.errors import BadValueError

# Candidate pairs examined per vectorised step: bounds the temporary arrays.
_CHUNK = 1 << 22
# (box, cell) entries handled at once: the cells are cut into slabs along one
# axis of about this many entries, so that a slab's arrays stay in the cache.
#: The most touching pairs kept (16 bytes each here, and a few dozen in a sweep's
#: adjacency): 10^5 copies of one cube would be 5*10^9 pairs, tens of gigabytes.
MAX_CONTACTS = 100_000_000

_SLAB_ENTRIES = 1 << 17
# Boxes whose extents choose the grid cell (a strided sample of larger models).
_CELL_SAMPLE = 1 << 14
# The largest boxes, counted besides the sample when choosing the cell.
_LARGEST = 64


class Contacts(NamedTuple):
    """Pairs ``i < j`` of touching boxes (k, 2) and the dimension of each contact (k,)."""

    pairs: np.ndarray
    dims: np.ndarray

    @property
    def connected(self) -> np.ndarray:
        """The pairs that share a face patch or volume: connected boxes."""
        return self.pairs[self.dims >= 2]

    @property
    def thin(self) -> np.ndarray:
        """The pairs that touch only along an edge or at a corner."""
        return self.pairs[self.dims < 2]


def touching_pairs(boxes: np.ndarray) -> Contacts:
    """All pairs ``i < j`` of intersecting closed boxes, and each intersection's dimension.

    Returns :class:`Contacts` ``(pairs, dims)``: an int64 array of shape (k, 2)
    and an int8 array of shape (k,).  Boxes are binned on a uniform grid (cells a small multiple
    of a typical box, by estimated cost); pairs are tested only within a cell
    and reported only in the cell that holds the lower corner of their
    intersection, so each pair is found once.  Sparse models cost
    O(n log n + k); only crowded cells, such as long bars crossing, approach
    all pairs, as their k does.  The grid is worked through in slabs, each
    small enough to stay in the cache, so time per box holds steady as models
    grow.  More than :data:`MAX_CONTACTS` pairs are a
    :class:`~reeb_scad.errors.BadValueError`, not a machine out of memory.
    """
    n = len(boxes)
    if n < 2:
        return _empty()
    # Slabs run along an axis the boxes are already sorted on (the sweep
    # hands them over sorted by their bottoms), else along x after sorting:
    # each slab's boxes are then a run in memory.  Coordinates are permuted
    # so that the slab axis comes first.
    axes = _slab_axes(boxes)
    local = None
    if axes is None:
        axes = (0, 1, 2)
        local = np.argsort(boxes[:, 0, 0], kind="stable")
        boxes = boxes[local]
    lo, hi = boxes[:, 0, list(axes)], boxes[:, 1, list(axes)]
    origin = lo.min(axis=0)
    cell = _cell_size(lo, hi, origin)
    first = np.floor((lo - origin) / cell).astype(np.int64)
    last = np.floor((hi - origin) / cell).astype(np.int64)
    dims = last.max(axis=0) + 2
    grid = _Grid(lo, hi, first, last, dims)
    found_pairs, found_dims, found = [], [], 0
    for x0, x1 in _slabs(first, last):
        for a, b, dim in grid.pairs_in_slab(x0, x1):
            found += len(a)
            if found > MAX_CONTACTS:
                raise BadValueError(
                    f"more than {MAX_CONTACTS:,} pairs of boxes touch (boxes that overlap "
                    "very many others, such as many copies of one cube); each pair needs "
                    "memory in the sweep"
                )
            if local is not None:
                a, b = local[a], local[b]  # back to the caller's numbering
            found_pairs.append(np.stack([np.minimum(a, b), np.maximum(a, b)], axis=1))
            found_dims.append(dim)
    if not found_pairs:
        return _empty()
    return Contacts(np.concatenate(found_pairs).astype(np.int64), np.concatenate(found_dims))


def _slab_axes(boxes: np.ndarray) -> tuple[int, int, int] | None:
    """The three axes, first one along which the boxes' lower corners are sorted; else None."""
    for axis in (2, 0, 1):
        bottoms = boxes[:, 0, axis]
        if (bottoms[1:] >= bottoms[:-1]).all():
            return (axis, *plane_axes(axis))
    return None


class _Grid:
    """Boxes (sorted on the first axis) binned on the grid; pairs found cell by cell."""

    def __init__(self, lo, hi, first, last, dims) -> None:
        self.first, self.last, self.dims = first, last, dims
        self.widest = int((last[:, 0] - first[:, 0]).max())
        # One contiguous array per axis: pair tests gather single values.
        self.lo_axes = [np.ascontiguousarray(lo[:, k]) for k in range(3)]
        self.hi_axes = [np.ascontiguousarray(hi[:, k]) for k in range(3)]
        self.first_axes = [np.ascontiguousarray(first[:, k]) for k in range(3)]

    def pairs_in_slab(self, x0: int, x1: int) -> Iterator[tuple[np.ndarray, ...]]:
        """Pairs (a, b, dimension) whose intersection's lower corner is in columns x0..x1-1."""
        first, last, dims = self.first, self.last, self.dims
        # The boxes reaching the slab: their first column is at most x1 - 1 and
        # at least x0 - widest (a run, by the numbering), their last >= x0.
        if x0 == 0 and x1 > last[:, 0].max():  # one slab: every box, unclipped
            member, f, spans = None, first, last - first + 1
        else:
            begin, end = np.searchsorted(first[:, 0], [x0 - self.widest, x1])
            member = begin + np.flatnonzero(last[begin:end, 0] >= x0)
            f, g = first[member], last[member]
            f[:, 0] = np.maximum(f[:, 0], x0)
            g[:, 0] = np.minimum(g[:, 0], x1 - 1)
            spans = g - f + 1
        if len(f) < 2:
            return
        counts = spans.prod(axis=1)
        entry = np.repeat(np.arange(len(f)), counts)
        rank = ranges(0, counts)
        sy, sz = spans[entry, 1], spans[entry, 2]
        cx = f[entry, 0] + rank // (sy * sz)
        cy = f[entry, 1] + (rank // sz) % sy
        cz = f[entry, 2] + rank % sz
        key = (cx * dims[1] + cy) * dims[2] + cz
        order = np.argsort(key, kind="stable")
        key, box = key[order], entry[order]
        if member is not None:
            box = member[box]
        # Pairs within each cell: element p pairs with the later elements of its run.
        run_end = np.searchsorted(key, key, side="right")
        partners = run_end - np.arange(len(key)) - 1
        for start, stop in _chunks(partners):
            sub = partners[start:stop]
            i = np.repeat(np.arange(start, stop), sub)
            j = i + 1 + ranges(0, sub)
            a, b = box[i], box[j]
            # Two boxes share a run of cells; keep the pair only in the lowest,
            # which holds the lower corner of their intersection, if any.
            fx, fy, fz = self.first_axes
            home = np.maximum(fx[a], fx[b]) * dims[1] + np.maximum(fy[a], fy[b])
            home = home * dims[2] + np.maximum(fz[a], fz[b])
            once = home == key[i]
            a, b = a[once], b[once]
            dim = np.zeros(len(a), np.int8)
            for lo, hi in zip(self.lo_axes, self.hi_axes):
                overlap = np.minimum(hi[a], hi[b]) - np.maximum(lo[a], lo[b])
                meets = overlap >= 0
                a, b, dim = a[meets], b[meets], dim[meets] + (overlap[meets] > 0)
            yield a, b, dim


def _slabs(first: np.ndarray, last: np.ndarray) -> Iterator[tuple[int, int]]:
    """Column ranges [x0, x1) holding about ``_SLAB_ENTRIES`` (box, cell) entries each."""
    columns = int(last[:, 0].max()) + 1
    spans = last - first + 1
    per_column = spans[:, 1] * spans[:, 2]  # a box's entries in each of its columns
    if float(per_column @ spans[:, 0]) <= _SLAB_ENTRIES:
        yield 0, columns
        return
    weight = np.bincount(first[:, 0], per_column, columns + 1)
    weight -= np.bincount(last[:, 0] + 1, per_column, columns + 1)
    cumulative = np.cumsum(np.cumsum(weight)[:columns])
    cuts = np.searchsorted(
        cumulative, np.arange(1, cumulative[-1] // _SLAB_ENTRIES + 1) * _SLAB_ENTRIES
    )
    bounds = np.unique(np.concatenate([[0], cuts + 1, [columns]]).clip(0, columns))
    yield from zip(bounds[:-1].tolist(), bounds[1:].tolist())


def _cell_size(lo: np.ndarray, hi: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """The grid cell, chosen among multiples of the median box by estimated cost.

    Small cells make each box cover many cells (binning costs); large ones
    crowd many boxes into a cell (pair tests cost).  For each candidate (half
    the median box to eight times it; then on in steps of two up to the whole
    model while the largest candidate is the cheapest) the number of (box,
    cell) entries is counted on a strided sample of the boxes plus the boxes
    much larger than the median (one block a thousand times the size of the
    rest covers a billion small cells, and a sample would miss it), and the
    pairs per cell are estimated as if the entries were spread evenly over
    the occupied extent.
    """
    span = hi.max(axis=0) - origin
    n = len(lo)
    stride = max(1, n // _CELL_SAMPLE)
    sample = np.arange(0, n, stride)
    base = np.maximum(np.median(hi[sample] - lo[sample], axis=0), np.maximum(span, 1.0) * 1e-9)
    large = sample[:0]
    if stride > 1:  # else the sample is every box
        extent = hi - lo
        large = np.flatnonzero((extent > 4 * base).any(axis=1))
        if len(large) > _LARGEST:  # the ones covering most cells
            score = (extent[large] / base + 1).prod(axis=1)
            large = large[np.argpartition(score, -_LARGEST)[-_LARGEST:]]
        if len(large):
            sample = np.setdiff1d(sample, large, assume_unique=True)
    groups = ((sample, stride), (large, 1))

    def candidates(factors: np.ndarray) -> np.ndarray:  # (candidate, axis)
        with np.errstate(over="ignore"):  # a cell past the largest double holds everything
            return base * factors[:, None]

    cells = candidates(np.array([0.5, 1.0, 2.0, 4.0, 8.0]))
    cost = _cell_costs(lo, hi, origin, span, cells, groups)
    top = float((span / base).max())
    if int(np.argmin(cost)) == len(cells) - 1 and top > 8.0:
        more = candidates(2.0 ** np.arange(4, int(np.ceil(np.log2(top))) + 2))
        cells = np.concatenate([cells, more])
        cost = np.concatenate([cost, _cell_costs(lo, hi, origin, span, more, groups)])
    return cells[int(np.argmin(cost))]


def _cell_costs(lo, hi, origin, span, cells, groups) -> np.ndarray:
    """The estimated cost of a grid of each of ``cells`` (candidate, axis): the
    entries of each group of boxes ``(rows, weight)``, and the pairs in a cell."""
    cells = cells[:, None, :]  # (candidate, 1, axis)
    entries = np.zeros(len(cells))
    for rows, weight in groups:
        if len(rows):
            spans = np.floor((hi[rows] - origin) / cells) - np.floor((lo[rows] - origin) / cells)
            entries += (spans + 1).prod(axis=2).sum(axis=1) * weight
    occupied = (np.floor(span / cells[:, 0]) + 1).prod(axis=1)
    return entries + entries * entries / (2 * np.minimum(occupied, entries))


def _empty() -> Contacts:
    return Contacts(np.empty((0, 2), np.int64), np.empty(0, np.int8))


def _chunks(counts: np.ndarray) -> Iterator[tuple[int, int]]:
    """Ranges of boxes whose candidate counts add up to about ``_CHUNK``."""
    cumulative = np.cumsum(counts)
    first, n = 0, len(counts)
    while first < n:
        base = cumulative[first - 1] if first else 0
        last = int(np.searchsorted(cumulative, base + _CHUNK, side="right"))
        last = max(last, first + 1)
        if cumulative[last - 1] > base:
            yield first, min(last, n)
        first = last


def adjacency(n: int, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Compressed neighbour lists (indptr, indices) of an undirected pair list."""
    if len(pairs) == 0:
        return np.zeros(n + 1, np.int64), np.empty(0, np.int64)
    both = np.concatenate([pairs, pairs[:, ::-1]])
    order = np.lexsort((both[:, 1], both[:, 0]))
    both = both[order]
    indptr = np.zeros(n + 1, np.int64)
    np.cumsum(np.bincount(both[:, 0], minlength=n), out=indptr[1:])
    return indptr, both[:, 1].copy()
