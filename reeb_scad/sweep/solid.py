"""The exact Reeb graph of the solid, by a sweep over critical heights.

For each critical height h (a box's bottom or top) the level set at h and the
open slabs on either side are compared: a slab component is an arc, joining
the level component it touches below to the one it touches above.  Boxes are
connected only through area (volume overlap or a shared face patch); the
level set includes the plane itself, so a cube resting on another continues
its arc.

Only the components an event touches are examined, and the smaller side
pays; boxes that touch no other are not swept at all (one arc each).
Contacts are found once (:mod:`reeb_scad.contacts`).  Every active box
carries its component's label.  Components that meet at a level merge into
the largest, relabelling only the others.  When boxes end, searches start
from their remaining neighbours, one step each in turn, merging where they
meet; as soon as all but one have run out, those are the pieces split off,
and the one still running keeps the label without being explored.  Regular
nodes are never created: a touched component with one slab component below
and one above continues its arc."""

from __future__ import annotations

import gc
from dataclasses import dataclass, field

import numpy as np

from reeb_scad.connectivity import UnionFind
from reeb_scad.contacts import adjacency, touching_pairs
from reeb_scad.graph import RawGraph

PROGRESS_EVERY = 50_000  # heights between calls of a progress callback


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
    boxes: np.ndarray,
    axis: int = 2,
    *,
    trace: bool = False,
    trace_labels: bool = False,
    progress=None,
) -> SweepResult:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring.

    ``trace`` records a :class:`Step` per critical height; ``trace_labels``
    adds each box's component below and above (for drawings of small models).
    ``progress(done, total)`` is called now and then on long sweeps.
    """
    # The sweep makes millions of small objects and no reference cycles; the
    # cyclic collector's full passes over them would make it superlinear.
    paused = gc.isenabled()
    gc.disable()
    try:
        # Work on the boxes numbered by their bottoms: boxes that meet then
        # sit close in memory, which keeps large models in cache.
        perm = np.argsort(boxes[:, 0, axis], kind="stable")
        ordered = boxes[perm]
        pairs, dims = touching_pairs(ordered)
        # A box that touches no other is a component from its bottom to its
        # top: a minimum, a maximum and one arc, made with numpy.  The others
        # are swept as a model of their own (all boxes when tracing, since
        # steps count every component).
        touched = np.ones(len(boxes), bool)
        if not trace:
            touched[:] = False
            touched[pairs.ravel()] = True
        kept = np.flatnonzero(touched)
        number = np.cumsum(touched) - 1
        original = perm[kept].tolist()
        result = _sweep(
            ordered[kept], number[pairs], dims, axis, trace, trace_labels, progress, original
        )
        add_lone_boxes(result.graph, ordered[~touched], axis)
        return _renumbered(result, original)
    finally:
        if paused:
            gc.enable()


def _renumbered(result: SweepResult, original: list[int]) -> SweepResult:
    """The result in the caller's box numbering."""
    for contact in result.weak_contacts:
        a, b = original[contact.first], original[contact.second]
        contact.first, contact.second = min(a, b), max(a, b)
    for step in result.steps:
        step.starts = sorted(original[b] for b in step.starts)
        step.ends = sorted(original[b] for b in step.ends)
        for name in ("labels_below", "labels_above"):
            labels = getattr(step, name)
            if labels is not None:
                setattr(step, name, {original[b]: lab for b, lab in labels.items()})
    return result


def add_lone_boxes(raw: RawGraph, boxes: np.ndarray, axis: int) -> None:
    """A minimum, a maximum and the arc between them for each of ``boxes``."""
    count, first = len(boxes), len(raw.heights)
    heights = np.concatenate([boxes[:, 0, axis], boxes[:, 1, axis]])
    points = np.tile((boxes[:, 0, :] + boxes[:, 1, :]) / 2, (2, 1))
    points[:, axis] = heights
    bottom = first + np.arange(count)
    raw.heights = np.concatenate([np.asarray(raw.heights, np.float64), heights])
    raw.points = np.concatenate([np.asarray(raw.points, np.float64).reshape(-1, 3), points])
    arcs = np.asarray(raw.arcs, np.int64).reshape(-1, 2)
    raw.arcs = np.concatenate([arcs, np.stack([bottom, bottom + count], axis=1)])


