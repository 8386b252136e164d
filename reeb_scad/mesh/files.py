"""Mesh files (.off, .stl, .obj, .ply and whatever else trimesh reads) as input."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from reeb_scad.errors import Diagnostic, InputFileError, ReebScadError
from reeb_scad.mesh.surface import TriangleMesh, separate_touching_sheets, validated_mesh
from reeb_scad.text import plural

#: trimesh merges vertices closer than 1e-8 through int64 (coordinates times 1e8):
#: beyond this, only vertices that are equal are merged.
_MERGE_REACH = 1e10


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
    if kind == "AMF":
        return _closed_mesh(*_amf_triangles(name), name, kind, warnings)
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
    vertices, faces = separate_touching_sheets(np.asarray(vertices, float), faces)
    try:
        return validated_mesh(vertices, faces, "the mesh")
    except ReebScadError as exc:
        raise type(exc)(exc.message, file=name) from None


def _amf_triangles(name: str) -> tuple[np.ndarray, np.ndarray]:
    """All the objects of an AMF file as one set of triangles (each object closed)."""
    from reeb_scad.mesh.amf import AmfError, read_amf

    try:
        objects = read_amf(name)
    except (AmfError, OSError) as exc:
        raise InputFileError(f"cannot read the mesh: {exc}", file=name) from None
    offsets = np.cumsum([0] + [len(v) for v, _ in objects])
    vertices = np.concatenate([v for v, _ in objects] or [np.zeros((0, 3))])
    triangles = np.concatenate(
        [t + offset for (_, t), offset in zip(objects, offsets)] or [np.zeros((0, 3), np.int64)]
    )
    return vertices, triangles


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
