"""A model: the evaluated union of closed axis-aligned boxes."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.errors import Diagnostic, SourcePos

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class Model:
    """Boxes as a float64 array of shape (n, 2, 3): lower and upper corners.

    ``sources[i]`` is the position of the ``cube`` call that made box ``i``
    (``None`` for boxes given as an array); ``warnings`` are what evaluation
    reported.
    """

    boxes: np.ndarray
    sources: tuple[SourcePos | None, ...] = ()
    warnings: tuple[Diagnostic, ...] = field(default=())
    file: str | None = None

    def __post_init__(self) -> None:
        if not self.sources:
            object.__setattr__(self, "sources", (None,) * len(self.boxes))

    def __len__(self) -> int:
        return len(self.boxes)

    def describe_box(self, index: int) -> str:
        """Where box ``index`` came from, for messages."""
        pos = self.sources[index]
        return f"the cube at {pos}" if pos is not None else f"box {index}"


def as_boxes(boxes) -> np.ndarray:
    """Validate an (n, 2, 3) array of boxes with positive extent on every axis."""
    array = np.asarray(boxes, dtype=np.float64)
    if array.ndim != 3 or array.shape[1:] != (2, 3):
        raise ValueError(f"boxes must have shape (n, 2, 3), not {array.shape}")
    if not np.isfinite(array).all():
        raise ValueError("box coordinates must be finite")
    if (array[:, 1] <= array[:, 0]).any():
        bad = int(np.nonzero((array[:, 1] <= array[:, 0]).any(axis=1))[0][0])
        raise ValueError(f"box {bad} does not have positive extent on every axis")
    return array
