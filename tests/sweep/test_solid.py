"""The sweep against the brute-force grid oracle on random models.

Three families (integer, half and 1/1000 coordinates, each with snapped
coordinates so contacts, stacks and ties are common), on all three axes:
400 models each, 1200 in all, plus invariances that need no oracle.
"""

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
