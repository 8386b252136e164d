"""Closed triangle meshes: the edge structure the mesh algorithms use, and validation.

A :class:`TriangleMesh` holds float64 vertices and int64 triangles.  Its edge
table maps every triangle to its three edges and every edge to its two
triangles; a mesh whose edges do not each border exactly two triangles is not
a closed 2-manifold and is rejected with the place where it fails.  A vertex
where several fans of triangles meet only at a point (two cubes touching at a
corner) is split into one vertex per fan, the way manifold3d separates such
parts; sheets that share an edge of more than two triangles (two solids
touching along it) are paired across the solid and set apart.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from reeb_scad.connectivity import label_components
from reeb_scad.errors import InputFileError
from reeb_scad.text import plural


@dataclass(frozen=True)
class TriangleMesh:
    vertices: np.ndarray  # (nv, 3) float64
    triangles: np.ndarray  # (nt, 3) int64
    #: What methods derive from the mesh and keep for the next one (the slabs' cuts).
    derived: dict = field(default_factory=dict, compare=False, repr=False)

    @cached_property
    def edges(self) -> EdgeTable:
        return EdgeTable.build(self.triangles, len(self.vertices))

    def euler_characteristic(self) -> int:
        return len(self.vertices) - len(self.edges.endpoints) + len(self.triangles)

    def volume(self) -> float:
        """The signed volume the surface encloses (positive when its triangles face out)."""
        a, b, c = (self.vertices[self.triangles[:, k]] for k in range(3))
        return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)

    def components(self) -> np.ndarray:
        """A component label for every vertex (labels are 0..k-1)."""
        return label_components(len(self.vertices), self.edges.endpoints)


def edge_keys(triangles: np.ndarray, n_vertices: int) -> np.ndarray:
    """One key per half-edge (corner k to corner k + 1 of each triangle, in order):
    ``lo * n_vertices + hi`` of its two vertex ids, the same for both halves."""
    a = triangles.ravel()
    b = triangles[:, [1, 2, 0]].ravel()
    return np.minimum(a, b) * n_vertices + np.maximum(a, b)


@dataclass(frozen=True)
class EdgeTable:
    endpoints: np.ndarray  # (ne, 2) vertex ids, smaller first
    of_triangle: np.ndarray  # (nt, 3) edge ids: edge k joins corners k and k+1
    triangles_of: np.ndarray  # (ne, 2) the two triangles of each edge

    @staticmethod
    def build(
        triangles: np.ndarray, n_vertices: int, where: str = "the mesh", vertices=None
    ) -> EdgeTable:
        keys = edge_keys(triangles, n_vertices)
        unique, edge_of_half, counts = np.unique(keys, return_inverse=True, return_counts=True)
        if (counts != 2).any():
            bad = int(np.nonzero(counts != 2)[0][0])
            u, v = divmod(int(unique[bad]), n_vertices)
            problem = "an open boundary" if counts[bad] == 1 else "a non-manifold edge"
            at = f"vertices {u} and {v}"
            if vertices is not None:
                at += " at " + " - ".join(_point(vertices[i]) for i in (u, v))
            raise InputFileError(
                f"{where} is not a closed 2-manifold: {problem}, the edge between {at} has "
                f"{plural(int(counts[bad]), 'triangle')} "
                f"({int((counts == 1).sum())} boundary and {int((counts > 2).sum())} non-manifold "
                "edges in all)"
            )
        endpoints = np.stack([unique // n_vertices, unique % n_vertices], axis=1)
        order = np.argsort(edge_of_half, kind="stable")
        triangles_of = (order // 3).reshape(-1, 2)
        return EdgeTable(endpoints, edge_of_half.reshape(-1, 3), triangles_of)


def validated_mesh(vertices, triangles, where: str = "the mesh") -> TriangleMesh:
    """Check a mesh is a closed 2-manifold, splitting vertices where fans meet at a point."""
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    triangles = np.ascontiguousarray(triangles, dtype=np.int64)
    if len(triangles) == 0:
        raise InputFileError(f"{where} has no triangles")
    if not np.isfinite(vertices).all():
        raise InputFileError(f"{where} has vertices that are not finite numbers")
    repeated = (
        (triangles[:, 0] == triangles[:, 1])
        | (triangles[:, 1] == triangles[:, 2])
        | (triangles[:, 0] == triangles[:, 2])
    )
    if repeated.any():
        raise InputFileError(
            f"{where} has a degenerate triangle (number {int(np.nonzero(repeated)[0][0])}) "
            "that repeats a vertex"
        )
    if triangles.min() < 0 or triangles.max() >= len(vertices):
        raise InputFileError(f"{where} has triangles that refer to missing vertices")
    edges = EdgeTable.build(triangles, len(vertices), where, vertices)
    vertices, triangles = _split_pinched_vertices(vertices, triangles, edges)
    return TriangleMesh(vertices, triangles)


def _split_pinched_vertices(vertices, triangles, edges: EdgeTable):
    """Give each fan of triangles around a vertex its own vertex; drop unused vertices.

    Corners (triangle, vertex) are joined across the edges their triangles
    share; more than one group of corners at a vertex means the surface is
    pinched there.  New ids follow the old order, so ties break the same way.
    """
    corner_vertex = triangles.ravel()
    pairs = []
    for end in (0, 1):
        vertex = edges.endpoints[:, end][:, None]
        corners = [
            3 * t + np.argmax(triangles[t] == vertex, axis=1)
            for t in (edges.triangles_of[:, 0], edges.triangles_of[:, 1])
        ]
        pairs.append(np.stack(corners, axis=1))
    fan = label_components(len(corner_vertex), np.concatenate(pairs))
    fans, new_id = np.unique(np.stack([corner_vertex, fan], axis=1), axis=0, return_inverse=True)
    if len(fans) == len(vertices) and (fans[:, 0] == np.arange(len(vertices))).all():
        return vertices, triangles  # one fan per vertex, every vertex used
    return vertices[fans[:, 0]], new_id.reshape(-1, 3).astype(np.int64)


def welded(vertices: np.ndarray, triangles: np.ndarray):
    """Vertices at one place made one vertex, and the sheets that then share an edge
    set apart (:func:`separate_touching_sheets`).

    manifold3d keeps a solid a 2-manifold where two parts of it touch along an
    edge by giving the edge two copies, and it may join each copy's two
    triangles across the parts, so that the parts are one surface there,
    although they only touch (the rule is connection through area).  Welded,
    then separated across the solid, each part bounds its own side again.
    Ids follow the first vertex at each place; a mesh with no two vertices at
    one place comes back as it is.
    """
    first, inverse = _unique_rows(vertices)
    changed = len(first) < len(vertices)
    if changed:
        rank = np.empty(len(first), np.int64)
        rank[np.argsort(first, kind="stable")] = np.arange(len(first))
        vertices = vertices[np.sort(first)]
        triangles = rank[inverse.ravel()][triangles]
        a, b, c = triangles.T
        triangles = triangles[(a != b) & (b != c) & (a != c)]  # slivers folded flat
    while True:  # an edge may be cut by the vertices of several others
        split = _split_at_vertices_on_edges(vertices, triangles)
        if split is None:
            break
        triangles, changed = split, True
    if not changed:
        return vertices, triangles
    vertices, triangles = separate_touching_sheets(vertices, triangles)
    crowded = _crowded_edges(triangles, len(vertices))
    if len(crowded):  # the sheets share both ends of the edge: give it a middle to part at
        vertices, triangles = _with_midpoints(vertices, triangles, crowded)
        vertices, triangles = separate_touching_sheets(vertices, triangles)
    return vertices, triangles


def _crowded_edges(triangles: np.ndarray, n: int) -> np.ndarray:
    """The edges (pairs of vertex ids, smaller first) of more than two triangles."""
    keys, counts = np.unique(edge_keys(triangles, n), return_counts=True)
    return np.stack(np.divmod(keys[counts > 2], n), axis=1)


def _with_midpoints(vertices: np.ndarray, triangles: np.ndarray, edges: np.ndarray):
    """Each of the edges cut at its middle, a new vertex, in every triangle that has it.

    Sheets that touch along an edge but are joined round both of its ends cannot
    be parted at a vertex; at the new middle vertex they can.
    """
    middle = {(int(u), int(v)): len(vertices) + i for i, (u, v) in enumerate(edges.tolist())}
    vertices = np.concatenate([vertices, (vertices[edges[:, 0]] + vertices[edges[:, 1]]) / 2])
    out = []
    pending = triangles.tolist()
    while pending:
        tri = pending.pop()
        for k in range(3):
            u, v, w = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            m = middle.get((min(u, v), max(u, v)))
            if m is not None:
                pending += [[u, m, w], [m, v, w]]
                break
        else:
            out.append(tri)
    return vertices, np.array(out[::-1], np.int64)


def _unique_rows(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The index of the first of each distinct row (in sorted order of the rows) and
    each row's number among them: ``np.unique(rows, axis=0)``'s index and inverse,
    by a sort of the columns (several times faster than its sort of whole rows)."""
    order = np.lexsort(rows.T[::-1])
    sorted_rows = rows[order]
    new = np.ones(len(rows), bool)
    new[1:] = (sorted_rows[1:] != sorted_rows[:-1]).any(axis=1)
    group = np.cumsum(new) - 1
    inverse = np.empty(len(rows), np.int64)
    inverse[order] = group
    return order[new], inverse


