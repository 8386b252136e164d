"""A CSG tree of cubes to boxes: exact transforms, OpenSCAD's rules for booleans, sources.

The expected boxes of resize, hull and the empty-child rules were read off
OpenSCAD 2021.01's .off export of the same programs.
"""

import re
from fractions import Fraction

import numpy as np
import pytest

import reeb_scad
from reeb_scad.api import parse_tree
from reeb_scad.csg.boxes import Affine, affine_of, tree_boxes
from reeb_scad.errors import BadValueError, UnsupportedError


def _bounds(source: str) -> list:
    boxes = reeb_scad.parse(source).boxes
    return [boxes[:, 0].min(axis=0).tolist(), boxes[:, 1].max(axis=0).tolist()]


def _volume(source: str) -> float:
    from reeb_scad.mesh.meshing import mesh_boxes

    return mesh_boxes(reeb_scad.parse(source).boxes).volume


@pytest.mark.parametrize(
    "turn, bounds",
    [
        ("rotate([90, 0, 0])", [[0, -3, 0], [1, 0, 2]]),
        ("rotate([0, 90, 0])", [[0, 0, -1], [3, 2, 0]]),
        ("rotate(90)", [[-2, 0, 0], [0, 1, 3]]),
        ("rotate(a = 180)", [[-1, -2, 0], [0, 0, 3]]),
        ("rotate(90, [1, 0, 0])", [[0, -3, 0], [1, 0, 2]]),
        ("rotate(-90, v = [0, 0, 2])", [[0, -1, 0], [2, 0, 3]]),
        ("rotate([90, 90, 0])", [[0, -3, -1], [2, 0, 0]]),
        ("mirror([1, 0, 0])", [[-1, 0, 0], [0, 2, 3]]),
        ("mirror([1, 1, 0])", [[-2, -1, 0], [0, 0, 3]]),
        ("scale([2, -1, 0.5])", [[0, -2, 0], [2, 0, 1.5]]),
        ("scale(-1)", [[-1, -2, -3], [0, 0, 0]]),
        ("multmatrix([[0, 0, 2, 1], [1, 0, 0, 0], [0, -1, 0, 3]])", [[1, 0, 1], [7, 1, 3]]),
    ],
)
def test_transforms_that_keep_boxes_boxes(turn, bounds):
    assert _bounds(f"{turn} cube([1, 2, 3]);") == bounds


def test_transforms_compose_exactly():
    source = "translate([0.1, 0, 0]) rotate(90) scale([0.2, 1, 1]) cube([1, 0.1, 1]);"
    tree = parse_tree(source).tree
    (corners,) = tree_boxes(tree, exact=True).corners
    assert corners[:2] == (Fraction(0), Fraction(0)) or corners[:2] == (0, 0)
    assert corners[3:5] == (Fraction(1, 10), Fraction(1, 5))


def test_affine_then_is_composition():
    turn = affine_of(((0, -1, 0, 0), (1, 0, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)))
    move = Affine((0, 1, 2), (1, 1, 1), (5, 0, 0))
    assert turn.then(move).box((0, 0, 0, 1, 2, 3)) == turn.box(move.box((0, 0, 0, 1, 2, 3)))
    assert turn.then(move).box((0, 0, 0, 1, 2, 3)) == (-2, 5, 0, 0, 6, 3)


@pytest.mark.parametrize(
    "source, bounds",
    [
        ("resize([10, 0, 0]) cube([2, 4, 8]);", [[0, 0, 0], [10, 4, 8]]),
        ("resize([10, 0, 0], auto = true) cube([2, 4, 8]);", [[0, 0, 0], [10, 20, 40]]),
        (
            "resize([10, 0, 0], auto = [false, true, false]) cube([2, 4, 8]);",
            [[0, 0, 0], [10, 20, 8]],
        ),
        (
            "resize([0, 0, 3], auto = true) translate([1, 1, 1]) cube([2, 4, 8]);",
            [[0.375, 0.375, 0.375], [1.125, 1.875, 3.375]],
        ),
        (
            "resize([5, 5, 5]) difference() { cube(10); translate([5, 0, 0]) cube(10); }",
            [[0, 0, 0], [5, 5, 5]],
        ),
        ("hull() { cube(2); translate([0, 0, 1]) cube(2); }", [[0, 0, 0], [2, 2, 3]]),
        (
            "difference() { if (false) cube(1); cube(5); translate([1, 1, 1]) cube(2); }",
            [[0, 0, 0], [5, 5, 5]],
        ),
        (
            "intersection() { cube(5); if (false) cube(1); translate([1, 1, 1]) cube(5); }",
            [[1, 1, 1], [5, 5, 5]],
        ),
        ("difference() { cube(10); cube([10, 10, 5]); }", [[0, 0, 5], [10, 10, 10]]),
        ("scale([1, 0, 1]) cube(1); cube(2);", [[0, 0, 0], [2, 2, 2]]),
    ],
)
def test_as_openscad_exports_them(source, bounds):
    assert _bounds(source) == bounds


