"""The 3D primitives that are not boxes, as manifold3d solids in their own frame.

``sphere`` and ``cylinder`` take OpenSCAD's tessellation
(:mod:`reeb_scad.mesh.tessellation`); ``polyhedron`` takes OpenSCAD's face
order (clockwise seen from outside); ``import`` reads STL, OFF, OBJ, PLY,
3MF and AMF through trimesh; ``surface`` reads OpenSCAD's ``.dat`` height
maps and PNG images.  A solid that is not a closed, oriented surface is a positioned error.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from reeb_scad.csg.tree import Node
from reeb_scad.errors import BadValueError, UnsupportedError
from reeb_scad.mesh import tessellation
from reeb_scad.values import to_float

#: ``import`` of these files makes 2D geometry.
IMPORTS_2D = (".dxf", ".svg")


def manifold_of(vertices, triangles, node: Node, *, orient: bool = False):
    """A Manifold of triangles over vertices; equal vertices are merged, and triangles
    left with a repeated vertex dropped.  ``orient`` turns an inside-out result
    right way out.  Not a closed oriented surface: a positioned error."""
    from manifold3d import Manifold, Mesh64

    vertices = np.asarray(vertices, np.float64).reshape(-1, 3)
    triangles = np.asarray(triangles, np.int64).reshape(-1, 3)
    if not len(triangles):
        return None
    merged, inverse = np.unique(vertices, axis=0, return_inverse=True)
    triangles = inverse.ravel()[triangles]
    distinct = (
        (triangles[:, 0] != triangles[:, 1])
        & (triangles[:, 1] != triangles[:, 2])
        & (triangles[:, 0] != triangles[:, 2])
    )
    triangles = triangles[distinct]
    if orient and _signed_volume(merged, triangles) < 0:
        triangles = triangles[:, ::-1]
    try:
        solid = Manifold(Mesh64(merged, np.ascontiguousarray(triangles, np.uint64)))
    except Exception:  # manifold3d.ManifoldError: not an oriented 2-manifold
        solid = _reoriented(merged, triangles) if orient else None
    if solid is None:
        raise BadValueError(
            f"{node.call or node.name}() is not a closed surface: every edge must join "
            "exactly two faces, in opposite directions",
            node.pos,
        )
    return solid


def _reoriented(vertices: np.ndarray, triangles: np.ndarray):
    """A closed surface whose faces disagree on which side is out, made to agree (as
    OpenSCAD's CGAL accepts it), or ``None`` when it is not closed."""
    import trimesh
    from manifold3d import Manifold, Mesh64

    mesh = trimesh.Trimesh(vertices, triangles, process=False)
    if not mesh.is_watertight:
        return None
    trimesh.repair.fix_winding(mesh)
    faces = np.asarray(mesh.faces, np.int64)
    if _signed_volume(vertices, faces) < 0:
        faces = faces[:, ::-1]
    try:
        return Manifold(Mesh64(vertices, np.ascontiguousarray(faces, np.uint64)))
    except Exception:
        return None


def _signed_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    a, b, c = (vertices[triangles[:, i]] for i in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


def sphere(mesher, node: Node):
    r = to_float(node.param("r"))
    if not r > 0 or not np.isfinite(r):
        return None
    vertices, triangles = tessellation.sphere(
        r, tessellation.fragments(r, *tessellation.parameters(node))
    )
    return manifold_of(vertices, triangles, node)


def cylinder(mesher, node: Node):
    h, r1, r2 = (to_float(node.param(p)) for p in ("h", "r1", "r2"))
    if not (h > 0 and r1 >= 0 and r2 >= 0 and max(r1, r2) > 0):
        return None
    if not np.isfinite([h, r1, r2]).all():
        return None
    n = tessellation.fragments(max(r1, r2), *tessellation.parameters(node))
    vertices, triangles = tessellation.cylinder(h, r1, r2, bool(node.param("center")), n)
    return manifold_of(vertices, triangles, node)


def polyhedron(mesher, node: Node):
    """OpenSCAD's polyhedron: faces clockwise seen from outside, polygons triangulated."""
    points, faces = node.param("points"), node.param("faces")
    if type(points) is not tuple or type(faces) is not tuple or not points:
        return None
    try:
        vertices = np.array([[to_float(c) for c in p] for p in points], float)
    except (TypeError, ValueError):
        raise BadValueError("polyhedron(): points must be vectors of 3 numbers", node.pos) from None
    if vertices.ndim != 2 or vertices.shape[1] != 3 or not np.isfinite(vertices).all():
        raise BadValueError("polyhedron(): points must be vectors of 3 numbers", node.pos)
    triangles = []
    for face in faces:
        if type(face) is not tuple:
            continue
        loop = [int(to_float(i)) for i in face][::-1]  # counterclockwise seen from outside
        if any(not 0 <= i < len(vertices) for i in loop):
            raise BadValueError(
                f"polyhedron(): a face refers to point {max(loop)}, of {len(vertices)} points",
                node.pos,
            )
        triangles.extend(triangulate_face(vertices, loop))
    solid = manifold_of(vertices, triangles, node, orient=True)
    if solid is not None:
        crossing = crossing_faces(solid)
        if crossing is not None:
            a, b = crossing
            raise BadValueError(
                f"{node.call or 'polyhedron'}() intersects itself: two of its faces cross, near "
                f"({', '.join(f'{c:g}' for c in a)}) and ({', '.join(f'{c:g}' for c in b)})",
                node.pos,
            )
    return solid


def crossing_faces(solid):
    """Two faces of a closed mesh that meet though they share no vertex (their centres),
    or ``None``: by the separating-axis test on the pairs whose boxes meet."""
    from reeb_scad.contacts import touching_pairs

    mesh = solid.to_mesh64()
    vertices = np.asarray(mesh.vert_properties, float)[:, :3]
    triangles = np.asarray(mesh.tri_verts, np.int64).reshape(-1, 3)
    if len(triangles) < 4:
        return None
    corners = vertices[triangles]  # (m, 3, 3)
    pad = 1e-9 * max(1.0, float(np.abs(vertices).max()))
    boxes = np.stack([corners.min(axis=1) - pad, corners.max(axis=1) + pad], axis=1)
    pairs = touching_pairs(boxes).pairs
    if not len(pairs):
        return None
    shared = (triangles[pairs[:, 0], :, None] == triangles[pairs[:, 1], None, :]).any(axis=(1, 2))
    pairs = pairs[~shared]
    if not len(pairs):
        return None
    p, q = corners[pairs[:, 0]], corners[pairs[:, 1]]
    edges_p = np.roll(p, -1, axis=1) - p
    edges_q = np.roll(q, -1, axis=1) - q
    normal_p = np.cross(edges_p[:, 0], edges_p[:, 1])
    normal_q = np.cross(edges_q[:, 0], edges_q[:, 1])
    axes = [normal_p, normal_q]
    axes += [np.cross(edges_p[:, i], edges_q[:, j]) for i in range(3) for j in range(3)]
    # In-plane axes, for faces in one plane (a large flat face cut into triangles).
    axes += [np.cross(normal_p, edges_p[:, i]) for i in range(3)]
    axes += [np.cross(normal_q, edges_q[:, i]) for i in range(3)]
    separated = np.zeros(len(pairs), bool)
    for axis in axes:
        on_p = np.einsum("kij,kj->ki", p, axis)
        on_q = np.einsum("kij,kj->ki", q, axis)
        scale = np.linalg.norm(axis, axis=1) * pad
        separated |= (on_p.max(axis=1) < on_q.min(axis=1) - scale) | (
            on_q.max(axis=1) < on_p.min(axis=1) - scale
        )
    meeting = np.nonzero(~separated)[0]
    if not len(meeting):
        return None
    k = meeting[0]
    return tuple(p[k].mean(axis=0)), tuple(q[k].mean(axis=0))


def triangulate_face(vertices: np.ndarray, loop: list[int]) -> list[list[int]]:
    """Triangles of a face (a loop of vertex indices, counterclockwise seen from the
    side it faces), by its projection on its plane."""
    from manifold3d import triangulate

    if len(loop) < 3:
        return []
    if len(loop) == 3:
        return [loop]
    points = vertices[loop]
    # Newell's normal, then a basis of the face's plane that keeps its orientation.
    normal = np.cross(points, np.roll(points, -1, axis=0)).sum(axis=0)
    length = np.linalg.norm(normal)
    if length == 0:
        return []
    normal /= length
    u = np.cross(normal, [1.0, 0, 0] if abs(normal[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    w = np.cross(normal, u)
    flat = np.column_stack([points @ u, points @ w])
    return [[loop[i] for i in t] for t in np.asarray(triangulate([flat])).tolist()]


def import_(mesher, node: Node):
    """A 3D mesh file, found next to the file that imports it."""
    import trimesh

    path = file_of(node)
    if path.suffix.lower() in IMPORTS_2D:
        # Dimension inference sends these to the 2D route; a solid of one is a slip.
        raise UnsupportedError(f"import() of a {path.suffix} file is 2D, not a solid", node.pos)
    if not path.is_file():
        mesher._warn(f"Can't open import file '{path}', import() at line skipped", node.pos)
        return None
    if path.suffix.lower() == ".amf":
        return _amf(path, node)
    try:
        loaded = trimesh.load(str(path), force="mesh", process=False)
    except Exception:
        raise BadValueError(f"import(): cannot read the mesh file {path}", node.pos) from None
    if not isinstance(loaded, trimesh.Trimesh) or not len(loaded.faces):
        return None
    return manifold_of(loaded.vertices, loaded.faces, node, orient=True)


def _amf(path: Path, node: Node):
    """An AMF file's objects, each a solid, in one union (as OpenSCAD joins them)."""
    from manifold3d import Manifold, OpType

    from reeb_scad.mesh.amf import AmfError, read_amf

    try:
        objects = read_amf(path)
    except (AmfError, OSError) as exc:
        raise BadValueError(f"import(): cannot read the AMF file {path}: {exc}", node.pos) from None
    parts = [manifold_of(v, t, node, orient=True) for v, t in objects]
    parts = [p for p in parts if p is not None]
    if not parts:
        return None
    return Manifold.batch_boolean(parts, OpType.Add) if len(parts) > 1 else parts[0]


def surface(mesher, node: Node):
    """A height map: a ``.dat`` file (line ``r`` of numbers is ``y = r``, number ``c``
    of it ``x = c``) or a PNG image (pixel brightness, ``100 * (0.2126 R + 0.7152 G +
    0.0722 B) / 255``, the image's last row at ``y = 0``; ``invert`` makes it
    ``100 -`` that), as OpenSCAD reads them (:func:`_height_map`); ``center`` puts
    the grid's middle at the origin."""
    path = file_of(node)
    if path.suffix.lower() == ".png":
        grid = _image_heights(mesher, node, path)
    else:
        grid = _data_heights(mesher, node, path)
    if grid is None:
        return None
    rows, width = grid.shape
    vertices, triangles = _height_map(grid)
    if node.param("center"):
        vertices[:, 0] -= (width - 1) / 2
        vertices[:, 1] -= (rows - 1) / 2
    return manifold_of(vertices, triangles, node, orient=True)


def _data_heights(mesher, node: Node, path: Path):
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError):
        mesher._warn(f"Can't open DAT file '{path}'.", node.pos)
        return None
    rows = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            try:
                rows.append([float(x) for x in line.replace(",", " ").split()])
            except ValueError:
                message = f"surface(): {path} is not a grid of numbers"
                raise BadValueError(message, node.pos) from None
    width = min((len(r) for r in rows), default=0)
    if len(rows) < 2 or width < 2:
        return None
    return np.array([r[:width] for r in rows], float)


def _image_heights(mesher, node: Node, path: Path):
    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(path) as image:
            rgb = np.asarray(image.convert("RGB"), float)
    except (OSError, UnidentifiedImageError):
        mesher._warn(f"Can't open image file '{path}'.", node.pos)
        return None
    heights = 100 * (rgb @ np.array([0.2126, 0.7152, 0.0722])) / 255
    if node.param("invert"):
        heights = 100 - heights
    if heights.shape[0] < 2 or heights.shape[1] < 2:
        return None
    return heights[::-1]  # the image's last row is y = 0


def _height_map(grid: np.ndarray):
    """A closed solid over a grid, as OpenSCAD's ``surface`` makes it: the heights on
    top, each cell cut into four triangles at its middle (the mean of its corners),
    on a flat base at ``min(lowest - 1, 0)``."""
    rows, cols = grid.shape
    base = min(grid.min() - 1, 0.0)
    ys, xs = np.mgrid[0:rows, 0:cols]
    top = np.column_stack([xs.ravel(), ys.ravel(), grid.ravel()]).astype(float)
    n = rows * cols
    index = np.arange(n).reshape(rows, cols)
    a, b = index[:-1, :-1].ravel(), index[:-1, 1:].ravel()
    c, d = index[1:, 1:].ravel(), index[1:, :-1].ravel()
    middle = (top[a] + top[b] + top[c] + top[d]) / 4
    m = 2 * n + np.arange(len(a))
    bottom = top.copy()
    bottom[:, 2] = base
    vertices = np.concatenate([top, bottom, middle])
    faces = [np.stack(t, 1) for t in ((a, b, m), (b, c, m), (c, d, m), (d, a, m))]
    faces += [np.stack([a + n, c + n, b + n], 1), np.stack([a + n, d + n, c + n], 1)]
    rim = np.concatenate([index[0, :], index[1:, -1], index[-1, -2::-1], index[-2:0:-1, 0]])
    nxt = np.roll(rim, -1)
    faces += [np.stack([rim, rim + n, nxt + n], 1), np.stack([rim, nxt + n, nxt], 1)]
    return vertices, np.concatenate(faces)


def file_of(node: Node) -> Path:
    """The file a node reads (``import``, ``surface``, an extrusion's DXF), found next to
    the file that names it, as OpenSCAD finds it."""
    name = str(node.param("file"))
    folder = Path(node.pos.file).parent if node.pos is not None and node.pos.file else Path.cwd()
    return folder / name


#: The node name of each primitive, and what makes its solid.
PRIMITIVES = {
    "sphere": sphere,
    "cylinder": cylinder,
    "polyhedron": polyhedron,
    "import": import_,
    "surface": surface,
}
