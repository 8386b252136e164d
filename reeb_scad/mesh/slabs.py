"""Both Reeb graphs of a closed mesh, from its cross-sections between critical heights.

The mesh's critical vertices (:func:`~reeb_scad.mesh.ascending.classify`,
ties broken by index) sit at a few heights ``H_0 < ... < H_K``.  A plane just
above each ``H_i`` (below the next vertex height) passes no vertex, and cuts
the surface into *slabs*, each holding one critical height.  Between two
planes nothing changes, so:

* **surface graph**: a node for each connected piece of the surface within a
  slab (the level set at ``H_i`` up to homotopy), an arc for each contour loop
  on a plane, from the piece below it to the piece above;
* **solid graph**: the cross-section on a plane is a set of regions, each an
  outer loop and the loops of its holes (found by nesting: a loop inside an
  even number of others is an outer one).  The pieces of the surface that
  bound one region, below or above it, are one node; each region is an arc.
  A slab of the solid is connected through its interior exactly when its
  boundary pieces are linked through the regions on its two planes, since a
  closed solid's slab has no boundary but those.

Regular nodes are left for :func:`~reeb_scad.graph.build_graph` to remove.

A triangle is cut once for every slab it crosses, and a long one on a curved
model crosses thousands.  So shells whose boxes do not meet are cut apart,
each on its own critical heights (:func:`groups`), and each cut is made a run
of slabs at a time (:func:`chunks`): memory stays bounded, and time grows
with the parts cut.

>>> from reeb_scad.mesh.meshing import mesh_boxes
>>> import numpy as np
>>> ring = np.array([[[0, 0, 0], [3, 1, 1]], [[0, 2, 0], [3, 3, 1]],
...                  [[0, 0, 0], [1, 3, 1]], [[2, 0, 0], [3, 3, 1]]], float)
>>> surface, solid = slab_graphs(mesh_boxes(ring).mesh, 2)
>>> len(surface.arcs), len(solid.arcs)   # the rim and the hole's rim, or one region
(2, 1)
"""

from __future__ import annotations

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.connectivity import label_components, ranges
from reeb_scad.contacts import touching_pairs
from reeb_scad.graph import RawGraph
from reeb_scad.mesh.ascending import classify
from reeb_scad.mesh.surface import TriangleMesh

#: (triangle, slab) parts cut at once: bounds a cut's memory (some 100 bytes a part).
PARTS_PER_CHUNK = 2_000_000
#: Triangles: a group of shells this large is cut on the planes of its own heights.
SMALLEST_GROUP = 5_000


def slab_graphs(mesh: TriangleMesh, axis: int) -> tuple[RawGraph, RawGraph]:
    """The surface and the solid Reeb graph of height ``axis`` on a closed mesh."""
    graphs = [_slab_graphs(cut, loops) for cut, loops in _sections(mesh, axis)]
    return _disjoint([s for s, _ in graphs]), _disjoint([s for _, s in graphs])


def _slab_graphs(cut: _Cut, loops: _Loops) -> tuple[RawGraph, RawGraph]:
    surface = cut.graph(np.arange(cut.component_count), loops.below, loops.above)
    # Pieces that bound one region, below or above it, are one node of the solid.
    regions = loops.region
    lead = np.full(regions.max(initial=-1) + 1, -1, np.int64)
    lead[regions[::-1]] = np.arange(loops.count)[::-1]  # each region's first loop
    below, above = loops.below, loops.above
    pairs = np.concatenate(
        [
            np.column_stack([below, below[lead[regions]]]),
            np.column_stack([above, above[lead[regions]]]),
        ]
    )
    node_of = label_components(cut.component_count, pairs)
    keep = lead[np.unique(regions)] if loops.count else np.zeros(0, np.int64)
    solid = cut.graph(node_of, below[keep], above[keep])
    return surface, solid


def _disjoint(graphs: list[RawGraph]) -> RawGraph:
    """The graph of the parts' disjoint union: their nodes one after another."""
    if len(graphs) == 1:
        return graphs[0]
    offsets = np.cumsum([0] + [len(g.heights) for g in graphs[:-1]])
    return RawGraph(
        np.concatenate([g.heights for g in graphs]),
        np.concatenate([g.points for g in graphs]),
        np.concatenate([g.arcs + offset for g, offset in zip(graphs, offsets)]),
    )


