"""Meshing a union of boxes with manifold3d: volume, parts, and how it treats
boxes that touch only along an edge."""

import networkx as nx
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import grid_inside
from strategies import models, no_thin_contacts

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
