"""The mesh route: manifold3d meshing, ascending paths, and independent cross-checks.

cereeberus (not written here) computes the exact Reeb graph of the lower-star
height on the same mesh; after merging flat arcs, ascending paths must equal
it.  The tie-broken (raw) graph of a Morse function on a closed orientable
surface has exactly genus-many independent loops per component.
"""

import networkx as nx
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import grid_inside, same_graph, signature
from peers import cereeberus_graph
from strategies import models, no_thin_contacts

import reeb_scad
from reeb_scad.api import mesh_reeb_graph
from reeb_scad.errors import ReebScadError
from reeb_scad.mesh.meshing import mesh_boxes
from reeb_scad.mesh.surface import validated_mesh
from reeb_scad.sections import find_hole

AXIS = st.integers(0, 2)


def _grid_volume(boxes) -> float:
    coords, inside, order = grid_inside(boxes, 2)
    widths = [np.diff(c) for c in coords]
    cell = widths[0][:, None, None] * widths[1][None, :, None] * widths[2][None, None, :]
    return float((cell * inside).sum())


@settings(max_examples=100)
@given(models("half"))
def test_mesh_volume(boxes):
    assert mesh_boxes(boxes).volume == pytest.approx(_grid_volume(boxes), rel=1e-9)


@settings(max_examples=100)
@given(models("half"))
def test_mesh_parts_are_the_solid_components_without_thin_contacts(boxes):
    assume(no_thin_contacts(boxes))
    parts = nx.number_weakly_connected_components(reeb_scad.reeb_graph(boxes))
    assert mesh_boxes(boxes).parts == parts


def test_manifold3d_joins_some_edge_contacts():
    """A known difference: manifold3d's resolution of edge contacts is its own.

    Two cubes on an edge come out as two parts, but a cube touching an L of
    two others along two edges that meet at a point is joined to it, so the
    mesh route sees one part where contact through area sees two.
    """
    two = np.array([[[0, 0, 0], [1, 1, 1]], [[1, 1, 0], [2, 2, 1]]], float)
    assert mesh_boxes(two).parts == 2
    three = np.array(
        [[[4, 0, 1], [5, 1, 2]], [[4, 1, 0], [6, 2, 1]], [[5, 0, 0], [6, 1, 1]]], float
    )
    assert mesh_boxes(three).parts == 1
    assert nx.number_weakly_connected_components(reeb_scad.reeb_graph(three)) == 2


def _agrees_with_cereeberus(boxes, axis):
    mesh = mesh_boxes(boxes).mesh
    ours, theirs = mesh_reeb_graph(mesh, axis), cereeberus_graph(mesh, axis)
    assert same_graph(ours, theirs), (signature(ours), signature(theirs))


@settings(max_examples=150)
@given(models("integer"), AXIS)
def test_mesh_equals_cereeberus_with_touching_faces(boxes, axis):
    _agrees_with_cereeberus(boxes, axis)


@settings(max_examples=100)
@given(models("millesimal"), AXIS)
def test_mesh_equals_cereeberus_in_general_position(boxes, axis):
    _agrees_with_cereeberus(boxes, axis)


@settings(max_examples=150)
@given(models("integer"), AXIS)
def test_raw_graph_has_genus_many_loops_per_component(boxes, axis):
    mesh = mesh_boxes(boxes).mesh
    raw = mesh_reeb_graph(mesh, axis, raw=True)
    labels = mesh.components()
    genera = []
    for part in range(labels.max() + 1):
        in_part = labels == part
        vertices = int(in_part.sum())
        triangles = int(in_part[mesh.triangles[:, 0]].sum())
        edges = int(in_part[mesh.edges.endpoints[:, 0]].sum())
        genera.append((2 - (vertices - edges + triangles)) // 2)
    loops = sorted(
        c.number_of_edges() - c.number_of_nodes() + 1
        for c in (raw.subgraph(n) for n in nx.weakly_connected_components(raw))
    )
    assert loops == sorted(genera)
    # Extrema have one arc, saddles three or more (a monkey saddle may survive
    # tie-breaking); no node is regular.
    for _, data in raw.nodes(data=True):
        assert data["down"] + data["up"] == 1 or (data["down"] >= 1 and data["up"] >= 1)
        assert data["down"] + data["up"] != 2


@settings(max_examples=150)
@given(models("integer"), AXIS)
def test_mesh_equals_sweep_without_holes_or_thin_contacts(boxes, axis):
    assume(no_thin_contacts(boxes) and find_hole(boxes, axis) is None)
    assert same_graph(
        reeb_scad.reeb_graph(boxes, axis, method="mesh"), reeb_scad.reeb_graph(boxes, axis)
    )


SURFACE_DIFFERS = {"frame_flat": [(0.0, "min", 0, 2), (1.0, "max", 2, 0)]}


@pytest.mark.parametrize(
    "name",
    [
        "torus",
        "kissing_torus",
        "lattice",
        "4_torus",
        "crown",
        "stair_ring",
        "frame_flat",
        "frame_upright",
        "edge_contact",
    ],
)
def test_mesh_method_on_model_files(name, models_dir):
    model = reeb_scad.load(models_dir / f"{name}.scad")
    axis = "z" if name.startswith(("frame", "stair", "edge")) else "y"
    mesh = reeb_scad.reeb_graph(model, axis, method="mesh")
    assert mesh.graph["domain"] == "surface"
    expected = SURFACE_DIFFERS.get(name, signature(reeb_scad.reeb_graph(model, axis)))
    assert signature(mesh) == expected


def test_lattice_raw_graph_shows_the_extra_saddle_pair(models_dir):
    """The paper's Figure 9: two saddles at y=1 where the exact graph has one 3-to-1 node."""
    model = reeb_scad.load(models_dir / "lattice.scad")
    raw = reeb_scad.reeb_graph(model, "y", method="mesh", raw=True)
    at_one = [(d["kind"], d["down"], d["up"]) for _, d in raw.nodes(data=True) if d["height"] == 1]
    assert at_one == [("join", 2, 1), ("join", 2, 1)]
    merged = reeb_scad.reeb_graph(model, "y", method="mesh")
    at_one = [
        (d["kind"], d["down"], d["up"]) for _, d in merged.nodes(data=True) if d["height"] == 1
    ]
    assert at_one == [("join", 3, 1)]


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
