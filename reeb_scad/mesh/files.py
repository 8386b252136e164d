"""Mesh files (.off, .stl, .obj, .ply and whatever else trimesh reads) as input."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from reeb_scad.errors import Diagnostic, InputFileError, ReebScadError
from reeb_scad.mesh.surface import TriangleMesh, validated_mesh
from reeb_scad.text import plural

#: trimesh merges vertices closer than 1e-8 through int64 (coordinates times 1e8):
#: beyond this, only vertices that are equal are merged.
_MERGE_REACH = 1e10

MESH_SUFFIXES = (".off", ".stl", ".obj", ".ply", ".glb", ".gltf", ".3mf", ".dae")


def is_mesh_file(path: str | Path) -> bool:
    return Path(path).suffix.lower() in MESH_SUFFIXES


def load_mesh(path: str | Path, warnings: list[Diagnostic] | None = None) -> TriangleMesh:
    """Read a closed triangle mesh; duplicate vertices are merged.

    Triangles that repeat a vertex once the duplicates are merged are
    dropped, with a warning appended to ``warnings``: OpenSCAD prints six
    significant digits, which turns a sliver triangle of its mesh into a
    triangle with two equal corners.  Dropping such a triangle keeps the
    surface closed (its two other edges were each other's neighbours across
    the sliver) and changes no height.
    """
    import trimesh

    name = str(path)
    if not Path(path).is_file():
        raise InputFileError("cannot read the file: No such file or directory", file=name)
    kind = Path(path).suffix.lower().lstrip(".").upper()
    if kind == "OFF":
        data = Path(path).read_bytes()
        check_off_counts(data, name)
        read = read_off(data)
        if read is not None:
            return _closed_mesh(*read, name, warnings=warnings)
    try:
        loaded = trimesh.load(name, force="mesh", process=False)
    except Exception:  # trimesh raises many kinds on malformed files, none of them ours
        raise InputFileError(
            f"cannot read the mesh: the file is not a valid {kind} file", file=name
        ) from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputFileError("the file holds no triangles", file=name)
    return _closed_mesh(loaded.vertices, loaded.faces, name, kind, warnings)


def _closed_mesh(
    vertices, faces, name: str, kind: str = "OFF", warnings: list[Diagnostic] | None = None
) -> TriangleMesh:
    """Vertices and triangles read from a file, merged and validated as a closed mesh."""
    import trimesh

    if not len(faces):
        raise InputFileError("the file holds no triangles", file=name)
    shape = np.shape(vertices)
    if len(shape) != 2 or shape[1] != 3:
        raise InputFileError("the mesh's vertices are not points in 3D (x, y, z)", file=name)
    loaded = trimesh.Trimesh(vertices, faces, process=False)
    if not np.isfinite(loaded.vertices).all():
        raise InputFileError("the mesh has vertices that are not finite numbers", file=name)
    if np.abs(loaded.vertices).max() < _MERGE_REACH:
        try:
            loaded.merge_vertices()
        except Exception:
            raise InputFileError(
                f"cannot read the mesh: the file is not a valid {kind} file", file=name
            ) from None
        vertices, faces = loaded.vertices, loaded.faces
    else:  # trimesh would overflow: equal vertices only
        vertices, inverse = np.unique(loaded.vertices, axis=0, return_inverse=True)
        faces = inverse.ravel()[np.asarray(loaded.faces)]
    faces = np.asarray(faces)
    a, b, c = faces.T
    repeated = (a == b) | (b == c) | (a == c)
    if repeated.any():
        faces = faces[~repeated]
        if warnings is not None:
            count = int(repeated.sum())
            warnings.append(Diagnostic(
                f"{plural(count, 'triangle')} with two equal corners (after merging equal "
                f"vertices) {'was' if count == 1 else 'were'} dropped",
                file=name,
            ))  # fmt: skip
    vertices, faces = _separate_touching_sheets(np.asarray(vertices, float), faces)
    try:
        return validated_mesh(vertices, faces, "the mesh")
    except ReebScadError as exc:
        raise type(exc)(exc.message, file=name) from None


def _separate_touching_sheets(vertices: np.ndarray, faces: np.ndarray):
    """Vertices and faces with the sheets that meet along an edge of more than two
    triangles apart.

    OpenSCAD's 6 digits can merge two vertices that bound a sliver of solid,
    and two solids touching along an edge meet so: their faces at the edge
    then number four (or six, ...).  Around such an edge the faces are taken
    in angular order and each is paired with its neighbour across the solid
    it bounds (the side its normal does not face), as manifold3d separates
    parts that touch.  Every vertex is then given one copy per fan of
    triangles joined across paired edges, so the sheets no longer share the
    edge.  Vertices and faces come back as given when no edge is crowded or
    the faces around one do not alternate solid and empty (the validation
    then says where).
    """
    from reeb_scad.connectivity import label_components

    n = len(vertices)
    a = faces.ravel()
    b = faces[:, [1, 2, 0]].ravel()
    keys = np.minimum(a, b) * n + np.maximum(a, b)
    order = np.argsort(keys, kind="stable")
    unique, first, counts = np.unique(keys[order], return_index=True, return_counts=True)
    if (counts <= 2).all() or (counts % 2).any():
        return vertices, faces
    pairs = [order[first[counts == 2]], order[first[counts == 2] + 1]]
    extra = []
    for edge in np.flatnonzero(counts > 2).tolist():
        halves = order[first[edge] : first[edge] + counts[edge]].tolist()
        ring = _paired_round_edge(vertices, faces, halves)
        if ring is None:
            return vertices, faces
        extra += ring
    if extra:
        extra = np.array(extra, np.int64).reshape(-1, 2)
        pairs = [np.concatenate([pairs[0], extra[:, 0]]), np.concatenate([pairs[1], extra[:, 1]])]
    h1, h2 = pairs  # half-edges k of triangle t as 3 t + k: corner k to corner k + 1
    nxt = lambda h: h - h % 3 + (h % 3 + 1) % 3  # noqa: E731 - the half-edge's end corner
    joins = np.concatenate([np.stack([h1, nxt(h2)], 1), np.stack([nxt(h1), h2], 1)])
    fan = label_components(3 * len(faces), joins)
    fans, new_id = np.unique(np.stack([a, fan], 1), axis=0, return_inverse=True)
    return vertices[fans[:, 0]], new_id.reshape(-1, 3).astype(np.int64)


def _paired_round_edge(vertices, faces, halves: list[int]) -> list[tuple[int, int]] | None:
    """The half-edges of one crowded edge, paired across the solid (see above)."""
    t0, k0 = divmod(halves[0], 3)
    u, v = faces[t0][k0], faces[t0][(k0 + 1) % 3]
    axis = vertices[v] - vertices[u]
    axis = axis / np.linalg.norm(axis)
    ring = []
    for half in halves:
        t, k = divmod(half, 3)
        r = vertices[faces[t][(k + 2) % 3]] - vertices[u]  # toward the corner off the edge
        r = r - axis * (r @ axis)
        p, q, w = vertices[faces[t]]
        ring.append((half, r, np.cross(q - p, w - p)))
    x = ring[0][1] / (np.linalg.norm(ring[0][1]) or 1.0)
    y = np.cross(axis, x)
    angle = np.array([np.arctan2(r @ y, r @ x) % (2 * np.pi) for _, r, _ in ring])
    # A face whose normal turns toward smaller angles has its solid toward larger
    # ones: it pairs with the next face round, whose normal must turn the other way.
    after = np.array([normal @ np.cross(axis, r) < 0 for _, r, normal in ring])
    # Faces on top of each other (a gap closed by the rounding) are one angle: the
    # one that ends a solid comes first, so that the gap between them is empty.
    by_angle = np.argsort(angle, kind="stable")
    group = np.concatenate([[0], np.cumsum(np.diff(angle[by_angle]) > 1e-9)])
    tier = np.empty(len(ring), np.int64)
    tier[by_angle] = group
    if tier[by_angle[-1]] > 0 and angle[by_angle[-1]] > 2 * np.pi - 1e-9:
        tier[tier == tier[by_angle[-1]]] = 0  # the last angle is the first, round
    ring_order = np.lexsort((after, tier))
    ring = [ring[i] for i in ring_order]
    solid_after = after[ring_order].tolist()
    if not solid_after[0]:
        ring, solid_after = ring[1:] + ring[:1], solid_after[1:] + solid_after[:1]
    if solid_after != [True, False] * (len(ring) // 2):
        return None
    return [(ring[i][0], ring[i + 1][0]) for i in range(0, len(ring), 2)]


def read_off(data: bytes) -> tuple[np.ndarray, np.ndarray] | None:
    """Vertices and triangles of an OFF file of one element per line, as OpenSCAD writes
    it, its polygons triangulated in their planes; ``None`` for any other layout.

    trimesh's reader fails on faces of more than four vertices, which
    OpenSCAD writes for every flat face of a curved solid.

    >>> square = b"OFF\\n4 1 0\\n0 0 0\\n1 0 0\\n1 1 0\\n0 1 0\\n4 0 1 2 3\\n"
    >>> vertices, triangles = read_off(square)
    >>> triangles.tolist()
    [[0, 1, 2], [2, 3, 0]]
    """
    from reeb_scad.mesh.shapes import triangulate_face

    header = _off_header(data)
    if header is None:
        return None
    nv, nf, body = header
    try:
        vertices = np.array([[float(x) for x in line[:3]] for line in body[:nv]], float)
        faces = [[int(x) for x in line[1 : 1 + int(line[0])]] for line in body[nv : nv + nf]]
    except (IndexError, ValueError):
        return None
    if vertices.shape != (nv, 3) or len(faces) != nf:
        return None
    if any(not 0 <= i < nv for face in faces for i in face):
        return None
    triangles = []
    for face in faces:
        triangles.extend(triangulate_face(vertices, face))
    return vertices, np.array(triangles, np.int64).reshape(-1, 3)


def check_off_counts(data: bytes, name: str) -> None:
    """Refuse an OFF file whose header's counts disagree with its data.

    A reader that trusts the header either fails without saying why or
    reads part of the file, and the part looks like a mesh with a hole.
    The header promises ``V`` vertices and ``F`` faces: the data must hold
    at least ``3V + 4F`` numbers, and in a file of one element per line (as
    OpenSCAD and most tools write), no more than ``V + F`` lines.  Anything
    this does not understand is left to the reader.

    >>> check_off_counts(b"OFF\\n3 1 0\\n0 0 0\\n1 0 0\\n0 1 0\\n3 0 1 2\\n", "t.off")
    >>> check_off_counts(b"OFF\\n1000 1 0\\n0 0 0\\n", "t.off")
    Traceback (most recent call last):
    ...
    reeb_scad.errors.InputFileError: t.off: error: the OFF header promises 1000 vertices \
