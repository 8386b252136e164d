"""Cross-sections: the rectangles cut by a plane, coloured by component."""

from __future__ import annotations

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.draw import axes

PALETTE = [
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#17becf",
    "#bcbd22",
    "#7f7f7f",
    "#d62728",
]


def draw_section(
    boxes: np.ndarray, labels: dict[int, int], axis: int, bounds, title: str = "", ax=None
):
    """Draw the footprints of the boxes in ``labels`` (box -> component), one colour
    per component, within ``bounds`` (see :func:`plane_bounds`); returns the axes."""
    from matplotlib.patches import Rectangle

    ax = axes(ax)
    plane = list(plane_axes(axis))
    colour_of: dict[int, str] = {}
    for box, component in sorted(labels.items()):
        colour = colour_of.setdefault(component, PALETTE[len(colour_of) % len(PALETTE)])
        (u0, v0), (u1, v1) = boxes[box, 0, plane], boxes[box, 1, plane]
        ax.add_patch(
            Rectangle(
                (u0, v0),
                u1 - u0,
                v1 - v0,
                facecolor=colour,
                alpha=0.75,
                edgecolor="black",
                linewidth=0.6,
            )
        )
    (u0, v0), (u1, v1) = bounds
    pad = 0.05 * max(u1 - u0, v1 - v0)
    ax.set_xlim(u0 - pad, u1 + pad)
    ax.set_ylim(v0 - pad, v1 + pad)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)
    return ax


def plane_bounds(boxes: np.ndarray, axis: int):
    """The lower and upper corners of the boxes' footprints across ``axis``."""
    plane = list(plane_axes(axis))
    return boxes[:, 0, plane].min(axis=0), boxes[:, 1, plane].max(axis=0)
