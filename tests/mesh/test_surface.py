"""Validating a triangle mesh: closed 2-manifolds only, pinched vertices split."""

import numpy as np
import pytest
from oracle import signature

from reeb_scad.api import mesh_reeb_graph
from reeb_scad.errors import ReebScadError
from reeb_scad.mesh.surface import validated_mesh


def _cube_mesh():
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    t = np.array(
        [
            [0, 1, 3],
            [0, 3, 2],
            [4, 6, 7],
            [4, 7, 5],
            [0, 4, 5],
            [0, 5, 1],
            [2, 3, 7],
            [2, 7, 6],
            [0, 2, 6],
            [0, 6, 4],
            [1, 5, 7],
            [1, 7, 3],
        ]
    )
    return v, t


def test_validation_accepts_a_closed_cube():
    v, t = _cube_mesh()
    mesh = validated_mesh(v, t)
    assert mesh.euler_characteristic() == 2
    assert signature(mesh_reeb_graph(mesh, "z")) == [(0.0, "min", 0, 1), (1.0, "max", 1, 0)]


def test_validation_names_an_open_boundary():
    v, t = _cube_mesh()
    with pytest.raises(ReebScadError, match="open boundary, the edge between vertices"):
        validated_mesh(v, t[:-1])


def test_validation_names_a_non_manifold_edge():
    v, t = _cube_mesh()
    v2 = np.concatenate([v, v + [1, 1, 0]])
    t2 = np.concatenate([t, t + 8])
    # Glue the second cube's edge x=y=1 onto the first's: four triangles on one edge.
    v2[8 + 0], v2[8 + 1] = v[6], v[7]
    with pytest.raises(ReebScadError, match="non-manifold edge"):
        validated_mesh(v2, np.where(t2 == 8, 6, np.where(t2 == 9, 7, t2)))


def test_validation_rejects_degenerate_triangles():
    v, t = _cube_mesh()
    t[0] = [0, 0, 1]
    with pytest.raises(ReebScadError, match="degenerate triangle"):
        validated_mesh(v, t)


def test_pinched_vertex_is_split():
    v, t = _cube_mesh()
    second = t + 8
    v2 = np.concatenate([v, v + 1])
    t2 = np.concatenate([t, np.where(second == 8, 7, second)])  # share one corner
    mesh = validated_mesh(v2, t2)
    assert len(mesh.vertices) == 16 and mesh.components().max() == 1
    assert signature(mesh_reeb_graph(mesh, "z")) == [
        (0.0, "min", 0, 1),
        (1.0, "max", 1, 0),
        (1.0, "min", 0, 1),
        (2.0, "max", 1, 0),
    ]


def test_unused_vertices_are_dropped():
    v, t = _cube_mesh()
    mesh = validated_mesh(np.concatenate([v, [[5, 5, 5]]]), t)
    assert len(mesh.vertices) == 8
