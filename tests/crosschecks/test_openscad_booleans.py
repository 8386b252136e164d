"""Booleans and quarter turns of cubes against OpenSCAD 2021.01's .off export.

For each program: the volume, the bounds, the number of parts and the genus
of each part of our exact evaluation (its boxes, united by manifold3d) equal
those of OpenSCAD's mesh; the mesh method's graph on OpenSCAD's mesh equals
the exact surface sweep's on every axis; and the mesh method on our tree
(manifold3d's own booleans) equals it too.  Programs whose result has edge
or corner contacts are compared by volume and bounds only: OpenSCAD's mesh
is not a manifold there; so are those where OpenSCAD keeps a face that two
solids only share (its booleans are not regularised): by volume alone.
"""

import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, assume, given, settings
from openscad import export, openscad
from oracle import same_graph, signature
from strategies import csg_programs, no_thin_contacts

import reeb_scad
from reeb_scad.api import mesh_reeb_graph
from reeb_scad.errors import BadValueError
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_boxes, mesh_tree

PROGRAMS = {
    "top half": "difference() { cube(10); cube([10, 10, 5]); }",
    # hypothesis found it: OpenSCAD is given the point reflection as a half turn and a mirror
    "point reflection beside a cube": (
        "translate([5, 0, 0]) cube(1); "
        "scale(-1) difference() { cube(3); translate([1, 1, 1]) cube(1); }"
    ),
    "hole through": "difference() { cube([10, 10, 2]); translate([3, 3, 0]) cube([4, 4, 2]); }",
    "touching cut": "difference() { cube(4); translate([4, 0, 0]) cube(4); }",
    "pit": "difference() { cube([6, 6, 3]); translate([2, 2, 1]) cube([2, 2, 5]); }",
    "two holes": (
        "difference() { cube([9, 4, 1]); for (x = [1, 5]) translate([x, 1, -1]) cube([3, 2, 3]); }"
    ),
    "box": (
        "difference() { cube([10, 8, 6]); translate([1, 1, 1]) cube([8, 6, 6]); }"
        " translate([0, 0, 6]) cube([10, 8, 1]);"
    ),
    "cavity": "difference() { cube(6); translate([2, 2, 2]) cube(2); }",
    "intersection": "intersection() { cube(6); translate([3, 3, 3]) cube(6); }",
    "intersection_for": ("intersection_for (i = [0:2]) translate([i, 0, 0]) cube([5, 5, 5 - i]);"),
    "cross": (
        "union() { cube([9, 3, 3], center = true);"
        " rotate([0, 0, 90]) cube([9, 3, 3], center = true);"
        " rotate([0, 90, 0]) cube([9, 3, 3], center = true); }"
    ),
    "frame of turned bars": (
        "for (a = [0:90:270]) rotate(a) translate([2, -3, 0]) cube([1, 6, 1]);"
    ),
    "mirrored": "cube([3, 1, 1]); mirror([1, 0, 0]) translate([1, 0, 0]) cube([2, 1, 2]);"
    " mirror([1, 1, 0]) cube([1, 4, 1]);",
    "scaled": "scale([2, -1, 0.5]) difference() { cube(4); translate([1, 1, 1]) cube([2, 2, 4]); }",
    "resized": "resize([6, 0, 0], auto = true) difference() { cube([3, 2, 2]); cube(1); }",
    "resize one axis": "resize([0, 0, 9]) translate([1, 1, 1]) cube([2, 4, 8]);",
    "resize by no number": "resize([undef, 0, 0], auto = true) cube([1, 2, 3]);",
    "hull of a stack": "hull() { cube(2); translate([0, 0, 2]) cube(2); }",
    "multmatrix": "multmatrix([[0, 0, 2, 1], [1, 0, 0, 0], [0, -1, 0, 3]]) cube([1, 2, 3]);",
    "empty first child": (
        "difference() { if (false) cube(1); cube(5); translate([1, 1, 1]) cube([3, 3, 5]); }"
    ),
    "exact decimals": (
        "difference() { cube([0.3, 1, 1]); translate([0.1, 0, 0]) cube([0.2, 0.5, 1]); }"
        " translate([0.1 + 0.2, 0, 0]) cube([1, 1, 0.5]);"
    ),
    "stacked cuts": (
        "difference() { cube([6, 6, 6]); for (i = [0:2]) translate([2 * i, 2 * i, 0])"
        " cube([1, 1, 6]); translate([0, 0, 2]) cube([6, 1, 2]); }"
    ),
    "nested": (
        "difference() { cube(8); intersection() { translate([1, 1, -1]) cube([6, 6, 10]);"
        " difference() { translate([-1, -1, 3]) cube([10, 10, 2]); translate([3, 3, 0])"
        " cube([2, 2, 8]); } } }"
    ),
}


