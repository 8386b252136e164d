"""Boxes to a closed triangle mesh of their union, with manifold3d (float64 vertices)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reeb_scad.mesh.surface import TriangleMesh, validated_mesh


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

    parts = [
        Manifold.cube(tuple(map(float, hi - lo)), False).translate(tuple(map(float, lo)))
        for lo, hi in boxes
    ]
    union = Manifold.batch_boolean(parts, OpType.Add) if len(parts) > 1 else parts[0]
    raw = union.to_mesh64()
    vertices = np.asarray(raw.vert_properties, dtype=np.float64)[:, :3]
    triangles = np.asarray(raw.tri_verts, dtype=np.int64)
    mesh = validated_mesh(vertices, triangles, "the union's mesh")
    return Meshed(mesh, float(union.volume()), int(mesh.components().max()) + 1)
