"""Writers: DOT, JSON (node-link) and GraphML render the graph faithfully."""

import io
import json
import re

import networkx as nx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reeb_scad
from reeb_scad.graph import RawGraph, build_arrays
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
    if strings:  # a line each
        lines = text.split('"warnings": [\n', 1)[1].split("\n  ]", 1)[0].split("\n")
        assert [json.loads(line.strip().removesuffix(",")) for line in lines] == strings


@settings(max_examples=60)
@given(
    st.lists(
        st.tuples(
            st.floats(allow_nan=True, allow_infinity=True, width=64),
            st.sampled_from([0.0, -0.0, 0.5, 1e-300, 1e300, 1 / 3, -2.5]),
        ),
        min_size=1,
        max_size=12,
    ),
    st.data(),
)
def test_json_of_array_graphs_is_the_encoders_byte_for_byte(values, data):
    """Array graphs are written by a format per node and edge: the same bytes as the
    JSON encoder writes for the same graph held by networkx (with -0.0, tiny and
    huge numbers, and the encoder's own NaN and Infinity where they occur)."""
    heights = [v for v, _ in values]
    points = [(w, v, -w) for v, w in values]
    count = len(values)
    arcs = data.draw(
        st.lists(st.tuples(st.integers(0, count - 1), st.integers(0, count - 1)), max_size=20)
    )
    raw = RawGraph(heights, points, arcs)
    arrays = build_arrays(raw, axis="z", domain="solid", method="sweep", keep_regular=True)
    arrays.graph["warnings"] = ["a", 'b", "c']
    assert to_json(arrays) == to_json(arrays.to_networkx())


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


def test_json_warnings_written_in_batches_are_the_same_lines(monkeypatch):
    """Warnings are encoded a batch at a time: any batch size gives the same text."""
    from reeb_scad.errors import Diagnostic, SourcePos
    from reeb_scad.readwrite import json as json_writer

    at = [SourcePos("m.scad", line, 2) for line in range(1, 8)]
    warnings = [Diagnostic(f'cube {i} "x"\n', at[i % 7]) for i in range(23)]
    graph = nx.MultiDiGraph(warnings=warnings, axis="z")
    graph.add_edge(0, 1)
    whole = to_json(graph)
    for size in (1, 2, 22, 23):
        monkeypatch.setattr(json_writer, "WARNINGS_AT_ONCE", size)
        assert to_json(graph) == whole
    assert from_json(whole).graph["warnings"] == [str(w) for w in warnings]
    assert whole.count("\n   \"m.scad:") == 23  # a line each
