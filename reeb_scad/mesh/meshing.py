"""A model to a closed triangle mesh with manifold3d (float64 vertices).

Two routes: :func:`mesh_boxes` unites the model's boxes; :func:`mesh_tree`
meshes its CSG tree, every node of it, with OpenSCAD's tessellation
(:mod:`reeb_scad.mesh.tessellation`) and manifold3d's own booleans and
transforms, an evaluation independent of the exact one in
:mod:`reeb_scad.csg.boxes`.  :func:`mesh_model` takes the tree for a model
that is not boxes, and wherever a box tree cuts or turns, so that on boxes
the mesh method is a second opinion on the booleans, not a copy of them.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from reeb_scad.csg.tree import IDENTITY, UNIONS, Node
from reeb_scad.errors import BadValueError, Diagnostic, UnsupportedError
from reeb_scad.mesh import extrusion
from reeb_scad.mesh.dxf import dxf_shape
from reeb_scad.mesh.planar import PLANAR, cross_section, fixed_point
from reeb_scad.mesh.shapes import IMPORTS_2D, PRIMITIVES, file_of
from reeb_scad.mesh.surface import TriangleMesh, validated_mesh, welded
from reeb_scad.values import add, divide, multiply, to_float

#: Primitives whose solid depends on their parameters alone: made once for each set.
_SHARED = frozenset({"sphere", "cylinder"})

#: Nodes that make 3D geometry from nothing or from 2D children.
SOLIDS = frozenset(
    {"cube", "sphere", "cylinder", "polyhedron", "surface", "linear_extrude", "rotate_extrude"}
)


@dataclass(frozen=True)
class Meshed:
    mesh: TriangleMesh
    volume: float
    parts: int  # connected components of the surface
    warnings: tuple[Diagnostic, ...] = ()  # what meshing skipped, as OpenSCAD warns of it


def mesh_boxes(boxes: np.ndarray) -> Meshed:
    """The boundary of the union of ``boxes`` (n, 2, 3), as one triangle mesh.

    Boxes touching only along an edge or at a corner come out as separate
    parts, as connectivity through area requires.
    """
    from manifold3d import Manifold, OpType

    parts = [_cube(np.where(_CORNERS, hi, lo), False) for lo, hi in boxes]
    union = Manifold.batch_boolean(parts, OpType.Add) if len(parts) > 1 else parts[0]
    return _meshed(union, "the union's mesh")


def mesh_tree(tree: Node, file: str | None = None) -> Meshed:
    """The boundary of what a CSG tree evaluates to, meshed as OpenSCAD 2021.01 meshes it.

    Every geometric node is read (:class:`_Mesher`): cubes exactly, curved
    primitives with OpenSCAD's tessellation, 2D subtrees as cross-sections
    (:mod:`reeb_scad.mesh.planar`), booleans, hulls and Minkowski sums by
    manifold3d.  What OpenSCAD warns of and skips (a 2D child of a 3D
    operation) is warned of and skipped; a model with no 3D geometry is an
    error, as OpenSCAD's export refuses it.

    Examples
    --------
    >>> from reeb_scad.api import parse_tree
    >>> tree = parse_tree("difference() { cube(3); translate([1, 1, -1]) cube([1, 1, 5]); }").tree
    >>> meshed = mesh_tree(tree)
    >>> meshed.volume, meshed.parts, meshed.mesh.euler_characteristic()
    (24.0, 1, 0)
    >>> ball = mesh_tree(parse_tree("sphere(1, $fn=8);").tree)
    >>> len(ball.mesh.vertices), round(ball.volume, 4)  # 4 rings of 8
    (32, 3.229)
    """
    mesher = _Mesher(file)
    if mesher.dimension(tree) == 2:
        raise BadValueError(
            'the model is 2D: a Reeb graph needs a 3D object (OpenSCAD: "Current top level '
            'object is not a 3D object")',
            file=file,
        )
    solid = mesher.solid(tree, IDENTITY)
    if solid is None or solid.is_empty():
        empty = BadValueError(
            'the model is empty: it has no 3D geometry (OpenSCAD: "Current top level object '
            'is empty")',
            file=file,
        )
        empty.warnings = tuple(mesher.warnings)  # what was skipped may be why
        raise empty
    meshed = _meshed(solid, "the CSG tree's mesh", snap=True)
    return dataclasses.replace(meshed, warnings=tuple(mesher.warnings))


def mesh_model(model) -> Meshed:
    """The model's mesh, made once: from its tree where the tree is not only a union of
    boxes, else from its boxes."""
    if "mesh" not in model.derived:
        tree = model.tree
        if tree is not None and (model.curved is not None or _cuts_or_turns(tree)):
            model.derived["mesh"] = mesh_tree(tree, model.file)
        else:
            model.derived["mesh"] = mesh_boxes(model.boxes)
    return model.derived["mesh"]


def _meshed(solid, where: str, snap: bool = False) -> Meshed:
    raw = solid.to_mesh64()
    vertices = np.asarray(raw.vert_properties, dtype=np.float64)[:, :3]
    triangles = np.asarray(raw.tri_verts, dtype=np.int64).reshape(-1, 3)
    if snap:
        vertices = snapped(vertices)
    vertices, triangles = welded(vertices, triangles)
    mesh = validated_mesh(vertices, triangles, where)
    return Meshed(mesh, float(solid.volume()), int(mesh.components().max()) + 1)


#: Coordinates closer than this (times the model's size) are one coordinate.
SNAP = 1e-12


def snapped(vertices: np.ndarray) -> np.ndarray:
    """Vertices with each coordinate that differs from another by rounding alone made equal.

    manifold3d computes a cut point on an edge from both its ends, so a point
    on a horizontal edge may come out an ulp above or below it: a tie of
    OpenSCAD's exact mesh (CGAL) broken, and a critical height split in two.
    Per axis, values within ``SNAP`` times the model's size of the first of
    their run take the run's most common value (manifold3d's own precision is
    ``1e-12`` relative).

    >>> snapped(np.array([[0.0, 0, 1], [1, 0, 1 + 2e-16], [2, 0, 1], [3, 0, 1.5]]))[:, 2].tolist()
    [1.0, 1.0, 1.0, 1.5]
    """
    if not len(vertices):
        return vertices
    out = vertices.copy()
    tol = SNAP * max(1.0, float(np.abs(vertices).max()))
    for axis in range(3):
        values, inverse, counts = np.unique(
            vertices[:, axis], return_inverse=True, return_counts=True
        )
        if len(values) < 2 or np.diff(values).min() > tol:
            continue
        run = np.zeros(len(values), np.int64)  # the run each distinct value is in
        start = 0
        for i in range(1, len(values)):
            if values[i] - values[start] > tol:
                start = i
            run[i] = start
        # The most common value of each run (the first, among equals).
        order = np.lexsort((np.arange(len(values)), -counts, run))
        best = np.full(len(values), -1)
        best[run[order][::-1]] = order[::-1]
        out[:, axis] = values[best[run]][inverse.ravel()]
    return out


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


class _Mesher:
    """Walks a CSG tree to manifold3d solids (3D) and cross-sections (2D).

    A node's dimension is its first child's that has one, as OpenSCAD
    decides it; children of the other dimension are warned of and skipped.
    ``matrix`` is the exact product of the transforms above a 3D node: a
    cube's corners go through it exactly and are rounded once, as the exact
    route rounds them, so that both meshes meet where the exact solids meet;
    other primitives are made in their own frame and moved by its rounding.
    """

    def __init__(self, file: str | None) -> None:
        self.file = file
        self.warnings: list[Diagnostic] = []
        self._dimensions: dict[int, int | None] = {}
        self._shared: dict[tuple, object] = {}

    def _primitive(self, node: Node):
        """A primitive's solid in its own frame; spheres and cylinders made once for each
        set of parameters (a plate of 10^4 equal holes meshes one cylinder)."""
        if node.name not in _SHARED:
            return PRIMITIVES[node.name](self, node)
        key = (node.name, node.params)
        if key not in self._shared:
            self._shared[key] = PRIMITIVES[node.name](self, node)
        return self._shared[key]

    def dimension(self, node: Node) -> int | None:
        """2 or 3 for the geometry the node makes, ``None`` for none at all."""
        key = id(node)
        if key not in self._dimensions:
            self._dimensions[key] = self._dimension(node)
        return self._dimensions[key]

    def _dimension(self, node: Node) -> int | None:
        name = node.name
        if name in PLANAR:
            return 2
        if name in SOLIDS:
            return 3
        if name == "import":
            return 2 if str(node.param("file")).lower().endswith(IMPORTS_2D) else 3
        for child in node.children:
            found = self.dimension(child)
            if found is not None:
                return found
        return None

    def parts(self, node: Node, dimension: int, matrix=IDENTITY) -> list:
        """The children's geometry, those of the node's own dimension; others warned of."""
        found = []
        mixed = False
        for child in node.children:
            if child.modifier == "%":
                continue
            own = self.dimension(child)
            if own is None:
                continue
            if own != dimension:
                mixed = True
                message = f"Ignoring {own}D child object for {dimension}D operation"
                self._warn(message, child.pos or node.pos)
                continue
            part = self.solid(child, matrix) if dimension == 3 else cross_section(self, child)
            if part is not None:
                found.append(part)
        if mixed and node.name in UNIONS:
            self._warn("Mixing 2D and 3D objects is not supported", node.pos)
        return found

    def united(self, node: Node, dimension: int, matrix=IDENTITY):
        """The union of the children of the node's dimension, ``None`` when there are none."""
        from manifold3d import CrossSection, Manifold, OpType

        parts = self.parts(node, dimension, matrix)
        if not parts:
            return None
        if len(parts) == 1:
            return parts[0]
        if dimension == 2:
            return fixed_point(CrossSection.batch_boolean(parts, OpType.Add))
        return Manifold.batch_boolean(parts, OpType.Add)

    def solid(self, node: Node, matrix):
        """The node's 3D geometry as a Manifold, or ``None`` where it has none."""
        from manifold3d import Manifold, OpType

        if node.modifier == "%":
            return None
        name = node.name
        if name == "cube":
            return _box(node, matrix)
        if name == "multmatrix":
            m = node.param("m")
            floats = np.array(m, dtype=np.float64)
            if not np.isfinite(floats).all() or np.linalg.det(floats[:3, :3]) == 0:
                return None
            return self.united(node, 3, _product(matrix, m))
        if name in UNIONS:
            return self.united(node, 3, matrix)
        if name == "resize":
            return self._resized(node, matrix)
        if name in PRIMITIVES:
            local = self._primitive(node)
            return None if local is None else local.transform(_affine(matrix))
        if name in ("linear_extrude", "rotate_extrude"):
            if node.param("file") is not None:  # a DXF drawing, not the children
                if not file_of(node).is_file():  # OpenSCAD: nothing, and a warning
                    self._warn(f"Can't open DXF file '{node.param('file')}'.", node.pos)
                    return None
                shape = dxf_shape(node, self._warn)
            else:
                shape = self.united(node, 2)
            if shape is None or shape.is_empty():
                return None
            extrude = extrusion.linear if name == "linear_extrude" else extrusion.rotational
            local = extrude(node, shape, self._warn)
            return None if local is None else local.transform(_affine(matrix))
        if name == "hull":
            return self._hull(node, matrix)
        if name == "minkowski":  # in its own frame: a sum of moved parts moves twice
            total = _minkowski(self.parts(node, 3))
            return total.transform(_affine(matrix)) if total is not None else None
        parts = self.parts(node, 3, matrix)
        if not parts:
            return None
        if name == "difference":
            if len(parts) == 1:
                return parts[0]
            return parts[0] - Manifold.batch_boolean(parts[1:], OpType.Add)
        if name == "intersection":
            return Manifold.batch_boolean(parts, OpType.Intersect)
        raise UnsupportedError(f"{node.call or name}() cannot be meshed", node.pos)

    def _hull(self, node: Node, matrix):
        """The hull of the children's points: a polyhedron's own points, closed or not
        (``hull() polyhedron(points, [[0, 1, ...]])`` is a common idiom)."""
        from manifold3d import Manifold

        points = [p for child in node.children for p in self._points(child, matrix)]
        points = [p for p in points if len(p)]
        if not points:
            return None
        return Manifold.hull_points(np.concatenate(points))

    def _points(self, node: Node, matrix) -> list[np.ndarray]:
        if node.modifier == "%" or self.dimension(node) != 3:
            return []
        if node.name == "polyhedron":
            points = node.param("points")
            try:
                local = np.array([[to_float(c) for c in p] for p in points], float)
            except (TypeError, ValueError):
                local = np.zeros((0, 3))
            if local.ndim != 2 or local.shape[1:] != (3,) or not np.isfinite(local).all():
                return []
            affine = _affine(matrix)
            return [local @ affine[:, :3].T + affine[:, 3]]
        if node.name in UNIONS:
            return [p for child in node.children for p in self._points(child, matrix)]
        if node.name == "multmatrix":
            m = node.param("m")
            if not np.isfinite(np.array(m, dtype=np.float64)).all():
                return []
            inner = _product(matrix, m)
            return [p for child in node.children for p in self._points(child, inner)]
        solid = self.solid(node, matrix)
        if solid is None or solid.is_empty():
            return []
        return [np.asarray(solid.to_mesh64().vert_properties, float)[:, :3]]

    def _resized(self, node: Node, matrix):
        """OpenSCAD's resize: scale about the origin, new size over old, ``auto`` by the largest.

        The children are meshed where they are, the scale is found from their
        bounding box, and they are meshed again under it.
        """
        inner = self.united(node, 3)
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
        return self.united(node, 3, _product(matrix, scaled))

    def _warn(self, message: str, pos) -> None:
        self.warnings.append(Diagnostic(message, pos, self.file))


