"""The empty regions of a layer of rectangles: which one a point is in, and its lowest corner.

The plane outside a union of closed rectangles falls into components: the
unbounded one, and holes.  Each slab between consecutive distinct x values
is cut by the rectangles spanning it into intervals of y, covered or empty;
empty intervals of neighbouring slabs that overlap in more than a point are
connected (a point where two rectangles meet corner to corner is covered, so
the empty cells on either side of it are apart).  A hole's lowest corner (x,
then y) is the lower end of its lowest interval in its leftmost slab.  The
work is in the rectangles' spans over the slabs, not in the cells of a grid.
"""

from __future__ import annotations

import numpy as np

from reeb_scad.connectivity import label_components, ranges
from reeb_scad.sweep.fans import NW, SE, SW

WEST, SOUTH = (SW, NW), (SW, SE)  # the quadrants on each side of a vertex


class Voids:
    """The empty components of the plane outside ``rects`` ((k, 2, 2): lower, upper corners)."""

    def __init__(self, rects: np.ndarray) -> None:
        xs = np.unique(rects[:, :, 0])
        ys = np.unique(rects[:, :, 1])
        self.xs, self.ys = xs, ys
        stride = len(ys) + 2  # one slab's keys: (slab + 1) * stride + (rank + 1)
        self.stride = stride
        r0, r1 = np.searchsorted(ys, rects[:, 0, 1]), np.searchsorted(ys, rects[:, 1, 1])
        by_low = np.argsort(r0, kind="stable")  # so that a stable sort by slab gives (slab, low)
        r0, r1 = r0[by_low], r1[by_low]
        i0 = np.searchsorted(xs, rects[by_low, 0, 0])
        counts = np.searchsorted(xs, rects[by_low, 1, 0]) - i0
        slab = ranges(i0, counts)
        low, high = np.repeat(r0, counts), np.repeat(r1, counts)
        small = slab.astype(np.int16) if len(xs) < 2**15 else slab  # a radix sort
        order = np.argsort(small, kind="stable")
        slab, low, high = slab[order], low[order], high[order]
        # Within a slab the rectangles sorted by their lower ends: an empty
        # interval starts wherever the next lower end passes every upper end
        # so far.  Keys of one slab exceed every key of the slabs before it.
        reach = np.maximum.accumulate((slab + 1) * stride + high + 1) - (slab + 1) * stride - 1
        first = np.r_[True, slab[1:] != slab[:-1]]
        last = np.r_[slab[1:] != slab[:-1], True]
        gap = ~first & (low > np.r_[0, reach[:-1]])
        # Empty intervals (slab, lower rank, upper rank); -1 and len(ys) stand
        # for minus and plus infinity.  Slabs run from -1 (left of all) to
        # len(xs) - 1 (right of all); slabs no rectangle spans are empty.
        spanned = np.zeros(len(xs) + 1, bool)
        spanned[slab + 1] = True
        bare = np.flatnonzero(~spanned) - 1
        top = len(ys)
        i_slab = np.concatenate([slab[first], slab[gap], slab[last], bare])
        i_low = np.concatenate(
            [
                np.full(first.sum(), -1),
                np.r_[0, reach[:-1]][gap],
                reach[last],
                np.full(len(bare), -1),
            ]
        )
        i_high = np.concatenate(
            [low[first], low[gap], np.full(last.sum(), top), np.full(len(bare), top)]
        )
        keys = (i_slab + 1) * stride + i_low + 1
        order = np.argsort(keys)
        self.slab, self.low, self.high = i_slab[order], i_low[order], i_high[order]
        self.low_keys = keys[order]
        high_keys = (self.slab + 1) * stride + self.high + 1
        # Intervals of slab s + 1 overlapping one of slab s: from the first
        # whose upper end is above its lower end to the last whose lower end
        # is below its upper end.
        start = np.searchsorted(high_keys, self.low_keys + stride, side="right")
        stop = np.searchsorted(self.low_keys, high_keys + stride, side="left")
        counts = np.maximum(stop - start, 0)
        mine = np.repeat(np.arange(len(self.slab)), counts)
        other = ranges(start, counts)
        self.label = label_components(len(self.slab), np.stack([mine, other], axis=1))
        count = int(self.label.max()) + 1 if len(self.label) else 0
        unbounded = np.zeros(count, bool)
        outer = (
            (self.low == -1) | (self.high == top) | (self.slab == -1) | (self.slab == len(xs) - 1)
        )
        unbounded[self.label[outer]] = True
        self.unbounded = unbounded
        lowest = np.argsort(self.label, kind="stable")  # by label, then slab, then low
        firsts = lowest[np.r_[True, self.label[lowest][1:] != self.label[lowest][:-1]]]
        self.corner = np.full((count, 2), np.nan)
        bounded = ~unbounded[self.label[firsts]]
        chosen = firsts[bounded]
        self.corner[self.label[chosen]] = np.stack(
            [xs[self.slab[chosen]], ys[self.low[chosen]]], axis=1
        )

    def region(self, x: float, y: float, quadrant: int) -> int | None:
        """The label of the empty region holding the cell at ``quadrant`` of the vertex (x, y).

        ``None`` when the cell is covered.
        """
        if quadrant in WEST:
            slab = int(np.searchsorted(self.xs, x, side="left")) - 1
        else:
            slab = int(np.searchsorted(self.xs, x, side="right")) - 1
        if quadrant in SOUTH:
            rank = int(np.searchsorted(self.ys, y, side="left")) - 1
        else:
            rank = int(np.searchsorted(self.ys, y, side="right")) - 1
        at = int(np.searchsorted(self.low_keys, (slab + 1) * self.stride + rank + 1, "right")) - 1
        if at < 0 or self.slab[at] != slab or self.high[at] <= rank:
            return None
        return int(self.label[at])

    def hole_corner(self, region: int) -> tuple[float, float] | None:
        """The lowest corner of an empty region; ``None`` for the unbounded one."""
        if self.unbounded[region]:
            return None
        cx, cy = self.corner[region]
        return float(cx), float(cy)

    def lowest_corner(self, x: float, y: float, quadrant: int):
        """The lowest corner of the hole holding the cell at ``quadrant`` of the vertex (x, y).

        ``None`` for the unbounded region; ``False`` when the cell is covered.
        """
        region = self.region(x, y, quadrant)
        return False if region is None else self.hole_corner(region)
