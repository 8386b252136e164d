"""Contacts against brute force: every intersecting pair once, with its dimension."""

from contextlib import contextmanager

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import models

from reeb_scad import contacts
from reeb_scad.contacts import adjacency, touching_pairs


def brute_force(boxes):
    found = {}
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            overlap = np.minimum(boxes[i, 1], boxes[j, 1]) - np.maximum(boxes[i, 0], boxes[j, 0])
            if (overlap >= 0).all():
                found[(i, j)] = int((overlap > 0).sum())
    return found


def as_dict(pairs, dims):
    assert len({tuple(p) for p in pairs.tolist()}) == len(pairs)  # each pair once
    assert (pairs[:, 0] < pairs[:, 1]).all()
    return {(int(a), int(b)): int(d) for (a, b), d in zip(pairs, dims)}


@settings(max_examples=300)
@given(models("integer", max_boxes=20))
def test_contacts_match_brute_force(boxes):
    assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)


@settings(max_examples=100)
@given(models("half", max_boxes=20), st.integers(0, 2), st.integers(1, 30))
def test_contacts_with_long_bars(boxes, axis, stretch):
    boxes = boxes.copy()
    boxes[::2, 1, axis] += stretch  # every other box a long bar
    assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)


@settings(max_examples=200)
@given(models("half", max_boxes=20), st.integers(0, 2), st.integers(0, 30), st.integers(1, 40))
def test_contacts_found_slab_by_slab(boxes, axis, stretch, budget):
    """Cut into slabs of a few entries, each pair is still found exactly once."""
    boxes = boxes.copy()
    boxes[::3, 1, axis] += stretch  # long bars cross many slabs
    with _slab_entries(budget):
        assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)


@settings(max_examples=200)
@given(models("half", max_boxes=20), st.integers(0, 2), st.integers(1, 40))
def test_contacts_of_boxes_sorted_on_an_axis(boxes, axis, budget):
    """Boxes sorted by their bottoms (as the sweep hands them over) are cut along that axis."""
    boxes = boxes[np.argsort(boxes[:, 0, axis], kind="stable")]
    assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)
    with _slab_entries(budget):
        assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)


@settings(max_examples=200)
@given(models("half", max_boxes=20), st.integers(1, 4), st.integers(0, 3), st.floats(1, 1e6))
def test_contacts_with_a_few_huge_boxes_and_the_cell_chosen_on_a_sample(boxes, sample, count, size):
    """Boxes many times the others' size, with the cell chosen on a sample of a few
    boxes (as for large models): the huge ones are counted apart, pairs stay exact."""
    huge = boxes[:count].copy()
    huge[:, 1] = huge[:, 0] + size
    boxes = np.concatenate([boxes, huge])
    saved, contacts._CELL_SAMPLE = contacts._CELL_SAMPLE, sample
    try:
        assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)
    finally:
        contacts._CELL_SAMPLE = saved


def test_one_block_among_many_small_boxes_covers_few_cells():
    """A block 10^4 times the size of 40,000 small boxes (which the cell is sampled
    from): the cell grows with the block instead of cutting it into 10^12 cells."""
    rng = np.random.default_rng(0)
    lo = rng.uniform(0, 1000, (40_000, 3))
    block = np.array([[[0, 0, 0], [1000, 1000, 1000]]], float)
    boxes = np.concatenate([np.stack([lo, lo + 0.1], axis=1)[:20_000], block,
                            np.stack([lo, lo + 0.1], axis=1)[20_000:]])  # fmt: skip
    lo, hi = boxes[:, 0], boxes[:, 1]
    origin = lo.min(axis=0)
    cell = contacts._cell_size(lo, hi, origin)
    spans = np.floor((hi - origin) / cell) - np.floor((lo - origin) / cell) + 1
    assert spans.prod(axis=1).sum() < 10 * len(boxes)
    pairs = touching_pairs(boxes).pairs
    assert len(pairs) == 40_000 and (pairs == 20_000).any(axis=1).all()  # all in the block


def test_extreme_coordinates_need_no_overflowing_cell():
    """Boxes up to the largest doubles: candidate cells past them hold everything."""
    boxes = np.array([[[0, 0, 0], [1e308] * 3], [[1, 1, 1], [2, 2, 2]],
                      [[5e307, 0, 0], [1.7e308, 1, 1]]])  # fmt: skip
    with np.errstate(over="raise", invalid="raise", divide="raise"):
        assert as_dict(*touching_pairs(boxes)) == brute_force(boxes) == {(0, 1): 3, (0, 2): 3}


@contextmanager
def _slab_entries(budget):
    saved, contacts._SLAB_ENTRIES = contacts._SLAB_ENTRIES, budget
    try:
        yield
    finally:
        contacts._SLAB_ENTRIES = saved


def test_dense_and_sparse_random_clutter():
    rng = np.random.default_rng(5)
    for side in (3.0, 30.0):
        lo = rng.uniform(0, side, (400, 3))
        boxes = np.stack([lo, lo + rng.uniform(0.2, 2.5, (400, 3))], axis=1)
        assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)
        with _slab_entries(500):
            assert as_dict(*touching_pairs(boxes)) == brute_force(boxes)


def test_adjacency_lists_both_directions():
    indptr, neighbours = adjacency(4, np.array([[0, 1], [1, 3], [0, 3]]))
    assert [sorted(neighbours[indptr[v] : indptr[v + 1]].tolist()) for v in range(4)] == [
        [1, 3],
        [0, 3],
        [],
        [0, 1],
    ]
