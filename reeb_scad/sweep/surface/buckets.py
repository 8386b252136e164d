"""The rectangles present at a height of the surface sweep, filed in grids of buckets."""

from __future__ import annotations

import math

import numpy as np


class Buckets:
    """The rectangles present, filed in grids of square buckets.

    A rectangle goes to the grid (its *tier*) whose buckets are at least as
    large as it (the median rectangle's size times a power of two), so it lies in at most
    two by two of them whatever its size: a base plate under small parts
    costs no more to file than the parts.
    """

    def __init__(self, rects: np.ndarray) -> None:
        self.corners = rects.tolist()
        extent = (rects[:, 1] - rects[:, 0]).max(axis=1)
        base = float(np.median(extent)) if len(extent) else 1.0
        tier = np.maximum(0, np.ceil(np.log2(extent / base))).astype(np.int64)
        size = base * np.exp2(tier)
        first = np.floor(rects[:, 0] / size[:, None]).astype(np.int64)
        last = np.floor(rects[:, 1] / size[:, None]).astype(np.int64)
        self.tier = tier.tolist()
        self.spans = np.concatenate([first, last], axis=1).tolist()
        self.sizes = {k: base * 2.0**k for k in set(self.tier)}
        self.files: dict[int, dict[tuple[int, int], set[int]]] = {}

    @staticmethod
    def _cells(i0: int, j0: int, i1: int, j1: int):
        return ((i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1))

    def add(self, boxes: list[int]) -> None:
        for box in boxes:
            files = self.files.setdefault(self.tier[box], {})
            for cell in self._cells(*self.spans[box]):
                files.setdefault(cell, set()).add(box)

    def remove(self, boxes: list[int]) -> None:
        for box in boxes:
            files = self.files[self.tier[box]]
            for cell in self._cells(*self.spans[box]):
                filed = files[cell]
                filed.discard(box)
                if not filed:
                    del files[cell]

    def touching(self, lo, hi) -> list[int]:
        """The rectangles present that meet the closed window ``(lo, hi)``, sorted."""
        found: set[int] = set()
        for tier, files in self.files.items():
            size = self.sizes[tier]
            i0, j0 = math.floor(lo[0] / size), math.floor(lo[1] / size)
            i1, j1 = math.floor(hi[0] / size), math.floor(hi[1] / size)
            if (i1 - i0 + 1) * (j1 - j0 + 1) <= len(files):
                for cell in self._cells(i0, j0, i1, j1):
                    if cell in files:
                        found.update(files[cell])
            else:  # a window wider than what is filed: look at what is filed
                for (i, j), filed in files.items():
                    if i0 <= i <= i1 and j0 <= j <= j1:
                        found.update(filed)
        corners = self.corners
        return sorted(box for box in found if meets(corners[box], lo, hi))


def meets(rect, lo, hi) -> bool:
    """Whether the closed rectangle ``rect`` meets the closed window ``(lo, hi)``."""
    (x0, y0), (x1, y1) = rect
    return x0 <= hi[0] and x1 >= lo[0] and y0 <= hi[1] and y1 >= lo[1]
