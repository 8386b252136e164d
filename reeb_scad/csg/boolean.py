"""Exact booleans of sets of boxes on an integer grid.

A :class:`BoxSet` is a union of closed boxes whose corners are integer ranks
(the index of each coordinate among all the distinct coordinates of a
model, per axis: :mod:`reeb_scad.csg.boxes` compresses them), so every
comparison is exact and the work is numpy's.  Boxes of a set may overlap: a
union is the concatenation of its operands.  Each box remembers ``source``,
the index of the cube it was cut from.

Booleans are regularised, as OpenSCAD's: the result is the closure of the
interior, so faces that only touch add or remove nothing.

* ``intersection(A, B)`` is the set of positive-volume intersections of the
  pairs of boxes that overlap, found with the contact grid of
  :func:`~reeb_scad.contacts.touching_pairs`: O(n log n + k) for k pairs.
* ``difference(A, B)`` cuts every box of ``A`` by the boxes of ``B`` it
  overlaps, all boxes of ``A`` at once, as a k-d split: a piece with no box
  of ``B`` on it is kept, a piece inside one is dropped, and any other piece
  is split at the median of the faces of its ``B`` boxes that cross it, on
  the axis that has most of them.  Each round halves the faces a piece
  holds, so a plate with k holes takes O(log k) rounds of O(k) work and
  comes out as O(k) boxes: the work grows with the pieces made, not with
  the product of the operands' sizes.

Small operands (at most ``SMALL_PAIRS`` pairs) are cut by Python instead,
on the set's rows as tuples: each box of ``B`` in turn carves the pieces it
overlaps into at most six slabs.  A CSG tree of thousands of primitives has
thousands of such booleans, and numpy's fixed cost per call would be most of
their work.  Both paths give the same point set; the tests run both.

>>> plate = BoxSet.of([[0, 0, 0, 3, 3, 1]])
>>> hole = BoxSet.of([[1, 1, 0, 2, 2, 1]])
>>> ring = difference(plate, hole)
>>> len(ring), int(ring.volume())
(4, 8)
>>> int(intersection(plate, hole).volume()), len(difference(hole, plate))
(1, 0)
"""

from __future__ import annotations

import numpy as np

from reeb_scad.contacts import touching_pairs

__all__ = ["BoxSet", "difference", "intersection", "union"]

# Up to this many pairs, test them all; beyond, find them on the contact grid.
_DIRECT = 4096
# Up to this many boxes, a union is a list of tuples; up to this many pairs of
# operands, a difference or an intersection is computed by Python on them.
# (A random CSG tree has thousands of such small booleans, where numpy's cost
# per call would be most of the work.)
SMALL = 64
SMALL_PAIRS = 64


class BoxSet:
    """Boxes as int64 ``lo`` and ``hi`` arrays of shape (k, 3), and their ``source`` (k,).

    A small set is also, or only, its ``rows``: tuples ``(x0, y0, z0, x1, y1,
    z1, source)``.  Each form is made from the other when first asked for,
    and kept.
    """

    __slots__ = ("_lo", "_hi", "_source", "_rows")

    def __init__(self, lo: np.ndarray, hi: np.ndarray, source: np.ndarray) -> None:
        self._lo, self._hi, self._source, self._rows = lo, hi, source, None

    @staticmethod
    def of(rows, source=None) -> BoxSet:
        """A set from rows ``(x0, y0, z0, x1, y1, z1)``; sources default to row numbers."""
        array = np.asarray(rows, dtype=np.int64).reshape(-1, 6)
        if source is None:
            source = np.arange(len(array))
        return BoxSet(array[:, :3].copy(), array[:, 3:].copy(), np.asarray(source, np.int64))

    @staticmethod
    def of_rows(rows: list[tuple]) -> BoxSet:
        """A set from tuples ``(x0, y0, z0, x1, y1, z1, source)``."""
        boxes = BoxSet(None, None, None)
        boxes._rows = rows
        return boxes

    @staticmethod
    def empty() -> BoxSet:
        return BoxSet.of_rows([])

    def __len__(self) -> int:
        return len(self._rows) if self._rows is not None else len(self._source)

    @property
    def lo(self) -> np.ndarray:
        if self._lo is None:
            self._arrays()
        return self._lo

    @property
    def hi(self) -> np.ndarray:
        if self._hi is None:
            self._arrays()
        return self._hi

    @property
    def source(self) -> np.ndarray:
        if self._source is None:
            self._arrays()
        return self._source

    @property
    def rows(self) -> list[tuple]:
        if self._rows is None:
            table = np.concatenate([self._lo, self._hi, self._source[:, None]], axis=1)
            self._rows = list(map(tuple, table.tolist()))
        return self._rows

    def _arrays(self) -> None:
        table = np.array(self._rows, np.int64).reshape(-1, 7)
        self._lo, self._hi, self._source = table[:, :3], table[:, 3:6], table[:, 6]

    def take(self, rows) -> BoxSet:
        return BoxSet(self.lo[rows], self.hi[rows], self.source[rows])

    def volume(self) -> int:
        """Sum of the boxes' volumes in rank units (the union's only when they are disjoint)."""
        return int((self.hi - self.lo).prod(axis=1).sum())


