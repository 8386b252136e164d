"""The paper's Algorithm 1: where it agrees with the sweep, and its documented blind spot."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import same_graph, signature

import reeb_scad
from reeb_scad.graph import component_count, loop_count

AGREES = [
    "torus",
    "vert_line",
    "fork_join",
    "fork",
    "join",
    "crown",
    "4_torus",
    "flat_line",
    "lattice",
    "frame_upright",
    "frame_flat",
    "edge_contact",
]


@pytest.mark.parametrize("name", AGREES)
def test_naive_agrees_where_a_box_spans_every_contact(name, models_dir):
    model = reeb_scad.load(models_dir / f"{name}.scad")
    axis = "y" if name not in {"frame_upright", "frame_flat", "stair_ring", "edge_contact"} else "z"
    naive = reeb_scad.reeb_graph(model, axis=axis, method="naive")
    assert same_graph(naive, reeb_scad.reeb_graph(model, axis=axis))


def test_kissing_torus_comes_out_as_four_pieces(models_dir):
    """The documented difference: no cube spans y=2 or y=6, so the link is missed."""
    model = reeb_scad.load(models_dir / "kissing_torus.scad")
    naive = reeb_scad.reeb_graph(model, axis="y", method="naive")
    assert component_count(naive) == 4 and loop_count(naive) == 0
    assert signature(naive) == sorted(
        [
            (-2.0, "min", 0, 1),
            (2.0, "max", 1, 0),
            (2.0, "min", 0, 1),
            (2.0, "min", 0, 1),
            (6.0, "max", 1, 0),
            (6.0, "max", 1, 0),
            (6.0, "min", 0, 1),
            (10.0, "max", 1, 0),
        ]
    )
    exact = reeb_scad.reeb_graph(model, axis="y")
    assert component_count(exact) == 1 and loop_count(exact) == 1


def test_stacked_cubes_come_out_as_two_pieces(models_dir):
    model = reeb_scad.load(models_dir / "stacked.scad")
    naive = reeb_scad.reeb_graph(model, method="naive")
    assert signature(naive) == [
        (0.0, "min", 0, 1),
        (1.0, "max", 1, 0),
        (1.0, "min", 0, 1),
        (2.0, "max", 1, 0),
    ]
    assert component_count(reeb_scad.reeb_graph(model)) == 1


def test_stair_ring_comes_out_as_four_pieces(models_dir):
    """The crossing bars rest on the lower bars' ends: again nothing spans z=1."""
    model = reeb_scad.load(models_dir / "stair_ring.scad")
    naive = reeb_scad.reeb_graph(model, method="naive")
    assert component_count(naive) == 4
    assert signature(reeb_scad.reeb_graph(model))[2] == (1.0, "saddle", 2, 2)


@st.composite
def distinct_height_models(draw):
    """Integer footprints (many contacts), but all bottoms and tops at distinct heights."""
    n = draw(st.integers(1, 8))
    heights = draw(st.permutations(range(2 * n)))
    boxes = []
    for k in range(n):
        a, b = sorted((heights[2 * k], heights[2 * k + 1]))
        x, y = draw(st.integers(0, 4)), draw(st.integers(0, 4))
        w, d = draw(st.integers(1, 3)), draw(st.integers(1, 3))
        boxes.append([[x, y, a], [x + w, y + d, b]])
    return np.array(boxes, float)


@settings(max_examples=200)
@given(distinct_height_models())
def test_naive_agrees_when_heights_are_distinct(boxes):
    """Under the paper's own assumption (distinct critical heights) the transcription is right."""
    assert same_graph(reeb_scad.reeb_graph(boxes, method="naive"), reeb_scad.reeb_graph(boxes))


def test_sweep_matches_naive_on_a_larger_model_with_distinct_heights():
    """200 boxes in one tangle: merges, and splits into several pieces at once."""
    rng = np.random.default_rng(11)
    n = 200
    heights = rng.permutation(2 * n).reshape(n, 2)
    heights.sort(axis=1)
    xy = rng.integers(0, 12, (n, 2))
    size = rng.integers(1, 4, (n, 2))
    boxes = np.zeros((n, 2, 3))
    boxes[:, 0, :2], boxes[:, 1, :2] = xy, xy + size
    boxes[:, 0, 2], boxes[:, 1, 2] = heights[:, 0], heights[:, 1]
    sweep = reeb_scad.reeb_graph(boxes)
    kinds = [k for _, k in sweep.nodes(data="kind")]
    assert kinds.count("split") >= 5 and kinds.count("join") >= 5
    assert same_graph(reeb_scad.reeb_graph(boxes, method="naive"), sweep)
