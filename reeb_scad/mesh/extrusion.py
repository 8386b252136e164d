"""``linear_extrude`` and ``rotate_extrude`` of a cross-section, as OpenSCAD 2021.01 makes them.

``linear_extrude`` twists clockwise (``-twist`` degrees at the top), scales
after twisting, and gets :func:`~reeb_scad.mesh.tessellation.helix_slices`
slices when it gives none; manifold3d's extrusion does the same steps.
``rotate_extrude`` maps the profile's ``(x, y)`` to ``(x cos a, x sin a, y)``
at OpenSCAD's angles (:func:`~reeb_scad.mesh.tessellation.revolve_segments`),
built here so that the angles are OpenSCAD's.
"""

from __future__ import annotations

import math

import numpy as np

from reeb_scad.csg.tree import Node
from reeb_scad.mesh import tessellation
from reeb_scad.mesh.shapes import manifold_of
from reeb_scad.scad.builtin_functions import cos_degrees, sin_degrees
from reeb_scad.values import to_float


def linear(node: Node, shape, warn):
    """The extrusion of ``shape`` (a CrossSection) that ``node`` says, or ``None``.

    Layer ``i`` of ``slices`` is the profile turned by ``-twist * i / slices``,
    then scaled by ``1 + (scale - 1) * i / slices``, at ``height * i / slices``.
    Each side quad (an edge of the profile between two layers) is split along
    its shorter diagonal, the one from the edge's first point below to its
    second above on a tie, as OpenSCAD splits them.
    """
    height = to_float(node.param("height"))
    if not height > 0 or not math.isfinite(height):
        return None
    twist = to_float(node.param("twist", 0))
    scale = np.array([max(to_float(s), 0.0) for s in node.param("scale", (1, 1))])
    contours = [np.asarray(c, float) for c in shape.to_polygons() if len(c) >= 3]
    if not contours or not math.isfinite(twist) or not np.isfinite(scale).all():
        return None
    slices = node.param("slices")
    if slices is not None:
        slices = max(int(to_float(slices)), 1)
    elif twist != 0:
        r_sqr = float(max((c * c).sum(axis=1).max() for c in contours))
        uniform = float(scale[0]) if scale[0] == scale[1] else 1.0
        slices = tessellation.helix_slices(
            r_sqr, height, twist, *tessellation.parameters(node), scale=uniform
        )
    elif scale[0] != scale[1]:
        points = np.concatenate(contours)
        delta_sqr = float(((points - points * scale) ** 2).sum(axis=1).max())
        fn, fs, _ = tessellation.parameters(node)
        slices = tessellation.stretch_slices(delta_sqr, height, fn, fs)
    else:
        slices = 1
    bottom = -height / 2 if node.param("center") else 0.0
    profile = np.concatenate(contours)
    layers = []
    for i in range(slices + 1):
        angle = -twist * i / slices
        c, s = cos_degrees(angle), sin_degrees(angle)
        turned = profile @ np.array([[c, s], [-s, c]])
        factor = 1 + (scale - 1) * i / slices
        z = np.full(len(profile), bottom + height * i / slices)
        layers.append(np.column_stack([turned * factor, z]))
    vertices = np.concatenate(layers)
    triangles = _swept(contours, vertices, slices + 1, closed=False, shorter=True)
    return manifold_of(vertices, triangles, node, orient=True)


def rotational(node: Node, shape, warn):
    """The revolution of ``shape`` about the z axis that ``node`` says, or ``None``."""
    contours = [np.asarray(c, float) for c in shape.to_polygons() if len(c) >= 3]
    if not contours:
        return None
    xs = np.concatenate([c[:, 0] for c in contours])
    if xs.min() < 0 < xs.max():
        warn(
            "all points for rotate_extrude() must have the same X coordinate sign "
            f"(range is {xs.min():g} -> {xs.max():g})",
            node.pos,
        )
        return None
    angle = to_float(node.param("angle", 360))
    if not math.isfinite(angle) or angle == 0:
        return None
    full = abs(angle) >= 360
    fn, fs, fa = tessellation.parameters(node)
    segments = tessellation.revolve_segments(float(np.abs(xs).max()), angle, fn, fs, fa)
    if full:
        angles = [180.0 - 360.0 * i / segments for i in range(segments)]
    else:
        angles = [angle * i / segments for i in range(segments + 1)]
    turns = np.array([(cos_degrees(a), sin_degrees(a)) for a in angles])
    vertices, triangles = _revolved(contours, turns, closed=full)
    return manifold_of(vertices, triangles, node, orient=True)


def _revolved(contours, turns: np.ndarray, closed: bool):
    """Vertices and triangles of contours swept through the given (cos, sin) turns."""
    profile = np.concatenate(contours)
    rings = len(turns)
    # Vertex (k, s): profile point k at turn s.
    x, y = profile[:, 0], profile[:, 1]
    vertices = np.stack(
        [np.outer(turns[:, 0], x), np.outer(turns[:, 1], x), np.broadcast_to(y, (rings, len(x)))],
        axis=-1,
    ).reshape(-1, 3)
    return vertices, _swept(contours, vertices, rings, closed=closed, shorter=False)


def _swept(contours, vertices: np.ndarray, rings: int, *, closed: bool, shorter: bool):
    """The triangles of contours swept through ``rings`` layers of vertices (layer
    ``s`` holds every contour's points in turn): two a side quad, split from an edge's
    first point below to its second above, or (``shorter``) along the quad's shorter
    diagonal, that one on a tie; the last layer joined to the first when ``closed``,
    else both capped."""
    from manifold3d import triangulate

    count = sum(len(c) for c in contours)
    triangles = []
    start = 0
    for contour in contours:
        n = len(contour)
        a = start + np.arange(n)
        b = start + (np.arange(n) + 1) % n
        for s in range(rings if closed else rings - 1):
            lo, hi = s * count, (s + 1) % rings * count
            one = [np.stack([a + lo, b + lo, b + hi], 1), np.stack([a + lo, b + hi, a + hi], 1)]
            if shorter:
                rising = np.linalg.norm(vertices[a + lo] - vertices[b + hi], axis=1)
                falling = np.linalg.norm(vertices[b + lo] - vertices[a + hi], axis=1)
                two = [np.stack([a + lo, b + lo, a + hi], 1), np.stack([b + lo, b + hi, a + hi], 1)]
                first = (rising <= falling)[:, None]
                one = [np.where(first, x, y) for x, y in zip(one, two)]
            triangles += one
        start += n
    if not closed:
        cap = np.asarray(triangulate(contours), np.int64)
        triangles += [cap[:, ::-1], cap + (rings - 1) * count]
    return np.concatenate(triangles)
