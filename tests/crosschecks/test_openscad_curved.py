"""Curved, rotated, extruded and hulled geometry against OpenSCAD 2021.01's ``.off`` export.

For each program, our mesh (:func:`reeb_scad.mesh.meshing.mesh_tree`) and the
mesh OpenSCAD exports have the same vertices (within the 6 digits OpenSCAD
prints) where OpenSCAD's tessellation alone makes them, the same volume, and,
on every axis, the same solid and surface Reeb graphs, critical heights
included.  Booleans of curved solids are compared by volume and graphs only:
manifold3d and CGAL put different vertices on the cut lines (manifold3d
splits OpenSCAD's flat quads).
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from openscad import export, openscad
from oracle import close_graphs, pruned
from peers import cereeberus_graph

from reeb_scad.api import mesh_reeb_graph, parse_tree
from reeb_scad.errors import BadValueError, InputFileError
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_tree
from reeb_scad.mesh.surface import TriangleMesh

SAME = "same vertices"
CUT = "cut"  # a boolean: volume and graphs
STRETCHED = "stretched"  # scaled unevenly, no twist: OpenSCAD writes bent quads, split by us
PLANAR = "planar"  # through OpenSCAD's fixed-point 2D (Clipper): cut to 2^-16

PROGRAMS = {
    "sphere $fn": ("sphere(1, $fn=8);", SAME),
    "sphere default": ("sphere(5);", SAME),
    "sphere $fa $fs": ("sphere(r=2, $fa=5, $fs=0.5);", SAME),
    "cone": ("cylinder(h=2, r1=1, r2=0, $fn=6);", SAME),
    "cylinder centred": ("cylinder(h=3, r=2, center=true);", SAME),
    "cylinder diameters": ("cylinder(h=3, d1=4, d2=2, $fn=9);", SAME),
    "tilted cylinder": ("rotate([30, 40, 0]) cylinder(h=2, r=1);", SAME),
    "lying cylinder": ("rotate([90, 0, 0]) cylinder(h=4, r=2, center=true, $fn=12);", SAME),
    "twist": ("linear_extrude(2, twist=90) square(1);", SAME),
    "twist and scale": (
        "linear_extrude(height=3, twist=180, scale=0.5) square([2, 1], center=true);",
        SAME,
    ),
    # Slices by $fs along OpenSCAD's path: a flat spiral and the height as a right
    # triangle's sides (82 here, where the path's true length gives 83).
    "twist, scale and $fs": (
        "linear_extrude(height=30.05, twist=180, scale=0.1, $fs=1, $fa=1) circle(38, $fn=6);",
        SAME,
    ),
    "twist, uneven scale and $fs": (  # OpenSCAD counts a straight helix
        "linear_extrude(height=10, twist=200, scale=[0.5, 1.5], $fs=0.5, $fa=2)"
        " square([4, 2], center=true);",
        STRETCHED,
    ),
    "twisted ring": (
        "linear_extrude(height=1, twist=-45) difference() { square(4, center=true);"
        " square(2, center=true); }",
        PLANAR,
    ),
    "twist off the axis": (
        "linear_extrude(height=2, twist=60) translate([1, 0]) circle(1, $fn=5);",
        SAME,
    ),
    "twisted text": ('linear_extrude(height=1, twist=45, scale=0.7) text("o", size=2.25);', PLANAR),
    "stretch": (
        "linear_extrude(height=2, scale=[2, 0.5], center=true) circle(1, $fn=7);",
        STRETCHED,
    ),
    "torus": ("rotate_extrude($fn=5) translate([2, 0]) circle(0.5, $fn=6);", SAME),
    "torus default": ("rotate_extrude() translate([3, 0]) circle(1);", SAME),
    "quarter turn": ("rotate_extrude(angle=90, $fn=8) translate([2, 0]) square(1);", SAME),
    "200 degrees": ("rotate_extrude(angle=200) translate([2, 0]) square([1, 2]);", SAME),
    "mirrored sphere": ("mirror([1, 0, 0]) translate([1, 0, 0]) sphere(2);", SAME),
    "hull": ("hull() { sphere(1); translate([3, 0, 0]) cube(1); }", SAME),
    "minkowski": ("minkowski() { cube(1); sphere(0.5, $fn=8); }", SAME),
    "offset r": ("linear_extrude(1) offset(r=1) square(2);", SAME),
    "offset r concave": (
        "linear_extrude(1) offset(r=0.5, $fn=12) polygon([[0,0],[4,0],[4,4],[2,1],[0,4]]);",
        SAME,
    ),
    "offset -r": (
        "linear_extrude(1) offset(r=-0.5, $fn=12) polygon([[0,0],[4,0],[4,4],[2,1],[0,4]]);",
        SAME,
    ),
    "offset round circle": ("linear_extrude(1) offset(r=1, $fa=5, $fs=0.2) circle(2);", PLANAR),
    "offset chamfer": ("linear_extrude(1) offset(delta=1, chamfer=true) square(2);", SAME),
    "offset delta": ("linear_extrude(1) offset(delta=1) polygon([[0,0],[4,0],[2,3]]);", SAME),
    "cut": ("linear_extrude(1) projection(cut=true) sphere(2);", SAME),
    "shadow": ("linear_extrude(1) projection() rotate([45, 0, 0]) cube(2);", SAME),
    "tetrahedron": (
        "polyhedron(points=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]],"
        " faces=[[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);",
        SAME,
    ),
    "pyramid inside out": (
        "polyhedron(points=[[0,0,0],[2,0,0],[2,2,0],[0,2,0],[1,1,2]],"
        " faces=[[0,1,4],[1,2,4],[2,3,4],[3,0,4],[1,0,3],[2,1,3]]);",
        SAME,
    ),
    "polygon with a hole": (
        "linear_extrude(1) polygon([[0,0],[4,0],[4,4],[0,4],[1,1],[3,1],[3,3],[1,3]],"
        " [[0,1,2,3],[4,5,6,7]]);",
        SAME,
    ),
    "resize": ("resize([4, 4, 4]) sphere(1);", SAME),
    "hollow cube": ("difference() { cube(4, center=true); sphere(2.5, $fn=16); }", CUT),
    "tube": (
        "difference() { cylinder(h=2, r=3); translate([0, 0, -1]) cylinder(h=4, r=1); }",
        SAME,
    ),
    "rounded cube": ("intersection() { sphere(2); cube(3, center=true); }", CUT),
    "turned cube": ("rotate([0, 0, 45]) cube([2, 1, 1]);", SAME),
    "tumbled cube": ("translate([0.1, 0, 0]) rotate([10, 20, 30]) cube(1);", SAME),
    "ellipsoid": ("scale([1, 2, 0.5]) sphere(1, $fn=10);", SAME),
    "text": ('linear_extrude(2) text("Hi");', PLANAR),
    "centred text": (
        'linear_extrude(1) text("Reeb", size=5, halign="center", valign="center");',
        PLANAR,
    ),
    "bold text": (
        'linear_extrude(1) text("g-AV", font="Liberation Sans:style=Bold", spacing=1.2);',
        PLANAR,
    ),
    "turned text": ('rotate_extrude() translate([1, 0]) text("o");', PLANAR),
    "fixed point union": (
        "linear_extrude(1) union() { translate([-1/3, -2/3]) square(1/3); square(1/7); }",
        PLANAR,
    ),
    "fixed point circle": (
        "linear_extrude(1) union() { circle(1/3, $fn=6); translate([5, 0]) square(1); }",
        PLANAR,
    ),
    "fixed point polygon": ("linear_extrude(1) polygon([[0, 0], [1/3, 0], [0, 1/3]]);", PLANAR),
    "children united": (
        "linear_extrude(1) { square(1/3); translate([1, 0]) square(1/7); }",
        PLANAR,
    ),
    "fixed point minkowski": (
        "linear_extrude(1) minkowski() { square(1/3); square(1/7); }",
        PLANAR,
    ),
    "minkowski of a frustum and a ball": (  # convex both: the hull of the sums
        "minkowski() { linear_extrude(2, scale=0.4) circle(3, $fn=20); sphere(1, $fn=12); }",
        SAME,
    ),
    "minkowski of an L and a circle": (
        "linear_extrude(1) minkowski() {"
        " polygon([[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]]); circle(0.5, $fn=8); }",
        PLANAR,
    ),
    "minkowski of a frame and a dart": (  # neither is convex
        "linear_extrude(1) minkowski() { difference() { square(6); translate([2, 2]) square(2); }"
        " polygon([[0, 0], [1, 0], [0.2, 0.3], [0, 1]]); }",
        PLANAR,
    ),
    "no fixed point in a hull": (
        "linear_extrude(1) hull() { square(1/3); translate([1/3, 0]) square(1/7); }",
        SAME,
    ),
    "small text": ('linear_extrude(1) text("H", size=1/3);', PLANAR),
    # FreeType hints the outlines as OpenSCAD loads them: DejaVu's points snap to whole
    # pixels in y (Liberation Sans turns its hinting off at this size).
    "hinted font": ('linear_extrude(1) text("Reeb 8", font="DejaVu Sans", size=15);', PLANAR),
    "missing glyphs": (  # no CJK in the font: each is its .notdef box, hinted
        'linear_extrude(1) text("\u9806\u66a2", font="DejaVu Sans", size=15);',
        PLANAR,
    ),
    "aligned text": (
        'linear_extrude(1) text("Hg", halign="right", valign="bottom");',
        PLANAR,
    ),
    "minkowski of an empty child": (
        "minkowski() { cube([1, 1, -0.2]); sphere(1, $fn=8); }",
        SAME,
    ),
    "hull of an open polyhedron": (
        "hull() { translate([1, 1, 0]) polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],"
        " [[0, 1, 2, 3]]); cylinder(1, 1, 1); }",
        SAME,
    ),
    "post": ("union() { cylinder(h=1, r=2); translate([0, 0, 1]) sphere(1); }", SAME),
    "2D hull": (
        "linear_extrude(height=1) hull() { circle(1); translate([3, 0]) circle(0.5); }",
        SAME,
    ),
    "shear": ("multmatrix([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]) cube(1);", SAME),
    "handle": (
        "difference() { cube([6, 2, 4]); translate([1, -1, 1]) cube([4, 4, 2]); }"
        " translate([3, 1, 4]) rotate([90, 0, 0]) cylinder(r=1, h=2, center=true, $fn=8);",
        CUT,
    ),
}


@pytest.fixture(scope="module", autouse=True)
def _binary():
    openscad()


def _six_digits(points: np.ndarray) -> np.ndarray:
    """The numbers as OpenSCAD writes them in an .off file: 6 significant digits."""
    return np.vectorize(lambda x: float(f"{x:.6g}"))(points)


def _nearest(a: np.ndarray, b: np.ndarray) -> float:
    """The largest distance from a point of ``a`` to the nearest point of ``b``."""
    worst = 0.0
    for chunk in np.array_split(a, max(1, len(a) // 256)):
        d = np.linalg.norm(chunk[:, None, :] - b[None, :, :], axis=2).min(axis=1)
        worst = max(worst, float(d.max(initial=0)))
    return worst


def _genera(mesh) -> list[int]:
    labels = mesh.components()
    genera = []
    for part in range(labels.max() + 1):
        inside = labels == part
        v = int(inside.sum())
        e = int(inside[mesh.edges.endpoints[:, 0]].sum())
        f = int(inside[mesh.triangles[:, 0]].sum())
        genera.append((2 - (v - e + f)) // 2)
    return sorted(genera)


def _describe(graph) -> list:
    return sorted((round(d["height"], 4), d["kind"]) for _, d in graph.nodes(data=True))


def check_against_openscad(source: str, kind: str, workdir) -> None:
    done, out = export(source, workdir, ".off")
    assert done.returncode == 0 and out.exists(), done.stderr
    theirs = load_mesh(out)
    ours = mesh_tree(parse_tree(source).tree).mesh
    scale = max(1.0, float(np.abs(theirs.vertices).max()))
    tol = 1e-5 * scale  # OpenSCAD prints 6 digits
    if kind in (PLANAR, CUT):  # and its 2D points are cut to 2^-16: two steps either way
        tol += 2.0**-15
    if kind in (SAME, PLANAR):
        assert len(ours.vertices) == len(theirs.vertices)
        assert _nearest(ours.vertices, theirs.vertices) <= tol
        assert _nearest(theirs.vertices, ours.vertices) <= tol
    # Ours with its vertices printed as OpenSCAD prints them (6 digits).
    printed = TriangleMesh(_six_digits(ours.vertices), ours.triangles)
    if kind != STRETCHED:
        # A long thin outline moves by its length times the rounding: more than 1e-4
        # of its volume.
        # abs: OpenSCAD writes a polyhedron given inside out as it is; we turn it out.
        # Vertices that move by tol move the volume by up to the area times tol: a
        # sliver's volume is far below its area (found: a text cut by a sphere).
        corners = printed.vertices[printed.triangles]
        area = 0.5 * np.linalg.norm(
            np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1
        ).sum()
        expected = abs(theirs.volume())
        assert printed.volume() == pytest.approx(expected, rel=1e-4, abs=area * tol)
    assert np.allclose(ours.vertices.min(axis=0), theirs.vertices.min(axis=0), atol=tol)
    assert np.allclose(ours.vertices.max(axis=0), theirs.vertices.max(axis=0), atol=tol)
    assert _genera(ours) == _genera(theirs)  # the parts, and the genus of each
    if len(theirs.triangles) <= 3000:  # and software nobody here wrote, on OpenSCAD's mesh
        mine, peer = mesh_reeb_graph(ours, 2), cereeberus_graph(theirs, 2)
        assert close_graphs(mine, peer, tol), (_describe(mine), _describe(peer))
    for axis in range(3):
        for domain in ("solid", "surface"):
            mine = mesh_reeb_graph(ours, axis, domain=domain)
            other = mesh_reeb_graph(theirs, axis, domain=domain)
            if not close_graphs(mine, other, tol):
                # OpenSCAD's 6 digits can make heights 5e-5 apart one height, and a
                # tie changes the nodes: then ours, printed so, must have its graph.
                mine = mesh_reeb_graph(printed, axis, domain=domain)
            if not close_graphs(mine, other, tol):
                # Or they leave a sliver a millionth thick where a cut ends (a split
                # and a max 1e-6 apart): pairs closer than the print are not compared.
                mine, other = pruned(mine, tol), pruned(other, tol)
            assert close_graphs(mine, other, tol), (axis, domain, _describe(mine), _describe(other))


@pytest.mark.parametrize("name", PROGRAMS)
def test_our_mesh_is_openscads(name, tmp_path):
    source, kind = PROGRAMS[name]
    check_against_openscad(source, kind, tmp_path)


_SHAPES = st.sampled_from(
    [
        "sphere(r={r}{q});",
        "cylinder(h={h}, r={r}{q});",
        "cylinder(h={h}, r1={r}, r2=0{q}, center=true);",
        "linear_extrude(height={h}) circle(r={r}{q});",
        "rotate_extrude({q2}) translate([{r}, 0]) circle(r=0.5{q});",
        "linear_extrude(height={h}) offset(r={r}{q}) square(1);",
    ]
)
_QUALITY = st.one_of(
    st.integers(3, 16).map(lambda n: f", $fn={n}"),
    st.tuples(st.integers(4, 30), st.sampled_from(["0.3", "0.5", "1", "2"])).map(
        lambda t: f", $fa={t[0]}, $fs={t[1]}"
    ),
    st.just(""),
)


@st.composite
def curved_programs(draw) -> str:
    shape = draw(_SHAPES)
    quality = draw(_QUALITY)
    r = draw(st.sampled_from(["0.7", "1", "1.5", "2.25", "3"]))
    h = draw(st.sampled_from(["1", "2", "0.5"]))
    body = shape.format(r=r, h=h, q=quality, q2=quality.lstrip(", "))
    a, b, c = (draw(st.integers(0, 359)) for _ in range(3))
    x = draw(st.sampled_from(["0", "0.1", "1.5", "-2"]))
    return f"translate([{x}, 0.2, 0]) rotate([{a}, {b}, {c}]) {body}"


@settings(
    max_examples=60,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(curved_programs())
def test_random_curved_solids_are_openscads(tmp_path, source):
    check_against_openscad(source, SAME, tmp_path)


_PLANE = st.sampled_from(
    [
        "circle(r={r}{q})",
        "square([{r}, 1], center=true)",
        "offset(r=0.25{q}) square({r})",
        "offset(delta=0.25, chamfer=true) square({r})",
        "polygon([[0, 0], [{r}, 0], [0.5, {r}]])",
        'text("Rg", size={r}{q})',
        "hull() {{ circle(0.5{q}); translate([{r}, 0]) square(0.5); }}",
        "difference() {{ square({r} + 1); translate([0.5, 0.5]) circle(0.25{q}); }}",
    ]
)
_SOLID = st.sampled_from(
    [
        "sphere(r={r}{q})",
        "cylinder(h={h}, r1={r}, r2=0.5{q})",
        "linear_extrude(height={h}, twist={t}, scale=0.7) {plane}",
        "linear_extrude(height={h}, center=true) {plane}",
        # Off the axis: OpenSCAD's CGAL turns a profile that touches it into nothing.
        "rotate_extrude(angle={a}{q}) translate([{r} + 0.5, 0]) {plane}",
        "hull() {{ sphere(0.5{q}); translate([{r}, 0, 1]) cube(0.5); }}",
        "minkowski() {{ cube([{r}, 1, 0.5]); sphere(0.25, $fn=6); }}",
        "resize([{r}, 2, 1]) sphere(1{q})",
    ]
)
_OPERATION = st.sampled_from(["union", "difference", "intersection"])


@st.composite
def mixed_programs(draw) -> str:
    """Two solids of every kind under turns by any angle, with a boolean between them."""

    def solid(at: str) -> str:
        r = draw(st.sampled_from(["1", "1.5", "2.25"]))
        quality = draw(_QUALITY)
        plane = draw(_PLANE).format(r=r, q=quality)
        body = draw(_SOLID).format(
            r=r,
            h=draw(st.sampled_from(["1", "2"])),
            q=quality,
            t=draw(st.sampled_from(["0", "45", "-90"])),
            a=draw(st.sampled_from(["360", "90", "270"])),
            plane=plane if "text" not in plane else plane.replace("Rg", "o"),
        )
        a, b = (draw(st.integers(0, 359)) for _ in range(2))
        return f"translate({at}) rotate([{a}, {b}, 0]) {body};"

    # Apart, so that no two vertices meet by construction (OpenSCAD's 6 printed
    # digits would then make slivers of what touches).
    first = solid(draw(st.sampled_from(["[0, 0, 0.1]", "[0.5, 0.05, 0]"])))
    second = solid(draw(st.sampled_from(["[1.25, 0.3, 0.2]", "[0.7, -0.4, 0.35]"])))
    return f"{draw(_OPERATION)}() {{ {first} {second} }}"


@settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(mixed_programs())
def test_random_mixed_models_are_openscads(tmp_path, source):
    done, out = export(source, tmp_path, ".off")
    if not out.exists() or out.stat().st_size == 0:  # an empty intersection: no mesh
        assert "top level object is empty" in done.stderr, done.stderr
        with pytest.raises(BadValueError, match="the model is empty"):
            mesh_tree(parse_tree(source).tree)
        return
    try:
        load_mesh(out)
    except InputFileError:  # rounded to 6 digits, OpenSCAD's mesh may fold a triangle flat
        assume(False)
    check_against_openscad(source, CUT, tmp_path)


def test_fragments_of_a_tiny_circle_match():
    # A sanity check of the numbers the tolerances above rely on.
    assert math.isclose(
        mesh_tree(parse_tree("sphere(1, $fn=8);").tree).volume, 3.2290, rel_tol=1e-4
    )


def test_glyphs_are_placed_where_openscad_places_them(tmp_path):
    """Right-aligned, the last glyphs sit near 0, where OpenSCAD's 6 digits are fine,
    after the advances and kerning of all the others: each rounded to FreeType's
    26.6 units as HarfBuzz over FreeType rounds it (left unrounded, these points
    are 2.7 times the bound off)."""
    source = 'linear_extrude(1) text("WAVE To AV Ty WAVE To AV Ty", size=2, halign="right");'
    done, off = export(source, tmp_path, ".off")
    assert done.returncode == 0, done.stderr
    theirs = load_mesh(off).vertices[:, :2]
    ours = mesh_tree(parse_tree(source).tree).mesh.vertices[:, :2]
    nearest = theirs[np.argmin(((ours[:, None] - theirs[None]) ** 2).sum(axis=2), axis=1)]
    # Half of the sixth digit OpenSCAD prints, and two steps of Clipper's 2^-16 grid.
    digit = 0.5 * 10.0 ** (np.floor(np.log10(np.maximum(np.abs(nearest), 1e-300))) - 5)
    assert (np.abs(ours - nearest) <= digit + 2.0**-15).all()
