"""A model to a closed triangle mesh with manifold3d (float64 vertices).

Two routes: :func:`mesh_boxes` unites the model's boxes; :func:`mesh_tree`
evaluates its CSG tree with manifold3d's own booleans and transforms, an
evaluation independent of the exact one in :mod:`reeb_scad.csg.boxes`.
:func:`mesh_model` takes the tree wherever it cuts or turns, so that the
mesh method is a second opinion on the booleans, not a copy of them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reeb_scad.csg.boxes import REACH
from reeb_scad.csg.tree import IDENTITY, UNIONS, Node
from reeb_scad.errors import UnsupportedError
from reeb_scad.mesh.surface import TriangleMesh, validated_mesh
from reeb_scad.values import add, divide, multiply, to_float


@dataclass(frozen=True)
class Meshed:
    mesh: TriangleMesh
    volume: float
    parts: int  # connected components of the surface


def mesh_boxes(boxes: np.ndarray) -> Meshed:
    """The boundary of the union of ``boxes`` (n, 2, 3), as one triangle mesh.

    Boxes touching only along an edge or at a corner come out as separate
    parts, as connectivity through area requires.
    """
    from manifold3d import Manifold, OpType

    parts = [_cube(np.where(_CORNERS, hi, lo), False) for lo, hi in boxes]
    union = Manifold.batch_boolean(parts, OpType.Add) if len(parts) > 1 else parts[0]
    return _meshed(union, "the union's mesh")


def mesh_tree(tree: Node) -> Meshed:
    """The boundary of what a CSG tree of cubes evaluates to, by manifold3d's booleans.

    Examples
    --------
    >>> from reeb_scad.api import parse_tree
    >>> tree = parse_tree("difference() { cube(3); translate([1, 1, -1]) cube([1, 1, 5]); }").tree
    >>> meshed = mesh_tree(tree)
    >>> meshed.volume, meshed.parts, meshed.mesh.euler_characteristic()
    (24.0, 1, 0)
    """
    from manifold3d import Manifold

    solid = _manifold(tree, IDENTITY)
    return _meshed(solid if solid is not None else Manifold(), "the CSG tree's mesh")


def mesh_model(model) -> Meshed:
    """The model's mesh, made once: from its tree where the tree cuts or turns, else its boxes."""
    if "mesh" not in model.derived:
        tree = model.tree
        if tree is not None and _cuts_or_turns(tree):
            model.derived["mesh"] = mesh_tree(tree)
        else:
            model.derived["mesh"] = mesh_boxes(model.boxes)
    return model.derived["mesh"]


def _meshed(solid, where: str) -> Meshed:
    raw = solid.to_mesh64()
    vertices = np.asarray(raw.vert_properties, dtype=np.float64)[:, :3]
    triangles = np.asarray(raw.tri_verts, dtype=np.int64).reshape(-1, 3)
    mesh = validated_mesh(vertices, triangles, where)
    return Meshed(mesh, float(solid.volume()), int(mesh.components().max()) + 1)


def _cuts_or_turns(tree: Node) -> bool:
    stack = [tree]
    while stack:
        node = stack.pop()
        if node.name in ("difference", "intersection", "hull", "resize"):
            return True
        if node.name == "multmatrix":
            m = node.param("m")
            if tuple(tuple(row[:3]) for row in m[:3]) != ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
                return True
        stack.extend(node.children)
    return False


# The corners of a box, vertex x + 2y + 4z, and its triangles facing out.
_CORNERS = np.array([[x, y, z] for z in (0, 1) for y in (0, 1) for x in (0, 1)], bool)
_FACES = np.array(
    [[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4],
     [2, 6, 7], [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]],
    np.uint32,
)  # fmt: skip


def _cube(vertices: np.ndarray, mirrored: bool):
    """A Manifold of a cube's eight vertices (as ``_CORNERS`` orders them), exactly there."""
    from manifold3d import Manifold, Mesh64

    faces = _FACES[:, ::-1] if mirrored else _FACES
    return Manifold(Mesh64(np.ascontiguousarray(vertices, np.float64), faces.copy()))


