"""OpenSCAD 2021.01's tessellation: how many fragments a curve gets, and where its points go.

Measured on Debian's OpenSCAD 2021.01 (its ``.off`` export), so that a mesh
made here has the vertices OpenSCAD's has, and so the same critical heights:

* A circle of radius ``r`` gets :func:`fragments` points: ``$fn`` when it is
  positive (at least 3), else ``ceil(max(min(360 / $fa, 2 pi r / $fs), 5))``;
  3 for a radius below 2^-20.  Point ``i`` is at ``360 i / n`` degrees from
  the +x axis, with OpenSCAD's degree trigonometry (exact at multiples of 30
  and 45 degrees).
* A sphere of ``n`` fragments has ``(n + 1) // 2`` rings; ring ``i`` is at the
  polar angle ``180 (i + 0.5) / rings``, each a circle of ``n`` points.
* A cone's apex (``r1`` or ``r2`` zero) is one vertex.
* ``linear_extrude`` with a twist and no ``slices``: :func:`helix_slices`;
  with a scale that differs between x and y and no twist:
  :func:`stretch_slices`; else one slice.
* ``rotate_extrude``: the fragments of the largest x of the profile; a
  partial ``angle`` gets ``max(floor(n |angle| / 360), 1)`` segments from 0
  degrees; a full turn puts its points at ``180 - 360 i / n`` degrees.

>>> fragments(10, 0, 2, 12), fragments(3, 0, 2, 12), fragments(1, 2, 2, 12)
(30, 10, 3)
>>> circle(2, 4).tolist()
[[2.0, 0.0], [0.0, 2.0], [-2.0, -0.0], [-0.0, -2.0]]
>>> helix_slices(25, 1, 45, 0, 2, 12), helix_slices(0.25, 1, 360, 0, 2, 12)
(3, 3)
"""

from __future__ import annotations

import math

import numpy as np

from reeb_scad.scad.builtin_functions import cos_degrees, sin_degrees
from reeb_scad.values import to_float

#: Below this radius a circle is a triangle, whatever ``$fn``, ``$fa``, ``$fs`` say.
GRID_FINE = 2.0**-20


def parameters(node) -> tuple[float, float, float]:
    """A CSG node's ``$fn``, ``$fs`` and ``$fa``, as doubles (OpenSCAD's defaults where
    the node has none: 0, 2 and 12)."""
    return tuple(to_float(node.param(p, d)) for p, d in (("$fn", 0), ("$fs", 2), ("$fa", 12)))


def fragments(r: float, fn: float, fs: float, fa: float) -> int:
    """The number of points OpenSCAD puts on a circle of radius ``r``."""
    if r < GRID_FINE or not math.isfinite(fn):
        return 3
    if fn > 0:
        return max(int(fn), 3)
    return int(math.ceil(max(min(360.0 / fa, r * 2 * math.pi / fs), 5)))


def helix_slices(
    r_sqr: float, h: float, twist: float, fn: float, fs: float, fa: float, scale: float = 1.0
) -> int:
    """The slices of a twisted ``linear_extrude`` that gives none, as OpenSCAD's
    ``Calc::get_helix_slices`` and ``get_conical_helix_slices`` count them: at least
    3 a turn, else ``$fn`` a turn, else the fewer of one per ``$fa`` of twist and one
    per ``$fs`` along the path of the profile's farthest point (``r_sqr``: its
    squared distance from the axis).  ``scale``: the extrusion's, when it is the
    same along x and y (else 1: OpenSCAD then counts a straight helix).  Scaled,
    the path's length is OpenSCAD's: the flat Archimedes spiral's length and the
    height as the sides of a right triangle (a scale above 1 counts as its inverse).
    """
    twist = abs(twist)
    least = max(int(math.ceil(twist / 120.0)), 1)
    r = math.sqrt(r_sqr)
    if r < GRID_FINE or not math.isfinite(fn):
        return least
    if fn > 0:
        return max(int(math.ceil(twist / 360.0 * fn)), least)
    by_angle = int(math.ceil(twist / fa))
    by_length = int(math.ceil(_helix_length(r_sqr, h, twist, scale) / fs))
    return max(min(by_angle, by_length), least)


