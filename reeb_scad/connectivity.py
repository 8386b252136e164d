"""Connected components: a union-find over integer keys, and vectorised labelling.

Also the runs of indices that gather the rows of compressed adjacency arrays.
"""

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

    Each round hooks the larger of two roots joined by a pair onto the
    smaller, then jumps pointers until every item points at its root; pairs
    already inside one component are dropped.  A few rounds even on long
    chains (boundary loops), since hooking merges whole trees at once.
    """
    labels = np.arange(n)
    if len(pairs):
        a, b = pairs[:, 0], pairs[:, 1]
        while True:
            la, lb = labels[a], labels[b]
            apart = la != lb
            if not apart.any():
                break
            a, b, la, lb = a[apart], b[apart], la[apart], lb[apart]
            np.minimum.at(labels, np.maximum(la, lb), np.minimum(la, lb))
            while True:
                jumped = labels[labels]
                if (jumped == labels).all():
                    break
                labels = jumped
    return np.unique(labels, return_inverse=True)[1]


def ranges(starts, counts) -> np.ndarray:
    """``starts[i], ..., starts[i] + counts[i] - 1`` for each i in turn, as one array.

    With the row offsets and lengths of a compressed (CSR) array, the indices
    of those rows' entries; with ``starts`` 0, each entry's rank in its run.
    """
    counts = np.asarray(counts)
    return np.repeat(starts - np.cumsum(counts) + counts, counts) + np.arange(int(counts.sum()))