def _split_at_vertices_on_edges(vertices: np.ndarray, triangles: np.ndarray):
    """The triangles with each axis-parallel edge that passes through other vertices cut
    there (each triangle at one such edge, fanned from its opposite corner); ``None``
    when no edge passes through a vertex.

    manifold3d may join two parts that touch along a line with one long edge on one
    side and two short ones on the other: a T where the line meets a third part.
    Cut at the T, the line is one edge of four triangles, which
    :func:`separate_touching_sheets` sets apart.  Lines of contact come from
    boxes and extrusions, so only edges along an axis, which are exact, are cut.
    """
    n = len(vertices)
    a, b = np.divmod(np.unique(edge_keys(triangles, n)), n)  # each edge once, though a
    # cut may show one side of it only
    cuts: dict[tuple[int, int], list[int]] = {}
    for axis in range(3):
        others = [o for o in range(3) if o != axis]
        parallel = np.flatnonzero((vertices[a][:, others] == vertices[b][:, others]).all(axis=1))
        if not len(parallel):
            continue
        # Lines by their two other coordinates, points on a line by their coordinate.
        keys = np.concatenate([vertices[:, others], vertices[a[parallel]][:, others]])
        _, line = _unique_rows(keys)
        vertex_line, edge_line = line[: len(vertices)], line[len(vertices) :]
        _, height = np.unique(vertices[:, axis], return_inverse=True)
        height = height.ravel()
        span = int(height.max()) + 1
        order = np.argsort(vertex_line * span + height, kind="stable")
        composite = (vertex_line * span + height)[order]
        lo = np.minimum(height[a[parallel]], height[b[parallel]])
        hi = np.maximum(height[a[parallel]], height[b[parallel]])
        start = np.searchsorted(composite, edge_line * span + lo, side="right")
        stop = np.searchsorted(composite, edge_line * span + hi, side="left")
        for e in np.flatnonzero(stop > start).tolist():
            u, v = int(a[parallel[e]]), int(b[parallel[e]])
            inner = order[start[e] : stop[e]].tolist()
            if vertices[u, axis] > vertices[v, axis]:
                inner.reverse()
            cuts[(u, v)] = inner
    if not cuts:
        return None
    out = []
    for tri in triangles.tolist():
        for k in range(3):
            u, v, w = tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]
            inner = cuts.get((u, v)) or cuts.get((v, u), [])[::-1]
            if inner:
                if w in inner:  # a flat sliver along the edge: the cut pieces of the
                    break  # edge's other triangle cover its two short edges; it goes
                chain = [u, *inner, v]
                out += [[p, q, w] for p, q in zip(chain, chain[1:])]
                break
        else:
            out.append(tri)
    return np.array(out, np.int64)


