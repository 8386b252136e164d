"""The Reeb graph of a height on a closed triangle mesh, by ascending paths.

The method of Hajij and Rosen, as recapped in the seed paper (section 4.1):

1. Ties are broken by a total order (height, then vertex index), which makes
   the piecewise-linear function Morse.  Critical points come from the sign
   changes around each vertex's link, counted for all vertices at once with
   numpy: none (minimum or maximum), two (regular), 2k (a saddle of
   multiplicity k - 1).
2. Critical sets, kept per component: for each saddle and maximum q, the
   contour loops just below q that reach q (the level set at rank(q) - 1/2,
   as cycles of crossing edges).  They are exact loops of edges, not the
   paper's vertex over-approximation, so an ascending path meets the critical
   set of the next node of its arc and no other first.
3. Ascending paths: from each minimum, and from each saddle once per contour
   loop just above it (two upward wedges on one loop are one arc), climb to
   the highest neighbour until a path edge lies on a critical set; the arc
   ends at the lowest critical point whose set it meets.

The result is the Morse (tie-broken) graph: on flat faces it has extra saddle
pairs joined by arcs at one height, the paper's "Tri Mesh Result".  Merge
those (:func:`reeb_scad.graph.contract_flat_arcs`) for the exact graph.
"""

from __future__ import annotations

import numpy as np

from reeb_scad.graph import RawGraph
from reeb_scad.mesh.surface import TriangleMesh


