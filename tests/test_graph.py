"""The graph model: numbering, the networkx graph it builds, equivalence of graphs."""

import networkx as nx
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import reeb_scad


def test_equivalent_compares_large_graphs_by_hash():
    from reeb_scad.graph import equivalent

    rows = np.array([[[3 * i, 0, 0], [3 * i + 1, 1, 1 + (i % 3)]] for i in range(200)], float)
    a = reeb_scad.reeb_graph(rows)
    b = reeb_scad.reeb_graph(rows[::-1])
    assert a.number_of_nodes() == 400
    assert equivalent(a, b)
    taller = rows.copy()
    taller[0, 1, 2] += 5
    assert not equivalent(a, reeb_scad.reeb_graph(taller))


def test_graph_is_what_networkx_builds_itself():
    """The graph model writes networkx's dicts directly; compare with the public calls."""
    frame = [[[0, 0, 0], [3, 1, 1]], [[0, 2, 0], [3, 3, 1]], [[0, 0, 0], [1, 3, 1]]]
    boxes = np.array(frame + [[[2, 0, 0], [3, 3, 1]], [[5, 0, 0], [6, 1, 4]]])
    for domain in ("solid", "surface"):
        graph = reeb_scad.reeb_graph(boxes.astype(float), "z", domain)
        again = nx.MultiDiGraph(**graph.graph)
        again.add_nodes_from(graph.nodes(data=True))
        again.add_edges_from(graph.edges(keys=True, data=True))
        assert nx.utils.graphs_equal(graph, again)
        assert list(graph.edges(keys=True)) == list(again.edges(keys=True))
        assert max(k for _, _, k in graph.edges(keys=True)) == (1 if domain == "surface" else 0)
        assert dict(graph.pred) == dict(again.pred) and dict(graph.succ) == dict(again.succ)
        graph.add_edge(0, 1)  # and it stays an ordinary, mutable networkx graph
        assert graph.number_of_edges() == again.number_of_edges() + 1


def test_nodes_are_numbered_by_height_then_point():
    """Numbering sorts by height, ties by x, y, z, then by the method's own order."""
    from reeb_scad.graph import RawGraph, build_graph

    rng = np.random.default_rng(7)
    for _ in range(200):
        n = int(rng.integers(1, 30))
        heights = rng.integers(0, 4, n).astype(float)
        points = rng.integers(0, 2, (n, 3)).astype(float)
        raw = RawGraph(heights, points, np.empty((0, 2), np.int64))
        graph = build_graph(raw, axis="z", domain="solid", method="sweep")
        expected = np.lexsort((np.arange(n), *points.T[::-1], heights))
        got = [(d["height"], d["x"], d["y"], d["z"]) for _, d in sorted(graph.nodes(data=True))]
        assert got == [(heights[i], *points[i]) for i in expected]


@settings(max_examples=150, deadline=None)
@given(
    st.integers(1, 12).flatmap(
        lambda n: st.tuples(
            st.lists(st.integers(0, 3), min_size=n, max_size=n),
            st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=20),
        )
    ),
    st.booleans(),
)
def test_the_array_graph_reads_and_writes_as_its_networkx_graph(data, keep_regular):
    """The command line writes the ArrayGraph without networkx: every output, the
    counts and the summary must be what the networkx graph gives."""
    from reeb_scad.graph import ArrayGraph, RawGraph, build_arrays, component_count, loop_count
    from reeb_scad.readwrite import WRITERS
    from reeb_scad.text import summary

    levels, pairs = data
    arcs = [(a, b) if levels[a] < levels[b] else (b, a) for a, b in pairs if levels[a] != levels[b]]
    points = [(i % 2, i % 3, 0) for i in range(len(levels))]
    raw = RawGraph([float(h) for h in levels], points, arcs)
    arrays = build_arrays(raw, axis="z", domain="solid", method="sweep", keep_regular=keep_regular)
    arrays.graph["warnings"] = [reeb_scad.Diagnostic("a note", file="m.scad")]
    graph = arrays.to_networkx()
    assert isinstance(arrays, ArrayGraph) and isinstance(graph, nx.MultiDiGraph)
    assert list(arrays.nodes(data=True)) == list(graph.nodes(data=True))
    assert list(arrays.nodes(data="kind")) == list(graph.nodes(data="kind"))
    assert list(arrays.edges(keys=True, data=True)) == list(graph.edges(keys=True, data=True))
    assert list(arrays.edges()) == list(graph.edges())
    assert component_count(arrays) == nx.number_weakly_connected_components(graph)
    assert loop_count(arrays) == loop_count(graph)
    assert summary(arrays, "t") == summary(graph, "t")
    for name in ("dot", "json", "graphml"):
        assert WRITERS[name].export(arrays, None) == WRITERS[name].export(graph, None), name
