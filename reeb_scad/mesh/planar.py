"""2D subtrees to manifold3d cross-sections, as OpenSCAD 2021.01 evaluates them.

A 2D node (``square``, ``circle``, ``polygon``, ``offset``, ``projection``,
``text``, ...) and the unions, booleans, hulls and transforms above it
evaluate to one :class:`manifold3d.CrossSection` in the frame of the
extrusion that reads it.  Polygons are read by the even-odd rule, as
OpenSCAD reads them; circles get OpenSCAD's points
(:mod:`reeb_scad.mesh.tessellation`).  A 2D transform is the ``x, y`` rows of
the 4x4 matrix (OpenSCAD drops ``z``).
"""

from __future__ import annotations

import math

import numpy as np

from reeb_scad.csg.tree import UNIONS, Node
from reeb_scad.errors import UnsupportedError
from reeb_scad.mesh import tessellation
from reeb_scad.scad.builtin_functions import cos_degrees
from reeb_scad.values import to_float

#: Nodes that make 2D geometry from nothing or from 2D children.
PLANAR = frozenset({"square", "circle", "polygon", "text", "offset", "projection"})


def fragments_of(node: Node, r: float) -> int:
    """The fragments of a circle of radius ``r`` under the node's ``$fn``, ``$fs``, ``$fa``."""
    return tessellation.fragments(r, *tessellation.parameters(node))


def cross_section(mesher, node: Node):
    """The node's 2D geometry as a CrossSection (``None`` where OpenSCAD has none)."""
    if node.modifier == "%":
        return None
    if node.name in _PRIMITIVES:
        return _primitive(mesher, node)
    if node.name in ("projection", "multmatrix"):
        return _from_one(mesher, node)
    return _combined(mesher, node)


_PRIMITIVES = ("square", "circle", "polygon", "text", "import")


def _primitive(mesher, node: Node):
    """A shape of its own: a square, circle, polygon, text or 2D file."""
    from manifold3d import CrossSection

    name = node.name
    if name == "square":
        size = [to_float(s) for s in node.param("size")]
        if min(size) <= 0:
            return CrossSection()
        return CrossSection.square(size, bool(node.param("center")))
    if name == "circle":
        r = to_float(node.param("r"))
        if not r > 0:
            return CrossSection()
        return CrossSection([tessellation.circle(r, fragments_of(node, r))])
    if name == "polygon":
        return fixed_point(_polygon(node))
    if name == "text":
        from reeb_scad.mesh.text import text_outline

        return fixed_point(text_outline(node))
    # import(): the 2D files, DXF and SVG
    suffix = str(node.param("file")).rsplit(".", 1)[-1].lower()
    if suffix == "dxf":
        return _dxf(mesher, node)
    if suffix == "svg":
        from reeb_scad.mesh.svg import svg_shape

        return svg_shape(node, mesher._warn)
    raise UnsupportedError(f"import() of .{suffix} files is not supported", node.pos)


def _from_one(mesher, node: Node):
    """A projection of the node's 3D children, or its 2D children transformed."""
    name = node.name
    if name == "projection":
        solid = mesher.united(node, 3)
        if solid is None:
            return None
        if node.param("cut"):
            return solid.slice(0.0).simplify(1e-9)  # not where a cut crossed a split face
        return fixed_point(solid.project().simplify(1e-9))
    # multmatrix(): its xy part
    inner = mesher.united(node, 2)
    m = node.param("m")
    affine = np.array([[to_float(m[i][j]) for j in (0, 1, 3)] for i in (0, 1)])
    if inner is None or not np.isfinite(affine).all() or np.linalg.det(affine[:, :2]) == 0:
        return None
    return inner.transform(affine)


def _combined(mesher, node: Node):
    """The node's 2D children combined: a union, boolean, hull, sum, offset or resize."""
    from manifold3d import CrossSection, OpType

    name = node.name
    if name in UNIONS:
        return mesher.united(node, 2)
    parts = mesher.parts(node, 2)
    if not parts:
        return None
    if name == "difference":
        if len(parts) == 1:
            return parts[0]
        return fixed_point(parts[0] - CrossSection.batch_boolean(parts[1:], OpType.Add))
    if name == "intersection":
        if len(parts) == 1:
            return parts[0]
        return fixed_point(CrossSection.batch_boolean(parts, OpType.Intersect))
    if name == "hull":
        return CrossSection.batch_hull(parts)
    if name == "minkowski":
        return fixed_point(_minkowski(node, parts))
    if name == "offset":
        return fixed_point(_offset(node, mesher.united(node, 2)))
    if name == "resize":
        return _resized(node, CrossSection.batch_boolean(parts, OpType.Add))
    raise UnsupportedError(f"{node.call or name}() is not supported in 2D", node.pos)


