"""The surface sweep: hand-worked cases, the 3D grid oracle, and two peers.

Every hand-worked case is checked against the sweep and the oracle (so the
oracle is tested too), and beside the solid graph it differs from.  Random
models with touching faces, stacks, ties and edge or corner contacts are
compared with the oracle; models without edge or corner contacts (where the
manifold3d mesh is the same surface) with the mesh method and with
cereeberus' exact graph on that mesh.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import same_graph, signature
from peers import cereeberus_graph
from strategies import exact_boxes, framed_boxes, models, no_thin_contacts, to_array
from surface_oracle import surface_oracle_graph

import reeb_scad
from reeb_scad.contacts import touching_pairs
from reeb_scad.graph import component_count, loop_count
from reeb_scad.mesh.meshing import mesh_boxes
from reeb_scad.sections import find_hole
from reeb_scad.sweep.surface import sweep as surface_sweep
from reeb_scad.sweep.surface.boundary import Boundary

MIN, MAX, JOIN, SPLIT, SADDLE = "min", "max", "join", "split", "saddle"
AXIS = st.integers(0, 2)

# model file (axis z) -> surface graph, solid graph; each as
# (nodes as (height, kind, down, up), loops, components), worked out by hand.
HAND = {
    "frame_flat": (
        ([(0, MIN, 0, 2), (1, MAX, 2, 0)], 1, 1),
        ([(0, MIN, 0, 1), (1, MAX, 1, 0)], 0, 1),
    ),
    "frame_upright": (
        ([(0, MIN, 0, 1), (1, SPLIT, 1, 2), (2, JOIN, 2, 1), (3, MAX, 1, 0)], 1, 1),
        ([(0, MIN, 0, 1), (1, SPLIT, 1, 2), (2, JOIN, 2, 1), (3, MAX, 1, 0)], 1, 1),
    ),
    # The floor's top, inside the walls, is a second minimum of the surface;
    # the outer wall runs from the bottom to the rim untouched.
    "cup": (
        ([(0, MIN, 0, 1), (1, MIN, 0, 2), (2, MAX, 1, 0), (4, MAX, 2, 0)], 0, 1),
        ([(0, MIN, 0, 1), (1, SPLIT, 1, 2), (2, MAX, 1, 0), (4, MAX, 1, 0)], 0, 1),
    ),
    "nested_frames": (
        ([(0, MIN, 0, 2)] * 2 + [(1, MAX, 2, 0)] * 2, 2, 2),
        ([(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
    ),
    # At z=1 the inner wall below and the inner wall above both meet the
    # exposed ring of faces: one level component, one loop in, one out.
    "ring_two_layers": (
        ([(0, MIN, 0, 2), (2, MAX, 2, 0)], 1, 1),
        ([(0, MIN, 0, 1), (2, MAX, 1, 0)], 0, 1),
    ),
    "stair_ring": (
        ([(0, MIN, 0, 1)] * 2 + [(1, SADDLE, 2, 2)] + [(2, MAX, 1, 0)] * 2, 0, 1),
        ([(0, MIN, 0, 1)] * 2 + [(1, SADDLE, 2, 2)] + [(2, MAX, 1, 0)] * 2, 0, 1),
    ),
    # Corner contacts do not close the ring: one loop around the C, one
    # around the fourth bar (not a figure eight, not a hole).
    "corner_ring": (
        ([(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
        ([(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
    ),
    "edge_contact": (
        ([(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
        ([(0, MIN, 0, 1)] * 2 + [(1, MAX, 1, 0)] * 2, 0, 2),
    ),
}


def _expected(nodes):
    return sorted((float(h), kind, down, up) for h, kind, down, up in nodes)


@pytest.mark.parametrize("name", sorted(HAND))
def test_hand_worked_surface_graphs(name, models_dir):
    model = reeb_scad.load(models_dir / f"{name}.scad")
    for domain, (nodes, loops, parts) in zip(("surface", "solid"), HAND[name]):
        graph = reeb_scad.reeb_graph(model, "z", domain=domain)
        assert signature(graph) == _expected(nodes), domain
        assert (loop_count(graph), component_count(graph)) == (loops, parts), domain
    oracle = surface_oracle_graph(model.boxes, 2)
    assert signature(oracle) == _expected(HAND[name][0][0])


def test_surface_differs_from_solid_exactly_as_worked_out(models_dir):
    """Where the hand-worked graphs differ, a cross-section has a hole."""
    for name, (surface, solid) in HAND.items():
        boxes = reeb_scad.load(models_dir / f"{name}.scad").boxes
        assert (surface != solid) == (find_hole(boxes, 2) is not None), name


@pytest.mark.parametrize(
    "name", ["torus", "kissing_torus", "lattice", "4_torus", "crown", "fork_join"]
)
def test_paper_models_surface_equals_mesh(name, models_dir):
    model = reeb_scad.load(models_dir / f"{name}.scad")
    surface = reeb_scad.reeb_graph(model, "y", domain="surface")
    assert same_graph(surface, surface_oracle_graph(model.boxes, 1))
    assert same_graph(surface, reeb_scad.reeb_graph(model, "y", method="mesh"))


def _agrees_with_oracle(boxes, axis):
    ours = reeb_scad.reeb_graph(boxes, axis, domain="surface")
    theirs = surface_oracle_graph(boxes, axis)
    assert same_graph(ours, theirs), (signature(ours), signature(theirs))


@settings(max_examples=300)
@given(models("integer"), AXIS)
def test_integer_models_match_surface_oracle(boxes, axis):
    _agrees_with_oracle(boxes, axis)


@settings(max_examples=300)
@given(models("half"), AXIS)
def test_half_models_match_surface_oracle(boxes, axis):
    _agrees_with_oracle(boxes, axis)


@settings(max_examples=300)
@given(models("millesimal"), AXIS)
def test_millesimal_models_match_surface_oracle(boxes, axis):
    _agrees_with_oracle(boxes, axis)


@settings(max_examples=60)
@given(exact_boxes(max_boxes=14).map(to_array), AXIS)
def test_larger_models_match_surface_oracle(boxes, axis):
    _agrees_with_oracle(boxes, axis)


@pytest.mark.parametrize("margin", [1e-3, 0.5, 3.0])
@settings(max_examples=100)
@given(boxes=exact_boxes(step=Fraction(1, 2), max_boxes=12).map(to_array), axis=AXIS)
def test_windows_of_any_margin_match_surface_oracle(margin, boxes, axis):
    """Tight windows cut many loops; wide ones merge at ties and hold whole loops."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        _agrees_with_oracle(boxes, axis)