@pytest.mark.parametrize(
    "source",
    [
        "difference() { cube(0); cube(5); }",  # an empty first child is still the first
        "intersection() { cube(5); cube(0); }",
        "difference() { cube(5); cube(5); }",
        "intersection() { cube(1); translate([1, 0, 0]) cube(1); }",  # they only touch
    ],
)
def test_nothing_left(source):
    with pytest.raises(BadValueError, match="no geometry"):
        reeb_scad.parse(source)


def test_difference_volumes_are_exact():
    assert _volume("difference() { cube(10); translate([2, 2, -1]) cube([6, 6, 12]); }") == 640
    source = (
        "difference() { cube([0.3, 1, 1]); translate([0.1, 0, 0]) cube([0.1, 1, 1]); }"
        "translate([0.1 + 0.2, 0, 0]) cube(1);"
    )
    model = reeb_scad.parse(source)
    assert sorted(model.boxes[:, :, 0].ravel().tolist()) == [0, 0.1, 0.2, 0.3, 0.3, 1.3]
    graph = reeb_scad.reeb_graph(model, axis="x")
    assert graph.number_of_nodes() == 4  # two solids: the cut-off piece touches the cube


def test_pieces_keep_the_position_of_their_cube():
    source = "difference() {\n  cube([3, 3, 1]);\n  translate([1, 1, 0]) cube(1);\n}\n"
    model = reeb_scad.parse(source, "m.scad")
    assert len(model.boxes) == 4
    assert {(p.line, p.column) for p in model.sources} == {(2, 3)}
    hull = reeb_scad.parse("hull() {\n cube(1); translate([0, 0, 1]) cube(1); }", "m.scad")
    assert [(p.line, p.column) for p in hull.sources] == [(1, 1)]


def test_booleans_warn_about_what_is_flattened():
    model = reeb_scad.parse("scale([1, 0, 1]) cube(1);\ncube(2);", "m.scad")
    assert [str(w) for w in model.warnings] == [
        "m.scad:1:1: warning: scale() flattens what it holds to no volume; it adds no geometry"
    ]


@pytest.mark.parametrize(
    ("source", "message"),
    [
        (
            "cube();\n  hull() { cube(1); translate([1, 1, 1]) cube(1); }",
            r"m.scad:2:3: error: hull\(\) of these boxes",
        ),
        ("rotate(90, [1, 1, 0]) cube();", r"m.scad:1:1: error: rotate\(\) is not made of"),
        ("difference() { sphere(); cube(); }", r"m.scad:1:16: error: sphere\(\) is not a box"),
    ],
)
def test_what_is_not_a_box_is_meshed_and_a_positioned_error_for_the_sweep(source, message):
    model = reeb_scad.parse(source, "m.scad")
    assert len(model) == 0 and re.match(message, str(model.curved))
    with pytest.raises(UnsupportedError, match=message + r".*--method sweep reads boxes only"):
        reeb_scad.reeb_graph(model, method="sweep")
    graph = reeb_scad.reeb_graph(model)
    assert graph.graph["method"] == "mesh" and graph.graph["route"].startswith("mesh: ")


def test_unions_of_cubes_come_out_in_order_unchanged():
    source = "cube(1); translate([5, 0, 0]) { cube(2); translate([0, 0, 3]) cube(1); }"
    boxes = reeb_scad.parse(source).boxes
    assert boxes.tolist() == [
        [[0, 0, 0], [1, 1, 1]],
        [[5, 0, 0], [7, 2, 2]],
        [[5, 0, 3], [6, 1, 4]],
    ]
    assert np.asarray(boxes).dtype == np.float64