def _box(node: Node, matrix):
    """A cube, its corners moved by the exact matrix and rounded once."""
    from manifold3d import Manifold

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


def _minkowski(parts):
    """The Minkowski sum of the parts that are not empty, as OpenSCAD skips those.

    Two convex parts sum to the hull of the sums of their vertices, as
    OpenSCAD computes it; manifold3d's own sum, for the rest, adds up pairs of
    faces, which took minutes on a frustum and a ball of 48 segments.
    """
    from manifold3d import Manifold

    parts = [p for p in parts if not p.is_empty()]
    if not parts:
        return None
    total = parts[0]
    for other in parts[1:]:
        if _is_convex(total) and _is_convex(other):
            a, b = (np.asarray(p.to_mesh().vert_properties)[:, :3] for p in (total, other))
            total = Manifold.hull_points((a[:, None, :] + b[None, :, :]).reshape(-1, 3))
        else:
            total = total.minkowski_sum(other)
    return total


def _is_convex(solid) -> bool:
    hull = solid.hull().volume()
    return abs(hull - solid.volume()) <= 1e-9 * max(hull, 1.0)


def _affine(matrix) -> np.ndarray:
    """The top three rows of an exact 4x4 matrix, rounded: manifold3d's 3x4 transform."""
    return np.array([[to_float(e) for e in row] for row in matrix[:3]], np.float64)


def _row(matrix, i: int, point) -> float:
    """Coordinate ``i`` of ``matrix`` times ``point``, exact, then rounded once."""
    total = matrix[i][3]
    for j in range(3):
        if matrix[i][j] != 0:
            total = add(total, multiply(matrix[i][j], point[j]))
    return to_float(total)


def _product(a, b) -> tuple:
    if a is IDENTITY or a == IDENTITY:  # the common case above the first transform
        return b
    return tuple(
        tuple(_sum(multiply(a[i][k], b[k][j]) for k in range(4)) for j in range(4))
        for i in range(4)
    )


def _sum(terms):
    total = 0
    for term in terms:
        total = add(total, term)
    return total
