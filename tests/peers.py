"""Reeb graphs from software nobody here wrote, in our graph model for comparison."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from reeb_scad.graph import RawGraph, build_graph


def cereeberus_graph(mesh, axis: int) -> nx.MultiDiGraph:
    """cereeberus' exact Reeb graph of the lower-star height on a triangle mesh."""
    cereeberus = pytest.importorskip("cereeberus")
    f = mesh.vertices[:, axis]
    t = np.sort(mesh.triangles, axis=1)
    edges = mesh.edges.endpoints
    complex_ = cereeberus.LowerStar()
    complex_.insert_batch(np.arange(len(f))[None, :], f)
    complex_.insert_batch(edges.T, f[edges].max(axis=1))
    complex_.insert_batch(t.T, f[t].max(axis=1))
    reeb = cereeberus.computeReeb(complex_, set_pos=False, validate=False)
    raw = RawGraph()
    ids = {n: raw.add_node(float(reeb.f[n]), (0.0, 0.0, 0.0)) for n in reeb.nodes}
    raw.arcs.extend(
        (ids[u], ids[v]) if reeb.f[u] <= reeb.f[v] else (ids[v], ids[u])
        for u, v, _ in reeb.edges(keys=True)
    )
    return build_graph(raw, axis="xyz"[axis], domain="surface", method="cereeberus")