def find_hole(mesh: TriangleMesh, axis: int):
    """A cross-section of the solid with a hole: ``(below, above, point)``, the critical
    heights around the lowest plane with a hole and a point of a hole's rim (in the
    plane's two axes), or ``None`` when every cross-section is a set of disks (then
    both graphs agree)."""
    found = []
    for cut, loops in _sections(mesh, axis):
        if loops.hole is not None:
            j, point = loops.hole
            above = cut.levels[j + 1] if j + 1 < len(cut.levels) else cut.levels[j]
            found.append((float(cut.planes[j]), float(cut.levels[j]), float(above), point))
    return min(found)[1:] if found else None


def _sections(mesh: TriangleMesh, axis: int) -> list[tuple[_Cut, _Loops]]:
    """The cut along ``axis`` of each group of the mesh's shells (:func:`groups`) and
    its loops, made once per mesh (``--compare`` asks for the solid graph, then for
    a hole to explain it)."""
    key = ("slab sections", axis)
    if key not in mesh.derived:
        made = []
        for part in groups(mesh):
            cut = _Cut(part, axis)
            made.append((cut, cut.loops()))
        mesh.derived[key] = made
    return mesh.derived[key]


def groups(mesh: TriangleMesh, smallest: int | None = None) -> list[TriangleMesh]:
    """The mesh as meshes to be cut apart, each on the planes of its own critical heights.

    Shells whose boxes do not meet cannot share a cross-section's region, so
    each group of shells joined by meeting boxes is cut on its own: a plate of
    parts side by side then costs what its parts cost, not each part cut at
    every part's heights.  Groups of fewer than ``smallest`` triangles
    (:data:`SMALLEST_GROUP`) are cut together, and a mesh of one group is
    itself.

    >>> from reeb_scad.mesh.meshing import mesh_boxes
    >>> apart = np.array([[[0, 0, 0], [1, 1, 1]], [[3, 0, 0], [4, 1, 2]]], float)
    >>> [len(part.triangles) for part in groups(mesh_boxes(apart).mesh, smallest=1)]
    [12, 12]
    """
    smallest = SMALLEST_GROUP if smallest is None else smallest
    shell = mesh.components()
    count = int(shell.max(initial=-1)) + 1
    if count < 2 or len(mesh.triangles) < 2 * smallest:
        return [mesh]
    low = np.full((count, 3), np.inf)
    high = np.full((count, 3), -np.inf)
    np.minimum.at(low, shell, mesh.vertices)
    np.maximum.at(high, shell, mesh.vertices)
    pairs, _ = touching_pairs(np.stack([low, high], axis=1))
    group = label_components(count, pairs)[shell[mesh.triangles[:, 0]]]
    sizes = np.bincount(group)
    group = np.where(sizes[group] >= smallest, group, len(sizes))  # the small ones, together
    present = np.unique(group)
    if len(present) < 2:
        return [mesh]
    return [_submesh(mesh, np.flatnonzero(group == g)) for g in present]


def _submesh(mesh: TriangleMesh, triangles: np.ndarray) -> TriangleMesh:
    """The mesh of some of a mesh's triangles, its vertices in the same order."""
    corners = mesh.triangles[triangles]
    used = np.unique(corners)
    number = np.empty(len(mesh.vertices), np.int64)
    number[used] = np.arange(len(used))
    return TriangleMesh(mesh.vertices[used], number[corners])


def chunks(low: np.ndarray, high: np.ndarray, slots: int, size: int | None = None):
    """Runs ``(s0, s1)`` of the slots ``0..slots-1`` that together hold about ``size``
    of the items (:data:`PARTS_PER_CHUNK`), item ``i`` being in slots
    ``low[i]..high[i] - 1`` (a slot alone may hold more).  A cut is made a run at
    a time, so that its memory stays bounded however many slabs a triangle crosses.

    >>> chunks(np.array([0, 0, 2]), np.array([4, 1, 3]), 4, size=3)
    [(0, 2), (2, 4)]
    """
    if not slots:
        return []
    per_slot = np.cumsum(
        np.bincount(low, minlength=slots + 1) - np.bincount(high, minlength=slots + 1)
    )[:slots]
    run = np.concatenate([[0], np.cumsum(per_slot)[:-1]]) // max(size or PARTS_PER_CHUNK, 1)
    starts = np.flatnonzero(np.diff(run, prepend=-1))
    ends = np.append(starts[1:], slots)
    return [(int(s0), int(s1)) for s0, s1 in zip(starts, ends)]