and 1 face, but the file holds only 3 numbers after it
    """
    header = _off_header(data)
    if header is None:
        return
    vertices, faces, body = header
    if vertices < 0 or faces < 0:
        return
    said = (
        f"the OFF header promises {_count(vertices, 'vertex', 'vertices')} "
        f"and {_count(faces, 'face', 'faces')}"
    )
    numbers = sum(len(line) for line in body)
    if numbers < 3 * vertices + 4 * faces:
        raise InputFileError(
            f"{said}, but the file holds only {numbers} numbers after it", file=name
        )
    if len(body) > vertices + faces and all(len(line) == 3 for line in body[:vertices]):
        raise InputFileError(
            f"{said}, but {len(body)} lines of vertices and faces follow it", file=name
        )


def _off_header(data: bytes) -> tuple[int, int, list] | None:
    """An OFF file's vertex and face counts, and its lines after them (comments and
    blank lines dropped, each split into words); ``None`` when it has no such header."""
    lines = [line.split(b"#", 1)[0].split() for line in data.splitlines()]
    lines = [line for line in lines if line]
    if not lines or lines[0][0] != b"OFF":
        return None
    if len(lines[0]) > 1:  # "OFF V F E" on one line
        counts, body = lines[0][1:], lines[1:]
    else:
        counts, body = (lines[1] if len(lines) > 1 else []), lines[2:]
    try:
        return int(counts[0]), int(counts[1]), body
    except (IndexError, ValueError):
        return None


def _count(n: int, one: str, many: str) -> str:
    return f"{n} {one if n == 1 else many}"
