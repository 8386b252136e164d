"""Reeb graphs from software nobody here wrote, in our graph model for comparison."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from reeb_scad.graph import RawGraph, build_graph


def cereeberus_graph(mesh, axis: int) -> nx.MultiDiGraph:
    """cereeberus' exact Reeb graph of the lower-star height on a triangle mesh."""
    f = mesh.vertices[:, axis]
    triangles = np.sort(mesh.triangles, axis=1)
    return _lower_star(f, mesh.edges.endpoints, triangles, axis, "surface")


def cereeberus_solid_graph(mesh, axis: int) -> nx.MultiDiGraph:
    """cereeberus' Reeb graph of the height on a tetrahedralisation (TetGen) of the solid
    a closed mesh bounds: its level sets are the solid's cross-sections."""
    tetgen = pytest.importorskip("tetgen")
    solid = tetgen.TetGen(np.asarray(mesh.vertices, float), np.asarray(mesh.triangles, np.int32))
    nodes, tets = solid.tetrahedralize(quiet=True, nobisect=True)[:2]
    f = nodes[:, axis]
    edges = _faces_of(tets, [(i, j) for i in range(4) for j in range(i + 1, 4)])
    triangles = _faces_of(tets, [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)])
    return _lower_star(f, edges, triangles, axis, "solid")


def _lower_star(f, edges, triangles, axis: int, domain: str) -> nx.MultiDiGraph:
    """cereeberus' Reeb graph of the lower-star filtration of ``f`` on a 2-complex (its
    vertices, edges and triangles), in our graph model."""
    cereeberus = pytest.importorskip("cereeberus")
    complex_ = cereeberus.LowerStar()
    complex_.insert_batch(np.arange(len(f))[None, :], f)
    complex_.insert_batch(edges.T, f[edges].max(axis=1))
    complex_.insert_batch(triangles.T, f[triangles].max(axis=1))
    reeb = cereeberus.computeReeb(complex_, set_pos=False, validate=False)
    raw = RawGraph()
    ids = {n: raw.add_node(float(reeb.f[n]), (0.0, 0.0, 0.0)) for n in reeb.nodes}
    raw.arcs.extend(
        (ids[u], ids[v]) if reeb.f[u] <= reeb.f[v] else (ids[v], ids[u])
        for u, v, _ in reeb.edges(keys=True)
    )
    return build_graph(raw, axis="xyz"[axis], domain=domain, method="cereeberus")


def _faces_of(tets: np.ndarray, corners: list[tuple]) -> np.ndarray:
    """The distinct faces of tetrahedra, each given by corner positions, sorted."""
    faces = np.concatenate([tets[:, list(c)] for c in corners])
    return np.unique(np.sort(faces, axis=1), axis=0)
