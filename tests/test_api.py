"""The Python API: models, arrays, arguments."""

import networkx as nx
import numpy as np
import pytest

import reeb_scad


def test_reeb_graph_takes_an_array():
    boxes = np.array([[[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [1, 1, 2]]], float)
    graph = reeb_scad.reeb_graph(boxes)
    assert isinstance(graph, nx.MultiDiGraph)
    assert graph.graph["axis"] == "z" and graph.graph["domain"] == "solid"
    assert [graph.nodes[v]["kind"] for v in graph] == ["min", "max"]
    assert graph.nodes[0] == {
        "height": 0.0,
        "kind": "min",
        "down": 0,
        "up": 1,
        "x": 0.5,
        "y": 0.5,
        "z": 0.0,
    }


def test_axis_names_and_indices_agree():
    model = reeb_scad.parse("cube([1, 2, 3]); translate([5, 0, 0]) cube(1);")
    for index, name in enumerate("xyz"):
        by_name = reeb_scad.reeb_graph(model, axis=name)
        by_index = reeb_scad.reeb_graph(model, axis=index)
        assert list(by_name.nodes(data=True)) == list(by_index.nodes(data=True))
        assert by_name.graph["axis"] == name


def test_heights_follow_the_axis():
    model = reeb_scad.parse("cube([1, 2, 3]);")
    assert [reeb_scad.reeb_graph(model, axis=a).nodes[1]["height"] for a in "xyz"] == [1, 2, 3]


@pytest.mark.parametrize(
    "boxes, message",
    [
        (np.zeros((2, 3)), "shape"),
        (np.array([[[0, 0, 0], [1, 1, 0]]]), "positive extent"),
        (np.array([[[0, 0, 0], [np.inf, 1, 1]]]), "finite"),
    ],
)
def test_bad_arrays(boxes, message):
    with pytest.raises(ValueError, match=message):
        reeb_scad.reeb_graph(boxes)


def test_bad_arguments():
    cube = reeb_scad.parse("cube();")
    with pytest.raises(ValueError, match="axis"):
        reeb_scad.reeb_graph(cube, axis="w")
    with pytest.raises(ValueError, match="method"):
        reeb_scad.reeb_graph(cube, method="magic")
    with pytest.raises(ValueError, match="domain"):
        reeb_scad.reeb_graph(cube, domain="volume")


def test_model_keeps_warnings_and_sources():
    model = reeb_scad.parse("cube(foo=1);", "m.scad")
    assert len(model) == 1 and model.sources[0].line == 1
    assert model.warnings[0].pos.file == "m.scad"
