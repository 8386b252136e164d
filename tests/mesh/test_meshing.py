"""Meshing a union of boxes with manifold3d: volume, parts, and how it treats
boxes that touch only along an edge."""

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import grid_inside
from strategies import models

import reeb_scad
from reeb_scad.mesh.meshing import mesh_boxes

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
def test_mesh_parts_are_the_solid_components(boxes):
    parts = nx.number_weakly_connected_components(reeb_scad.reeb_graph(boxes))
    assert mesh_boxes(boxes).parts == parts


def test_edge_contacts_that_manifold3d_joins_are_set_apart():
    """manifold3d joins a cube to an L of two others that it touches along two edges
    meeting at a point (a long edge on one side, two short ones on the other); cut
    at the T and set apart across the solid, they are the two parts that contact
    through area makes."""
    two = np.array([[[0, 0, 0], [1, 1, 1]], [[1, 1, 0], [2, 2, 1]]], float)
    assert mesh_boxes(two).parts == 2
    three = np.array(
        [[[4, 0, 1], [5, 1, 2]], [[4, 1, 0], [6, 2, 1]], [[5, 0, 0], [6, 1, 1]]], float
    )
    assert mesh_boxes(three).parts == 2
    assert nx.number_weakly_connected_components(reeb_scad.reeb_graph(three)) == 2


def test_a_flat_sliver_along_a_cut_edge_is_dropped():
    """manifold3d's mesh of this plate has a triangle of no area whose corners lie
    on one edge (keyseebee's cutting pattern, cut down); the edge cut at the middle
    corner, the sliver goes and the plate with three holes is a closed surface."""
    from reeb_scad.mesh.meshing import mesh_model

    model = reeb_scad.parse(
        "linear_extrude(1.4) difference() {\n"
        "  translate([19.05 / 2 + 3, 0]) square([10, 19.05], center = true);\n"
        "  translate([19.05 / 2 + 3, 6]) for (i = [-3.2, -6.2, -10.2])\n"
        "    translate([2.3, i]) square([1, 2], center = true);\n"
        "}\n"
    )
    meshed = mesh_model(model)
    assert meshed.parts == 1
    assert meshed.volume == pytest.approx((10 * 19.05 - 3 * 2) * 1.4, rel=1e-5)
    graph = reeb_scad.reeb_graph(model, domain="surface")
    assert graph.number_of_nodes() == 2 and graph.number_of_edges() == 4  # three holes