def _sweep(
    boxes, pairs, dims, axis, trace, trace_labels, progress, original: list[int]
) -> SweepResult:
    n = len(boxes)
    indptr, neighbours = adjacency(n, pairs[dims >= 2])
    ptr, nb = indptr.tolist(), neighbours.tolist()
    low, high = boxes[:, 0, axis], boxes[:, 1, axis]
    levels = np.unique(np.concatenate([low, high]))
    start_level = np.searchsorted(levels, low)
    end_level = np.searchsorted(levels, high)
    start_order, start_bounds = by_level(start_level, len(levels))
    end_order, end_bounds = by_level(end_level, len(levels))
    weak = _weak_queries(pairs[dims < 2], dims[dims < 2], boxes, axis, levels)
    centre = (boxes[:, 0, :] + boxes[:, 1, :]) / 2
    heights = levels.tolist()

    raw = RawGraph()
    state = _State(n, ptr, nb)
    label, active, size, arc_from = state.label, state.active, state.size, state.arc_from
    starting = bytearray(n)
    found_weak: list[WeakContact] = []
    open_slab_queries: list[tuple[int, int, int, int]] = []
    steps: list[Step] = []

    node_box: list[int] = []  # the box each node's point is taken from
    node_height: list[float] = []

    def node_at(box: int, height: float) -> int:
        node_box.append(box)
        node_height.append(height)
        return len(node_box) - 1

    at_level = weak.at_level
    for level, height in enumerate(heights):
        if progress is not None and level % PROGRESS_EVERY == 0:
            progress(level, len(heights))
        s0, s1, e0, e1 = (
            start_bounds[level],
            start_bounds[level + 1],
            end_bounds[level],
            end_bounds[level + 1],
        )
        if s1 - s0 + e1 - e0 == 1 and not trace and level not in at_level:
            # One box begins or ends here: the common case away from ties.
            if s1 > s0:
                _single_start(state, start_order[s0], height, node_at, raw.arcs)
            else:
                _single_end(state, end_order[e0], height, node_at, raw.arcs)
            if open_slab_queries or level in weak.slab_start:
                open_slab_queries = _check_slabs(
                    open_slab_queries, weak, level, heights, label, found_weak
                )
            continue
        starts = start_order[s0:s1]
        ends = end_order[e0:e1]
        if trace:
            step = Step(height, state.components, 0, starts, ends, [])
            if trace_labels:
                step.labels_below = state.labels()
            steps.append(step)
        for box in starts:
            starting[box] = 1

        # Level components: touched labels and starting boxes, joined through
        # the starting boxes' contacts (keys: label >= 0, or -1 - box).
        keys = UnionFind()
        find, parent = keys.find, keys.parent
        witness: dict[int, int] = {}  # a box of each touched label
        for box in ends:
            find(label[box])
            witness.setdefault(label[box], box)
        for box in starts:
            own = find(-1 - box)
            for other in nb[ptr[box] : ptr[box + 1]]:
                if active[other]:
                    key = label[other]
                    witness.setdefault(key, other)
                elif starting[other]:
                    key = -1 - other
                else:
                    continue
                root = find(key)
                if root != own:
                    parent[root] = own
        for first, second, dim in weak.at_level.get(level, ()):
            a = find(label[first]) if active[first] else find(-1 - first)
            b = find(label[second]) if active[second] else find(-1 - second)
            if a != b:
                found_weak.append(WeakContact(first, second, dim, height))

        groups: dict[int, tuple[list[int], list[int]]] = {}
        for key in list(parent):
            labels, new_boxes = groups.setdefault(find(key), ([], []))
            if key >= 0:
                labels.append(key)
            else:
                new_boxes.append(-1 - key)
        ended_of: dict[int, list[int]] = {}
        for box in ends:
            ended_of.setdefault(label[box], []).append(box)

        # Merge each group into its largest component (others are relabelled).
        merged = []
        for labels, new_boxes in groups.values():
            host = max(labels, key=size.__getitem__) if labels else state.new_label(0)
            for other in labels:
                if other != host:
                    state.relabel(witness[other], other, host)
            for box in new_boxes:
                label[box] = host
            size[host] += len(new_boxes)
            ended = [b for lab in labels for b in ended_of.get(lab, ())]
            merged.append((labels, new_boxes, host, ended))
        for box in ends:
            active[box] = 0
        for box in starts:
            active[box] = 1
            starting[box] = 0

        # Split what lost boxes; make a node wherever the group is not regular.
        for labels, new_boxes, host, ended in merged:
            above = [host]
            if ended:
                size[host] -= len(ended)
                for box in ended:
                    label[box] = -1
                if size[host] == 0:
                    above = []
                    state.components -= 1
                else:
                    above = state.split(ended, host)
            if len(labels) == 1 and len(above) == 1:
                continue  # regular: the arc goes on
            node = node_at(min(ended + new_boxes, key=original.__getitem__), height)
            raw.arcs.extend((arc_from[lab], node) for lab in labels)
            for lab in above:
                arc_from[lab] = node
            if trace:
                step.nodes.append((len(labels), len(above)))
        if trace:
            step.above = state.components
            if trace_labels:
                step.labels_above = state.labels()

        open_slab_queries = _check_slabs(open_slab_queries, weak, level, heights, label, found_weak)
    # Nodes and arcs as arrays: millions of tuples would cost seconds.
    node_height = np.asarray(node_height, np.float64)
    points = centre[np.asarray(node_box, np.int64)].reshape(-1, 3)
    points[:, axis] = node_height
    raw.heights, raw.points = node_height, points
    raw.arcs = np.asarray(raw.arcs, np.int64).reshape(-1, 2)
    return SweepResult(raw, found_weak, steps)