class _Loops:
    """Contour loops on the planes, each with the surface pieces just below and above
    it and its region (its own number for an outer loop, its outer loop's for a
    hole), and ``hole``: ``(plane, point)`` of a hole on the lowest plane with one."""

    def __init__(self, below, above, region, hole) -> None:
        self.below, self.above, self.region, self.hole = below, above, region, hole
        self.count = len(below)


class _Cut:
    """The mesh cut by one plane just above each critical height.

    An edge's part in each slab it crosses is a *part*, numbered edge by edge
    (:meth:`_part`); parts that share a triangle's part in a slab are one
    connected *piece* of the surface (``piece_of``).  Pieces and loops are
    found a run of slabs at a time (:func:`chunks`).
    """

    def __init__(self, mesh: TriangleMesh, axis: int) -> None:
        vertices, triangles = mesh.vertices, mesh.triangles
        height = vertices[:, axis]
        nv = len(vertices)
        rank = np.empty(nv, np.int64)
        rank[np.lexsort((np.arange(nv), height))] = np.arange(nv)
        changes, _ = classify(mesh, rank)
        critical = np.unique(height[changes != 2])
        distinct = np.unique(height)
        # Plane j: halfway from critical height j to the next vertex height.
        after = np.searchsorted(distinct, critical, side="right")
        has_next = after < len(distinct)
        self.levels = critical
        self.planes = (critical[has_next] + distinct[after[has_next]]) / 2
        self.height = height
        self.vertices = vertices
        self.plane_axes = list(plane_axes(axis))
        self.is_critical = changes != 2
        edges = mesh.edges
        self.endpoints = edges.endpoints
        self.of_triangle = edges.of_triangle
        z = height[self.endpoints]
        self.edge_low = np.searchsorted(self.planes, z.min(axis=1))  # first slab of each edge
        self.edge_high = np.searchsorted(self.planes, z.max(axis=1))  # last slab
        spans = self.edge_high - self.edge_low + 1
        self.part_start = np.concatenate([[0], np.cumsum(spans)[:-1]])
        tz = height[triangles]
        self.tri_low = np.searchsorted(self.planes, tz.min(axis=1))
        self.tri_high = np.searchsorted(self.planes, tz.max(axis=1))
        self.piece_of = np.empty(int(spans.sum()), np.int64)
        self.piece_slab, self.piece_first = self._pieces()

    def _part(self, edge: np.ndarray, slab: np.ndarray) -> np.ndarray:
        return self.part_start[edge] + slab - self.edge_low[edge]

    def _pieces(self) -> tuple[np.ndarray, np.ndarray]:
        """Label every part with its piece (``piece_of``); each piece's slab and first
        part.  Pieces are numbered slab run by slab run, and within a run by their
        first part."""
        slabs, first_parts, count = [], [], 0
        for s0, s1 in chunks(self.tri_low, self.tri_high + 1, len(self.planes) + 1):
            tri, slab = _clipped(self.tri_low, self.tri_high + 1, s0, s1)
            local = _Numbering(self.edge_low, self.edge_high + 1, s0, s1)
            present = []
            for k in range(3):
                e = self.of_triangle[tri, k]
                inside = (self.edge_low[e] <= slab) & (slab <= self.edge_high[e])
                present.append(np.where(inside, local.of(e, slab), -1))
            anchor = np.max(present, axis=0)  # a present part of each triangle part
            pairs = [np.column_stack([p[p >= 0], anchor[p >= 0]]) for p in present]
            label = label_components(local.count, np.concatenate(pairs))
            edge, slab = local.items()
            self.piece_of[self._part(edge, slab)] = label + count
            first = np.empty(int(label.max(initial=-1)) + 1, np.int64)
            first[label[::-1]] = np.arange(local.count)[::-1]
            slabs.append(slab[first])
            first_parts.append(self._part(edge[first], slab[first]))
            count += len(first)
        return _joined(slabs), _joined(first_parts)

    def loops(self) -> _Loops:
        """The contour loops on every plane, from the triangles each plane crosses."""
        below, above, region, hole, count = [], [], [], None, 0
        for p0, p1 in chunks(self.tri_low, self.tri_high, len(self.planes)):
            tri, plane = _clipped(self.tri_low, self.tri_high, p0, p1)
            local = _Numbering(self.edge_low, self.edge_high, p0, p1)
            crossing = []
            for k in range(3):
                e = self.of_triangle[tri, k]
                crosses = (self.edge_low[e] <= plane) & (plane < self.edge_high[e])
                crossing.append(np.where(crosses, local.of(e, plane), -1))
            crossing = np.sort(np.stack(crossing, axis=1), axis=1)[:, 1:]  # the two crossed
            label = label_components(local.count, crossing)
            loops = int(label.max(initial=-1)) + 1
            first = np.empty(loops, np.int64)
            first[label[::-1]] = np.arange(local.count)[::-1]
            edge, on = local.items()
            edge, on = edge[first], on[first]
            below.append(self.piece_of[self._part(edge, on)])
            above.append(self.piece_of[self._part(edge, on + 1)])
            ends = self._points(local.edge_of(crossing), plane[:, None])
            owner = label[crossing[:, 0]]
            here = self._regions(loops, owner, plane, ends)
            region.append(here + count)
            if hole is None:
                hole = _lowest_hole(here, on, owner, plane, ends)
            count += loops
        return _Loops(_joined(below), _joined(above), _joined(region), hole)

    def _points(self, edge: np.ndarray, plane: np.ndarray) -> np.ndarray:
        """Where edges cross planes, in the plane's two coordinates."""
        a, b = self.endpoints[edge, 0], self.endpoints[edge, 1]
        za, zb = self.height[a], self.height[b]
        t = (self.planes[plane] - za) / (zb - za)
        pa = self.vertices[a][..., self.plane_axes]
        pb = self.vertices[b][..., self.plane_axes]
        return pa + (pb - pa) * t[..., None]

    @staticmethod
    def _regions(count: int, owner: np.ndarray, plane: np.ndarray, ends: np.ndarray):
        """A region label for each of ``count`` loops (``owner``: the loop of each
        segment, on ``plane``): an outer loop's own, a hole's its outer loop's."""
        region = np.arange(count)
        if not count:
            return region
        loop_plane = np.zeros(count, np.int64)
        loop_plane[owner] = plane
        order = np.argsort(owner, kind="stable")
        owner, ends = owner[order], ends[order]
        start = np.searchsorted(owner, np.arange(count))
        size = np.searchsorted(owner, np.arange(count), side="right") - start
        sample = ends[start, 0]  # a point on each loop
        for j in np.unique(loop_plane):
            here = np.nonzero(loop_plane == j)[0]
            if len(here) < 2:
                continue
            segments = ranges(start[here], size[here])
            local = np.repeat(np.arange(len(here)), size[here])  # each segment's loop, here
            a, b = loops_around(sample[here], ends[segments], local)
            depth = np.bincount(a, minlength=len(here))
            # A hole's outer loop: the innermost loop around it, one level up.
            hole = depth % 2 == 1
            parent = np.full(len(here), -1)
            pick = hole[a] & (depth[b] == depth[a] - 1)
            parent[a[pick]] = b[pick]
            region[here[hole]] = here[parent[hole]]
        return region

    @property
    def component_count(self) -> int:
        return len(self.piece_slab)

    def graph(self, class_of: np.ndarray, below: np.ndarray, above: np.ndarray) -> RawGraph:
        """Nodes at the slabs' critical heights, one per class of surface pieces
        (``class_of``: piece -> class), and arcs from ``below`` to ``above``."""
        _, node_of_piece = np.unique(class_of, return_inverse=True)
        node_of_piece = node_of_piece.ravel()
        count = int(node_of_piece.max(initial=-1)) + 1
        slab = np.zeros(count, np.int64)
        slab[node_of_piece] = self.piece_slab
        heights = self.levels[slab]
        # A point for each node: a vertex in it, a critical one where there is one.
        vertex_slab = np.searchsorted(self.planes, self.height)
        edge_of_vertex = np.zeros(len(self.vertices), np.int64)
        edge_of_vertex[self.endpoints[:, 0]] = np.arange(len(self.endpoints))
        edge_of_vertex[self.endpoints[:, 1]] = np.arange(len(self.endpoints))
        vertex_node = node_of_piece[self.piece_of[self._part(edge_of_vertex, vertex_slab)]]
        chosen = np.full(count, -1, np.int64)
        order = np.argsort(self.is_critical, kind="stable")  # critical vertices last: they win
        chosen[vertex_node[order]] = order
        points = self.vertices[np.maximum(chosen, 0)].copy()
        lone = chosen < 0  # a band with no vertex: where its first edge crosses the height
        if lone.any():
            latest = np.argsort(self.piece_first)[::-1]  # so that each node's first part wins
            first = np.zeros(count, np.int64)
            first[node_of_piece[latest]] = self.piece_first[latest]
            edge = np.searchsorted(self.part_start, first[lone], side="right") - 1
            a, b = self.endpoints[edge, 0], self.endpoints[edge, 1]
            za, zb = self.height[a], self.height[b]
            t = np.clip((heights[lone] - za) / np.where(zb != za, zb - za, 1.0), 0, 1)
            points[lone] = self.vertices[a] + (self.vertices[b] - self.vertices[a]) * t[:, None]
        arcs = np.column_stack([node_of_piece[below], node_of_piece[above]])
        return RawGraph(heights.astype(float), points, arcs.reshape(-1, 2).astype(np.int64))


