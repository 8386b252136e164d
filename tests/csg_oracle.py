"""A brute-force solid of a CSG tree of cubes: its tree evaluated on every grid cell.

Independent of :mod:`reeb_scad.csg` (no ranks, no k-d split, no exact
transforms): every cube's corners go through its float 4x4 matrices, the grid
is every distinct coordinate of every cube per axis, and each cell's centre
is inside or outside by evaluating the boolean tree on it, with OpenSCAD's
rules (the first present child of a ``difference`` is cut by the rest; a
group without geometry is skipped; ``%`` is not part of the model; a hull is
the bounding box of what it holds, checked to be a box by the caller's
programs).  The inside cells, merged into runs along x, are boxes whose union
is the solid: the box oracles (:mod:`oracle`, :mod:`surface_oracle`) take it
from there.  Coordinates must be exact in float64 (the strategies use
halves).
"""

from __future__ import annotations

import numpy as np

UNIONS = {"group", "union", "color", "render"}


def _leaves(node, matrix, out) -> None:
    if node.modifier == "%":
        return
    if node.name == "multmatrix":
        matrix = matrix @ np.array(node.param("m"), dtype=float)
    if node.name == "cube":
        size = np.array(node.param("size"), dtype=float)
        if (size > 0).all():
            lo = -size / 2 if node.param("center") else np.zeros(3)
            unit = np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
            moved = (lo + size * unit) @ matrix[:3, :3].T + matrix[:3, 3]
            out.append((moved.min(axis=0), moved.max(axis=0)))
    for child in node.children:
        _leaves(child, matrix, out)


def _inside(node, matrix, points):
    """(present, inside mask) of a node at the points; absent is OpenSCAD's empty group."""
    if node.modifier == "%":
        return False, None
    name = node.name
    if name == "multmatrix":
        m = np.array(node.param("m"), dtype=float)
        if abs(np.linalg.det(m[:3, :3])) == 0:
            return False, None
        matrix = matrix @ m
        name = "group"
    if name == "cube":
        found: list = []
        _leaves(node, matrix, found)
        if not found:
            return True, np.zeros(len(points), bool)
        lo, hi = found[0]
        return True, ((points > lo) & (points < hi)).all(axis=1)
    parts = [_inside(child, matrix, points) for child in node.children]
    masks = [mask for present, mask in parts if present]
    if not masks:
        return False, None
    if name in UNIONS:
        return True, np.logical_or.reduce(masks)
    if name == "difference":
        return True, masks[0] & ~np.logical_or.reduce([np.zeros(len(points), bool), *masks[1:]])
    if name == "intersection":
        return True, np.logical_and.reduce(masks)
    if name == "hull":
        union = np.logical_or.reduce(masks)
        if not union.any():
            return True, union
        inside = points[union]
        return True, ((points >= inside.min(axis=0)) & (points <= inside.max(axis=0))).all(axis=1)
    raise ValueError(f"the oracle does not evaluate {name}")


def solid_cells(tree) -> np.ndarray:
    """The solid of the tree as boxes (n, 2, 3): its inside grid cells, merged along x."""
    found: list = []
    _leaves(tree, np.eye(4), found)
    if not found:
        return np.empty((0, 2, 3))
    corners = np.array([[lo, hi] for lo, hi in found])
    coords = [np.unique(corners[:, :, a]) for a in range(3)]
    centres = [(c[:-1] + c[1:]) / 2 for c in coords]
    grid = np.stack(np.meshgrid(*centres, indexing="ij"), axis=-1)
    _, inside = _inside(tree, np.eye(4), grid.reshape(-1, 3))
    if inside is None:
        return np.empty((0, 2, 3))
    inside = inside.reshape(grid.shape[:3])
    boxes = []
    for j, k in zip(*np.nonzero(inside.any(axis=0))):
        run = np.concatenate([[False], inside[:, j, k], [False]]).astype(np.int8)
        starts, stops = np.flatnonzero(np.diff(run) == 1), np.flatnonzero(np.diff(run) == -1)
        x, y, z = coords
        for a, b in zip(starts, stops):
            boxes.append([[x[a], y[j], z[k]], [x[b], y[j + 1], z[k + 1]]])
    return np.array(boxes, dtype=float).reshape(-1, 2, 3)
