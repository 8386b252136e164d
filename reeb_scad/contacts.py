"""Which boxes touch, found by sort and sweep (never all pairs).

Two closed boxes intersect in a box; its dimension says how they touch:
3 (overlap in volume), 2 (a shared face patch), 1 (only an edge), 0 (only a
corner).  Boxes are *connected* when that dimension is at least 2; lower
contacts are reported to the user, since they look joined but are not.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

# Candidate pairs examined per vectorised step: bounds the temporary arrays.
_CHUNK = 1 << 22


def touching_pairs(boxes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All pairs ``i < j`` of intersecting closed boxes, and each intersection's dimension.

    Returns ``(pairs, dims)``: an int64 array of shape (k, 2) and an int8 array
    of shape (k,).  Sorts on the axis with the fewest overlapping candidates,
    so the cost is O(n log n + c) for c candidate pairs on that axis.
    """
    n = len(boxes)
    if n < 2:
        return np.empty((0, 2), np.int64), np.empty(0, np.int8)
    lo, hi = boxes[:, 0, :], boxes[:, 1, :]
    best = None
    for axis in range(3):
        order = np.argsort(lo[:, axis], kind="stable")
        ends = np.searchsorted(lo[order, axis], hi[order, axis], side="right")
        counts = ends - np.arange(1, n + 1)
        total = int(counts.sum())
        if best is None or total < best[0]:
            best = (total, order, counts)
    _, order, counts = best
    lo_s, hi_s = lo[order], hi[order]
    found_pairs, found_dims = [], []
    for first, last in _chunks(counts):
        sub = counts[first:last]
        i = np.repeat(np.arange(first, last), sub)
        within = np.arange(len(i)) - np.repeat(np.cumsum(sub) - sub, sub)
        j = i + 1 + within
        overlap = np.minimum(hi_s[i], hi_s[j]) - np.maximum(lo_s[i], lo_s[j])
        meets = (overlap >= 0).all(axis=1)
        dims = (overlap[meets] > 0).sum(axis=1).astype(np.int8)
        a, b = order[i[meets]], order[j[meets]]
        found_pairs.append(np.stack([np.minimum(a, b), np.maximum(a, b)], axis=1))
        found_dims.append(dims)
    if not found_pairs:
        return np.empty((0, 2), np.int64), np.empty(0, np.int8)
    return np.concatenate(found_pairs).astype(np.int64), np.concatenate(found_dims)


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
