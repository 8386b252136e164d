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
from reeb_scad.sweep import crossing
from reeb_scad.sweep import surface as surface_sweep
from reeb_scad.sweep.fans import NE, NW, SE, SW
from reeb_scad.sweep.levels import level_structure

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


@pytest.mark.parametrize("margin", [1e-3, 0.25, 1.0])
@settings(max_examples=150)
@given(boxes=exact_boxes(step=Fraction(1, 2), max_boxes=12).map(to_array), axis=AXIS)
def test_windows_around_events_match_surface_oracle(margin, boxes, axis):
    """Every group computed in a window first (tight windows fail often, wide ones rarely)."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_FROM", 2)
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        _agrees_with_oracle(boxes, axis)


@pytest.mark.parametrize("margin", [1e-3, 0.25, 1.0])
@settings(max_examples=100)
@given(boxes=st.sampled_from([1, 8]).flatmap(lambda across: framed_boxes(across=across)), axis=AXIS)
def test_windows_round_holes_match_surface_oracle(margin, boxes, axis):
    """Frames and cubes, every group in a window first: loops of holes and outer loops
    reach the window's edge and are named there (or, where cells of their piece meet
    at a corner, the group is computed whole)."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_FROM", 2)
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        _agrees_with_oracle(boxes, axis)


@pytest.mark.parametrize("margin", [1e-3, 0.25])
@settings(max_examples=60)
@given(boxes=st.sampled_from([1, 8]).flatmap(lambda across: framed_boxes(across=across)), axis=AXIS)
def test_regions_told_by_the_last_labelling_match_surface_oracle(margin, boxes, axis):
    """Frames and cubes, every group in a window first, and no cell let out along a
    straight line: the region by a loop reaching the window's edge is told by the
    layer labelled last where it can be, or labelled."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_FROM", 2)
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        patch.setattr(crossing, "escapes", lambda *args: False)
        _agrees_with_oracle(boxes, axis)


@pytest.mark.parametrize("margin", [1e-3, 0.25])
@settings(max_examples=60)
@given(boxes=st.sampled_from([1, 8]).flatmap(lambda across: framed_boxes(across=across)), axis=AXIS)
def test_regions_told_in_a_wider_window_match_surface_oracle(margin, boxes, axis):
    """As above, with the layer labelled last not asked: the region by a loop reaching
    the window's edge is told by the rectangles in a wider window, or labelled."""
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(surface_sweep, "WINDOW_FROM", 2)
        patch.setattr(surface_sweep, "WINDOW_MARGIN", margin)
        patch.setattr(crossing, "escapes", lambda *args: False)
        patch.setattr(crossing.Layer, "told_region", lambda *args: (False, None))
        patch.setattr(crossing, "WINDOW_VOIDS_FROM", 0)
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
    """Many events per loop: keys carried across hundreds of heights."""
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


def test_level_structure_of_a_frame_over_a_plate():
    """Below: a 3x3 plate; above: a frame on it.

    The outer wall passes (one loop in, one out); the plate's top showing
    through the hole is a level component with only the frame's inner loop.
    """
    plate = np.array([[[0, 0], [3, 3]]], float)
    frame = np.array(
        [[[0, 0], [3, 1]], [[0, 2], [3, 3]], [[0, 1], [1, 2]], [[2, 1], [3, 2]]], float
    )
    below, above, components = level_structure(plate, frame)
    assert below == [(0.0, 0.0, 4)]
    assert sorted(above) == [(0.0, 0.0, 4), (1.0, 1.0, 0b1011)]
    assert sorted((len(d), len(u)) for d, u, _ in components) == [(0, 1), (1, 1)]


def test_corner_touching_rectangles_are_two_loops():
    pair = np.array([[[0, 0], [1, 1]], [[1, 1], [2, 2]]], float)
    below, above, components = level_structure(np.empty((0, 2, 2)), pair)
    assert below == []
    # At (1, 1) the two loops are told apart by the cell each bounds.
    assert sorted(above) == [(0.0, 0.0, 4), (1.0, 1.0, 4)]
    assert sorted((len(d), len(u)) for d, u, _ in components) == [(0, 1), (0, 1)]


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


def test_a_hole_filled_in_a_big_plate_is_settled_in_a_window(monkeypatch):
    """A 6x6 plate of cubes with a hole, filled from z=1: only the hole's loop changes."""
    plate = [[[i, j, 0], [i + 1, j + 1, 2]] for i in range(6) for j in range(6) if (i, j) != (2, 2)]
    boxes = np.array(plate + [[[2, 2, 1], [3, 3, 3]]], float)
    used = []
    compute = surface_sweep.level_structures

    def recording(groups):
        results = compute(groups)
        used.extend(g[2] is not None and not r.crossing for g, r in zip(groups, results))
        return results

    monkeypatch.setattr(surface_sweep, "level_structures", recording)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert any(used)  # the event at z=1 was settled in its window
    assert same_graph(graph, surface_oracle_graph(boxes, 2))
    # The hole's wall ends where the filler's bottom closes it: a maximum at z=1.
    assert (1.0, MAX, 1, 0) in signature(graph)