def classify(mesh: TriangleMesh, rank: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sign changes around each vertex's link, and whether its neighbours are above."""
    t = mesh.triangles
    nv = len(mesh.vertices)
    changes = np.zeros(nv, np.int64)
    above = np.zeros(nv, np.int64)
    corners = np.zeros(nv, np.int64)
    for a, b, c in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        va, vb, vc = t[:, a], t[:, b], t[:, c]
        up_b = rank[vb] > rank[va]
        up_c = rank[vc] > rank[va]
        changes += np.bincount(va, weights=up_b != up_c, minlength=nv).astype(np.int64)
        above += np.bincount(va, weights=up_b, minlength=nv).astype(np.int64)
        corners += np.bincount(va, minlength=nv)
    # Every corner at a vertex contributes one link edge and one link vertex
    # (counted once per incident triangle on its first side).
    return changes, above == corners


def ascending_paths(mesh: TriangleMesh, height: np.ndarray) -> tuple[RawGraph, list[int]]:
    """The tie-broken Reeb graph of ``height`` (one value per vertex) on ``mesh``.

    Returns the graph (nodes at critical vertices, with their positions) and
    the vertex id of each node.
    """
    climb = _Climb(mesh, height)
    marks = climb.critical_sets()
    graph = RawGraph()
    node_of: dict[int, int] = {}

    def node(v: int) -> int:
        if v not in node_of:
            node_of[v] = graph.add_node(float(height[v]), tuple(mesh.vertices[v]))
        return node_of[v]

    for p, q in climb.arcs(marks):
        graph.arcs.append((node(p), node(q)))
    for q in np.nonzero(climb.is_max)[0].tolist():
        node(q)
    return graph, list(node_of)


class _Climb:
    """The mesh's vertices ranked by height, their kinds, and edges oriented upward."""

    def __init__(self, mesh: TriangleMesh, height: np.ndarray) -> None:
        nv = len(mesh.vertices)
        order = np.lexsort((np.arange(nv), height))
        rank = np.empty(nv, np.int64)
        rank[order] = np.arange(nv)
        changes, all_above = classify(mesh, rank)
        self.is_min = (changes == 0) & all_above
        self.is_max = (changes == 0) & ~all_above
        self.is_saddle = changes >= 4
        self.rank = rank
        endpoints = mesh.edges.endpoints
        # Orient every edge upward in rank: low, high.
        swap = rank[endpoints[:, 0]] > rank[endpoints[:, 1]]
        low = np.where(swap, endpoints[:, 1], endpoints[:, 0])
        high = np.where(swap, endpoints[:, 0], endpoints[:, 1])
        self.tracer = _ContourTracer(
            mesh.edges.of_triangle, mesh.edges.triangles_of, rank[low], rank[high]
        )
        # Incident edges of every vertex, as CSR arrays.
        ends = np.concatenate([low, high])
        incident_order = np.argsort(ends, kind="stable")
        self.incident_edge = np.concatenate([np.arange(len(low))] * 2)[incident_order]
        self.incident_ptr = np.searchsorted(ends[incident_order], np.arange(nv + 1))
        self.low, self.high, self.rank_l = low.tolist(), high.tolist(), rank.tolist()
        # Neighbour lists for the climb.
        self.neighbours: list[list[tuple[int, int, int]]] = [[] for _ in range(nv)]
        for e, (a, b) in enumerate(zip(self.low, self.high)):
            self.neighbours[a].append((self.rank_l[b], b, e))

    def incident(self, v: int) -> list[int]:
        return self.incident_edge[self.incident_ptr[v] : self.incident_ptr[v + 1]].tolist()

    def critical_sets(self) -> dict[int, int]:
        """For each maximum and saddle q, the edges of the contour loops just below q
        that pass through q's downward edges; each edge -> the lowest such q."""
        rank, high = self.rank, self.high
        marks: dict[int, int] = {}
        upper = self.is_max | self.is_saddle
        for q in np.nonzero(upper)[0][np.argsort(rank[upper])].tolist():
            level = self.rank_l[q] - 0.5
            seen: set[int] = set()
            for e in self.incident(q):
                if high[e] == q and e not in seen:
                    for member in self.tracer.loop(e, level):
                        seen.add(member)
                        marks.setdefault(member, q)  # q visited in rank order: keep the lowest
        return marks

    def arcs(self, marks: dict[int, int]):
        """(lower, upper) vertex of each arc: ascending paths from every minimum, and
        from every saddle once per contour loop just above it."""
        low, high, rank_l = self.low, self.high, self.rank_l
        for p in np.nonzero(self.is_min | self.is_saddle)[0].tolist():
            ups = [e for e in self.incident(p) if low[e] == p]
            level = rank_l[p] + 0.5
            covered: set[int] = set()
            for e in sorted(ups, key=lambda e: -rank_l[high[e]]):
                if e in covered:
                    continue
                wedge = [x for x in self.tracer.loop(e, level) if low[x] == p]  # its edges at p
                covered.update(wedge)
                # Start up the steepest edge of this loop's wedges at p.
                start = max(wedge, key=lambda x: rank_l[high[x]])
                yield p, self._climb(start, marks)

    def _climb(self, start_edge: int, marks: dict[int, int]) -> int:
        """Follow an ascending path from an edge's upper end; the vertex its arc ends at."""
        e = start_edge
        high, neighbours = self.high, self.neighbours
        while True:
            if e in marks:
                return marks[e]
            _, _, e = max(neighbours[high[e]])


class _ContourTracer:
    """Traces a contour loop: the cycle of edges crossing one level, triangle to triangle."""

    def __init__(self, of_triangle, triangles_of, low_rank, high_rank) -> None:
        self.of_triangle = of_triangle.tolist()
        self.triangles_of = triangles_of.tolist()
        self.low = low_rank.tolist()
        self.high = high_rank.tolist()

    def loop(self, first: int, level: float) -> list[int]:
        low, high = self.low, self.high
        members = [first]
        triangle = self.triangles_of[first][0]
        edge = first
        while True:
            # In a triangle crossed by the level, exactly one other edge crosses it.
            for other in self.of_triangle[triangle]:
                if other != edge and low[other] < level < high[other]:
                    break
            if other == first:
                return members
            members.append(other)
            t1, t2 = self.triangles_of[other]
            triangle = t2 if t1 == triangle else t1
            edge = other
