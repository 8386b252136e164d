"""Writers: DOT, JSON (node-link) and GraphML render the graph faithfully."""

import io
import re

import networkx as nx
import pytest

import reeb_scad
from reeb_scad.readwrite import to_dot, to_graphml, to_json
from reeb_scad.readwrite.json import from_json


@pytest.fixture
def graph(models_dir):
    return reeb_scad.reeb_graph(reeb_scad.load(models_dir / "4_torus.scad"), axis="y")


def _same(a, b):
    assert list(a.nodes(data=True)) == list(b.nodes(data=True))
    assert sorted(a.edges()) == sorted(b.edges())


def test_json_round_trip(graph):
    back = from_json(to_json(graph))
    assert back.is_directed() and back.is_multigraph()
    _same(graph, back)
    assert back.number_of_edges(1, 2) == 4  # parallel arcs survive


@pytest.mark.parametrize(
    "strings",
    [["a", "b"], ['a", "b', "c"], ['x\\", "', "y"], ["}, {", "é\n"], []],
)
def test_json_keeps_any_attribute_one_item_per_line(strings):
    """Lists are broken into lines at the separators between items, never inside a value."""
    g = nx.MultiDiGraph(warnings=strings, mixed=[1, "a", [2]])
    g.add_node(0, kind="}, {", text='", "', nested={"a": {"b": 1}})
    g.add_node(1, kind="max")
    g.add_edge(0, 1, label='}, {"x": 1')
    g.add_edge(0, 1)
    text = to_json(g)
    back = from_json(text)
    assert back.graph == g.graph
    _same(g, back)
    assert list(back.edges(data=True)) == list(g.edges(data=True))
    nodes = text.split('"nodes": [\n', 1)[1].split("\n ]", 1)[0].split("\n")
    assert len(nodes) == 2 and nodes[1] == '  {"kind": "max", "id": 1}'


def test_graphml_round_trip(graph):
    back = nx.read_graphml(io.BytesIO(to_graphml(graph)), node_type=int, force_multigraph=True)
    assert back.is_directed() and back.is_multigraph()
    _same(graph, back)


def test_dot_lists_every_node_and_arc(graph):
    text = to_dot(graph)
    assert text.count(" -> ") == graph.number_of_edges() == 6
    for node, data in graph.nodes(data=True):
        assert f'  {node} [label="{data["kind"]}\\ny=' in text
    assert "rankdir=BT" in text


def test_dot_groups_nodes_of_one_height(models_dir):
    g = reeb_scad.reeb_graph(reeb_scad.load(models_dir / "crown.scad"), axis="y")
    assert "{ rank=same; 2; 3; 4; 5; }" in to_dot(g)


def test_dot_attributes_do_not_collide_with_graphviz(graph):
    text = to_dot(graph)
    node_lines = [
        line for line in text.splitlines() if line.lstrip()[:1].isdigit() and "->" not in line
    ]
    assert len(node_lines) == graph.number_of_nodes()
    for line in node_lines:
        assert not re.search(r"[\[ ,](height|width|pos)=", line), line
    assert 'reeb_height="8"' in text and 'reeb_kind="max"' in text
