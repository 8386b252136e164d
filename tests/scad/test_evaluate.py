"""Evaluation to boxes: OpenSCAD 2021.01's semantics, exact arithmetic, and errors.

The fallback table was measured with the OpenSCAD 2021.01 binary; the same
cases are cross-checked against that binary in crosschecks/test_openscad_evaluation.
"""

from fractions import Fraction

import numpy as np
import pytest
from fallbacks import FALLBACKS
from hypothesis import given, settings
from strategies import exact_boxes, to_array, to_scad

import reeb_scad
from reeb_scad import ReebScadError


def boxes(text):
    return reeb_scad.parse(text, "m.scad").boxes.tolist()


def warnings(text):
    return [str(w) for w in reeb_scad.parse(text, "m.scad").warnings]


UNIT = [[0, 0, 0], [1, 1, 1]]


@pytest.mark.parametrize("source", sorted(FALLBACKS))
def test_openscad_semantics(source):
    expected, warns = FALLBACKS[source]
    assert boxes(source) == expected
    assert bool(warnings(source)) == warns


def test_warnings_name_position_and_fallback():
    (warning,) = warnings('\n  cube([2, "a", 3]);')
    assert warning == (
        'm.scad:2:3: warning: cube(size=[2, "a", 3]): unable to convert size to a number or a '
        "vec3 of numbers; using size [2, 1, 1] (as OpenSCAD)"
    )
    (warning,) = warnings("translate(5) cube();")
    assert warning.startswith("m.scad:1:1: warning: translate(5): unable to convert")


def test_exact_arithmetic_touches():
    # 0.1 + 0.2 == 0.3 exactly, because the sum is taken before rounding.
    model = reeb_scad.parse("translate([0.1, 0, 0]) cube(0.2); translate([0.3, 0, 0]) cube(1);")
    assert model.boxes[0, 1, 0] == model.boxes[1, 0, 0] == 0.3
    graph = reeb_scad.reeb_graph(model, axis="x")
    assert graph.number_of_nodes() == 2  # one arc: the cubes share a face at x = 0.3


def test_exact_arithmetic_through_nested_translations():
    source = "translate([0.1, 0, 0]) translate([0.2, 0, 0]) translate([-0.3, 0, 0]) cube(0.7);"
    assert reeb_scad.parse(source).boxes[0, 0, 0] == 0.0
    centred = reeb_scad.parse("translate([0.15, 0, 0]) cube(0.1, center=true);").boxes
    assert centred[0, 0, 0] == 0.1 and centred[0, 1, 0] == 0.2


def test_rounding_happens_once():
    # Summing floats would give 0.30000000000000004 here.
    model = reeb_scad.parse("translate([0.1, 0, 0]) translate([0.2, 0, 0]) cube(1);")
    assert model.boxes[0, 0, 0] == 0.3


def test_sources_follow_boxes():
    model = reeb_scad.parse("cube();\n translate([2,0,0]) { cube(); cube(0); cube(3); }", "m.scad")
    assert [(p.line, p.column) for p in model.sources] == [(1, 1), (2, 23), (2, 40)]
    assert model.boxes.dtype == np.float64 and model.boxes.shape == (3, 2, 3)


@pytest.mark.parametrize(
    "source, message",
    [
        ("sphere(1);", "m.scad:1:1: error: sphere() is not a box; the exact sweep reads cubes"),
        (
            "cube();\n\n\nrotate([0,0,45]) cube();",
            "m.scad:4:1: error: rotate() is not made of quarter turns about the axes;",
        ),
        ("mirror([1,2,0]) cube();", "m.scad:1:1: error: mirror() mirrors in a plane that is not"),
        ("multmatrix([[1,1,0,0]]) cube();", "m.scad:1:1: error: multmatrix() does not map boxes"),
        ("hull() { cube(); translate([1,1,0]) cube(); }", "m.scad:1:1: error: hull() of these"),
        ("translate([1,0,0]) { cube(); sphere(); }", "m.scad:1:30: error: sphere() is not a box"),
        (
            "module m() sphere();\nfor (i = [0:1]) m();",
            "m.scad:1:12: error: sphere() is not a box",
        ),
        ("cube(1e400);", "m.scad:1:6: error: number 1e400 is out of range (larger than a double)"),
        (
            "translate([1e308, 0, 0]) translate([1e308, 0, 0]) cube();",
            "m.scad:1:51: error: cube coordinates overflow a double",
        ),
        ("", "m.scad: error: the model has no geometry"),
        ("// nothing\n;", "m.scad: error: the model has no geometry"),
        ("union();", "m.scad: error: the model has no geometry"),
        ("cube(0);", "m.scad:1:1: error: the model has no geometry: cube(size=[0, 0, 0]) has no"),
        ('assert(1 == 2, "too small") cube();', "m.scad:1:1: error: Assertion '(1 == 2)' failed"),
        ("function f(n) = 1 + f(n + 1);\ncube(f(0));", "m.scad:1:22: error: Recursion detected"),
        ("module m(n) { m(n + 1); }\nm(0);", "m.scad:1:15: error: Recursion detected calling"),
        (
            "cube(" + "-(" * 100_000 + "1" + ")" * 100_000 + ");",
            "m.scad: error: the program nests too deeply to evaluate",
        ),
    ],
)
def test_errors(source, message):
    """Bad programs, and (for the sweep, which reads boxes only) what is not a box."""
    with pytest.raises(ReebScadError) as caught:
        reeb_scad.reeb_graph(reeb_scad.parse(source, "m.scad"), method="sweep")
    assert str(caught.value).startswith(message)


def test_thousands_of_nested_blocks_evaluate():
    depth = 5000
    model = reeb_scad.parse("translate([1, 0, 0]) {" * depth + "cube();" + "}" * depth)
    assert model.boxes[0, 0, 0] == depth


def test_load_reads_files(tmp_path):
    path = tmp_path / "a.scad"
    path.write_text("cube(2);")
    assert reeb_scad.load(path).file == str(path)
    with pytest.raises(ReebScadError, match="cannot read the file"):
        reeb_scad.load(tmp_path / "missing.scad")


@settings(max_examples=200)
@given(exact=exact_boxes(step=Fraction(1, 1000), max_boxes=6))
def test_decimal_sources_evaluate_exactly(exact):
    """Every spelling in to_scad (corner, centre, split translations) rounds once, exactly."""
    assert np.array_equal(reeb_scad.parse(to_scad(exact)).boxes, to_array(exact))
