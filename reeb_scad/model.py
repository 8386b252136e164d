"""A model: the evaluated union of closed axis-aligned boxes."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from reeb_scad.axes import AXES
from reeb_scad.contacts import Contacts, touching_pairs
from reeb_scad.errors import Diagnostic, SourcePos, UnsupportedError

__all__ = ["AXES", "Model", "as_boxes"]


@dataclass(frozen=True)
class Model:
    """Boxes as a float64 array of shape (n, 2, 3): lower and upper corners.

    ``sources[i]`` is the position of the ``cube`` call that made box ``i``
    (``None`` for boxes given as an array); ``warnings`` are what evaluation
    reported; ``tree`` is the program's CSG tree
    (:class:`~reeb_scad.csg.tree.Node`) and ``echoes`` its ``ECHO:`` lines,
    where the model came from a program.  A tree that is not only boxes
    (a cylinder, a turn by 45 degrees) has no boxes; ``curved`` is then the
    error that names its first such node, and the model is meshed.  What is derived from the boxes
    alone is computed once and kept on the model: :attr:`contacts`, and
    whatever a method files in :attr:`derived` (such as the edge and corner
    contacts along an axis).

    Examples
    --------
    >>> model = Model(np.array([[[0, 0, 0], [1, 1, 1]], [[1, 0, 0], [2, 1, 1]]], float))
    >>> len(model), model.describe_box(1)
    (2, 'box 1')
    >>> model.contacts.pairs.tolist(), model.contacts.dims.tolist()
    ([[0, 1]], [2])
    """

    boxes: np.ndarray
    sources: tuple[SourcePos | None, ...] = ()
    warnings: tuple[Diagnostic, ...] = field(default=())
    file: str | None = None
    tree: object = field(default=None, repr=False, compare=False)
    echoes: tuple[str, ...] = field(default=(), repr=False, compare=False)
    curved: UnsupportedError | None = field(default=None, repr=False, compare=False)
    derived: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not self.sources:
            object.__setattr__(self, "sources", (None,) * len(self.boxes))

    def __len__(self) -> int:
        return len(self.boxes)

    @cached_property
    def contacts(self) -> Contacts:
        """Every pair of touching boxes and how they touch, computed once."""
        return touching_pairs(self.boxes)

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
    if len(array):
        with np.errstate(over="ignore"):
            span = array[:, 1].max(axis=0) - array[:, 0].min(axis=0)
        if not np.isfinite(span).all():
            raise ValueError("the boxes span more than a double can hold")
    if (array[:, 1] <= array[:, 0]).any():
        bad = int(np.nonzero((array[:, 1] <= array[:, 0]).any(axis=1))[0][0])
        raise ValueError(f"box {bad} does not have positive extent on every axis")
    return array
