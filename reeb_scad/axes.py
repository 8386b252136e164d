"""The three coordinate axes: names, indices, and the plane across a height axis.

>>> axis_index("y"), axis_index(2)
(1, 2)
>>> plane_axes(1)
(0, 2)
"""

from __future__ import annotations

AXES = ("x", "y", "z")


def axis_index(axis: str | int) -> int:
    """The index 0, 1 or 2 of an axis given by name (``"x"``) or index."""
    if axis in AXES:
        return AXES.index(axis)
    if axis in (0, 1, 2):
        return int(axis)
    raise ValueError(f"axis must be one of x, y, z, not {axis!r}")


def plane_axes(axis: int) -> tuple[int, int]:
    """The two axes of the planes across the height ``axis``, in order."""
    first, second = (a for a in range(3) if a != axis)
    return first, second