def separate_touching_sheets(vertices: np.ndarray, faces: np.ndarray):
    """Vertices and faces with the sheets that meet along an edge of more than two
    triangles apart.

    OpenSCAD's 6 digits can merge two vertices that bound a sliver of solid,
    and two solids touching along an edge meet so (in OpenSCAD's export, and in
    manifold3d's once its equal vertices are welded, :func:`welded`): their
    faces at the edge then number four (or six, ...).  Around such an edge the faces are taken
    in angular order and each is paired with its neighbour across the solid
    it bounds (the side its normal does not face), as manifold3d separates
    parts that touch.  Every vertex is then given one copy per fan of
    triangles joined across paired edges, so the sheets no longer share the
    edge.  Vertices and faces come back as given when no edge is crowded or
    the faces around one do not alternate solid and empty (the validation
    then says where).
    """
    n = len(vertices)
    a = faces.ravel()
    keys = edge_keys(faces, n)
    order = np.argsort(keys, kind="stable")
    unique, first, counts = np.unique(keys[order], return_index=True, return_counts=True)
    if (counts <= 2).all() or (counts % 2).any():
        return vertices, faces
    pairs = [order[first[counts == 2]], order[first[counts == 2] + 1]]
    extra = []
    for edge in np.flatnonzero(counts > 2).tolist():
        halves = order[first[edge] : first[edge] + counts[edge]].tolist()
        ring = _paired_round_edge(vertices, faces, halves)
        if ring is None:
            return vertices, faces
        extra += ring
    if extra:
        extra = np.array(extra, np.int64).reshape(-1, 2)
        pairs = [np.concatenate([pairs[0], extra[:, 0]]), np.concatenate([pairs[1], extra[:, 1]])]
    h1, h2 = pairs  # half-edges k of triangle t as 3 t + k: corner k to corner k + 1
    nxt = lambda h: h - h % 3 + (h % 3 + 1) % 3  # noqa: E731 - the half-edge's end corner
    joins = np.concatenate([np.stack([h1, nxt(h2)], 1), np.stack([nxt(h1), h2], 1)])
    fan = label_components(3 * len(faces), joins)
    fans, new_id = np.unique(np.stack([a, fan], 1), axis=0, return_inverse=True)
    return vertices[fans[:, 0]], new_id.reshape(-1, 3).astype(np.int64)


