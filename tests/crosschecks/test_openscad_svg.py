"""SVG drawings against OpenSCAD 2021.01: our mesh of each imported drawing is OpenSCAD's.

Each drawing is written here, imported under ``linear_extrude`` and compared as
the curved cross-checks compare meshes: the same vertices (within OpenSCAD's
6 digits and its 2^-16 fixed point), volume, bounds, parts and genera, and the
same graphs.  The drawings cover every element and path command OpenSCAD
reads, strokes with each cap and join, nested transforms, and the page:
units, ``viewBox``, ``preserveAspectRatio``, ``center`` and ``dpi``.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from openscad import export
from test_openscad_curved import PLANAR, check_against_openscad

from reeb_scad.api import parse_tree
from reeb_scad.errors import BadValueError, InputFileError
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_tree


def _page(body: str, attrs: str = 'width="40mm" height="30mm" viewBox="0 0 40 30"') -> str:
    return f'<svg xmlns="http://www.w3.org/2000/svg" {attrs}>{body}</svg>'


DRAWINGS = {
    "rect, circle, ellipse, polygon": _page(
        '<rect x="1" y="1" width="8" height="6"/><circle cx="15" cy="5" r="3"/>'
        '<ellipse cx="28" cy="6" rx="6" ry="3"/>'
        '<polygon points="2,12 10,12 10,20 6,16 2,20"/>'
    ),
    "rounded rects": _page(
        '<rect x="1" y="1" width="10" height="6" rx="2"/>'
        '<rect x="14" y="1" width="10" height="6" ry="1.5"/>'
        '<rect x="27" y="1" width="6" height="9" rx="5" ry="1"/>'
    ),
    "absolute path commands": _page(
        '<path d="M 2 2 L 12 2 H 14 V 10 C 14 14 10 16 6 14 S 2 8 2 6 Z"/>'
        '<path d="M 20 2 Q 30 0 32 8 T 24 14 L 20 10 z"/>'
    ),
    "relative path commands": _page(
        '<path d="m 2 2 l 10 0 h 2 v 8 c 0 4 -4 6 -8 4 s -4 -6 -4 -8 z"/>'
        '<path d="m20,2q10-2 12,6t-8 6l-4-4z"/>'
    ),
    "arcs": _page(
        '<path d="M 5 5 A 4 3 0 0 1 13 5 L 13 12 A 4 4 30 1 0 5 12 Z"/>'
        '<path d="M 20 10 a 5 5 0 1 1 10 0 a 5 5 0 1 1 -10 0 z"/>'
        '<path d="M 20 25 A 1 1 0 0 1 35 25 Z"/>'  # too small a radius: scaled up
    ),
    "subpaths and holes": _page(
        '<path d="M 2 2 H 20 V 20 H 2 Z M 6 6 V 16 H 16 V 6 Z M 8 8 H 14 V 14 H 8 Z"/>'
    ),
    "numbers written tightly": _page('<path d="M2,2L10-0.5.5.5 1e1 1.5e1 2.5,20z"/>'),
    "open path stroked": _page(
        '<path d="M 2 2 L 20 2 L 20 12 L 8 20" stroke-width="1.5"/>'
        '<path d="M 24 4 L 36 4 L 30 14" style="stroke-width:2;stroke-linecap:round;'
        'stroke-linejoin:round"/>'
    ),
    "caps and joins": _page(
        '<polyline points="2,2 12,4 4,8" stroke-width="2" stroke-linecap="butt"/>'
        '<polyline points="16,2 26,4 18,8" stroke-width="2" stroke-linejoin="bevel"/>'
        '<polyline points="2,14 12,16 4,20" stroke-width="2" stroke-linecap="round"'
        ' stroke-linejoin="round"/>'
        '<line x1="20" y1="14" x2="36" y2="22" stroke-width="3" stroke-linecap="square"/>'
        '<line x1="20" y1="26" x2="36" y2="26"/>'
    ),
    "open subpath before a closed one": _page(
        '<path d="M 2 2 L 12 2 L 12 8 M 16 2 L 30 2 L 30 12 Z" stroke-width="1"/>'
    ),
    "transforms": _page(
        '<g transform="translate(20, 2) rotate(30)"><rect width="6" height="4"/>'
        '<g transform="scale(0.5 1.5)"><circle cx="4" cy="6" r="3"/></g></g>'
        '<rect x="2" y="12" width="6" height="4" transform="rotate(45 5 14)"/>'
        '<rect x="12" y="14" width="6" height="4" transform="skewX(30)"/>'
        '<rect x="24" y="18" width="6" height="4" transform="skewY(-20) translate(2)"/>'
        '<polygon points="0,0 4,0 2,3" transform="matrix(1 0.5 -0.5 1 30 22)"/>'
    ),
    "defs and unknown elements": _page(
        '<defs><rect id="r" width="30" height="30"/></defs><use href="#r"/>'
        '<rect x="2" y="2" width="5" height="5"/><text x="10" y="10">a</text>'
        '<image x="10" y="10" width="5" height="5"/>'
    ),
    "page in px, no viewBox": _page(
        '<rect x="10" y="10" width="60" height="40"/><circle cx="100" cy="50" r="20"/>',
        'width="150px" height="100px"',
    ),
    "no size, viewBox at the dpi": _page(
        '<rect x="10" y="10" width="60" height="40"/>', 'viewBox="0 0 150 100"'
    ),
    "offset viewBox, inches": _page(
        '<rect x="-4" y="-4" width="6" height="8"/><circle r="3" cx="4" cy="0"/>',
        'width="1in" height="0.5in" viewBox="-5 -5 10 10"',
    ),
    "aspect meet, xMaxYMin": _page(
        '<rect x="0" y="0" width="10" height="10"/><circle cx="5" cy="5" r="2"/>',
        'width="40mm" height="20mm" viewBox="0 0 10 10" preserveAspectRatio="xMaxYMin meet"',
    ),
    "aspect slice, xMinYMax": _page(
        '<rect x="0" y="0" width="10" height="5"/>',
        'width="40mm" height="40mm" viewBox="0 0 10 5" preserveAspectRatio="xMinYMax slice"',
    ),
    "aspect none": _page(
        '<rect x="1" y="1" width="8" height="3"/>',
        'width="30mm" height="10mm" viewBox="0 0 10 5" preserveAspectRatio="none"',
    ),
    "cm and pt": _page(
        '<rect x="1" y="1" width="8" height="3"/>', 'width="3cm" height="72pt" viewBox="0 0 10 5"'
    ),
}

IMPORTS = {
    "plain": 'linear_extrude(1) import("d.svg");',
    "center": 'linear_extrude(2) import("d.svg", center=true);',
    "dpi": 'linear_extrude(1) import(file="d.svg", dpi=96);',
}


def _cases():
    for name in DRAWINGS:
        yield name, "plain"
    for name in ("rect, circle, ellipse, polygon", "offset viewBox, inches", "transforms"):
        yield name, "center"
    for name in ("page in px, no viewBox", "no size, viewBox at the dpi"):
        yield name, "dpi"


@pytest.mark.parametrize("name, program", list(_cases()))
def test_an_svg_drawing_is_meshed_as_openscad_meshes_it(name, program, tmp_path, monkeypatch):
    (tmp_path / "d.svg").write_text(DRAWINGS[name])
    monkeypatch.chdir(tmp_path)  # the program has no file: the drawing is found from here
    check_against_openscad(IMPORTS[program], PLANAR, tmp_path)


_TRANSFORM = st.sampled_from(
    [
        "",
        "translate({a} {b})",
        "rotate({t})",
        "rotate({t}, {a}, {b})",
        "scale({s})",
        "scale({s} 0.5)",
        "skewX({t})",
        "skewY(15) translate({a})",
        "matrix(0.8 0.2 -0.3 1.1 {a} {b})",
    ]
)
_CAPS = st.sampled_from(["", ' stroke-linecap="butt"', ' stroke-linecap="round"'])
_JOINS = st.sampled_from(["", ' stroke-linejoin="bevel"', ' stroke-linejoin="round"'])


@st.composite
def _element(draw) -> str:
    n = st.integers(0, 30)
    x, y, w, h = draw(n), draw(n), draw(st.integers(1, 12)), draw(st.integers(1, 12))
    kind = draw(st.sampled_from(["rect", "rounded", "circle", "ellipse", "polygon", "path",
                                 "open path", "polyline", "line"]))  # fmt: skip
    stroke = f' stroke-width="{draw(st.sampled_from(["0.5", "1", "2.5"]))}"'
    stroke += draw(_CAPS) + draw(_JOINS)
    if kind == "rect":
        return f'<rect x="{x}" y="{y}" width="{w}" height="{h}"/>'
    if kind == "rounded":
        return f'<rect x="{x}" y="{y}" width="{w}" height="{h}" rx="{draw(st.integers(1, 4))}"/>'
    if kind == "circle":
        return f'<circle cx="{x}" cy="{y}" r="{w / 2}"/>'
    if kind == "ellipse":
        return f'<ellipse cx="{x}" cy="{y}" rx="{w}" ry="{h / 2}"/>'
    points = [(x, y)] + [(draw(n), draw(n)) for _ in range(draw(st.integers(2, 4)))]
    text = " ".join(f"{px},{py}" for px, py in points)
    if kind == "polygon":
        return f'<polygon points="{text}"/>'
    if kind in ("polyline", "line"):
        if kind == "line":
            return f'<line x1="{x}" y1="{y}" x2="{points[1][0]}" y2="{points[1][1]}"{stroke}/>'
        return f'<polyline points="{text}"{stroke}/>'
    steps = []
    for px, py in points[1:]:
        command = draw(st.sampled_from(["L", "l", "Q", "C", "A", "H", "V"]))
        if command == "L":
            steps.append(f"L {px} {py}")
        elif command == "l":
            steps.append(f"l {px - x} {py - y}")
        elif command == "Q":
            steps.append(f"Q {px + 3} {py - 2} {px} {py}")
        elif command == "C":
            steps.append(f"C {x} {py} {px} {y} {px} {py}")
        elif command == "A":
            turn, large, sweep = draw(st.integers(0, 90)), draw(n) % 2, draw(n) % 2
            steps.append(f"A {w} {h} {turn} {large} {sweep} {px} {py}")
        else:
            steps.append(f"{command} {px if command == 'H' else py}")
        x, y = px, py
    close = "" if kind == "open path" else " Z"
    return f'<path d="M {points[0][0]} {points[0][1]} {" ".join(steps)}{close}"{stroke}/>'


@st.composite
def drawings(draw) -> str:
    body = ""
    for _ in range(draw(st.integers(1, 3))):
        transform = draw(_TRANSFORM).format(
            a=draw(st.integers(-5, 5)), b=draw(st.integers(-5, 5)),
            t=draw(st.sampled_from([0, 15, 30, 45, 60, 90, 120])),
            s=draw(st.sampled_from([0.5, 1, 1.5])),
        )  # fmt: skip
        elements = "".join(draw(_element()) for _ in range(draw(st.integers(1, 2))))
        body += f'<g transform="{transform}">{elements}</g>'
    return _page(body)


@settings(
    max_examples=25,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(drawings(), st.sampled_from(list(IMPORTS)))
def test_random_svg_drawings_are_openscads(tmp_path, monkeypatch, drawing, program):
    (tmp_path / "d.svg").write_text(drawing)
    monkeypatch.chdir(tmp_path)
    done, out = export(IMPORTS[program], tmp_path, ".off")
    if "top level object is empty" in done.stderr:  # nothing with an area: ours is empty too
        with pytest.raises(BadValueError, match="empty"):
            mesh_tree(parse_tree(IMPORTS[program]).tree)
        return
    # An outline that touches itself at a point (a bow tie) makes OpenSCAD's mesh pinched
    # along an edge: not a closed 2-manifold, or one the mesh route reads as one part, not
    # the two that the rule of connection through area makes. Such drawings are left out.
    try:
        vertices = load_mesh(out).vertices
    except InputFileError:
        assume(False)
    assume(len(np.unique(vertices, axis=0)) == len(vertices))
    check_against_openscad(IMPORTS[program], PLANAR, tmp_path)