def union(sets: list[BoxSet]) -> BoxSet:
    """The union: every operand's boxes, in order."""
    sets = [s for s in sets if len(s)]
    if not sets:
        return BoxSet.empty()
    if len(sets) == 1:
        return sets[0]
    if sum(map(len, sets)) <= SMALL:
        return BoxSet.of_rows([row for s in sets for row in s.rows])
    return BoxSet(
        np.concatenate([s.lo for s in sets]),
        np.concatenate([s.hi for s in sets]),
        np.concatenate([s.source for s in sets]),
    )


def overlapping(a: BoxSet, b: BoxSet) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs ``(i, j)`` of a box of ``a`` and a box of ``b`` that share volume."""
    if not len(a) or not len(b):
        empty = np.empty(0, np.int64)
        return empty, empty
    n = len(a)
    if n * len(b) <= _DIRECT:  # small: test every pair at once
        meet = (
            (np.minimum(a.hi[:, None], b.hi[None]) > np.maximum(a.lo[:, None], b.lo[None]))
            .all(axis=2)
            .nonzero()
        )
        return meet[0], meet[1]
    both = np.empty((n + len(b), 2, 3), np.float64)  # ranks are exact in float64
    both[:n, 0], both[:n, 1] = a.lo, a.hi
    both[n:, 0], both[n:, 1] = b.lo, b.hi
    contacts = touching_pairs(both)
    first, second = contacts.pairs[:, 0], contacts.pairs[:, 1]
    keep = (contacts.dims == 3) & (first < n) & (second >= n)
    return first[keep], second[keep] - n


def intersection(a: BoxSet, b: BoxSet) -> BoxSet:
    """The regularised intersection; each piece keeps the source of its box in ``a``."""
    if len(a) * len(b) <= SMALL_PAIRS:
        return BoxSet.of_rows(_small_intersection(a.rows, b.rows))
    i, j = overlapping(a, b)
    return BoxSet(np.maximum(a.lo[i], b.lo[j]), np.minimum(a.hi[i], b.hi[j]), a.source[i])


def difference(a: BoxSet, b: BoxSet) -> BoxSet:
    """The regularised difference ``a - b``, as disjoint pieces of ``a``'s boxes."""
    if not len(a) or not len(b):
        return a
    if len(a) * len(b) <= SMALL_PAIRS:
        return BoxSet.of_rows(_small_difference(a.rows, b.rows))
    piece, cutter = overlapping(a, b)
    lo, hi, source = a.lo, a.hi, a.source
    kept: list[BoxSet] = []
    while True:
        touched = np.zeros(len(source), bool)
        touched[piece] = True
        kept.append(BoxSet(lo[~touched], hi[~touched], source[~touched]))
        if not len(piece):
            break
        blo, bhi = b.lo[cutter], b.hi[cutter]
        plo, phi = lo[piece], hi[piece]
        covered = np.zeros(len(source), bool)
        covered[piece[((blo <= plo) & (bhi >= phi)).all(axis=1)]] = True
        live = touched & ~covered
        pair_live = live[piece]
        piece, cutter = piece[pair_live], cutter[pair_live]
        blo, bhi, plo, phi = blo[pair_live], bhi[pair_live], plo[pair_live], phi[pair_live]
        axis, plane = _split_planes(len(source), piece, blo, bhi, plo, phi)
        # Split every live piece in two at its plane; the pairs follow their halves.
        rows = np.flatnonzero(live)
        renumber = np.full(len(source), -1, np.int64)
        renumber[rows] = np.arange(len(rows))
        k = len(rows)
        cut_axis, cut_at = axis[rows], plane[rows]
        low_hi, high_lo = hi[rows].copy(), lo[rows].copy()
        low_hi[np.arange(k), cut_axis] = cut_at
        high_lo[np.arange(k), cut_axis] = cut_at
        lo = np.concatenate([lo[rows], high_lo])
        hi = np.concatenate([low_hi, hi[rows]])
        source = np.concatenate([source[rows], source[rows]])
        pair_axis, pair_at = axis[piece], plane[piece]
        index = np.arange(len(piece))
        goes_low = blo[index, pair_axis] < pair_at
        goes_high = bhi[index, pair_axis] > pair_at
        local = renumber[piece]
        piece = np.concatenate([local[goes_low], local[goes_high] + k])
        cutter = np.concatenate([cutter[goes_low], cutter[goes_high]])
    return union(kept)