@pytest.mark.parametrize("margin", [1e-3, 0.5, 3.0])
@settings(max_examples=80)
@given(boxes=st.sampled_from([1, 8]).flatmap(lambda across: framed_boxes(across=across)), axis=AXIS)
def test_windows_round_holes_match_surface_oracle(margin, boxes, axis):
    """Frames and cubes: the loops of holes and outer loops are cut at the windows'
    edges and joined again, many times over."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        _agrees_with_oracle(boxes, axis)


def _agrees_with_peers(boxes, axis):
    ours = reeb_scad.reeb_graph(boxes, axis, domain="surface")
    mesh = mesh_boxes(boxes).mesh
    for peer in (reeb_scad.reeb_graph(boxes, axis, method="mesh"), cereeberus_graph(mesh, axis)):
        assert same_graph(ours, peer), (signature(ours), signature(peer))


@settings(max_examples=150)
@given(models("integer"), AXIS)
def test_integer_models_match_mesh_and_cereeberus(boxes, axis):
    assume(no_thin_contacts(boxes))
    _agrees_with_peers(boxes, axis)


@settings(max_examples=100)
@given(models("half"), AXIS)
def test_half_models_match_mesh_and_cereeberus(boxes, axis):
    assume(no_thin_contacts(boxes))
    _agrees_with_peers(boxes, axis)


@settings(max_examples=100)
@given(models("millesimal"), AXIS)
def test_millesimal_models_match_mesh_and_cereeberus(boxes, axis):
    """Many distinct coordinates, scaled to integers first.

    manifold3d's tolerance is relative to the model: on a bar 0.001 thick and
    0.5 long, two cubes inside it come out as a second part.
    """
    assume(no_thin_contacts(boxes))
    _agrees_with_peers(boxes * 1000, axis)


@pytest.mark.parametrize("seed", range(4))
def test_hundreds_of_boxes_match_mesh(seed):
    """Many events per loop: loops cut and joined across hundreds of heights."""
    rng = np.random.default_rng(seed)
    lo = rng.integers(0, 48, (300, 3)) / 4
    boxes = np.stack([lo, lo + rng.integers(1, 12, (300, 3)) / 4], axis=1)
    while not no_thin_contacts(boxes):  # drop a box of each edge or corner contact
        pairs, dims = touching_pairs(boxes)
        boxes = np.delete(boxes, np.unique(pairs[dims < 2, 1]), axis=0)
    assert len(boxes) > 100
    surface = reeb_scad.reeb_graph(boxes, seed % 3, domain="surface")
    mesh = reeb_scad.reeb_graph(boxes, seed % 3, method="mesh")
    assert same_graph(surface, mesh)


@settings(max_examples=150)
@given(models("integer"), AXIS)
def test_surface_equals_solid_without_holes(boxes, axis):
    assume(find_hole(boxes, axis) is None)
    assert same_graph(
        reeb_scad.reeb_graph(boxes, axis, domain="surface"), reeb_scad.reeb_graph(boxes, axis)
    )


def test_boxes_sharing_no_area_are_spheres_of_their_own():
    # A bar, a cube on its edge (an edge contact only), a cube far off, and a
    # stack of two that does share a face.
    boxes = np.array(
        [
            [[0, 0, 0], [3, 1, 1]],
            [[3, 1, 0], [4, 2, 1]],
            [[9, 9, 0], [10, 10, 1]],
            [[5, 5, 0], [6, 6, 1]],
            [[5, 5, 1], [6, 6, 3]],
        ],
        float,
    )
    for axis in range(3):
        graph = reeb_scad.reeb_graph(boxes, axis, domain="surface")
        kinds = sorted(kind for _, kind in graph.nodes(data="kind"))
        assert kinds == ["max"] * 4 + ["min"] * 4 and graph.number_of_edges() == 4
        assert same_graph(graph, surface_oracle_graph(boxes, axis))


def _record_changes(monkeypatch) -> tuple[list, list]:
    """What each height changed (per level component: loops ended, loops begun), and
    how many crossings each loop cut open had."""
    changes, cuts = [], []
    change, cut_out = Boundary.change, Boundary._cut_out

    def recording_change(self, levels):
        result = change(self, levels)
        changes.append([(len(ended), len(begun)) for ended, begun, _ in result])
        return result

    def recording_cut_out(self, ends, leaving):
        cuts.append(len(ends))
        return cut_out(self, ends, leaving)

    monkeypatch.setattr(Boundary, "change", recording_change)
    monkeypatch.setattr(Boundary, "_cut_out", recording_cut_out)
    return changes, cuts


def _ring(size: int = 20) -> list:
    """A ring of unit bars round a big square hole, from z=0 to z=2."""
    ring = [[[i, 0, 0], [i + 1, 1, 2]] for i in range(size)]
    ring += [[[i, size - 1, 0], [i + 1, size, 2]] for i in range(size)]
    ring += [[[0, j, 0], [1, j + 1, 2]] for j in range(1, size - 1)]
    ring += [[[size - 1, j, 0], [size, j + 1, 2]] for j in range(1, size - 1)]
    return ring


def test_a_hole_filled_in_a_big_plate_touches_only_the_hole(monkeypatch):
    """A 6x6 plate of cubes with a hole, filled from z=1: the plate's outer loop is
    not in the filler's window, and goes through z=1 untouched."""
    plate = [[[i, j, 0], [i + 1, j + 1, 2]] for i in range(6) for j in range(6) if (i, j) != (2, 2)]
    boxes = np.array(plate + [[[2, 2, 1], [3, 3, 3]]], float)
    changes, cuts = _record_changes(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert changes[1] == [(1, 0)]  # at z=1 the hole's loop ends (a maximum), nothing else
    assert not cuts  # every loop that changed lay whole in its window
    assert same_graph(graph, surface_oracle_graph(boxes, 2))
    assert (1.0, MAX, 1, 0) in signature(graph)


def test_a_long_outer_loop_is_cut_open_where_it_leaves_the_window(monkeypatch):
    """A cube set against a long bar's side: the bar's outer loop leaves the window
    round the cube twice; it is cut there and joined again with the cube's walls."""
    bars = [[[i, 0, 0], [i + 1, 1, 2]] for i in range(30)]
    boxes = np.array(bars + [[[14, 1, 1], [15, 2, 3]]], float)
    changes, cuts = _record_changes(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert changes[1] == [(1, 1)]  # regular: one loop in, one out
    # One chain in the window, from its edge to its edge; at z=2 the cube's own
    # loop leaves the window round the bars that end.
    assert cuts == [1, 1]
    assert same_graph(graph, surface_oracle_graph(boxes, 2))
    assert same_graph(graph, reeb_scad.reeb_graph(boxes, "z"))  # no holes: as the solid


def test_a_big_hole_is_cut_open_where_it_leaves_the_window(monkeypatch):
    """A cube set on the inner side of a ring at z=1: the window round it cuts the
    hole's loop once, in and out, and nothing else; the ring's outer loop is far off."""
    boxes = np.array(_ring() + [[[9, 1, 1], [10, 2, 3]]], float)
    changes, cuts = _record_changes(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert changes[1] == [(1, 1)]  # the cube's bottom joins the hole's wall: regular
    assert cuts == [1]
    assert same_graph(graph, surface_oracle_graph(boxes, 2))


@pytest.mark.parametrize(
    "extra",
    [
        # Outside the ring, a bump and a hook that meet at a point: not on the hole's loop.
        [[[5, -1, 0], [6, 0, 2]], [[6, -2, 0], [7, -1, 2]], [[7, -2, 0], [8, 0, 2]]],
        # The same inside the ring, in the hole: the hole's loop passes the point.
        [[[5, 1, 0], [6, 2, 2]], [[6, 2, 0], [7, 3, 2]], [[7, 1, 0], [8, 3, 2]]],
    ],
)
def test_a_loop_through_a_corner_contact_is_cut_and_joined_as_two_sheets(extra):
    """Where two cells meet only at a corner the loops there are two sheets; a loop
    passing such a point is carried through the window round the cube on the ring."""
    boxes = np.array(_ring() + extra + [[[9, 1, 1], [10, 2, 3]]], float)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert same_graph(graph, surface_oracle_graph(boxes, 2))


def _merged_by_hand(windows):
    """Merge any two windows that touch until none do (the definition)."""
    windows = [list(map(list, w)) for w in windows]
    merged = True
    while merged:
        merged = False
        for i in range(len(windows)):
            for j in range(i + 1, len(windows)):
                (lo1, hi1), (lo2, hi2) = windows[i], windows[j]
                if all(lo1[a] <= hi2[a] and lo2[a] <= hi1[a] for a in (0, 1)):
                    windows[i] = [
                        [min(lo1[a], lo2[a]) for a in (0, 1)],
                        [max(hi1[a], hi2[a]) for a in (0, 1)],
                    ]
                    del windows[j]
                    merged = True
                    break
            if merged:
                break
    return sorted(map(str, windows))


@settings(max_examples=200)
@given(
    st.lists(
        st.tuples(st.integers(0, 12), st.integers(0, 12), st.integers(1, 4), st.integers(1, 4)),
        min_size=1,
        max_size=12,
    )
)
def test_windows_that_touch_are_merged(spans):
    """Touching at an edge or a corner counts, and merging goes on through the boxes
    merged windows make."""
    windows = [((x, y), (x + w, y + h)) for x, y, w, h in spans]
    lo = np.array([w[0] for w in windows], float)
    hi = np.array([w[1] for w in windows], float)
    new_lo, new_hi = surface_sweep._merged(lo, hi)
    ours = sorted(str([lo_.tolist(), hi_.tolist()]) for lo_, hi_ in zip(new_lo, new_hi))
    assert ours == _merged_by_hand([[list(map(float, a)), list(map(float, b))] for a, b in windows])


@settings(max_examples=100)
@given(
    st.lists(
        st.tuples(
            st.integers(-20, 20),
            st.integers(-20, 20),
            st.sampled_from([1, 2, 3, 40]),
            st.sampled_from([1, 2, 5, 40]),
        ),
        min_size=1,
        max_size=25,
    ),
    st.lists(st.tuples(st.booleans(), st.integers(0, 24)), max_size=40),
    st.lists(st.tuples(st.integers(-30, 30), st.integers(-30, 30), st.integers(0, 50)), max_size=5),
)
def test_buckets_find_the_rectangles_touching_a_window(spans, steps, windows):
    """Small and huge rectangles together, filed and unfiled, against a scan of all."""
    rects = np.array([[[x, y], [x + w, y + h]] for x, y, w, h in spans], float)
    buckets = surface_sweep.Buckets(rects)
    present: set[int] = set()
    for add, k in steps:
        box = k % len(rects)
        if add and box not in present:
            buckets.add([box])
            present.add(box)
        elif not add and box in present:
            buckets.remove([box])
            present.discard(box)
        for x, y, size in windows:
            lo, hi = [x, y], [x + size, y + size / 2]
            expected = sorted(
                b for b in present if (rects[b, 0] <= hi).all() and (rects[b, 1] >= lo).all()
            )
            assert buckets.touching(lo, hi) == expected
