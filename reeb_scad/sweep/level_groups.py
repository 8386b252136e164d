"""The level components at a crowded critical height, found with numpy.

At a height where thousands of boxes start at once (every layer of a voxel
model), the solid sweep's union-find over Python dictionaries costs several
microseconds a contact.  :func:`crowded_level_groups` finds the same level
components with array operations and returns them in the very order the
union-find gives them (sets ordered by their first key, keys by first use),
so the graph built from them is the same, node for node.

A key is a label (``>= 0``, a component below that the height touches) or
``-1 - box`` for a box starting there.  The keys are, in order of first use:
the labels of the ending boxes, then for each starting box its own key
followed by the keys of its neighbours that are active or starting.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from operator import itemgetter

import numpy as np

from reeb_scad.connectivity import label_components, ranges


@dataclass
class LevelGroup:
    """A level component at one height: the components below it touches (their
    labels), the boxes that start in it, the label it keeps, the boxes it loses."""

    labels: list[int]
    new_boxes: list[int]
    host: int = -1
    ended: list[int] = field(default_factory=list)


@dataclass
class LevelGroups:
    """The level components at one height, and what the sweep needs besides.

    ``groups`` in order; ``witness`` a box of each touched label; ``apart``
    the indices of the edge and corner queries whose boxes are in different
    level components.
    """

    groups: list[LevelGroup]
    witness: dict[int, int]
    apart: list[int]


def crowded_level_groups(
    starts: list[int],
    ends: list[int],
    label: list[int],
    active: bytearray,
    starting: bytearray,
    indptr: np.ndarray,
    neighbours: np.ndarray,
    queries: np.ndarray | None,
) -> LevelGroups:
    """The level components of the boxes ``starts`` and the labels they and ``ends`` touch.

    ``label`` and ``active`` are the sweep's per-box state (starting boxes
    not active yet), ``starting`` flags the boxes in ``starts``, and
    ``indptr``, ``neighbours`` the face and volume contacts (CSR).  ``queries``
    are the boxes of the edge and corner contacts meeting at this height, as
    an (m, 2) array (or ``None``).
    """
    begin = np.asarray(starts, np.int64)
    counts = indptr[begin + 1] - indptr[begin]
    other = neighbours[ranges(indptr[begin], counts)]
    owner = np.repeat(np.arange(len(begin)), counts)
    is_active = np.frombuffer(active, np.uint8)[other] != 0
    kept = is_active | (np.frombuffer(starting, np.uint8)[other] != 0)
    touched = other[is_active]
    touched_labels = _gather(label, touched)
    key = -1 - other
    key[is_active] = touched_labels
    key, owner = key[kept], owner[kept]
    del other, is_active, kept  # a crowded height may meet millions of contacts
    ended_labels = _gather(label, ends)

    # The sequence of keys in order of use: each start, then its neighbours' keys.
    block = 1 + np.bincount(owner, minlength=len(begin))
    own_at = np.cumsum(block) - block
    sequence = np.empty(int(block.sum()), np.int64)
    sequence[own_at] = -1 - begin
    neighbour_at = own_at[owner] + 1 + ranges(np.zeros(len(begin), np.int64), block - 1)
    sequence[neighbour_at] = key
    sequence = np.concatenate([ended_labels, sequence])
    shift = len(ended_labels)
    keys, first_use, node = np.unique(sequence, return_index=True, return_inverse=True)
    node = node.ravel()
    joins = np.stack([node[own_at[owner] + shift], node[neighbour_at + shift]], axis=1)
    del sequence, node, key, owner, neighbour_at
    component = label_components(len(keys), joins)
    del joins

    groups = _ordered_groups(keys, first_use, component)
    boxes = np.concatenate([np.asarray(ends, np.int64), touched])
    labels = np.concatenate([ended_labels, touched_labels])
    found, at = np.unique(labels, return_index=True)
    witness = dict(zip(found.tolist(), boxes[at].tolist()))
    return LevelGroups(groups, witness, _apart(queries, label, active, keys, component))


def _ordered_groups(keys: np.ndarray, first_use: np.ndarray, component: np.ndarray):
    """The components as :class:`LevelGroup`, in order of their first key's use."""
    by_use = np.argsort(first_use, kind="stable")
    used, comp = keys[by_use], component[by_use]
    _, first_of = np.unique(comp, return_index=True)
    rank = np.empty(len(first_of), np.int64)
    rank[np.argsort(first_of, kind="stable")] = np.arange(len(first_of))
    # Within a component, labels first and then new boxes, each in order of use.
    used_rank = rank[comp]
    order = np.lexsort((used < 0, used_rank))
    ordered, ordered_rank = used[order], used_rank[order]
    cuts = np.flatnonzero(np.diff(ordered_rank)) + 1
    edges = np.concatenate([[0], cuts, [len(ordered)]]).tolist()
    boxes_from = np.searchsorted(
        ordered_rank * 2 + (ordered < 0), np.arange(len(first_of)) * 2 + 1
    ).tolist()
    values = np.where(ordered < 0, -1 - ordered, ordered).tolist()
    return [
        LevelGroup(values[lo:mid], values[mid:hi])
        for lo, mid, hi in zip(edges[:-1], boxes_from, edges[1:])
    ]


#: Indices gathered at a time: a chunk's Python ints are made and freed before the next.
_CHUNK = 1 << 16


def _gather(values: list[int], indices) -> np.ndarray:
    """``values[i]`` for each index, as an int64 array (one C loop over the list).

    In chunks, so that millions of indices (a layer of bars crossing another)
    never exist as Python ints all at once.
    """
    if len(indices) <= _CHUNK:
        indices = indices.tolist() if isinstance(indices, np.ndarray) else indices
        if len(indices) < 2:
            return np.asarray([values[i] for i in indices], np.int64)
        return np.asarray(itemgetter(*indices)(values), np.int64)
    out = np.empty(len(indices), np.int64)
    for at in range(0, len(indices), _CHUNK):
        out[at : at + _CHUNK] = _gather(values, indices[at : at + _CHUNK])
    return out


def _search_sorted_needles(haystack: np.ndarray, needles: np.ndarray) -> np.ndarray:
    """``np.searchsorted(haystack, needles)``, the needles searched in sorted order
    (twice as fast on 10^5 of them: each search starts where the last ended)."""
    order = np.argsort(needles, kind="stable")
    found = np.empty(len(needles), np.int64)
    found[order] = np.searchsorted(haystack, needles[order])
    return found


def _apart(pairs, label, active, keys: np.ndarray, component: np.ndarray) -> list[int]:
    """The queries whose two boxes are in different level components (or not keys)."""
    if pairs is None or not len(pairs):
        return []
    flags = np.frombuffer(active, np.uint8)[pairs] != 0
    query_key = -1 - pairs
    query_key[flags] = _gather(label, pairs[flags])
    same_label = flags.all(axis=1) & (query_key[:, 0] == query_key[:, 1])
    at = np.minimum(_search_sorted_needles(keys, query_key.ravel()), len(keys) - 1).reshape(-1, 2)
    known = keys[at] == query_key
    # A key the height does not touch is a component of its own.
    where = np.where(known, component[at], -1 - np.arange(2 * len(pairs)).reshape(-1, 2))
    return np.flatnonzero(~same_label & (where[:, 0] != where[:, 1])).tolist()
