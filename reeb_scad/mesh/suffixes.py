"""Which files are meshes, by name: apart from the readers so that asking loads no numpy."""

from __future__ import annotations

from pathlib import Path

MESH_SUFFIXES = (".off", ".stl", ".obj", ".ply", ".glb", ".gltf", ".3mf", ".amf", ".dae")


def is_mesh_file(path: str | Path) -> bool:
    """Whether ``path`` names a mesh file (read by trimesh) rather than a program.

    >>> is_mesh_file("part.STL"), is_mesh_file("part.scad")
    (True, False)
    """
    return Path(path).suffix.lower() in MESH_SUFFIXES