@pytest.fixture(scope="module", autouse=True)
def _binary():
    openscad()


def _genera(mesh) -> list[int]:
    labels = mesh.components()
    edges = labels[mesh.edges.endpoints[:, 0]]
    faces = labels[mesh.triangles[:, 0]]
    parts = labels.max() + 1
    chi = np.bincount(labels, minlength=parts) - np.bincount(edges, minlength=parts)
    chi = chi + np.bincount(faces, minlength=parts)
    return sorted(int(g) for g in (2 - chi) // 2)


class OpenscadFailed(Exception):
    """OpenSCAD stopped on an internal error (a CGAL assertion) of its own."""


def _off_volume(path) -> float:
    """The signed volume enclosed by an OFF file's faces (fans of its polygons)."""
    words = path.read_text().split()
    nv, nf = int(words[1]), int(words[2])
    vertices = np.array(words[4 : 4 + 3 * nv], float).reshape(-1, 3)
    at, total = 4 + 3 * nv, 0.0
    for _ in range(nf):
        k = int(words[at])
        face = vertices[[int(w) for w in words[at + 1 : at + 1 + k]]]
        for i in range(1, k - 1):
            total += np.linalg.det(np.array([face[0], face[i], face[i + 1]])) / 6
        at += 1 + k
    return total


#: OpenSCAD 2021.01's CGAL loses the other operands of a union where one is turned
#: by a point reflection (``scale(-1)``, any matrix that negates all three axes):
#: ``translate([5, 0, 0]) cube(1); scale(-1) difference() { cube(3); ... }`` exports
#: without its cube(1). The same map as a half turn and a mirror it unites right.
POINT_REFLECTION = ("scale(-1)", "rotate([0, 0, 180]) mirror([0, 0, 1])")


def _check(source: str, workdir) -> None:
    done, out = export(source.replace(*POINT_REFLECTION), workdir, ".off")
    if "CGAL error" in done.stderr:  # OpenSCAD's own failure: nothing to compare
        raise OpenscadFailed(done.stderr)
    # OpenSCAD's booleans are not regularised: where solids only touch, it keeps the
    # face or edge they share (and warns that the result is not a manifold).
    skins = "may not be a valid 2-manifold" in done.stderr
    try:
        model = reeb_scad.parse(source)
    except BadValueError as error:
        assert "no geometry" in str(error)
        if done.returncode != 0:
            assert "top level object is empty" in done.stderr.lower(), done.stderr
        else:
            assert skins and _off_volume(out) == pytest.approx(0, abs=1e-9)
        return
    assert done.returncode == 0, done.stderr
    boxes = model.boxes
    theirs = trimesh.load(str(out), force="mesh", process=True)
    ours = mesh_boxes(boxes)
    assert abs(theirs.volume) == pytest.approx(ours.volume, rel=1e-5)
    if skins:
        return
    lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
    assert np.allclose(theirs.bounds, [lo, hi], atol=1e-4 * (1 + np.abs(hi - lo).max()))
    if not no_thin_contacts(boxes):
        return
    their_mesh = load_mesh(out)
    assert their_mesh.components().max() + 1 == ours.parts
    assert _genera(their_mesh) == _genera(ours.mesh)
    manifold_mesh = mesh_tree(model.tree).mesh
    for axis in range(3):
        exact = reeb_scad.reeb_graph(model, axis=axis, domain="surface")
        on_theirs = mesh_reeb_graph(their_mesh, axis)
        assert same_graph(exact, on_theirs), (axis, signature(exact), signature(on_theirs))
        on_manifold = mesh_reeb_graph(manifold_mesh, axis)
        assert same_graph(exact, on_manifold), (axis, signature(exact), signature(on_manifold))


@pytest.mark.parametrize("name", sorted(PROGRAMS))
def test_programs_evaluate_as_openscad(name, tmp_path):
    _check(PROGRAMS[name], tmp_path)


@settings(max_examples=40, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(source=csg_programs(max_cubes=5))
def test_random_programs_evaluate_as_openscad(source, tmp_path):
    try:
        _check(source, tmp_path)
    except OpenscadFailed:
        assume(False)
