"""Models and meshes in 3D, with the height axis pointing up, shaded, headless."""

from __future__ import annotations

import numpy as np

from reeb_scad.axes import AXES, plane_axes
from reeb_scad.draw import axes

LIGHT = np.array([0.4, -0.6, 0.7]) / np.linalg.norm([0.4, -0.6, 0.7])


def to_view(points: np.ndarray, axis: int) -> np.ndarray:
    """Reorder coordinates so that the height axis is matplotlib's vertical (third) axis."""
    return points[..., [*plane_axes(axis), axis]]


def _shade(normal: np.ndarray, base) -> tuple[float, float, float, float]:
    from matplotlib.colors import to_rgba

    r, g, b, a = to_rgba(base)
    k = 0.55 + 0.45 * abs(float(normal @ LIGHT))
    return (r * k, g * k, b * k, a)


def box_faces(lo: np.ndarray, hi: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """The six faces of a box as (corners (4, 3), outward normal)."""
    faces = []
    for a in range(3):
        b, c = plane_axes(a)
        for side, value in ((-1, lo[a]), (1, hi[a])):
            quad = np.zeros((4, 3))
            quad[:, a] = value
            quad[:, b] = [lo[b], hi[b], hi[b], lo[b]]
            quad[:, c] = [lo[c], lo[c], hi[c], hi[c]]
            normal = np.zeros(3)
            normal[a] = side
            faces.append((quad, normal))
    return faces


def draw_boxes(boxes: np.ndarray, axis: int = 2, ax=None, *, colours=None, alpha: float = 1.0):
    """Draw each box's faces, shaded, on 3D axes (new ones if ``ax`` is None); returns
    the axes.  ``colours`` gives each box's colour."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax = axes(ax, "3d")
    view = to_view(boxes, axis)
    polygons, colors = [], []
    for i, (lo, hi) in enumerate(view):
        base = colours[i] if colours is not None else "#8fb3d9"
        for quad, normal in box_faces(lo, hi):
            polygons.append(quad)
            colors.append(_shade(normal, base))
    ax.add_collection3d(
        Poly3DCollection(
            polygons, facecolors=colors, edgecolors="#33333380", linewidths=0.4, alpha=alpha
        )
    )
    _frame(ax, view.reshape(-1, 3), axis)
    return ax


def draw_mesh(vertices: np.ndarray, triangles: np.ndarray, axis: int = 2, ax=None):
    """Draw a triangle mesh with its edges on 3D axes (new ones if ``ax`` is None);
    returns the axes."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax = axes(ax, "3d")
    view = to_view(vertices, axis)
    tris = view[triangles]
    normals = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True) + 1e-300
    colors = [_shade(n_, "#d9b38f") for n_ in normals]
    ax.add_collection3d(
        Poly3DCollection(list(tris), facecolors=colors, edgecolors="#222222", linewidths=0.3)
    )
    _frame(ax, view, axis)
    return ax


def draw_plane(height: float, points: np.ndarray, axis: int = 2, ax=None):
    """A translucent horizontal plane at ``height`` across the extent of ``points``;
    returns the 3D axes."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    ax = axes(ax, "3d")
    view = to_view(points.reshape(-1, 3), axis)
    (u0, v0), (u1, v1) = view[:, :2].min(axis=0), view[:, :2].max(axis=0)
    pad = 0.1 * max(u1 - u0, v1 - v0, 1e-9)
    quad = [
        [u0 - pad, v0 - pad, height],
        [u1 + pad, v0 - pad, height],
        [u1 + pad, v1 + pad, height],
        [u0 - pad, v1 + pad, height],
    ]
    ax.add_collection3d(
        Poly3DCollection(
            [quad],
            facecolors=(0.84, 0.15, 0.16, 0.25),
            edgecolors=(0.84, 0.15, 0.16, 0.9),
            linewidths=1.0,
        )
    )
    return ax


def _frame(ax, points: np.ndarray, axis: int) -> None:
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-9)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    names = [AXES[a] for a in (*plane_axes(axis), axis)]
    ax.set_xlabel(names[0], labelpad=-12)
    ax.set_ylabel(names[1], labelpad=-12)
    ax.set_zlabel(names[2], labelpad=-12)
    ax.set_xticklabels([])
    ax.set_yticklabels([])
    ax.set_zticklabels([])
    ax.set_box_aspect((1, 1, 1))