#: OpenSCAD hands 2D geometry to Clipper in fixed point, 2^16 steps a unit.
CLIPPER_SCALE = 2.0**16


def fixed_point(shape):
    """The shape with its points cut to OpenSCAD's fixed point (toward zero, 2^-16).

    What OpenSCAD 2021.01 passes through Clipper comes back so: the union,
    difference or intersection of two or more shapes, a polygon, an offset,
    a Minkowski sum, text and a projection; one shape alone, a hull and a
    transform do not (``square(1/3)`` stays ``0.333333``; with a second
    square it is ``0.333328``).
    """
    from manifold3d import CrossSection

    if shape is None or shape.is_empty():
        return shape
    polygons = []
    for p in shape.to_polygons():
        cleaned = clean_polygon(np.trunc(np.asarray(p) * CLIPPER_SCALE))
        if len(cleaned) >= 3:
            polygons.append(cleaned / CLIPPER_SCALE)
    return CrossSection(polygons)


def clean_polygon(points: np.ndarray) -> np.ndarray:
    """Clipper 6's ``CleanPolygon`` (pyclipper's, the same Clipper 6.4.2), which OpenSCAD
    runs on every Clipper result: the points, in fixed-point units, without those within
    1.415 units of the point before them or of the line through their neighbours.

    >>> clean_polygon(np.array([[0, 0], [5, 0], [10, 0], [10, 10], [0, 10.0]])).tolist()
    [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]
    """
    import pyclipper

    if len(points) < 3:
        return points[:0]
    cleaned = pyclipper.CleanPolygon(points.astype(np.int64).tolist())
    return np.array(cleaned, float).reshape(-1, 2)


def _dxf(mesher, node: Node):
    """A DXF drawing (:mod:`reeb_scad.mesh.dxf`); a missing file warns, as OpenSCAD does."""
    from reeb_scad.mesh.dxf import dxf_shape
    from reeb_scad.mesh.shapes import file_of

    if not file_of(node).is_file():
        mesher._warn(f"Can't open DXF file '{node.param('file')}'.", node.pos)
        return None
    return dxf_shape(node, mesher._warn)


def _polygon(node: Node):
    from manifold3d import CrossSection

    points = node.param("points")
    if type(points) is not tuple or not points:
        return CrossSection()
    try:
        array = np.array([[to_float(c) for c in p[:2]] for p in points], float)
    except (TypeError, ValueError, IndexError):
        return CrossSection()
    paths = node.param("paths")
    if type(paths) is not tuple:
        loops = [array]
    else:
        loops = []
        for path in paths:
            indices = [int(to_float(i)) for i in path if 0 <= to_float(i) < len(array)]
            if len(indices) >= 3:
                loops.append(array[indices])
    loops = [loop for loop in loops if np.isfinite(loop).all() and len(loop) >= 3]
    return CrossSection.even_odd(loops) if loops else CrossSection()


def _offset(node: Node, shape):
    """``offset(r)`` rounds corners as OpenSCAD's Clipper does (:func:`_round_offset`);
    ``delta`` keeps corners sharp or, with ``chamfer``, cuts them."""
    from manifold3d import JoinType

    if node.param("r") is not None:
        r = to_float(node.param("r"))
        if r == 0 or shape.is_empty():
            return shape
        return _round_offset(shape, r, fragments_of(node, abs(r)))
    delta = to_float(node.param("delta"))
    if delta == 0:
        return shape
    join = JoinType.Square if node.param("chamfer") else JoinType.Miter
    return shape.offset(delta, join, 1e6)