def _manifold(node: Node, matrix):
    """The node's solid as a Manifold, or None where OpenSCAD has no geometry (skipped).

    ``matrix`` is the exact product of the transforms above; each cube's
    corners go through it exactly and are rounded once, as the exact route
    rounds them, so that both meshes meet where the exact solids meet.
    """
    from manifold3d import Manifold, OpType

    if node.modifier == "%":
        return None
    name = node.name
    if name == "cube":
        size = node.param("size")
        if min(size) <= 0:
            return Manifold()
        low = [divide(-s, 2) for s in size] if node.param("center") else [0, 0, 0]
        corners = [
            [_row(matrix, i, [lo + s * c for lo, s, c in zip(low, size, corner)]) for i in range(3)]
            for corner in _CORNERS.tolist()
        ]
        turn = np.array([[float(e) for e in row[:3]] for row in matrix[:3]])
        return _cube(np.array(corners, np.float64), np.linalg.det(turn) < 0)
    if name == "multmatrix":
        m = node.param("m")
        floats = np.array(m, dtype=np.float64)
        if not np.isfinite(floats).all() or np.linalg.det(floats[:3, :3]) == 0:
            return None
        return _united(node, _product(matrix, m))
    if name in UNIONS:
        return _united(node, matrix)
    if name == "resize":
        return _resized(node, matrix)
    parts = [p for p in (_manifold(child, matrix) for child in node.children) if p is not None]
    if not parts:
        return None
    if name == "hull":
        return Manifold.batch_hull(parts)
    if name == "difference":
        if len(parts) == 1:
            return parts[0]
        return parts[0] - Manifold.batch_boolean(parts[1:], OpType.Add)
    if name == "intersection":
        return Manifold.batch_boolean(parts, OpType.Intersect)
    raise UnsupportedError(f"{node.call or name}() is not a box; {REACH}", node.pos)


def _row(matrix, i: int, point) -> float:
    """Coordinate ``i`` of ``matrix`` times ``point``, exact, then rounded once."""
    total = matrix[i][3]
    for j in range(3):
        if matrix[i][j] != 0:
            total = add(total, multiply(matrix[i][j], point[j]))
    return to_float(total)


def _product(a, b) -> tuple:
    return tuple(
        tuple(_sum(multiply(a[i][k], b[k][j]) for k in range(4)) for j in range(4))
        for i in range(4)
    )


def _sum(terms):
    total = 0
    for term in terms:
        total = add(total, term)
    return total


def _united(node: Node, matrix):
    from manifold3d import Manifold, OpType

    parts = [p for p in (_manifold(child, matrix) for child in node.children) if p is not None]
    if not parts:
        return None
    return parts[0] if len(parts) == 1 else Manifold.batch_boolean(parts, OpType.Add)


def _resized(node: Node, matrix):
    """OpenSCAD's resize: scale about the origin, new size over old, ``auto`` by the largest.

    The children are meshed where they are, the scale is found from their
    bounding box, and they are meshed again under it.
    """
    inner = _united(node, IDENTITY)
    if inner is None or inner.is_empty():
        return inner
    box = inner.bounding_box()
    size = [box[a + 3] - box[a] for a in range(3)]
    newsize = [float(s) for s in node.param("newsize")]
    auto = node.param("auto")
    largest = max(range(3), key=lambda a: (newsize[a], -a))
    factors = [newsize[a] / size[a] if newsize[a] > 0 and size[a] else 1.0 for a in range(3)]
    scale = [
        factors[a] if not auto[a] or newsize[a] > 0 else factors[largest] for a in range(3)
    ]
    scaled = ((scale[0], 0, 0, 0), (0, scale[1], 0, 0), (0, 0, scale[2], 0), (0, 0, 0, 1))
    return _united(node, _product(matrix, scaled))