class _Numbering:
    """The items of a run ``s0..s1-1`` of slots (slabs or planes): edge ``e`` holds
    slots ``low[e]..high[e] - 1``; its items in the run are numbered together, edge
    by edge, so that each run is labelled on its own."""

    def __init__(self, low: np.ndarray, high: np.ndarray, s0: int, s1: int) -> None:
        self.low = np.maximum(low, s0)
        sizes = np.maximum(np.minimum(high, s1) - self.low, 0)
        self.start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
        self.sizes = sizes
        self.count = int(sizes.sum())

    def of(self, edge: np.ndarray, slot: np.ndarray) -> np.ndarray:
        return self.start[edge] + slot - self.low[edge]

    def items(self) -> tuple[np.ndarray, np.ndarray]:
        """The edge and the slot of every item, in their order."""
        edge = np.repeat(np.arange(len(self.sizes)), self.sizes)
        return edge, ranges(self.low[self.sizes > 0], self.sizes[self.sizes > 0])

    def edge_of(self, item: np.ndarray) -> np.ndarray:
        """The edge of each item."""
        return np.searchsorted(self.start, item, side="right") - 1


def _clipped(low: np.ndarray, high: np.ndarray, s0: int, s1: int):
    """``(item, slot)`` for every slot ``s0 <= slot < s1`` of item ``i``'s
    ``low[i]..high[i] - 1``."""
    first = np.maximum(low, s0)
    sizes = np.maximum(np.minimum(high, s1) - first, 0)
    return np.repeat(np.arange(len(low)), sizes), ranges(first, sizes)