def _paired_round_edge(vertices, faces, halves: list[int]) -> list[tuple[int, int]] | None:
    """The half-edges of one crowded edge, paired across the solid (see above)."""
    t0, k0 = divmod(halves[0], 3)
    u, v = faces[t0][k0], faces[t0][(k0 + 1) % 3]
    axis = vertices[v] - vertices[u]
    axis = axis / np.linalg.norm(axis)
    ring = []
    for half in halves:
        t, k = divmod(half, 3)
        r = vertices[faces[t][(k + 2) % 3]] - vertices[u]  # toward the corner off the edge
        r = r - axis * (r @ axis)
        p, q, w = vertices[faces[t]]
        ring.append((half, r, np.cross(q - p, w - p)))
    x = ring[0][1] / (np.linalg.norm(ring[0][1]) or 1.0)
    y = np.cross(axis, x)
    angle = np.array([np.arctan2(r @ y, r @ x) % (2 * np.pi) for _, r, _ in ring])
    # A face whose normal turns toward smaller angles has its solid toward larger
    # ones: it pairs with the next face round, whose normal must turn the other way.
    after = np.array([normal @ np.cross(axis, r) < 0 for _, r, normal in ring])
    # Faces on top of each other (a gap closed by the rounding) are one angle: the
    # one that ends a solid comes first, so that the gap between them is empty.
    by_angle = np.argsort(angle, kind="stable")
    group = np.concatenate([[0], np.cumsum(np.diff(angle[by_angle]) > 1e-9)])
    tier = np.empty(len(ring), np.int64)
    tier[by_angle] = group
    if tier[by_angle[-1]] > 0 and angle[by_angle[-1]] > 2 * np.pi - 1e-9:
        tier[tier == tier[by_angle[-1]]] = 0  # the last angle is the first, round
    ring_order = np.lexsort((after, tier))
    ring = [ring[i] for i in ring_order]
    solid_after = after[ring_order].tolist()
    if not solid_after[0]:
        ring, solid_after = ring[1:] + ring[:1], solid_after[1:] + solid_after[:1]
    if solid_after != [True, False] * (len(ring) // 2):
        return None
    return [(ring[i][0], ring[i + 1][0]) for i in range(0, len(ring), 2)]


def _point(p) -> str:
    return "(" + ", ".join(f"{float(c):g}" for c in p) + ")"
