"""Connected components: a union-find over integer keys, and vectorised labelling."""

from __future__ import annotations

import numpy as np


class UnionFind:
    """Union-find over integer keys, created on first use (path halving)."""

    def __init__(self) -> None:
        self.parent: dict[int, int] = {}

    def find(self, key: int) -> int:
        parent = self.parent
        parent.setdefault(key, key)
        root = key
        while parent[root] != root:
            root = parent[root]
        while parent[key] != root:
            parent[key], key = root, parent[key]
        return root


def label_components(n: int, pairs: np.ndarray) -> np.ndarray:
    """Component labels 0..k-1 of ``n`` items joined by ``pairs`` (k, 2), with numpy.

    Minimum-label propagation with pointer jumping; converges in a few rounds
    on the small-diameter graphs it is used for (fans, grids of cells).
    """
    labels = np.arange(n)
    if len(pairs):
        a, b = pairs[:, 0], pairs[:, 1]
        while True:
            low = np.minimum(labels[a], labels[b])
            if ((labels[a] == low) & (labels[b] == low)).all():
                break
            np.minimum.at(labels, a, low)
            np.minimum.at(labels, b, low)
            labels = labels[labels]
    return np.unique(labels, return_inverse=True)[1]
