"""Primitives that are not boxes: polyhedra checked for crossing faces, extrusions, text."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reeb_scad.api import parse_tree
from reeb_scad.errors import BadValueError
from reeb_scad.mesh.meshing import mesh_tree


def _polyhedron(vertices, triangles) -> str:
    points = [[round(float(c), 6) for c in p] for p in vertices]
    faces = [[int(i) for i in t[::-1]] for t in triangles]  # OpenSCAD: clockwise outside
    return f"polyhedron(points={points}, faces={faces});"


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(*[st.integers(-20, 20)] * 3), min_size=6, max_size=30, unique=True))
def test_convex_polyhedra_are_read_and_never_said_to_cross_themselves(points):
    from manifold3d import Manifold

    hull = Manifold.hull_points(np.array(points, float))
    if hull.is_empty() or hull.volume() < 1:
        return
    mesh = hull.to_mesh64()
    source = _polyhedron(mesh.vert_properties[:, :3], np.asarray(mesh.tri_verts))
    assert mesh_tree(parse_tree(source).tree).volume == pytest.approx(hull.volume(), rel=1e-9)


def test_a_polyhedron_that_crosses_itself_is_a_positioned_error():
    two = (
        "polyhedron(points=[[0,0,0],[4,0,0],[0,4,0],[0,0,4],[1,1,-1],[5,1,-1],[1,5,-1],[1,1,3]],"
        " faces=[[0,2,1],[0,1,3],[0,3,2],[1,2,3],[4,6,5],[4,5,7],[4,7,6],[5,6,7]]);"
    )
    with pytest.raises(BadValueError, match=r"p.scad:1:1: error: polyhedron\(\) intersects itself"):
        mesh_tree(parse_tree(two, "p.scad").tree)


def test_large_flat_faces_cut_into_triangles_do_not_cross():
    n = 24
    ring = [[float(np.cos(2 * np.pi * i / n)), float(np.sin(2 * np.pi * i / n))] for i in range(n)]
    points = [[x, y, 0] for x, y in ring] + [[x, y, 2] for x, y in ring]
    faces = [list(range(n)), list(range(2 * n - 1, n - 1, -1))]
    faces += [[i, n + i, n + (i + 1) % n, (i + 1) % n] for i in range(n)]
    source = f"polyhedron(points={points}, faces={faces});"
    assert mesh_tree(parse_tree(source).tree).volume > 0
