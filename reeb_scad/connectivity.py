"""Connected components: a union-find, and vectorised labelling with numpy.

Also the runs of indices that gather the rows of compressed adjacency arrays.
"""

from __future__ import annotations

import numpy as np


class UnionFind:
    """Union-find over hashable keys, each created on first use (path halving).

    >>> sets = UnionFind()
    >>> sets.union(1, 2, 3)
    1
    >>> sets.union(7, 8)
    7
    >>> sets.absorb(sets[7], [9, 10])
    >>> sets[3] == sets[1], sets[7] == sets[1]
    (True, False)
    >>> sorted(sorted(s) for s in sets.to_sets())
    [[1, 2, 3], [7, 8, 9, 10]]
    """

    def __init__(self) -> None:
        self._parent: dict = {}

    def find(self, key):
        """The representative of ``key``'s set (``key`` is added if new)."""
        parent = self._parent
        parent.setdefault(key, key)
        root = key
        while parent[root] != root:
            root = parent[root]
        while parent[key] != root:
            parent[key], key = root, parent[key]
        return root

    __getitem__ = find

    def union(self, first, *others):
        """Join the sets of all the keys; the representative of ``first``'s set
        stands for the union, which is returned."""
        find, parent = self.find, self._parent
        root = find(first)
        for key in others:
            other = find(key)
            if other != root:
                parent[other] = root
        return root

    def absorb(self, root, keys) -> None:
        """Join the sets of all ``keys`` into the set whose representative is ``root``.

        The fast form of :meth:`union` for loops that hold a representative
        (as :meth:`find` returned it) and add many keys to it at once.
        """
        find, parent = self.find, self._parent
        for key in keys:
            other = find(key)
            if other != root:
                parent[other] = root

    def __contains__(self, key) -> bool:
        return key in self._parent

    def __iter__(self):
        """Every key added so far, in the order added."""
        return iter(self._parent)

    def __len__(self) -> int:
        return len(self._parent)

    def to_sets(self) -> list[list]:
        """The sets, each a list of keys in the order added."""
        sets: dict = {}
        find = self.find
        for key in list(self._parent):
            sets.setdefault(find(key), []).append(key)
        return list(sets.values())


def label_components(n: int, pairs: np.ndarray) -> np.ndarray:
    """Component labels 0..k-1 of ``n`` items joined by ``pairs`` (k, 2), with numpy.

    Each round hooks the larger of two roots joined by a pair onto the
    smaller, then jumps pointers until every item points at its root; pairs
    already inside one component are dropped.  A few rounds even on long
    chains (boundary loops), since hooking merges whole trees at once.
    """
    # Half the memory where the items can be counted in int32 (millions of pairs).
    dtype = np.int32 if n < 2**31 else np.int64
    labels = np.arange(n, dtype=dtype)
    if len(pairs):
        a, b = pairs[:, 0].astype(dtype), pairs[:, 1].astype(dtype)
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
