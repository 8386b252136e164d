"""The sweep against the brute-force grid oracle on random models.

Three families (integer, half and 1/1000 coordinates, each with snapped
coordinates so contacts, stacks and ties are common), on all three axes:
400 models each, 1200 in all, plus invariances that need no oracle.
"""

from contextlib import contextmanager

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import oracle_graph, same_graph, signature
from strategies import exact_boxes, models, to_array

import reeb_scad
from reeb_scad.graph import loop_count

AXIS = st.integers(0, 2)


def _agree(boxes, axis):
    fast = reeb_scad.reeb_graph(boxes, axis=axis)
    slow = oracle_graph(boxes, axis)
    assert same_graph(fast, slow), (signature(fast), signature(slow))


@settings(max_examples=400)
@given(models("integer"), AXIS)
def test_integer_models_match_oracle(boxes, axis):
    _agree(boxes, axis)


@settings(max_examples=400)
@given(models("half"), AXIS)
def test_half_models_match_oracle(boxes, axis):
    _agree(boxes, axis)


@settings(max_examples=400)
@given(models("millesimal"), AXIS)
def test_millesimal_models_match_oracle(boxes, axis):
    _agree(boxes, axis)


@settings(max_examples=60)
@given(models("integer", max_boxes=14), AXIS)
def test_larger_integer_models_match_oracle(boxes, axis):
    _agree(boxes, axis)


@settings(max_examples=100)
@given(models("integer"), AXIS, st.integers(-7, 7), st.randoms(use_true_random=False))
def test_invariant_under_shift_and_order(boxes, axis, shift, rng):
    base = reeb_scad.reeb_graph(boxes, axis=axis)
    order = list(range(len(boxes)))
    rng.shuffle(order)
    moved = boxes[order] + shift
    other = reeb_scad.reeb_graph(moved, axis=axis)
    assert sorted((h - shift, k) for h, k in _kinds(other)) == sorted(_kinds(base))
    assert loop_count(other) == loop_count(base)


@settings(max_examples=100)
@given(models("integer"), AXIS)
def test_mirroring_the_height_swaps_minima_and_maxima(boxes, axis):
    flipped = boxes.copy()
    flipped[:, 0, axis], flipped[:, 1, axis] = -boxes[:, 1, axis], -boxes[:, 0, axis]
    swap = {"min": "max", "max": "min", "join": "split", "split": "join", "saddle": "saddle"}
    up = sorted((-h, swap[k]) for h, k in _kinds(reeb_scad.reeb_graph(flipped, axis=axis)))
    assert up == sorted(_kinds(reeb_scad.reeb_graph(boxes, axis=axis)))


@settings(max_examples=100)
@given(exact_boxes(), AXIS)
def test_graph_is_well_formed(exact, axis):
    graph = reeb_scad.reeb_graph(to_array(exact), axis=axis)
    for u, v in graph.edges():
        assert graph.nodes[u]["height"] < graph.nodes[v]["height"]
    for node, data in graph.nodes(data=True):
        assert (data["down"], data["up"]) == (graph.in_degree(node), graph.out_degree(node))
        assert (data["down"], data["up"]) != (1, 1)
        assert data["xyz"[axis]] == data["height"]
    heights = [graph.nodes[v]["height"] for v in graph]
    assert heights == sorted(heights)
    box_heights = set(to_array(exact)[:, :, axis].ravel())
    assert set(heights) <= box_heights
    assert min(heights) == min(box_heights) and max(heights) == max(box_heights)


def _kinds(graph):
    return [(d["height"], d["kind"]) for _, d in graph.nodes(data=True)]


def test_many_separate_cubes():
    boxes = np.array([[[3 * i, 0, 0], [3 * i + 1, 1, 1]] for i in range(50)], float)
    graph = reeb_scad.reeb_graph(boxes)
    assert graph.number_of_nodes() == 100 and graph.number_of_edges() == 50


# -- crowded heights: the level components found with numpy ------------------------------------


@contextmanager
def _crowded_from(starts):
    """Heights where ``starts`` boxes or more start taken as crowded, for the block."""
    from reeb_scad.sweep import solid

    saved, solid.CROWDED = solid.CROWDED, starts
    try:
        yield
    finally:
        solid.CROWDED = saved


def _swept(boxes, axis, crowded):
    from reeb_scad.sweep.solid import sweep_solid

    with _crowded_from(crowded):
        return sweep_solid(boxes, axis)


@settings(max_examples=300)
@given(models("integer", max_boxes=14), AXIS)
def test_crowded_heights_build_the_graph_node_for_node(boxes, axis):
    """Every height taken as crowded gives the union-find's graph, same numbering,
    and the same edge and corner contacts in the same order."""
    one, other = _swept(boxes, axis, 10**9), _swept(boxes, axis, 1)
    for name in ("heights", "points", "arcs"):
        assert np.array_equal(getattr(one.graph, name), getattr(other.graph, name)), name
    assert [vars(c) for c in one.weak_contacts] == [vars(c) for c in other.weak_contacts]


@settings(max_examples=200)
@given(models("half", max_boxes=10), AXIS)
def test_crowded_heights_match_oracle(boxes, axis):
    with _crowded_from(1):
        _agree(boxes, axis)


def test_a_voxel_layer_is_crowded_and_keeps_its_edge_contacts():
    """A checkerboard of 40 x 40 cubes on one layer: 800 cubes start at z = 0, each
    touching its diagonal neighbours along an edge only, and a lid joins them all."""
    cells = [(x, y) for x in range(40) for y in range(40) if (x + y) % 2 == 0]
    layer = [[[x, y, 0], [x + 1, y + 1, 1]] for x, y in cells]
    boxes = np.array([*layer, [[0, 0, 1], [40, 40, 2]]], float)
    from reeb_scad.sweep import solid

    assert len(cells) >= solid.CROWDED
    crowded, plain = _swept(boxes, 2, solid.CROWDED), _swept(boxes, 2, 10**9)
    assert np.array_equal(crowded.graph.arcs, plain.graph.arcs)
    assert len(crowded.weak_contacts) == len(plain.weak_contacts) > 1000
    assert (len(crowded.graph.heights), len(crowded.graph.arcs)) == (802, 801)


def test_a_crowded_height_with_too_many_contacts_is_swept_one_by_one():
    """Two layers of 300 bars crossing (90,000 contacts where the second layer starts):
    numpy's level components, or the union-find's past the contact budget, alike."""
    from reeb_scad.sweep import solid

    low = [[[0, 2 * i, 0], [600, 2 * i + 1, 1]] for i in range(300)]
    high = [[[2 * i, 0, 1], [2 * i + 1, 600, 2]] for i in range(300)]
    boxes = np.array(low + high, float)
    saved = solid.CROWDED_CONTACTS
    try:
        solid.CROWDED_CONTACTS = 10**9
        crowded = _swept(boxes, 2, solid.CROWDED)
        solid.CROWDED_CONTACTS = 1000
        budget = _swept(boxes, 2, solid.CROWDED)
    finally:
        solid.CROWDED_CONTACTS = saved
    plain = _swept(boxes, 2, 10**9)
    for name in ("heights", "points", "arcs"):
        assert np.array_equal(getattr(crowded.graph, name), getattr(plain.graph, name)), name
        assert np.array_equal(getattr(budget.graph, name), getattr(plain.graph, name)), name
    assert len(plain.graph.heights) == 300 + 1 + 300  # minima, where the layers meet, maxima
