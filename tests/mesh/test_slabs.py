"""Both graphs of a mesh from its cross-sections (:mod:`reeb_scad.mesh.slabs`).

Three independent references: the exact sweeps on meshes of boxes (both
domains), ascending paths on any mesh (surface), and cereeberus on a
tetrahedralisation of the solid the mesh bounds (solid): the level sets of
the height on the solid's tetrahedra are its cross-sections.
"""

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from oracle import same_graph, signature
from peers import cereeberus_solid_graph
from strategies import models, no_thin_contacts

import reeb_scad
from reeb_scad.api import mesh_reeb_graph, parse_tree
from reeb_scad.connectivity import label_components, ranges
from reeb_scad.graph import build_graph
from reeb_scad.mesh.meshing import mesh_boxes, mesh_tree
from reeb_scad.mesh.slabs import slab_graphs

AXIS = st.integers(0, 2)

CURVED = {
    "ball": "sphere(2, $fn=12);",
    "hollow ball": "difference() { sphere(3, $fn=16); sphere(2, $fn=12); }",
    "torus": "rotate_extrude($fn=16) translate([3, 0]) circle(1, $fn=8);",
    "standing torus": (
        "rotate([90, 0, 0]) rotate_extrude($fn=12) translate([3, 0]) circle(1, $fn=8);"
    ),
    "tubes in a tube": (
        "for (r = [2, 4]) difference() { cylinder(h=2, r=r, $fn=16);"
        " translate([0, 0, -1]) cylinder(h=4, r=r - 1, $fn=16); }"
    ),
    "cup": (
        "difference() { cylinder(h=4, r=3, $fn=12); translate([0, 0, 1])"
        " cylinder(h=4, r=2, $fn=12); }"
    ),
    "tilted cup": (
        "rotate([20, 30, 0]) difference() { cylinder(h=4, r=3, $fn=12); translate([0, 0, 1])"
        " cylinder(h=4, r=2, $fn=12); }"
    ),
    "pretzel": 'linear_extrude(2) text("B8", size=6);',
    "twisted": "linear_extrude(height=4, twist=120) translate([1, 0]) square([2, 1]);",
    "plate of parts": (
        "sphere(2, $fn=12); translate([6, 0, 1]) rotate([90, 0, 0]) cylinder(h=2, r=1.5, $fn=10);"
        " translate([0, 7, 0.5]) difference() { sphere(3, $fn=16); sphere(2, $fn=12); }"
    ),
    "hull and hole": (
        "difference() { hull() { sphere(1); translate([5, 0, 0]) sphere(1); }"
        " translate([2.5, 0, -2]) cylinder(h=4, r=0.5); }"
    ),
}


def _graphs(mesh, axis):
    surface, solid = slab_graphs(mesh, axis)
    name = "xyz"[axis]
    return (
        build_graph(surface, axis=name, domain="surface", method="mesh"),
        build_graph(solid, axis=name, domain="solid", method="mesh"),
    )


@settings(max_examples=150, deadline=None)
@given(models("integer"), AXIS)
def test_both_graphs_equal_the_exact_sweeps_on_boxes(boxes, axis):
    _equal_to_the_exact_sweeps(boxes, axis)


@settings(max_examples=60, deadline=None)
@given(models("millesimal"), AXIS)
def test_both_graphs_equal_the_exact_sweeps_in_general_position(boxes, axis):
    _equal_to_the_exact_sweeps(boxes, axis)


@settings(max_examples=60, deadline=None)
@given(models("integer"), AXIS, st.integers(1, 12))
def test_both_graphs_equal_the_exact_sweeps_cut_a_few_parts_at_a_time(boxes, axis, size):
    from unittest import mock

    from reeb_scad.mesh import slabs

    with (
        mock.patch.object(slabs, "PARTS_PER_CHUNK", size),
        mock.patch.object(slabs, "SMALLEST_GROUP", 1),  # every group of shells apart
    ):
        _equal_to_the_exact_sweeps(boxes, axis)


def _equal_to_the_exact_sweeps(boxes, axis):
    surface, solid = _graphs(mesh_boxes(boxes).mesh, axis)
    assert same_graph(solid, reeb_scad.reeb_graph(boxes, axis, method="sweep"))
    assert same_graph(surface, reeb_scad.reeb_graph(boxes, axis, "surface", method="sweep"))


@pytest.mark.parametrize("name", CURVED)
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_surface_graph_equals_ascending_paths(name, axis):
    mesh = mesh_tree(parse_tree(CURVED[name]).tree).mesh
    surface, _ = _graphs(mesh, axis)
    paths = mesh_reeb_graph(mesh, axis)
    assert same_graph(surface, paths), (signature(surface), signature(paths))


@pytest.mark.parametrize("name", CURVED)
@pytest.mark.parametrize("axis", [0, 2])
def test_solid_graph_equals_cereeberus_on_tetrahedra(name, axis):
    mesh = mesh_tree(parse_tree(CURVED[name]).tree).mesh
    _, solid = _graphs(mesh, axis)
    theirs = cereeberus_solid_graph(mesh, axis)
    assert same_graph(solid, theirs), (signature(solid), signature(theirs))


@settings(max_examples=40, deadline=None)
@given(models("integer", max_boxes=6), AXIS)
def test_solid_graph_equals_cereeberus_on_tetrahedra_of_boxes(boxes, axis):
    # Tetrahedra that share an edge or a corner are joined there: the peer cannot
    # follow connection through area, so contacts of no area are left out.
    assume(no_thin_contacts(boxes))
    mesh = mesh_boxes(boxes).mesh
    _, solid = _graphs(mesh, axis)
    assert same_graph(solid, cereeberus_solid_graph(mesh, axis))


