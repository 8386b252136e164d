"""DXF drawings against OpenSCAD 2021.01: our mesh of each program is OpenSCAD's.

Each drawing is written here with ezdxf, then imported by a program (``import``
under an extrusion, or an extrusion's own ``file=``); both meshes are compared
as the curved cross-checks compare them: the same vertices, volume, bounds,
parts and genera, and the same graphs.
"""

import ezdxf
import pytest
from test_openscad_curved import PLANAR, check_against_openscad


def _square(space, x0, y0, size, layer="0", jitter=0.0):
    corners = [(x0, y0), (x0 + size, y0 + jitter), (x0 + size, y0 + size), (x0, y0 + size)]
    for a, b in zip(corners, corners[1:] + corners[:1]):
        space.add_line(a, (b[0] + jitter, b[1]), dxfattribs={"layer": layer})


def _drawing(path, build) -> None:
    document = ezdxf.new()
    build(document, document.modelspace())
    document.saveas(path)


def _layers(doc, space):
    _square(space, 0, 0, 10, "plate")
    space.add_circle((5, 5), 3, dxfattribs={"layer": "plate"})  # a hole, by the even-odd rule
    space.add_arc((20, 0), 4, 300, 60, dxfattribs={"layer": "arc"})  # across 0 degrees
    space.add_line((20 + 2, -3.4641016151377544), (20 + 2, 3.4641016151377544),
                   dxfattribs={"layer": "arc"})  # fmt: skip


def _polylines(doc, space):
    space.add_lwpolyline([(0, 0), (8, 0), (8, 3), (4, 6), (0, 3)], close=True)
    space.add_lwpolyline([(10, 0), (16, 0), (16, 6), (10, 6)])  # open: OpenSCAD closes it
    space.add_polyline2d([(20, 0), (26, 0), (23, 5)], close=True)


def _blocks(doc, space):
    block = doc.blocks.new("tooth")
    block.add_lwpolyline([(0, 0), (4, 0), (2, 3)], close=True)
    space.add_blockref("tooth", (0, 0))
    space.add_blockref("tooth", (10, 0), dxfattribs={"rotation": 30, "xscale": 2, "yscale": 2})


def _profile(doc, space):  # a profile drawn to the axis, its side on the axis left out
    points = [(0, 10), (4, 8), (3, 5), (5, 2), (5, 0), (0, 0)]
    for a, b in zip(points, points[1:]):
        space.add_line(a, b)


def _near_ends(doc, space):  # ends drawn 0.0004 apart meet on OpenSCAD's grid of 2^-10
    _square(space, 0, 0, 5, jitter=0.0004)
    space.add_arc((12, 0), 2, 0, 180)


DRAWINGS = {
    "layers": (
        _layers,
        "linear_extrude(2) import(\"d.dxf\", layer=\"plate\");"
        "translate([0, 0, 3]) linear_extrude(1) import(\"d.dxf\", layer=\"arc\", $fn=7);",
    ),
    "all layers, origin and scale": (
        _layers,
        "linear_extrude(1) import(\"d.dxf\", origin=[2, 1], scale=0.5, $fa=5, $fs=0.5);",
    ),
    # Not twisted: OpenSCAD twists the drawing's own paths, unsanitised, so its side
    # quads may split along the other diagonal (a known difference, in dxf.py).
    "polylines": (_polylines, "linear_extrude(height=2, scale=[1.5, 0.5]) import(\"d.dxf\");"),
    "blocks": (_blocks, "linear_extrude(1) import(\"d.dxf\");"),
    "revolved profile": (_profile, "rotate_extrude($fn=12) import(\"d.dxf\");"),
    # Apart: in a union, CGAL drops the centre of the revolved flat bottom.
    "linear extrusion's own file": (
        _profile,
        "linear_extrude(file=\"d.dxf\", height=3, scale=2, origin=[1, 1]);",
    ),
    "rotate extrusion's own file": (_profile, "rotate_extrude(file=\"d.dxf\", $fn=9);"),
    "near ends": (_near_ends, "linear_extrude(1) import(\"d.dxf\", $fn=10);"),
}


@pytest.mark.parametrize("name", DRAWINGS)
def test_a_dxf_drawing_is_meshed_as_openscad_meshes_it(name, tmp_path, monkeypatch):
    build, source = DRAWINGS[name]
    _drawing(tmp_path / "d.dxf", build)
    monkeypatch.chdir(tmp_path)  # the program has no file: the drawing is found from here
    check_against_openscad(source, PLANAR, tmp_path)