def _single_start(state: _State, box: int, height: float, node_at, arcs) -> None:
    label, active, size, arc_from = state.label, state.active, state.size, state.arc_from
    touched: dict[int, int] = {}  # label -> a neighbour with it
    for other in state.nb[state.ptr[box] : state.ptr[box + 1]]:
        if active[other]:
            touched.setdefault(label[other], other)
    active[box] = 1
    if len(touched) == 1:
        (host,) = touched
        label[box] = host
        size[host] += 1
        return
    if not touched:
        host = state.new_label(1)
        label[box] = host
        arc_from[host] = node_at(box, height)
        return
    host = max(touched, key=size.__getitem__)
    node = node_at(box, height)
    for lab, witness in touched.items():
        arcs.append((arc_from[lab], node))
        if lab != host:
            state.relabel(witness, lab, host)
    label[box] = host
    size[host] += 1
    arc_from[host] = node


def _single_end(state: _State, box: int, height: float, node_at, arcs) -> None:
    label, size, arc_from = state.label, state.size, state.arc_from
    host = label[box]
    state.active[box] = 0
    label[box] = -1
    size[host] -= 1
    if size[host] == 0:
        state.components -= 1
        arcs.append((arc_from[host], node_at(box, height)))
        return
    above = state.split([box], host)
    if len(above) > 1:
        node = node_at(box, height)
        arcs.append((arc_from[host], node))
        for lab in above:
            arc_from[lab] = node


def _check_slabs(queries, weak, level, heights, label, found):
    """Edge and corner contacts along a run of slabs: apart in the slab above ``level``?"""
    queries = queries + weak.slab_start.get(level, [])
    if not queries or level + 1 >= len(heights):
        return queries
    still_open = []
    for first, second, dim, last_level in queries:
        if label[first] != label[second]:
            found.append(WeakContact(first, second, dim, (heights[level] + heights[level + 1]) / 2))
        elif last_level > level + 1:
            still_open.append((first, second, dim, last_level))
    return still_open