def _round_offset(shape, delta: float, n: int):
    """The outline moved by ``delta`` with round joins, as Clipper 6 makes them for the
    arc tolerance OpenSCAD asks, ``|delta| (1 - cos(180 / n))``.

    At a convex corner the arc starts on the first edge's normal and turns by a
    fixed step (a turn of ``steps`` of them is a full circle) as many times as
    the corner's angle holds, rounded; then it ends on the second edge's normal.
    A concave corner gets its point and both normals' ends; the loops that makes
    fall away in the union by the positive rule.  All of it in OpenSCAD's fixed
    point: the outline cut to 2^-16 steps, each new point rounded to one.
    """
    from manifold3d import CrossSection

    delta = delta * CLIPPER_SCALE
    # OpenSCAD's degree cosine: cos(30) is sqrt(3) / 2 to the last bit, and a corner
    # of 1.5 steps rounds down, not up, as it does there.
    tolerance = min(abs(delta) * (1 - cos_degrees(180 / n)), abs(delta) * 0.25)
    steps = math.pi / math.acos(1 - tolerance / abs(delta))
    steps = min(steps, abs(delta) * math.pi)
    step_sin, step_cos = math.sin(2 * math.pi / steps), math.cos(2 * math.pi / steps)
    if delta < 0:
        step_sin = -step_sin
    per_radian = steps / (2 * math.pi)
    paths = []
    for contour in shape.to_polygons():
        points = np.trunc(np.asarray(contour, float) * CLIPPER_SCALE)
        if len(points) < 3:
            continue
        edges = np.roll(points, -1, axis=0) - points
        lengths = np.hypot(edges[:, 0], edges[:, 1])
        normals = np.column_stack([edges[:, 1], -edges[:, 0]]) / lengths[:, None]
        out = []
        for j in range(len(points)):
            k = j - 1
            nk, nj, p = normals[k], normals[j], points[j]
            sin_a = nk[0] * nj[1] - nj[0] * nk[1]
            cos_a = nk[0] * nj[0] + nk[1] * nj[1]
            if abs(sin_a * delta) < 1.0 and cos_a > 0:
                out.append(p + nk * delta)
                continue
            sin_a = max(-1.0, min(1.0, sin_a))
            if sin_a * delta < 0:
                out += [p + nk * delta, p, p + nj * delta]
                continue
            count = max(int(math.floor(per_radian * abs(math.atan2(sin_a, cos_a)) + 0.5)), 1)
            x, y = nk
            for _ in range(count):
                out.append(p + np.array([x, y]) * delta)
                x, y = x * step_cos - step_sin * y, x * step_sin + y * step_cos
            out.append(p + nj * delta)
        paths.append(_round_half_away(np.array(out)) / CLIPPER_SCALE)
    return CrossSection(paths) if paths else CrossSection()


def _round_half_away(x):
    return np.sign(x) * np.floor(np.abs(x) + 0.5)


def _minkowski(node: Node, parts):
    """The Minkowski sum of 2D shapes, exactly: each shape cut into convex pieces (itself
    when convex, else its triangles), and the union of the hulls of the sums of the
    vertices of every two pieces (a sum distributes over unions)."""
    from manifold3d import CrossSection, OpType

    parts = [p for p in parts if not p.is_empty()]  # OpenSCAD skips empty ones
    if not parts:
        return None
    total = parts[0]
    for other in parts[1:]:
        sums = [
            CrossSection.hull_points((a[:, None, :] + b[None, :, :]).reshape(-1, 2))
            for a in _convex_pieces(total)
            for b in _convex_pieces(other)
        ]
        if len(sums) == 1:
            total = sums[0]
        else:  # without the points left on straight sides where pieces met, as Clipper's
            total = CrossSection.batch_boolean(sums, OpType.Add).simplify(1e-9)
    return total


def _convex_pieces(shape) -> list[np.ndarray]:
    """The vertices of convex pieces that make up ``shape``: itself, or its triangles."""
    from manifold3d import triangulate

    polygons = [np.asarray(p, float) for p in shape.to_polygons()]
    points = np.concatenate(polygons)
    if _is_convex(shape):
        return [points]
    return [points[t] for t in np.asarray(triangulate(polygons)).reshape(-1, 3)]


def _is_convex(shape) -> bool:
    hull = shape.hull().area()
    return abs(hull - shape.area()) <= 1e-9 * max(hull, 1.0)


def _resized(node: Node, shape):
    if shape.is_empty():
        return shape
    low_x, low_y, high_x, high_y = shape.bounds()
    size = [high_x - low_x, high_y - low_y]
    newsize = [to_float(s) for s in node.param("newsize")[:2]]
    auto = node.param("auto")[:2]
    factors = [newsize[a] / size[a] if newsize[a] > 0 and size[a] else 1.0 for a in range(2)]
    largest = max(range(2), key=lambda a: (newsize[a], -a))
    scale = [factors[a] if not auto[a] or newsize[a] > 0 else factors[largest] for a in range(2)]
    return shape.scale(scale)
