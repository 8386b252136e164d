"""Mesh files (.off, .stl, .obj, .ply and whatever else trimesh reads) as input."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from reeb_scad.errors import InputFileError, ReebScadError
from reeb_scad.mesh.surface import TriangleMesh, validated_mesh

MESH_SUFFIXES = (".off", ".stl", ".obj", ".ply", ".glb", ".gltf", ".3mf", ".dae")


def is_mesh_file(path: str | Path) -> bool:
    return Path(path).suffix.lower() in MESH_SUFFIXES


def load_mesh(path: str | Path) -> TriangleMesh:
    """Read a closed triangle mesh; duplicate vertices are merged."""
    import trimesh

    name = str(path)
    if not Path(path).is_file():
        raise InputFileError("cannot read the file: No such file or directory", file=name)
    kind = Path(path).suffix.lower().lstrip(".").upper()
    try:
        loaded = trimesh.load(name, force="mesh", process=False)
    except Exception:  # trimesh raises many kinds on malformed files, none of them ours
        raise InputFileError(
            f"cannot read the mesh: the file is not a valid {kind} file", file=name
        ) from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputFileError("the file holds no triangles", file=name)
    if not np.isfinite(loaded.vertices).all():
        raise InputFileError("the mesh has vertices that are not finite numbers", file=name)
    try:
        loaded.merge_vertices()
    except Exception:
        raise InputFileError(
            f"cannot read the mesh: the file is not a valid {kind} file", file=name
        ) from None
    try:
        return validated_mesh(loaded.vertices, loaded.faces, "the mesh")
    except ReebScadError as exc:
        raise type(exc)(exc.message, file=name) from None
