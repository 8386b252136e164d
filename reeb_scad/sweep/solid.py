"""The exact Reeb graph of the solid, by a sweep over critical heights.

For each critical height h (a box's bottom or top) the level set at h and the
open slabs on either side are compared: a slab component is an arc, joining
the level component it touches below to the one it touches above.  Boxes are
connected only through area (volume overlap or a shared face patch); the
level set includes the plane itself, so a cube resting on another continues
its arc.

Only the components an event touches are examined.  Contacts are found once
(:mod:`reeb_scad.contacts`); merging is by relabelling the smaller component,
and a component that loses boxes is searched again to see whether it split.
Regular nodes are not created at all: a touched component with one slab
component below and one above continues its arc.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.connectivity import UnionFind
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph


@dataclass
class WeakContact:
    """Two boxes touching only along an edge or at a corner, apart where they touch."""

    first: int
    second: int
    dimension: int  # 1: an edge, 0: a corner
    height: float  # a height at which they are in different components


@dataclass
class Step:
    """What the sweep saw at one critical height (the rows of the paper's Figure 8)."""

    height: float
    below: int  # components of the cross-section just below
    above: int  # and just above
    starts: list[int]  # boxes whose bottom is here
    ends: list[int]  # boxes whose top is here
    nodes: list[tuple[int, int]]  # (arcs below, arcs above) of each node made here
    labels_below: dict[int, int] | None = None  # box -> component, when asked for
    labels_above: dict[int, int] | None = None


@dataclass
class SweepResult:
    graph: RawGraph
    weak_contacts: list[WeakContact] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)