def _exactly(graph):
    return sorted(graph.nodes(data=True)), sorted(graph.edges())


@pytest.mark.parametrize(
    "name", ["tubes in a tube", "hollow ball", "tilted cup", "pretzel", "plate of parts"]
)
@pytest.mark.parametrize("size", [1, 7, 100])
def test_a_cut_made_a_run_of_slabs_at_a_time_is_the_same_cut(monkeypatch, name, size):
    """Pieces and loops are found a few parts at a time, so that memory stays bounded,
    and groups of shells apart are cut apart; runs as short as one slab and every
    group on its own give the same graphs, node for node, and a hole on the same
    lowest plane (cut apart, the plane is nearer and the hole's span longer)."""
    from reeb_scad.mesh import slabs

    def cut(parts, smallest=10**9):
        monkeypatch.setattr(slabs, "PARTS_PER_CHUNK", parts)
        monkeypatch.setattr(slabs, "SMALLEST_GROUP", smallest)
        mesh = mesh_tree(parse_tree(CURVED[name]).tree).mesh
        return [_exactly(g) for g in _graphs(mesh, 2)], slabs.find_hole(mesh, 2)

    whole = cut(10**9)
    assert cut(size) == whole
    graphs, hole = cut(size, smallest=1)
    assert graphs == whole[0]
    assert (hole is None) == (whole[1] is None)
    assert hole is None or (hole[0] == whole[1][0] and hole[1] >= whole[1][1])
    assert len(slabs.chunks(*_triangle_slabs(name), size)) > 1


def test_a_cut_labels_no_more_than_a_run_of_parts_at_once(monkeypatch):
    """The bound that keeps a cut's memory: every labelling is of one run's parts."""
    from reeb_scad.mesh import slabs

    sizes = []

    def counting(n, pairs):
        sizes.append(len(pairs))
        return label_components(n, pairs)

    monkeypatch.setattr(slabs, "PARTS_PER_CHUNK", 50)
    monkeypatch.setattr(slabs, "label_components", counting)
    low, high, count = _triangle_slabs("tilted cup")
    widest = np.bincount(ranges(low, high - low), minlength=count).max()
    slabs.slab_graphs(mesh_tree(parse_tree(CURVED["tilted cup"]).tree).mesh, 2)
    assert len(sizes) > 4 and max(sizes[:-1]) <= 3 * (50 + widest) < sum(sizes[:-1]) / 2


def _triangle_slabs(name):
    from reeb_scad.mesh.slabs import _Cut

    made = _Cut(mesh_tree(parse_tree(CURVED[name]).tree).mesh, 2)
    return made.tri_low, made.tri_high + 1, len(made.planes) + 1


def test_regions_nest_by_parity():
    # Two tubes, one in the other: four loops on each plane, two regions.
    mesh = mesh_tree(parse_tree(CURVED["tubes in a tube"]).tree).mesh
    surface, solid = _graphs(mesh, 2)
    assert (surface.number_of_edges(), solid.number_of_edges()) == (4, 2)
    # A hollow ball: the cavity is a hole of the outer region, not a second solid.
    surface, solid = _graphs(mesh_tree(parse_tree(CURVED["hollow ball"]).tree).mesh, 2)
    assert (surface.number_of_edges(), solid.number_of_edges()) == (2, 1)
    assert [d["kind"] for _, d in solid.nodes(data=True)] == ["min", "max"]


def test_the_points_of_nodes_are_on_the_mesh():
    mesh = mesh_tree(parse_tree(CURVED["cup"]).tree).mesh
    surface, solid = slab_graphs(mesh, 2)
    for raw in (surface, solid):
        assert np.isfinite(raw.points).all()
        assert np.allclose(np.asarray(raw.points)[:, 2], raw.heights)


@settings(max_examples=200, deadline=None)
@given(
    st.lists(
        st.tuples(st.integers(0, 4), st.integers(0, 4), st.integers(3, 9), st.integers(1, 4)),
        min_size=1,
        max_size=25,
        unique_by=lambda t: (t[0], t[1], t[3]),
    )
)
def test_loops_around_a_point_are_found_as_by_every_segment(rows):
    """Regular polygons on a grid, nested about their centres or apart, against a ray
    cast through every segment of every loop."""
    from reeb_scad.mesh.slabs import loops_around

    loops = []
    for cx, cy, sides, size in rows:
        angles = 2 * np.pi * (np.arange(sides) + 0.3) / sides
        loops.append(
            np.column_stack([10 * cx + size * np.cos(angles), 10 * cy + size * np.sin(angles)])
        )
    ends = np.concatenate([np.stack([loop, np.roll(loop, -1, axis=0)], axis=1) for loop in loops])
    owner = np.repeat(np.arange(len(loops)), [len(loop) for loop in loops])
    points = np.array([loop[0] for loop in loops])
    found = set(zip(*(x.tolist() for x in loops_around(points, ends, owner))))

    def inside(p, loop):
        q1, q2 = loop, np.roll(loop, -1, axis=0)
        straddle = (q1[:, 1] > p[1]) != (q2[:, 1] > p[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            u = q1[:, 0] + (p[1] - q1[:, 1]) * (q2[:, 0] - q1[:, 0]) / (q2[:, 1] - q1[:, 1])
        return bool((straddle & (p[0] < u)).sum() % 2)

    expected = {
        (a, b)
        for a in range(len(loops))
        for b in range(len(loops))
        if a != b and inside(points[a], loops[b])
    }
    assert found == expected
