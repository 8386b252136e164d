"""Mesh files (.off, .stl, .obj, .ply and whatever else trimesh reads) as input."""

from __future__ import annotations

from pathlib import Path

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
    try:
        loaded = trimesh.load(name, force="mesh", process=True)
    except Exception as exc:  # trimesh raises many kinds on malformed files
        raise InputFileError(f"cannot read the mesh: {exc}", file=name) from None
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise InputFileError("the file holds no triangles", file=name)
    try:
        return validated_mesh(loaded.vertices, loaded.faces, "the mesh")
    except ReebScadError as exc:
        raise type(exc)(exc.message, file=name) from None
