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
carries its component's label.  Components that meet at a height merge into
the largest, relabelling only the others.  When boxes end, searches start
from their remaining neighbours, one step each in turn, merging where they
meet; as soon as all but one have run out, those are the pieces split off,
and the one still running keeps the label without being explored.  Regular
nodes are never created: a touched component with one slab component below
and one above continues its arc.  At a crowded height (a voxel model's
layer, where thousands of boxes start at once) the level components are
found with numpy (:mod:`reeb_scad.sweep.level_groups`), in the same order."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.connectivity import UnionFind
from reeb_scad.contacts import Contacts, adjacency, touching_pairs
from reeb_scad.gcpause import paused_gc
from reeb_scad.graph import RawGraph
from reeb_scad.sweep.events import Events, add_lone_boxes
from reeb_scad.sweep.level_groups import LevelGroup, crowded_level_groups

PROGRESS_EVERY = 50_000  # heights between calls of a progress callback
CROWDED = 256  # boxes starting at one height from which numpy finds the level components
# ... unless their contacts are more than this: numpy's arrays would cost about 90
# bytes a contact at once (a layer of bars crossing another: 25 million), where the
# union-find takes them one by one.
CROWDED_CONTACTS = 1 << 21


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
    contacts: Contacts | None = None,
    trace: bool = False,
    trace_labels: bool = False,
    progress=None,
) -> SweepResult:
    """Sweep ``boxes`` (shape (n, 2, 3)) along ``axis``; see the module docstring.

    ``contacts`` are :func:`~reeb_scad.contacts.touching_pairs` of the boxes,
    when the caller has them already.  ``trace`` records a :class:`Step` per
    critical height; ``trace_labels`` adds each box's component below and
    above (for drawings of small models).  ``progress(done, total)`` is
    called now and then on long sweeps.

    Examples
    --------
    Two cubes stacked face to face are one arc:

    >>> boxes = np.array([[[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [1, 1, 2]]], float)
    >>> result = sweep_solid(boxes)
    >>> result.graph.heights.tolist(), result.graph.arcs.tolist()
    ([0.0, 2.0], [[0, 1]])
    """
    with paused_gc():
        # Work on the boxes numbered by their bottoms: boxes that meet then
        # sit close in memory, which keeps large models in cache.
        perm = np.argsort(boxes[:, 0, axis], kind="stable")
        ordered = boxes[perm]
        pairs, dims = _contacts_in_order(ordered, perm, contacts)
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
        sweep = _Sweep(ordered[kept], number[pairs], dims, axis, original)
        del pairs, dims, number  # what the sweep does not keep goes now: millions of contacts
        result = sweep.run(trace, trace_labels, progress)
        add_lone_boxes(result.graph, ordered[~touched], axis)
        return _renumbered(result, original)


def _contacts_in_order(
    ordered: np.ndarray, perm: np.ndarray, contacts: Contacts | None
) -> tuple[np.ndarray, np.ndarray]:
    """The contacts of the boxes ``ordered`` (the caller's ``boxes[perm]``).

    Contacts given in the caller's numbering are renumbered; the edge and
    corner contacts, whose order is the order of the warnings, are sorted.
    """
    if contacts is None:
        return touching_pairs(ordered)
    rank = np.empty(len(perm), np.int64)
    rank[perm] = np.arange(len(perm))
    first, second = rank[contacts.pairs[:, 0]], rank[contacts.pairs[:, 1]]
    pairs = np.stack([np.minimum(first, second), np.maximum(first, second)], axis=1)
    thin = contacts.dims < 2
    if thin.any():
        order = np.flatnonzero(thin)
        # By (first, second): one int64 key sorts faster than a lexsort of two.
        key = pairs[order, 0] * len(perm) + pairs[order, 1]
        order = order[np.argsort(key, kind="stable")]
        pairs = np.concatenate([pairs[~thin], pairs[order]])
        dims = np.concatenate([contacts.dims[~thin], contacts.dims[order]])
        return pairs, dims
    return pairs, contacts.dims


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