def sweep_solid(
    boxes: np.ndarray, axis: int = 2, *, trace: bool = False, trace_labels: bool = False
) -> SweepResult:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring.

    ``trace`` records a :class:`Step` per critical height; ``trace_labels``
    adds each box's component below and above (for drawings of small models).
    """
    n = len(boxes)
    pairs, dims = touching_pairs(boxes)
    indptr, neighbours = adjacency(n, pairs[dims >= 2])
    low, high = boxes[:, 0, axis], boxes[:, 1, axis]
    levels = np.unique(np.concatenate([low, high]))
    start_level = np.searchsorted(levels, low)
    end_level = np.searchsorted(levels, high)
    starts_by_level = _group(start_level, len(levels))
    ends_by_level = _group(end_level, len(levels))
    weak = _weak_queries(pairs[dims < 2], dims[dims < 2], boxes, axis, levels)

    centre = (boxes[:, 0, :] + boxes[:, 1, :]) / 2
    raw = RawGraph()
    active = np.zeros(n, bool)
    starting = np.zeros(n, bool)
    label = np.full(n, -1, np.int64)
    members: dict[int, list[int]] = {}
    arc_from: dict[int, int] = {}  # label -> node its slab component's arc starts at
    next_label = 0
    found_weak: list[WeakContact] = []
    open_slab_queries: list[tuple[int, int, int, int]] = []

    def point(box: int, height: float) -> tuple[float, float, float]:
        p = centre[box].copy()
        p[axis] = height
        return tuple(p)

    steps: list[Step] = []
    for level, height in enumerate(levels):
        starts = starts_by_level[level]
        ends = ends_by_level[level]
        starting[starts] = True
        if trace:
            step = Step(float(height), len(members), 0, starts.tolist(), ends.tolist(), [])
            if trace_labels:
                step.labels_below = {b: int(label[b]) for b in np.nonzero(active)[0].tolist()}
            steps.append(step)

        # Level components: the touched slab components below, merged with the
        # boxes starting here through their contacts (union-find on keys:
        # label >= 0 for a slab component, -1 - box for a starting box).
        keys = UnionFind()
        find = keys.find
        for box in ends:
            find(int(label[box]))
        for box in starts:
            own = find(-1 - int(box))
            for other in neighbours[indptr[box] : indptr[box + 1]]:
                if active[other]:
                    other_root = find(int(label[other]))
                elif starting[other]:
                    other_root = find(-1 - int(other))
                else:
                    continue
                if other_root != own:
                    keys.parent[other_root] = own
        groups: dict[int, tuple[list[int], list[int]]] = {}
        for key in list(keys.parent):
            labels, new_boxes = groups.setdefault(find(key), ([], []))
            (labels if key >= 0 else new_boxes).append(key if key >= 0 else -1 - key)

        for first, second, dim in weak.at_level.get(level, ()):
            # A box from the slab below is keyed by its label, a new one by -1 - box.
            first_key = find(int(label[first])) if active[first] else find(-1 - first)
            second_key = find(int(label[second])) if active[second] else find(-1 - second)
            if first_key != second_key:
                found_weak.append(WeakContact(first, second, dim, float(height)))

        active[ends] = False
        active[starts] = True
        starting[starts] = False
        ended = set(ends.tolist())

        for labels, new_boxes in groups.values():
            boxes_here = [b for lab in labels for b in members[lab] if active[b]] + new_boxes
            if any(b in ended for lab in labels for b in members[lab]):
                above = _components(boxes_here, active, indptr, neighbours)
            else:
                above = [boxes_here] if boxes_here else []
            if len(labels) == 1 and len(above) == 1:
                node = arc_from[labels[0]]  # regular: the arc goes on
            else:
                critical = [b for lab in labels for b in members[lab] if b in ended] + new_boxes
                node = raw.add_node(height, point(min(critical), height))
                raw.arcs.extend((arc_from[lab], node) for lab in labels)
                if trace:
                    step.nodes.append((len(labels), len(above)))
            for lab in labels:
                del members[lab], arc_from[lab]
            for component in above:
                label[component] = next_label
                members[next_label] = component
                arc_from[next_label] = node
                next_label += 1

        if trace:
            step.above = len(members)
            if trace_labels:
                step.labels_above = {b: int(label[b]) for b in np.nonzero(active)[0].tolist()}

        open_slab_queries.extend(weak.slab_start.get(level, ()))
        if open_slab_queries and level + 1 < len(levels):
            still_open = []
            for first, second, dim, last_level in open_slab_queries:
                if label[first] != label[second]:
                    mid = (levels[level] + levels[level + 1]) / 2
                    found_weak.append(WeakContact(first, second, dim, float(mid)))
                elif last_level > level + 1:
                    still_open.append((first, second, dim, last_level))
            open_slab_queries = still_open
    return SweepResult(raw, found_weak, steps)


def _group(level_of_box: np.ndarray, count: int) -> list[np.ndarray]:
    """Boxes grouped by level index, each group in box order."""
    order = np.argsort(level_of_box, kind="stable")
    bounds = np.searchsorted(level_of_box[order], np.arange(count + 1))
    return [order[bounds[i] : bounds[i + 1]] for i in range(count)]


def _components(boxes: list[int], active, indptr, neighbours) -> list[list[int]]:
    """Connected components of ``boxes`` through contacts between active boxes."""
    seen: set[int] = set()
    components = []
    for seed in boxes:
        if seed in seen:
            continue
        seen.add(seed)
        component, frontier = [seed], [seed]
        while frontier:
            box = frontier.pop()
            for other in neighbours[indptr[box] : indptr[box + 1]].tolist():
                if active[other] and other not in seen:
                    seen.add(other)
                    component.append(other)
                    frontier.append(other)
        components.append(component)
    return components


@dataclass
class _WeakQueries:
    at_level: dict[int, list[tuple[int, int, int]]]
    slab_start: dict[int, list[tuple[int, int, int, int]]]


def _weak_queries(pairs, dims, boxes, axis, levels) -> _WeakQueries:
    """Where to check each edge or corner contact: one level, or a run of slabs."""
    at_level: dict[int, list[tuple[int, int, int]]] = {}
    slab_start: dict[int, list[tuple[int, int, int, int]]] = {}
    if len(pairs):
        bottom = np.maximum(boxes[pairs[:, 0], 0, axis], boxes[pairs[:, 1], 0, axis])
        top = np.minimum(boxes[pairs[:, 0], 1, axis], boxes[pairs[:, 1], 1, axis])
        first_level = np.searchsorted(levels, bottom)
        last_level = np.searchsorted(levels, top)
        for (a, b), dim, f, t in zip(
            pairs.tolist(), dims.tolist(), first_level.tolist(), last_level.tolist()
        ):
            if f == t:
                at_level.setdefault(f, []).append((a, b, dim))
            else:
                slab_start.setdefault(f, []).append((a, b, dim, t))
    return _WeakQueries(at_level, slab_start)
