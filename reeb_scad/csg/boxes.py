"""The boxes of a CSG tree that is a union of translated cubes.

The sweep reads boxes; a tree gives them when every node on the way to a
cube unites its children (``group``, ``union``, ``color``, ``render``) or
translates them (a ``multmatrix`` whose 3x3 part is the identity).  Corners
are summed exactly along the way and rounded to float64 once, at the end.
Any other node is a positioned :class:`~reeb_scad.errors.UnsupportedError`
naming the statement that made it.  ``%`` (background) subtrees are not part
of the model, as in OpenSCAD's export.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from reeb_scad.csg.tree import UNIONS, Node
from reeb_scad.errors import BadValueError, Diagnostic, SourcePos, UnsupportedError
from reeb_scad.values import add, divide, is_number, show, subtract

REACH = "the sweep reads unions of translated cubes for now"


@dataclass
class Boxes:
    """Exact corners of the cubes found, their sources, and what was said about them."""

    corners: list[tuple] = field(default_factory=list)
    sources: list[SourcePos | None] = field(default_factory=list)
    warnings: list[Diagnostic] = field(default_factory=list)

    def array(self, file: str | None) -> tuple[np.ndarray, tuple]:
        """The boxes as float64, each corner rounded once; thin boxes dropped with a warning."""
        boxes = np.empty((len(self.corners), 2, 3), dtype=np.float64)
        flat = boxes.reshape(-1, 6)
        for row, corners in enumerate(self.corners):
            try:
                flat[row] = [float(c) for c in corners]  # the one rounding
            except OverflowError:
                raise BadValueError(
                    "cube coordinates overflow a double", self.sources[row]
                ) from None
        if not np.isfinite(boxes).all():
            row = int(np.nonzero(~np.isfinite(flat).all(axis=1))[0][0])
            raise BadValueError("cube coordinates overflow a double", self.sources[row])
        sources = self.sources
        thin = (boxes[:, 1] <= boxes[:, 0]).any(axis=1)
        if thin.any():
            for row in np.nonzero(thin)[0]:
                self.warnings.append(
                    Diagnostic(
                        "cube is thinner than float64 resolution here and adds no geometry",
                        sources[row],
                    )
                )
            boxes = boxes[~thin]
            sources = [s for s, t in zip(sources, thin) if not t]
        if not len(boxes):
            raise BadValueError("the model has no geometry", file=file)
        return boxes, tuple(sources)


def tree_boxes(root: Node) -> Boxes:
    """Collect the cubes of a union-of-translated-cubes tree, exactly."""
    found = Boxes()
    stack: list[tuple[Node, tuple]] = [(root, (0, 0, 0))]
    while stack:
        node, offset = stack.pop()
        if node.modifier == "%":
            continue
        name = node.name
        if name in UNIONS:
            stack.extend((child, offset) for child in reversed(node.children))
        elif name == "multmatrix":
            shift = _translation_of(node)
            moved = tuple(add(o, s) for o, s in zip(offset, shift))
            stack.extend((child, moved) for child in reversed(node.children))
        elif name == "cube":
            _cube(node, offset, found)
        else:
            raise UnsupportedError(f"{node.call or name}() is not a box; {REACH}", node.pos)
    return found


def _translation_of(node: Node) -> tuple:
    m = node.param("m")
    linear = tuple(tuple(row[:3]) for row in m[:3])
    if linear != ((1, 0, 0), (0, 1, 0), (0, 0, 1)) or tuple(m[3]) != (0, 0, 0, 1):
        raise UnsupportedError(
            f"{node.call or 'multmatrix'}() is not a translation; {REACH}", node.pos
        )
    return tuple(row[3] for row in m[:3])


def _cube(node: Node, offset: tuple, found: Boxes) -> None:
    size = node.param("size")
    if not all(is_number(s) for s in size):
        raise BadValueError(f"cube(size = {show(size)}) is not a size", node.pos)
    if any(s <= 0 for s in size):
        found.warnings.append(
            Diagnostic(
                f"cube(size={show(tuple(size))}) has no volume and adds no geometry", node.pos
            )
        )
        return
    if node.param("center"):
        lower = tuple(subtract(o, divide(s, 2)) for o, s in zip(offset, size))
    else:
        lower = offset
    upper = tuple(add(lo, s) for lo, s in zip(lower, size))
    found.corners.append(tuple(lower) + upper)
    found.sources.append(node.pos)
