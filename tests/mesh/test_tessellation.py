"""OpenSCAD 2021.01's tessellation rules, with the counts its ``.off`` export shows.

Each expected number was read from Debian's OpenSCAD 2021.01 (vertices of
``-o out.off``); the cross-checks in ``tests/crosschecks/test_openscad_curved.py``
compare whole meshes.
"""

import math

import pytest

from reeb_scad.mesh import tessellation


@pytest.mark.parametrize(
    ("r", "fn", "fs", "fa", "count"),
    [
        (10, 0, 2, 12, 30),  # 360 / $fa
        (3, 0, 2, 12, 10),  # 2 pi r / $fs, rounded up
        (0.5, 0, 0.1, 12, 30),
        (1, 2, 2, 12, 3),  # $fn of at least 3
        (1, 0, 0.01, 7, 52),
        (0.1, 0, 2, 12, 5),  # never fewer than 5
        (1e-7, 100, 2, 12, 3),  # a point: a triangle
    ],
)
def test_fragments(r, fn, fs, fa, count):
    assert tessellation.fragments(r, fn, fs, fa) == count


@pytest.mark.parametrize(
    ("r", "twist", "fn", "slices"),
    [
        (5, 360, 0, 16),
        (1, 360, 0, 4),
        (0.5, 360, 0, 3),  # at least 3 a turn
        (10, 360, 0, 30),  # one per $fa
        (5, 10, 0, 1),
        (5, 20, 0, 2),
        (5, 40, 0, 2),
        (5, 45, 0, 3),
        (5, 68, 0, 4),
        (5, 720, 0, 32),
        (14.142, 90, 0, 8),
        (14.142, 90, 10, 3),  # $fn a turn
        (1, 360, 2, 3),
    ],
)
def test_helix_slices(r, twist, fn, slices):
    assert tessellation.helix_slices(r * r, 1, twist, fn, 2, 12) == slices


@pytest.mark.parametrize(
    ("shift", "h", "fn", "fs", "slices"),
    [(1, 2, 0, 2, 2), (1, 1, 0, 2, 1), (1, 10, 0, 2, 6), (0.01, 2, 0, 2, 2), (1, 2, 20, 2, 20),
     (1, 2, 0, 0.1, 23)],
)  # fmt: skip
def test_stretch_slices(shift, h, fn, fs, slices):
    assert tessellation.stretch_slices(shift * shift, h, fn, fs) == slices


@pytest.mark.parametrize(
    ("r", "angle", "fn", "segments"),
    [(3, 90, 8, 2), (3, 100, 8, 2), (3, 170, 8, 3), (3, 10, 8, 1), (3, 359, 8, 7),
     (3, 90, 0, 2), (3, 360, 5, 5), (0.2, 360, 0, 5)],
)  # fmt: skip
def test_revolve_segments(r, angle, fn, segments):
    assert tessellation.revolve_segments(r, angle, fn, 2, 12) == segments


def test_circle_points_are_exact_where_openscad_is():
    points = tessellation.circle(2, 12)
    assert points[1].tolist() == [math.sqrt(3), 1.0]  # 30 degrees: y exactly 1
    assert points[3].tolist() == [0.0, 2.0] and points[6][0] == -2.0


def test_sphere_rings_and_cones():
    vertices, triangles = tessellation.sphere(1, 6)
    assert sorted({round(z, 12) for z in vertices[:, 2]}) == [
        round(-math.sqrt(3) / 2, 12), 0.0, round(math.sqrt(3) / 2, 12)
    ]  # fmt: skip
    assert len(vertices) == 18 and len(triangles) == 2 * 18 - 4
    cone, _ = tessellation.cylinder(1, 1, 0, False, 6)
    assert len(cone) == 7  # the apex is one vertex


@pytest.mark.parametrize(
    ("scale", "h", "twist", "slices"),
    [(0.5, 1, 360, 12), (0.7, 1, 360, 14), (1.5, 1, 360, 14), (2, 1, 360, 12), (3, 1, 360, 11),
     (0.4, 1, 360, 12), (0.5, 2, 360, 12), (0.5, 5, 360, 13), (0.5, 20, 360, 16),
     (2, 1, 90, 4), (0.5, 1, 90, 4), (0, 1, 360, 9), (0.1, 1, 360, 10)],
)  # fmt: skip
def test_helix_slices_of_scaled_extrusions(scale, h, twist, slices):
    # A hexagon of radius 5: the helix narrows (a scale above 1 counts as its inverse).
    assert tessellation.helix_slices(25, h, twist, 0, 2, 12, scale=scale) == slices
