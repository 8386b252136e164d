"""Cross-sections of a box model: where one has a hole.

The solid and the surface Reeb graphs differ exactly where a cross-section
has a hole (a flat frame is one arc as a solid, a loop as a surface), so
this is what explains a difference between the two.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.connectivity import label_components


@dataclass(frozen=True)
class Hole:
    low: float  # the slab low < height < high whose cross-section has the hole
    high: float
    point: tuple[float, float]  # a point in the hole, in the two other axes


def find_hole(boxes: np.ndarray, axis: int) -> Hole | None:
    """The lowest slab between critical heights whose cross-section has a hole."""
    plane = list(plane_axes(axis))
    heights = np.unique(boxes[:, :, axis])
    for low, high in zip(heights[:-1], heights[1:]):
        active = boxes[(boxes[:, 0, axis] <= low) & (boxes[:, 1, axis] >= high)][:, :, plane]
        if len(active) >= 4:  # fewer rectangles cannot enclose anything
            point = _hole_in(active)
            if point is not None:
                return Hole(float(low), float(high), point)
    return None


def _hole_in(rects: np.ndarray) -> tuple[float, float] | None:
    """A point of a bounded component of the complement of closed rectangles, if any.

    Cells of the compressed grid are inside or outside; outside cells connect
    across edges and corners (the rectangles connect only across edges), and a
    one-cell border of outside stands for the unbounded part.
    """
    us, vs = np.unique(rects[:, :, 0]), np.unique(rects[:, :, 1])
    inside = np.zeros((len(us) + 1, len(vs) + 1), bool)  # padded by one cell each side
    for (u0, v0), (u1, v1) in rects:
        i0, i1 = np.searchsorted(us, [u0, u1]) + 1
        j0, j1 = np.searchsorted(vs, [v0, v1]) + 1
        inside[i0:i1, j0:j1] = True
    nu, nv = inside.shape
    index = np.arange(nu * nv).reshape(nu, nv)
    out = ~inside
    pairs = []
    for di, dj in ((1, 0), (0, 1), (1, 1), (1, -1)):  # each neighbour offset once
        a = index[: nu - di, max(0, -dj) : nv - max(0, dj)].ravel()
        b = index[di:, max(0, dj) : nv - max(0, -dj)].ravel()
        both = out.ravel()[a] & out.ravel()[b]
        pairs.append(np.stack([a[both], b[both]], axis=1))
    labels = label_components(nu * nv, np.concatenate(pairs)).reshape(nu, nv)
    outer = labels[0, 0]
    holes = np.argwhere(out & (labels != outer))
    if not len(holes):
        return None
    i, j = holes[0]
    edges_u = np.concatenate([[us[0] - 1], us, [us[-1] + 1]])
    edges_v = np.concatenate([[vs[0] - 1], vs, [vs[-1] + 1]])
    return (float((edges_u[i] + edges_u[i + 1]) / 2), float((edges_v[j] + edges_v[j + 1]) / 2))