def _lowest_hole(region, loop_plane, owner, plane, ends):
    """``(plane, point)`` of a hole loop on the lowest plane with one (a point of its
    rim, in the plane's two axes), or ``None`` when no loop here is a hole."""
    holes = np.flatnonzero(region != np.arange(len(region)))
    if not len(holes):
        return None
    hole = holes[np.argmin(loop_plane[holes])]
    segment = int(np.flatnonzero(owner == hole)[0])
    return int(plane[segment]), tuple(float(c) for c in ends[segment, 0])


def _joined(parts: list[np.ndarray]) -> np.ndarray:
    return np.concatenate(parts) if parts else np.zeros(0, np.int64)


def loops_around(points: np.ndarray, ends: np.ndarray, owner: np.ndarray):
    """Pairs ``(a, b)``: point ``a`` (on loop ``a``) is inside loop ``b``, ``a != b``.

    ``ends`` (s, 2, 2) are the loops' segments, ``owner`` the loop of each.  A ray
    from each point along +u crosses a loop an odd number of times when the
    loop is around it.  Only loops whose box holds the point are asked
    (:func:`boxes_holding`), and of each only the segments in its band of ``v``
    around the point (a loop of ``k`` segments is cut into ``sqrt(k)`` bands), so
    that a plate with 10^4 holes costs about 10^4 short lookups, not 10^8 tests.

    >>> square = lambda x, y, r: np.array([[[x - r, y - r], [x + r, y - r]], [[x + r, y - r],
    ...     [x + r, y + r]], [[x + r, y + r], [x - r, y + r]], [[x - r, y + r], [x - r, y - r]]])
    >>> ends = np.concatenate([square(0, 0, 3), square(0, 0, 1), square(5, 0, 1)])
    >>> points = np.array([[-3.0, -3.0], [-1.0, -1.0], [4.0, -1.0]])
    >>> [(int(a), int(b)) for a, b in zip(*loops_around(points, ends, np.repeat([0, 1, 2], 4)))]
    [(1, 0)]
    """
    n = len(points)
    order = np.argsort(owner, kind="stable")
    owner, ends = owner[order], ends[order]
    start = np.searchsorted(owner, np.arange(n))
    size = np.searchsorted(owner, np.arange(n), side="right") - start
    corner_low = ends.min(axis=1)
    corner_high = ends.max(axis=1)
    low = np.minimum.reduceat(corner_low, start)
    high = np.maximum.reduceat(corner_high, start)
    a, b = boxes_holding(points, low, high)
    if not len(a):
        return a, b
    # Each loop's bands of v, and the bands each of its segments lies in.
    bands = np.maximum(1, np.sqrt(size).astype(np.int64))
    first_band = np.concatenate([[0], np.cumsum(bands)[:-1]])
    extent = high[:, 1] - low[:, 1]
    step = np.where(extent > 0, extent / bands, 1.0)

    def band(loop, v):
        inside = ((v - low[loop, 1]) / step[loop]).astype(np.int64)
        return first_band[loop] + np.clip(inside, 0, bands[loop] - 1)

    lo, hi = band(owner, corner_low[:, 1]), band(owner, corner_high[:, 1])
    count = hi - lo + 1
    segment = np.repeat(np.arange(len(ends)), count)
    key = ranges(lo, count)
    by_key = np.argsort(key, kind="stable")
    key, segment = key[by_key], segment[by_key]
    asked = band(b, points[a, 1])
    at = np.searchsorted(key, asked)
    many = np.searchsorted(key, asked, side="right") - at
    pair = np.repeat(np.arange(len(a)), many)
    seg = segment[ranges(at, many)]
    q1, q2 = ends[seg, 0], ends[seg, 1]
    pu, pv = points[a[pair], 0], points[a[pair], 1]
    straddle = (q1[:, 1] > pv) != (q2[:, 1] > pv)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = q1[:, 0] + (pv - q1[:, 1]) * (q2[:, 0] - q1[:, 0]) / (q2[:, 1] - q1[:, 1])
    crossings = np.bincount(pair, weights=straddle & (pu < u), minlength=len(a))
    inside = crossings.astype(np.int64) % 2 == 1
    return a[inside], b[inside]