def _split_planes(n, piece, blo, bhi, plo, phi) -> tuple[np.ndarray, np.ndarray]:
    """Per piece, the axis with most crossing cutter faces and their median there.

    Every live pair has a face strictly inside its piece (the cutter overlaps
    the piece and does not cover it), so every live piece gets a plane.
    """
    faces = []
    for face in (blo, bhi):
        inside = (face > plo) & (face < phi)
        which, axis = np.nonzero(inside)
        faces.append((piece[which], axis, face[which, axis]))
    owner = np.concatenate([f[0] for f in faces])
    axis = np.concatenate([f[1] for f in faces])
    at = np.concatenate([f[2] for f in faces])
    counts = np.bincount(owner * 3 + axis, minlength=3 * n).reshape(n, 3)
    best = counts.argmax(axis=1)
    chosen = axis == best[owner]
    owner, at = owner[chosen], at[chosen]
    order = np.lexsort((at, owner))
    owner, at = owner[order], at[order]
    starts = np.searchsorted(owner, np.arange(n))
    sizes = counts[np.arange(n), best]
    plane = np.zeros(n, np.int64)
    has = sizes > 0
    plane[has] = at[starts[has] + sizes[has] // 2]
    return best, plane


def _small_intersection(a: list[tuple], b: list[tuple]) -> list[tuple]:
    """The intersection of a few rows with a few: every pair that shares volume."""
    out = []
    for x0, y0, z0, x1, y1, z1, source in a:
        for u0, v0, w0, u1, v1, w1, _ in b:
            lx, ly, lz = max(x0, u0), max(y0, v0), max(z0, w0)
            hx, hy, hz = min(x1, u1), min(y1, v1), min(z1, w1)
            if lx < hx and ly < hy and lz < hz:
                out.append((lx, ly, lz, hx, hy, hz, source))
    return out


def _small_difference(pieces: list[tuple], cutters: list[tuple]) -> list[tuple]:
    """A few rows minus a few: each cutter in turn carves the pieces it overlaps.

    A piece that a cutter overlaps is replaced by at most six slabs around it:
    the parts below and above the cutter along x, then along y within it,
    then along z within both.  What is left is inside the cutter.
    """
    for u0, v0, w0, u1, v1, w1, _ in cutters:
        out = []
        for piece in pieces:
            x0, y0, z0, x1, y1, z1, s = piece
            if u0 >= x1 or u1 <= x0 or v0 >= y1 or v1 <= y0 or w0 >= z1 or w1 <= z0:
                out.append(piece)
                continue
            if x0 < u0:
                out.append((x0, y0, z0, u0, y1, z1, s))
                x0 = u0
            if u1 < x1:
                out.append((u1, y0, z0, x1, y1, z1, s))
                x1 = u1
            if y0 < v0:
                out.append((x0, y0, z0, x1, v0, z1, s))
                y0 = v0
            if v1 < y1:
                out.append((x0, v1, z0, x1, y1, z1, s))
                y1 = v1
            if z0 < w0:
                out.append((x0, y0, z0, x1, y1, w0, s))
            if w1 < z1:
                out.append((x0, y0, w1, x1, y1, z1, s))
        pieces = out
        if not pieces:
            break
    return pieces