def _record_naming(monkeypatch) -> list:
    """The levels the sweep names loops in (None where it computes a group whole)."""
    named = []
    name_crossing = surface_sweep.name_crossing

    def recording(*args):
        result = name_crossing(*args)
        named.append(result)
        return result

    monkeypatch.setattr(surface_sweep, "name_crossing", recording)
    return named


def test_outer_loops_reaching_the_window_edge_are_named_by_their_lowest_corner(monkeypatch):
    """A cube set against a long bar's side: both outer loops leave the window around it."""
    bars = [[[i, 0, 0], [i + 1, 1, 2]] for i in range(30)]
    boxes = np.array(bars + [[[14, 1, 1], [15, 2, 3]]], float)
    named = _record_naming(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert named and all(level is not None for level in named)
    assert (0.0, 0.0, surface_sweep.NE_MASK) in named[0].keys[0]
    assert same_graph(graph, surface_oracle_graph(boxes, 2))
    assert same_graph(graph, reeb_scad.reeb_graph(boxes, "z"))  # no holes: as the solid


def test_a_hole_reaching_the_window_edge_is_named_by_its_lowest_corner(monkeypatch):
    """A ring of bars round a big hole, a cube set on its inner side at z=1.

    The window round the cube cuts the hole's loop and the ring's outer
    loop; the hole's key is the lowest corner of the empty region inside.
    """
    ring = [[[i, 0, 0], [i + 1, 1, 2]] for i in range(20)]
    ring += [[[i, 19, 0], [i + 1, 20, 2]] for i in range(20)]
    ring += [[[0, j, 0], [1, j + 1, 2]] for j in range(1, 19)]
    ring += [[[19, j, 0], [20, j + 1, 2]] for j in range(1, 19)]
    boxes = np.array(ring + [[[9, 1, 1], [10, 2, 3]]], float)
    named = _record_naming(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert len(named) == 1 and named[0] is not None
    hole = (1.0, 1.0, crossing.HOLE_MASK)
    assert hole in named[0].keys[0] and hole in named[0].keys[1]
    assert same_graph(graph, surface_oracle_graph(boxes, 2))


@pytest.mark.parametrize(
    ("extra", "named_in_window"),
    [
        # Outside the ring, a bump and a hook that meet at a point: not on the hole's loop.
        ([[[5, -1, 0], [6, 0, 2]], [[6, -2, 0], [7, -1, 2]], [[7, -2, 0], [8, 0, 2]]], True),
        # The same inside the ring, in the hole: the hole's loop passes the point.
        ([[[5, 1, 0], [6, 2, 2]], [[6, 2, 0], [7, 3, 2]], [[7, 1, 0], [8, 3, 2]]], False),
    ],
)
def test_a_loop_through_a_corner_contact_is_not_named_in_the_window(
    monkeypatch, extra, named_in_window
):
    """Where two cells meet only at a corner the loops there are two sheets; the hole's
    loop is named in the window unless it passes such a point."""
    ring = [[[i, 0, 0], [i + 1, 1, 2]] for i in range(20)]
    ring += [[[i, 19, 0], [i + 1, 20, 2]] for i in range(20)]
    ring += [[[0, j, 0], [1, j + 1, 2]] for j in range(1, 19)]
    ring += [[[19, j, 0], [20, j + 1, 2]] for j in range(1, 19)]
    boxes = np.array(ring + extra + [[[9, 1, 1], [10, 2, 3]]], float)
    named = _record_naming(monkeypatch)
    graph = reeb_scad.reeb_graph(boxes, "z", domain="surface")
    assert len(named) == 1 and (named[0] is not None) == named_in_window
    assert same_graph(graph, surface_oracle_graph(boxes, 2))


def test_a_cell_escapes_unless_rectangles_lie_all_round_it():
    frame = np.array(
        [[[0, 0], [3, 1]], [[0, 2], [3, 3]], [[0, 1], [1, 2]], [[2, 1], [3, 2]]], float
    )
    assert not crossing.escapes(frame, 1.0, 1.0, NE)  # the hole
    assert not crossing.escapes(frame, 2.0, 2.0, SW)
    assert crossing.escapes(frame, 3.0, 1.0, NE)  # beside the frame
    assert crossing.escapes(frame[:3], 2.0, 1.0, NE)  # the hole opened east


def test_pieces_with_cells_meeting_at_a_corner_are_found():
    rects = np.array(
        [[[0, 0], [1, 1]], [[1, 1], [2, 2]], [[5, 0], [6, 1]], [[5, 1], [6, 2]]], float
    )
    layer = crossing.Layer(rects, np.array([0, 1, 2, 2]))
    assert layer.pinched == {0: [(1.0, 1.0, (SE, NW))], 1: [(1.0, 1.0, (SE, NW))]}
    # Only rectangles with a corner on another's opposite corner need trying.
    tied = crossing.corner_ties(rects)
    assert tied.tolist() == [True, True, False, False]
    assert crossing.Layer(rects, np.array([0, 1, 2, 2]), tied).pinched == layer.pinched
    assert crossing.Layer(rects, np.array([0, 1, 2, 2]), ~tied).pinched == {}
    # Corners that meet where a third rectangle covers the cells between: no pinch.
    filled = np.concatenate([rects[:2], [[[0, 1], [1, 2]]]])
    assert crossing.Layer(filled, np.array([0, 0, 0])).pinched == {}