def boxes_holding(points: np.ndarray, low: np.ndarray, high: np.ndarray):
    """Pairs ``(a, b)``, ``a != b``, where box ``b`` (``low[b]``, ``high[b]``) holds point
    ``a``: through a grid of about one cell per box, so that a plate with 10^4 holes
    costs 10^4 lookups, not 10^8 tests.

    >>> points = np.array([[0.5, 0.5], [5.0, 5.0], [2.0, 2.0]])
    >>> low, high = points - [[0.5, 0.5], [0.1, 0.1], [3.0, 3.0]], points + 0.5
    >>> [(int(a), int(b)) for a, b in zip(*boxes_holding(points, low, high))]
    [(0, 2)]
    """
    n = len(points)
    origin = np.minimum(points.min(axis=0), low.min(axis=0))
    extent = np.maximum(points.max(axis=0), high.max(axis=0)) - origin
    cells = max(1, int(np.sqrt(n)))
    step = np.where(extent > 0, extent / cells, 1.0)

    def cell(x):
        return np.clip(((x - origin) / step).astype(np.int64), 0, cells - 1)

    first, last = cell(low), cell(high)
    across = last - first + 1
    # Every (cell, box) the boxes cover, row by row of cells.
    box = np.repeat(np.arange(n), across[:, 0] * across[:, 1])
    rank = ranges(np.zeros(n, np.int64), across[:, 0] * across[:, 1])
    cx = first[box, 0] + rank % across[box, 0]
    cy = first[box, 1] + rank // across[box, 0]
    key = cx * cells + cy
    order = np.argsort(key, kind="stable")
    key, box = key[order], box[order]
    at = cell(points)
    mine = at[:, 0] * cells + at[:, 1]
    start = np.searchsorted(key, mine)
    count = np.searchsorted(key, mine, side="right") - start
    a = np.repeat(np.arange(n), count)
    b = box[ranges(start, count)]
    pa = points[a]
    hold = (a != b) & (low[b] <= pa).all(axis=1) & (pa <= high[b]).all(axis=1)
    return a[hold], b[hold]