def _helix_length(r_sqr: float, h: float, twist: float, scale: float) -> float:
    """The length OpenSCAD takes for the path of a point ``sqrt(r_sqr)`` from the axis."""
    turn = twist * (math.pi / 180.0)
    if scale == 1:
        climb = h / turn
        return turn * math.sqrt(r_sqr + climb * climb)
    end = turn * scale / (scale - 1) if scale > 1 else turn / (1 - scale)
    start = end - turn
    a = math.sqrt(r_sqr) / end  # the spiral r = a * angle
    flat = _archimedes(a, end) - _archimedes(a, start)
    return math.sqrt(flat * flat + h * h)


def _archimedes(a: float, angle: float) -> float:
    """The length of the spiral ``r = a * angle`` from angle 0."""
    return 0.5 * a * (angle * math.sqrt(1 + angle * angle) + math.asinh(angle))


def stretch_slices(delta_sqr: float, h: float, fn: float, fs: float) -> int:
    """The slices of a ``linear_extrude`` scaled differently along x and y, with no twist
    and no ``slices``, as ``Calc::get_diagonal_slices`` counts them: ``$fn`` when
    positive, else one per ``$fs`` along the longest path a point of the profile
    takes (``delta_sqr``: the square of its largest shift in the plane)."""
    if math.sqrt(delta_sqr) < GRID_FINE or not math.isfinite(fn):
        return 1
    if fn > 0:
        return max(int(fn), 1)
    return max(int(math.ceil(math.sqrt(delta_sqr + h * h) / fs)), 1)


def revolve_segments(r: float, angle: float, fn: float, fs: float, fa: float) -> int:
    """The segments of a ``rotate_extrude`` whose profile reaches out to ``r``."""
    n = fragments(r, fn, fs, fa)
    if abs(angle) >= 360:
        return n
    return max(int(math.floor(n * abs(angle) / 360.0)), 1)


def circle(r: float, n: int, start: float = 0.0, step: float | None = None) -> np.ndarray:
    """``n`` points of a circle of radius ``r``, as OpenSCAD places them (n, 2)."""
    step = 360.0 / n if step is None else step
    points = np.empty((n, 2))
    for i in range(n):
        phi = start + step * i
        points[i] = (r * cos_degrees(phi), r * sin_degrees(phi))
    return points


def sphere(r: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """A sphere's vertices and outward triangles: rings from the top down."""
    rings = (n + 1) // 2
    ring = circle(1.0, n)
    vertices = []
    for i in range(rings):
        phi = 180.0 * (i + 0.5) / rings
        radius, z = r * sin_degrees(phi), r * cos_degrees(phi)
        vertices.append(np.column_stack([ring * radius, np.full(n, z)]))
    faces = [_fan(range(n))]  # the top, counterclockwise seen from above
    for i in range(rings - 1):
        top, bottom = i * n, (i + 1) * n
        for j in range(n):
            k = (j + 1) % n
            faces.append([[top + j, bottom + j, bottom + k], [top + j, bottom + k, top + k]])
    faces.append(_fan(range(rings * n - 1, (rings - 1) * n - 1, -1)))
    return np.concatenate(vertices), np.concatenate(faces)


def cylinder(h: float, r1: float, r2: float, center: bool, n: int):
    """A cylinder's or cone's vertices and outward triangles (an apex is one vertex)."""
    z1, z2 = (-h / 2, h / 2) if center else (0.0, h)
    ring = circle(1.0, n)
    parts, faces = [], []
    bottom = top = None
    if r1 > 0:
        bottom = np.arange(n)
        parts.append(np.column_stack([ring * r1, np.full(n, z1)]))
    else:
        parts.append([[0.0, 0.0, z1]])
    base = len(parts[0])
    if r2 > 0:
        top = base + np.arange(n)
        parts.append(np.column_stack([ring * r2, np.full(n, z2)]))
    else:
        parts.append([[0.0, 0.0, z2]])
    for j in range(n):
        k = (j + 1) % n
        if bottom is not None and top is not None:
            faces += [[bottom[j], bottom[k], top[k]], [bottom[j], top[k], top[j]]]
        elif bottom is not None:
            faces.append([bottom[j], bottom[k], base])
        else:
            faces.append([0, top[k], top[j]])
    if bottom is not None:
        faces += _fan(bottom[::-1]).tolist()
    if top is not None:
        faces += _fan(top).tolist()
    return np.concatenate([np.asarray(p, float) for p in parts]), np.array(faces)


def _fan(loop) -> np.ndarray:
    """Triangles of a convex loop, as a fan from its first point (its orientation kept)."""
    loop = list(loop)
    return np.array([[loop[0], loop[i], loop[i + 1]] for i in range(1, len(loop) - 1)])
