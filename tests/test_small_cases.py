"""Hand-worked graphs: the small cases of the semantics, and the paper's ten models.

Each expected graph was worked out from the cube coordinates by hand; every
case is checked against both the sweep and the grid oracle, so the oracle is
tested too.
"""

import numpy as np
import pytest
from oracle import oracle_graph, signature

import reeb_scad
from reeb_scad.graph import component_count, loop_count

MIN, MAX, JOIN, SPLIT, SADDLE = "min", "max", "join", "split", "saddle"

# model file -> (axis, nodes as (height, kind, down, up), loops, components)
EXPECTED = {
    "torus": ("y", [(0, MIN, 0, 1), (4, SPLIT, 1, 2), (5, JOIN, 2, 1), (9, MAX, 1, 0)], 1, 1),
    "vert_line": ("y", [(-2, MIN, 0, 1), (11, MAX, 1, 0)], 0, 1),
    "fork_join": (
        "y",
        [(-2, MIN, 0, 1)] * 2 + [(1, JOIN, 2, 1), (2, SPLIT, 1, 2)] + [(5, MAX, 1, 0)] * 2,
        0,
        1,
    ),
    "fork": ("y", [(-2, MIN, 0, 1), (2, SPLIT, 1, 2)] + [(5, MAX, 1, 0)] * 2, 0, 1),
    "join": ("y", [(-2, MIN, 0, 1)] * 2 + [(1, JOIN, 2, 1), (5, MAX, 1, 0)], 0, 1),
    "crown": ("y", [(-2, MIN, 0, 1), (2, SPLIT, 1, 4)] + [(5, MAX, 1, 0)] * 4, 0, 1),
    "4_torus": ("y", [(-2, MIN, 0, 1), (2, SPLIT, 1, 4), (4, JOIN, 4, 1), (8, MAX, 1, 0)], 3, 1),
    "flat_line": ("y", [(-2, MIN, 0, 1), (2, MAX, 1, 0)], 0, 1),
    "kissing_torus": (
        "y",
        [(-2, MIN, 0, 1), (2, SPLIT, 1, 2), (6, JOIN, 2, 1), (10, MAX, 1, 0)],
        1,
        1,
    ),
    "lattice": (
        "y",
        [(-2, MIN, 0, 1)] * 3
        + [(1, JOIN, 3, 1), (2, SPLIT, 1, 2), (4, JOIN, 2, 1), (5, SPLIT, 1, 3)]
        + [(8, MAX, 1, 0)] * 3,
        1,
        1,
    ),
    "stacked": ("z", [(0, MIN, 0, 1), (2, MAX, 1, 0)], 0, 1),
    "frame_upright": (
        "z",
        [(0, MIN, 0, 1), (1, SPLIT, 1, 2), (2, JOIN, 2, 1), (3, MAX, 1, 0)],
        1,
        1,
    ),
    "frame_flat": ("z", [(0, MIN, 0, 1), (1, MAX, 1, 0)], 0, 1),
    "stair_ring": (
        "z",
        [(0, MIN, 0, 1)] * 2 + [(1, SADDLE, 2, 2)] + [(2, MAX, 1, 0)] * 2,
        0,
        1,
    ),
    "edge_contact": ("z", [(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
    "cup": ("z", [(0, MIN, 0, 1), (1, SPLIT, 1, 2), (2, MAX, 1, 0), (4, MAX, 1, 0)], 0, 1),
    "nested_frames": ("z", [(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
    "ring_two_layers": ("z", [(0, MIN, 0, 1), (2, MAX, 1, 0)], 0, 1),
    "corner_ring": ("z", [(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
}


def _check(graph, nodes, loops, components):
    assert signature(graph) == sorted((float(h), k, d, u) for h, k, d, u in nodes)
    assert loop_count(graph) == loops
    assert component_count(graph) == components


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_model_files(name, models_dir):
    axis, nodes, loops, components = EXPECTED[name]
    model = reeb_scad.load(models_dir / f"{name}.scad")
    _check(reeb_scad.reeb_graph(model, axis=axis), nodes, loops, components)
    _check(oracle_graph(model.boxes, "xyz".index(axis)), nodes, loops, components)


def test_every_model_file_has_an_expected_graph(models_dir):
    assert {p.stem for p in models_dir.glob("*.scad")} == set(EXPECTED)


def box(lo, hi):
    return [lo, hi]


CASES = {
    "one cube": ([box([0, 0, 0], [1, 1, 1])], [(0, MIN, 0, 1), (1, MAX, 1, 0)], 0, 1),
    "side by side sharing a face": (
        [box([0, 0, 0], [1, 1, 1]), box([1, 0, 0], [2, 1, 1])],
        [(0, MIN, 0, 1), (1, MAX, 1, 0)],
        0,
        1,
    ),
    "sharing only a corner": (
        [box([0, 0, 0], [1, 1, 1]), box([1, 1, 1], [2, 2, 2])],
        [(0, MIN, 0, 1), (1, MAX, 1, 0), (1, MIN, 0, 1), (2, MAX, 1, 0)],
        0,
        2,
    ),
    "resting on an edge only": (
        [box([0, 0, 0], [1, 1, 1]), box([1, 0, 1], [2, 1, 2])],
        [(0, MIN, 0, 1), (1, MAX, 1, 0), (1, MIN, 0, 1), (2, MAX, 1, 0)],
        0,
        2,
    ),
    "table: four legs under one top": (
        [box([x, y, 0], [x + 1, y + 1, 2]) for x in (0, 3) for y in (0, 3)]
        + [box([0, 0, 2], [4, 4, 3])],
        [(0, MIN, 0, 1)] * 4 + [(2, JOIN, 4, 1), (3, MAX, 1, 0)],
        0,
        1,
    ),
    "offset stack: touching through the plane only": (
        [box([0, 0, 0], [2, 2, 1]), box([1, 1, 1], [3, 3, 2])],
        [(0, MIN, 0, 1), (2, MAX, 1, 0)],
        0,
        1,
    ),
    "two towers bridged at the top: one loop": (
        [box([0, 0, 0], [1, 1, 2]), box([2, 0, 0], [3, 1, 2]), box([0, 0, 2], [3, 1, 3])],
        [(0, MIN, 0, 1), (0, MIN, 0, 1), (2, JOIN, 2, 1), (3, MAX, 1, 0)],
        0,
        1,
    ),
    "a duplicate cube changes nothing": (
        [box([0, 0, 0], [1, 1, 1])] * 3,
        [(0, MIN, 0, 1), (1, MAX, 1, 0)],
        0,
        1,
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_small_cases(name):
    boxes, nodes, loops, components = CASES[name]
    _check(reeb_scad.reeb_graph(np.array(boxes, float)), nodes, loops, components)
    _check(oracle_graph(np.array(boxes, float)), nodes, loops, components)


def test_edge_contact_warns_with_both_positions(models_dir):
    graph = reeb_scad.reeb_graph(reeb_scad.load(models_dir / "edge_contact.scad"))
    (diagnostic,) = graph.graph["warnings"]
    assert (diagnostic.pos.line, diagnostic.pos.column) == (2, 1)
    warning = str(diagnostic)
    assert warning.startswith(f"{models_dir / 'edge_contact.scad'}:2:1: warning: ")
    assert f"{models_dir / 'edge_contact.scad'}:3:22" in warning
    assert "edge" in warning


def test_corner_contact_warns():
    graph = reeb_scad.reeb_graph(np.array(CASES["sharing only a corner"][0], float))
    (warning,) = graph.graph["warnings"]
    assert "box 0 and box 1 touch only at a corner" in str(warning)


def test_bridged_edge_contact_does_not_warn():
    # Two cubes meet along an edge, but a third joins them at every height there.
    boxes = [box([0, 0, 0], [1, 1, 1]), box([1, 1, 0], [2, 2, 1]), box([0, 1, 0], [2, 2, 1])]
    graph = reeb_scad.reeb_graph(np.array(boxes, float))
    assert graph.graph["warnings"] == []
    assert component_count(graph) == 1


def test_edge_contact_apart_in_part_of_its_range_warns():
    # The vertical edge at x=y=1 spans z 0..2; a bridge joins the cubes only in z 1..2.
    boxes = [
        box([0, 0, 0], [1, 1, 2]),
        box([1, 1, 0], [2, 2, 2]),
        box([0, 1, 1], [2, 2, 2]),
    ]
    graph = reeb_scad.reeb_graph(np.array(boxes, float))
    (warning,) = graph.graph["warnings"]
    assert "z=0.5" in str(warning)


def test_pruning_cancels_only_pairs_closer_than_the_tolerance():
    """The corpus report's second look: a min and a join 2.6e-6 apart (two cut meshes of
    one ball) cancel; a real branch, or a loop, stays."""
    import networkx as nx
    from oracle import pruned

    g = nx.MultiDiGraph()
    for node, height in enumerate([0.0, 1e-6, 3.6e-6, 5.0, 6.0, 9.0]):
        g.add_node(node, height=height)
    g.add_edges_from([(0, 2), (1, 2), (2, 3), (3, 4), (3, 4), (4, 5)])
    out = pruned(g, tol=1e-5)
    assert sorted(d["kind"] for _, d in out.nodes(data=True)) == ["join", "max", "min", "split"]
    assert out.number_of_edges() == 4  # min to split, the loop's two arcs, join to max
    assert pruned(g, tol=1e-7).number_of_nodes() == 6


def test_contraction_undoes_a_tie_broken_by_a_millionth():
    """A split into seven arcs (exact ties) against a split into three and one into
    five 1e-6 above it with a short loop between them: one graph once arcs shorter
    than the tolerance are contracted; a longer arc is kept."""
    import networkx as nx
    from oracle import close_graphs, contracted

    tied = nx.MultiDiGraph()
    tied.add_node(0, height=0.0)
    tied.add_node(1, height=1.0)
    for top in range(2, 9):
        tied.add_node(top, height=2.0)
        tied.add_edge(1, top)
    tied.add_edge(0, 1)
    broken = nx.MultiDiGraph()
    broken.add_node(0, height=0.0)
    broken.add_node(1, height=1.0)
    broken.add_node(9, height=1.0 + 1e-6)
    broken.add_edges_from([(0, 1), (1, 9), (1, 9)])  # the short loop
    for top in range(2, 9):
        broken.add_node(top, height=2.0)
        broken.add_edge(1 if top < 4 else 9, top)
    for g in (tied, broken):
        for node in g:
            g.nodes[node]["kind"] = ""
    assert not close_graphs(tied, broken, 1e-5)
    a, b = contracted(tied, 1e-5), contracted(broken, 1e-5)
    assert close_graphs(a, b, 1e-5) and b.number_of_edges() == 8
    assert contracted(broken, 1e-7).number_of_nodes() == 10
