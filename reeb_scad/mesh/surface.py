"""Closed triangle meshes: the edge structure the mesh algorithms use, and validation.

A :class:`TriangleMesh` holds float64 vertices and int64 triangles.  Its edge
table maps every triangle to its three edges and every edge to its two
triangles; a mesh whose edges do not each border exactly two triangles is not
a closed 2-manifold and is rejected with the place where it fails.  A vertex
where several fans of triangles meet only at a point (two cubes touching at a
corner) is split into one vertex per fan, the way manifold3d separates such
parts.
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


@dataclass(frozen=True)
class EdgeTable:
    endpoints: np.ndarray  # (ne, 2) vertex ids, smaller first
    of_triangle: np.ndarray  # (nt, 3) edge ids: edge k joins corners k and k+1
    triangles_of: np.ndarray  # (ne, 2) the two triangles of each edge

    @staticmethod
    def build(
        triangles: np.ndarray, n_vertices: int, where: str = "the mesh", vertices=None
    ) -> EdgeTable:
        a = triangles.ravel()
        b = triangles[:, [1, 2, 0]].ravel()
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        keys = lo * n_vertices + hi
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


def _point(p) -> str:
    return "(" + ", ".join(f"{float(c):g}" for c in p) + ")"