class _Nodes:
    """The nodes made so far: the box each one's point is taken from, and its height."""

    def __init__(self) -> None:
        self.box: list[int] = []
        self.height: list[float] = []

    def add(self, box: int, height: float) -> int:
        self.box.append(box)
        self.height.append(height)
        return len(self.box) - 1

    def into(self, raw: RawGraph, centre: np.ndarray, axis: int) -> None:
        """The nodes as arrays in ``raw``: millions of tuples would cost seconds."""
        heights = np.asarray(self.height, np.float64)
        points = centre[np.asarray(self.box, np.int64)].reshape(-1, 3)
        points[:, axis] = heights
        raw.heights, raw.points = heights, points


class _Sweep:
    """One sweep over the critical heights of boxes that each touch another."""

    def __init__(self, boxes, pairs, dims, axis: int, original: list[int]) -> None:
        indptr, neighbours = adjacency(len(boxes), pairs[dims >= 2])
        self.state = _State(len(boxes), indptr.tolist(), neighbours.tolist())
        self.indptr, self.neighbours = indptr, neighbours  # for crowded heights
        self.events = Events.of(boxes, axis)
        self.weak = _weak_queries(pairs[dims < 2], dims[dims < 2], boxes, axis, self.events)
        self.centre = (boxes[:, 0, :] + boxes[:, 1, :]) / 2
        self.axis = axis
        self.original = original
        self.nodes = _Nodes()
        self.arcs: list[tuple[int, int]] = []
        self.found_weak: list[WeakContact] = []
        self.starting = bytearray(len(boxes))

    def run(self, trace: bool, trace_labels: bool, progress) -> SweepResult:
        events, state, nodes, arcs, weak = self.events, self.state, self.nodes, self.arcs, self.weak
        heights = events.heights
        # The events' runs read directly: this loop runs once per height.
        start_order, start_bounds = events.start_order, events.start_bounds
        end_order, end_bounds = events.end_order, events.end_bounds
        add, single_height = nodes.add, weak.at_height
        steps: list[Step] = []
        open_slabs: list[tuple[int, int, int, int]] = []
        for k, height in enumerate(heights):
            if progress is not None and k % PROGRESS_EVERY == 0:
                progress(k, len(heights))
            first_start, first_end = start_bounds[k], end_bounds[k]
            starting = start_bounds[k + 1] - first_start
            if (
                starting + end_bounds[k + 1] - first_end == 1
                and not trace
                and k not in single_height
            ):
                # One box begins or ends here: the common case away from ties.
                if starting:
                    _single_start(state, start_order[first_start], height, add, arcs)
                else:
                    _single_end(state, end_order[first_end], height, add, arcs)
                if open_slabs or k in weak.slab_start:
                    open_slabs = self._check_slabs(open_slabs, k)
                continue
            step = self._event(k, height, trace, trace_labels)
            if step is not None:
                steps.append(step)
            open_slabs = self._check_slabs(open_slabs, k)
        raw = RawGraph()
        nodes.into(raw, self.centre, self.axis)
        raw.arcs = np.asarray(arcs, np.int64).reshape(-1, 2)
        return SweepResult(raw, self.found_weak, steps)

    def _event(self, k: int, height: float, trace: bool, trace_labels: bool) -> Step | None:
        """Several boxes start or end at the ``k``-th height (or a trace is kept)."""
        state = self.state
        starts, ends = self.events.starts(k), self.events.ends(k)
        step = None
        if trace:
            step = Step(height, state.components, 0, starts, ends, [])
            if trace_labels:
                step.labels_below = state.labels()
        groups = self._merged_groups(k, height, starts, ends)
        for box in ends:
            state.active[box] = 0
        for box in starts:
            state.active[box] = 1
            self.starting[box] = 0
        for group in groups:
            self._settle(group, height, step)
        if step is not None:
            step.above = state.components
            if trace_labels:
                step.labels_above = state.labels()
        return step

    def _merged_groups(self, k: int, height: float, starts, ends) -> list[LevelGroup]:
        """The level components at a height, each merged into its largest
        component below (the others relabelled), with the boxes it loses."""
        state = self.state
        label, size = state.label, state.size
        groups, witness = self._level_groups(k, height, starts, ends)
        ended_of: dict[int, list[int]] = {}
        for box in ends:
            ended_of.setdefault(label[box], []).append(box)
        for group in groups:
            labels = group.labels
            host = max(labels, key=size.__getitem__) if labels else state.new_label(0)
            for other in labels:
                if other != host:
                    state.relabel(witness[other], other, host)
            for box in group.new_boxes:
                label[box] = host
            size[host] += len(group.new_boxes)
            group.host = host
            group.ended = [b for lab in labels for b in ended_of.get(lab, ())]
        return groups

    def _level_groups(self, k: int, height: float, starts, ends):
        """Level components: touched labels and starting boxes, joined through the
        starting boxes' contacts; and a box of each touched label.

        Keys are labels (>= 0) and starting boxes (``-1 - box``).  Edge and
        corner contacts at this height whose boxes stay apart are recorded.
        """
        state, starting = self.state, self.starting
        label, active, ptr, nb = state.label, state.active, state.ptr, state.nb
        for box in starts:
            starting[box] = 1
        if len(starts) >= CROWDED and self._contacts_of(starts) <= CROWDED_CONTACTS:
            return self._crowded_level_groups(k, height, starts, ends)
        keys = UnionFind()
        find, absorb = keys.find, keys.absorb
        witness: dict[int, int] = {}
        for box in ends:
            find(label[box])
            witness.setdefault(label[box], box)
        for box in starts:
            joined = []
            for other in nb[ptr[box] : ptr[box + 1]]:
                if active[other]:
                    key = label[other]
                    witness.setdefault(key, other)
                elif starting[other]:
                    key = -1 - other
                else:
                    continue
                joined.append(key)
            absorb(find(-1 - box), joined)
        for first, second, dim in self.weak.at_height.get(k, ()):
            if active[first] and active[second] and label[first] == label[second]:
                continue  # one component already (and its label need not be a key)
            a = find(label[first]) if active[first] else find(-1 - first)
            b = find(label[second]) if active[second] else find(-1 - second)
            if a != b:
                self.found_weak.append(WeakContact(first, second, dim, height))
        groups = [
            LevelGroup([k for k in members if k >= 0], [-1 - k for k in members if k < 0])
            for members in keys.to_sets()
        ]
        return groups, witness

    def _contacts_of(self, starts) -> int:
        """How many face and volume contacts the boxes ``starts`` have."""
        begin = np.asarray(starts, np.int64)
        return int((self.indptr[begin + 1] - self.indptr[begin]).sum())

    def _crowded_level_groups(self, k: int, height: float, starts, ends):
        """:meth:`_level_groups` with numpy, for a height where many boxes start."""
        state, queries = self.state, self.weak.at_height.get(k, [])
        found = crowded_level_groups(
            starts, ends, state.label, state.active, self.starting,
            self.indptr, self.neighbours, self.weak.pairs_at_height.get(k),
        )  # fmt: skip
        for index in found.apart:
            first, second, dim = queries[index]
            self.found_weak.append(WeakContact(first, second, dim, height))
        return found.groups, found.witness

    def _settle(self, group: LevelGroup, height: float, step: Step | None) -> None:
        """Split what lost boxes; make a node wherever the group is not regular."""
        state = self.state
        host, ended = group.host, group.ended
        above = [host]
        if ended:
            state.size[host] -= len(ended)
            for box in ended:
                state.label[box] = -1
            if state.size[host] == 0:
                above = []
                state.components -= 1
            else:
                above = state.split(ended, host)
        if len(group.labels) == 1 and len(above) == 1:
            return  # regular: the arc goes on
        node = self.nodes.add(min(ended + group.new_boxes, key=self.original.__getitem__), height)
        self.arcs.extend((state.arc_from[lab], node) for lab in group.labels)
        for lab in above:
            state.arc_from[lab] = node
        if step is not None:
            step.nodes.append((len(group.labels), len(above)))

    def _check_slabs(self, queries, k: int):
        """Edge and corner contacts along a run of slabs: apart in the slab above
        the ``k``-th height?  The queries still open after it."""
        queries = queries + self.weak.slab_start.get(k, [])
        heights = self.events.heights
        if not queries or k + 1 >= len(heights):
            return queries
        label = self.state.label
        still_open = []
        for first, second, dim, last in queries:
            if label[first] != label[second]:
                middle = (heights[k] + heights[k + 1]) / 2
                self.found_weak.append(WeakContact(first, second, dim, middle))
            elif last > k + 1:
                still_open.append((first, second, dim, last))
        return still_open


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
        for neighbours touching each other) and race (see :func:`_race`).
        Which search owns a box is kept in per-box lists stamped with a
        generation number, so nothing needs clearing between calls.
        """
        # The seeds are gathered here, not in a helper: this runs once per
        # ended box, and a call more per box is measurable on dense models.
        active, ptr, nb, stamp, owner = self.active, self.ptr, self.nb, self.stamp, self.owner
        self.generation += 1
        gen = self.generation
        seeds: list[int] = []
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
        labels = [host]
        for piece in _race(self, groups):
            new = self.new_label(len(piece))
            label = self.label
            for box in piece:
                label[box] = new
            self.size[host] -= len(piece)
            labels.append(new)
        return labels


def _race(state: _State, groups: list[list[int]]) -> list[list[int]]:
    """The whole pieces split off, smallest first, by searches from ``groups`` of seeds.

    The searches take one step each in turn and merge where they meet, until
    at most one merged search is still running: the others have found whole
    components.  The one still running keeps the host label unexplored; when
    none is, the largest whole piece keeps it.  ``groups`` grow into the
    boxes each search reached.
    """
    active, ptr, nb = state.active, state.ptr, state.nb
    stamp, owner, gen = state.stamp, state.owner, state.generation
    for g, group in enumerate(groups):
        for box in group:
            owner[box] = g
    merged = UnionFind()
    root, union = merged.find, merged.union
    running = dict.fromkeys(range(len(groups)), 1)  # root -> its searches running
    queues = [group[:] for group in groups]
    order = list(range(len(groups)))
    while len(running) > 1:
        for g in order:
            queue = queues[g]
            box = queue.pop()
            for other in nb[ptr[box] : ptr[box + 1]]:
                if stamp[other] != gen:
                    if active[other]:
                        stamp[other] = gen
                        owner[other] = g
                        queue.append(other)
                        groups[g].append(other)
                elif owner[other] != g:
                    a, b = root(g), root(owner[other])
                    if a != b:
                        union(a, b)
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
    for g, group in enumerate(groups):
        r = root(g)
        if r not in running:
            pieces.setdefault(r, []).extend(group)
    done = sorted(pieces.values(), key=len)
    if not running:
        done.pop()  # the largest whole piece keeps the host label
    return done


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


@dataclass
class _WeakQueries:
    """Where to check each edge or corner contact: at the index of the one height
    where the two boxes meet, or along the run of slabs from the first index."""

    at_height: dict[int, list[tuple[int, int, int]]]
    slab_start: dict[int, list[tuple[int, int, int, int]]]
    pairs_at_height: dict[int, np.ndarray]  # at_height's boxes as an (m, 2) array


def _weak_queries(pairs, dims, boxes, axis: int, events: Events) -> _WeakQueries:
    """The queries of the edge and corner contacts ``pairs``, of dimensions ``dims``."""
    at_height: dict[int, list[tuple[int, int, int]]] = {}
    slab_start: dict[int, list[tuple[int, int, int, int]]] = {}
    pairs_at_height: dict[int, np.ndarray] = {}
    if len(pairs):
        heights = np.asarray(events.heights)
        bottom = np.maximum(boxes[pairs[:, 0], 0, axis], boxes[pairs[:, 1], 0, axis])
        top = np.minimum(boxes[pairs[:, 0], 1, axis], boxes[pairs[:, 1], 1, axis])
        first = np.searchsorted(heights, bottom)
        last = np.searchsorted(heights, top)
        # Grouped by first index with one stable sort: a Python loop over the
        # millions of contacts of a dense model took most of a second.
        for one, queries in ((True, at_height), (False, slab_start)):
            chosen = np.nonzero((first == last) == one)[0]
            chosen = chosen[np.argsort(first[chosen], kind="stable")]
            columns = [pairs[chosen, 0], pairs[chosen, 1], dims[chosen]]
            if not one:
                columns.append(last[chosen])
            rows = list(zip(*(c.tolist() for c in columns)))
            keys, starts = np.unique(first[chosen], return_index=True)
            ends = [*starts[1:].tolist(), len(rows)]
            chosen_pairs = pairs[chosen]
            for key, start, end in zip(keys.tolist(), starts.tolist(), ends):
                queries[key] = rows[start:end]
                if one:
                    pairs_at_height[key] = chosen_pairs[start:end]  # a view
    return _WeakQueries(at_height, slab_start, pairs_at_height)