class _State:
    """Labels of the active boxes, and per label its size and where its arc starts."""

    def __init__(self, n: int, ptr: list[int], nb: list[int]) -> None:
        self.ptr, self.nb = ptr, nb
        self.label = [-1] * n
        self.active = bytearray(n)
        self.size: list[int] = []
        self.arc_from: list[int] = []
        self.components = 0
        self.stamp = [0] * n  # generation in which a split search last reached a box
        self.owner = [0] * n  # and which search
        self.generation = 0

    def new_label(self, size: int) -> int:
        self.size.append(size)
        self.arc_from.append(-1)
        self.components += 1
        return len(self.size) - 1

    def labels(self) -> dict[int, int]:
        return {b: lab for b, lab in enumerate(self.label) if self.active[b]}

    def relabel(self, seed: int, old: int, new: int) -> None:
        """Move the component labelled ``old`` (containing ``seed``) to ``new``."""
        label, active, ptr, nb = self.label, self.active, self.ptr, self.nb
        label[seed] = new
        frontier = [seed]
        while frontier:
            box = frontier.pop()
            for other in nb[ptr[box] : ptr[box + 1]]:
                if active[other] and label[other] == old:
                    label[other] = new
                    frontier.append(other)
        self.size[new] += self.size[old]
        self.size[old] = 0
        self.components -= 1

    def split(self, ended: list[int], host: int) -> list[int]:
        """The labels of the components ``host`` falls into once ``ended`` are gone.

        Searches start from the ended boxes' active neighbours (one search
        for neighbours touching each other) and take one step each in turn;
        searches that meet merge.  When at most one merged search is still
        running, the others are whole components: they get new labels, and
        the one still running keeps ``host`` unexplored.
        Which search owns a box is kept in per-box lists stamped with a
        generation number, so nothing needs clearing between calls.
        """
        label, active, ptr, nb = self.label, self.active, self.ptr, self.nb
        stamp, owner = self.stamp, self.owner
        self.generation += 1
        gen = self.generation
        seeds = []
        for b in ended:
            for o in nb[ptr[b] : ptr[b + 1]]:
                if active[o] and stamp[o] != gen:
                    stamp[o] = gen
                    owner[o] = len(seeds)
                    seeds.append(o)
        if len(seeds) <= 1:
            return [host]
        # Seeds that touch each other are one search from the start; in dense
        # models this alone usually settles that nothing split.
        groups = _touching_groups(seeds, ptr, nb)
        if len(groups) == 1:
            return [host]
        # One search per group, one step each in turn.
        count = len(groups)
        for g, group in enumerate(groups):
            for box in group:
                owner[box] = g
        parent = list(range(count))
        running = dict.fromkeys(range(count), 1)  # root -> its searches still running

        def root(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        queues = [group[:] for group in groups]
        order = list(range(count))
        while len(running) > 1:
            for g in order:
                queue = queues[g]
                box = queue.pop()
                a = root(g)  # stays g's root: unions below keep a on top
                for other in nb[ptr[box] : ptr[box + 1]]:
                    if stamp[other] != gen:
                        if active[other]:
                            stamp[other] = gen
                            owner[other] = g
                            queue.append(other)
                            groups[g].append(other)
                    elif owner[other] != g:
                        b = root(owner[other])
                        if a != b:
                            parent[b] = a
                            running[a] = running.pop(a) + running.pop(b)
                if not queue:
                    r = root(g)
                    running[r] -= 1
                    if running[r] == 0:
                        del running[r]
                if len(running) <= 1:
                    break
            order = [g for g in order if queues[g]]
        pieces: dict[int, list[int]] = {}
        for g in range(count):
            r = root(g)
            if r not in running:
                pieces.setdefault(r, []).extend(groups[g])
        done = sorted(pieces.values(), key=len)
        if not running:
            done.pop()  # the largest whole piece keeps the host label
        labels = [host]
        for piece in done:
            new = self.new_label(len(piece))
            for box in piece:
                label[box] = new
            self.size[host] -= len(piece)
            labels.append(new)
        return labels


def _touching_groups(seeds: list[int], ptr: list[int], nb: list[int]) -> list[list[int]]:
    """The seeds grouped by direct contacts among themselves (set operations do the scanning)."""
    remaining = set(seeds)
    groups = []
    while remaining:
        group = [remaining.pop()]
        frontier = group[:]
        while frontier and remaining:
            box = frontier.pop()
            hit = remaining.intersection(nb[ptr[box] : ptr[box + 1]])
            if hit:
                remaining -= hit
                group.extend(hit)
                frontier.extend(hit)
        groups.append(group)
    return groups


def by_level(level_of_box: np.ndarray, count: int) -> tuple[list[int], list[int]]:
    """Boxes ordered by level index (box order within a level), and each level's bounds."""
    order = np.argsort(level_of_box, kind="stable")
    bounds = np.searchsorted(level_of_box[order], np.arange(count + 1))
    return order.tolist(), bounds.tolist()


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
