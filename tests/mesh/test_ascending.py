"""The mesh route: manifold3d meshing, ascending paths, and independent cross-checks.

cereeberus (not written here) computes the exact Reeb graph of the lower-star
height on the same mesh; after merging flat arcs, ascending paths must equal
it.  The tie-broken (raw) graph of a Morse function on a closed orientable
surface has exactly genus-many independent loops per component.
"""

import networkx as nx
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import same_graph, signature
from peers import cereeberus_graph
from strategies import models

import reeb_scad
from reeb_scad.api import mesh_reeb_graph
from reeb_scad.mesh.meshing import mesh_boxes
from reeb_scad.sections import find_hole

AXIS = st.integers(0, 2)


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
def test_mesh_equals_sweep_without_holes(boxes, axis):
    assume(find_hole(boxes, axis) is None)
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
