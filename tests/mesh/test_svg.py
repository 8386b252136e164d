"""The SVG reader's parts, each as OpenSCAD 2021.01's libsvg does it, and its errors."""

import math

import pytest

from reeb_scad.api import parse_tree
from reeb_scad.errors import BadValueError
from reeb_scad.mesh.meshing import mesh_tree
from reeb_scad.mesh.svg import (
    _alignment,
    _length_mm,
    _matrices,
    _split_dots,
    _viewbox,
    parse_double,
    read_svg,
    stroke,
    svg_loops,
)
from reeb_scad.scad.builtin_functions import atan2_degrees, tan_degrees


@pytest.mark.parametrize(
    "text, value",
    [("12", 12.0), ("-1.5e2", -150.0), ("1.", 1.0), (".25", 0.25), ("+3", 3.0),
     ("10px", 0), ("5%", 0), ("", 0), (" 1", 0), ("1e", 0), ("inf", math.inf)],
)  # fmt: skip
def test_a_number_is_the_whole_text_or_zero(text, value):
    assert parse_double(text) == value


def test_numbers_with_two_dots_split_as_openscad_splits_them():
    assert _split_dots("1.2.3") == ["1.2", ".3"]
    assert _split_dots("1.2.3.") == ["1.2", ".3"]  # the trailing dot is lost
    assert _split_dots("-0.5") == ["-0.5"]


def test_degree_tangents_are_exact_where_openscads_are():
    assert tan_degrees(30.0) == 0.57735026918962573106
    assert tan_degrees(60.0) == 1.73205080756887719318
    assert tan_degrees(45.0) == 1.0 and tan_degrees(-45.0) == -1.0
    assert tan_degrees(90.0) == math.inf and tan_degrees(270.0) == -math.inf
    assert tan_degrees(20.0) == math.tan(math.radians(20.0))
    assert atan2_degrees(1.0, 1.0) == 45.0 and atan2_degrees(-1.0, 0.0) == -90.0


def test_page_lengths_in_mm():
    assert _length_mm("20mm", 0, False, 72) == 20
    assert _length_mm("96px", 0, False, 72) == pytest.approx(25.4)
    assert _length_mm("72", 0, False, 72) == pytest.approx(25.4)  # no unit: the dpi
    assert _length_mm(" 2 cm ", 0, False, 72) == 20
    assert _length_mm("", 144, True, 72) == pytest.approx(50.8)  # no length: the viewBox's
    assert _length_mm("50%", 10, True, 72) == 10 and _length_mm("10 furlongs", 0, False, 72) == 0


def test_viewbox_and_alignment():
    assert _viewbox("0 0 10 20") == (0, 0, 10, 20) and _viewbox("-1,-2, 3 ,4") == (-1, -2, 3, 4)
    assert _viewbox("0 0 100") is None  # three numbers, not four read out of them
    assert _viewbox("0 0 -1 1") is None and _viewbox("") is None
    assert _alignment("") == ("mid", "mid", True)
    assert _alignment("xMaxYMin slice") == ("max", "min", False)
    assert _alignment("defer none") == ("none", "none", True)
    assert _alignment("bogus") == ("mid", "mid", True)


def test_transform_lists_apply_right_to_left_and_bad_ones_are_dropped():
    said = []
    matrices = _matrices("translate(10) scale(2, 3) matrix(1 2)", said.append)
    assert matrices == [((1.0, 0.0, 10.0), (0.0, 1.0, 0.0)), ((2.0, 0.0, 0.0), (0.0, 3.0, 0.0))]
    assert len(said) == 1 and "wrong number of arguments" in said[0]
    rotation = _matrices("rotate(90 1 1)", said.append)
    assert len(rotation) == 3 and rotation[0] == ((1.0, 0.0, 1.0), (0.0, 1.0, 1.0))


def test_a_stroke_with_round_caps_is_rounded():
    (outline,) = stroke([(0.0, 0.0), (10.0, 0.0)], 2.0, "round")
    assert outline[:, 0].min() == pytest.approx(-1.0, abs=1e-4)
    assert outline[:, 0].max() == pytest.approx(11.0, abs=1e-4)
    assert len(outline) > 8


def _shapes(tmp_path, body, attrs='width="10mm" height="10mm" viewBox="0 0 10 10"'):
    path = tmp_path / "d.svg"
    path.write_text(f'<svg xmlns="http://www.w3.org/2000/svg" {attrs}>{body}</svg>')
    said = []
    shapes = read_svg(path, None, lambda message, pos: said.append(message))
    return shapes, said


def test_defs_prefixed_names_and_unknown_elements_draw_nothing(tmp_path):
    shapes, _ = _shapes(
        tmp_path,
        '<defs><rect width="5" height="5"/></defs><svg:rect width="5" height="5"/>'
        '<use href="#a"/><image width="5" height="5"/><rect x="1" width="2" height="2"/>',
    )
    drawn = [s for s in shapes if s.paths]
    assert [s.name for s in drawn] == ["rect"] and drawn[0].paths[0][0] == (1.0, 0.0)


def test_group_transforms_wrap_the_shapes_own(tmp_path):
    shapes, _ = _shapes(
        tmp_path,
        '<g transform="translate(5 0)"><rect width="1" height="1" transform="scale(2)"/></g>',
    )
    (rect,) = [s for s in shapes if s.name == "rect"]
    assert rect.paths[0][2] == (7.0, 2.0)  # scaled first, then moved


def test_the_page_flips_y_and_puts_its_bottom_at_zero(tmp_path):
    shapes, _ = _shapes(tmp_path, '<rect x="1" y="1" width="2" height="3"/>')
    (outline,) = [o for loops in svg_loops(shapes, 72, False) for o in loops]
    assert outline.min(axis=0).tolist() == [1, 6] and outline.max(axis=0).tolist() == [3, 9]
    (centred,) = [o for loops in svg_loops(shapes, 72, True) for o in loops]
    assert centred.min(axis=0).tolist() == [-1, -1.5]


def test_an_unreadable_drawing_is_a_positioned_error(tmp_path, monkeypatch):
    (tmp_path / "bad.svg").write_text("<svg><rect></svg>")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(BadValueError, match=r"1:19: error: import\(\): cannot read the SVG file"):
        mesh_tree(parse_tree('linear_extrude(1) import("bad.svg");').tree)


def test_a_missing_drawing_warns_as_openscad_does(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "d.svg").write_text(
        '<svg xmlns="http://www.w3.org/2000/svg" width="4mm" height="4mm">'
        '<rect width="4" height="4"/></svg>'
    )
    source = 'linear_extrude(1) import("d.svg"); linear_extrude(1) import("gone.svg");'
    meshed = mesh_tree(parse_tree(source).tree)
    assert meshed.mesh.volume() == 16  # no viewBox: a user unit is a mm, as in OpenSCAD
    assert [str(w.message) for w in meshed.warnings] == ["Can't open SVG file 'gone.svg'."]
