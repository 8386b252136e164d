"""The CSG tree: what an OpenSCAD program evaluates to, before any geometry.

Each :class:`Node` is one node of OpenSCAD's own tree, named as its ``.csg``
export names it (``group``, ``multmatrix``, ``cube``, ``cylinder``,
``difference``, ``color``, ...), with its parameters resolved as OpenSCAD
resolves them (a ``cylinder`` has ``h``, ``r1``, ``r2``, ``center`` and its
``$fn``/``$fa``/``$fs``, whatever the call said), its children, and the
position and name of the statement that made it: a ``multmatrix`` made by
``rotate([90, 0, 0])`` keeps ``call == "rotate"``.  Numbers stay exact where
OpenSCAD's arithmetic is exact; matrices are 4x4 tuples of rows.

>>> cube = Node("cube", (("size", (1, 1, 1)), ("center", False)))
>>> moved = Node("multmatrix", (("m", translation((2, 0, 0))),), (cube,), call="translate")
>>> moved.param("m")[0], moved.children[0].param("size")
((1, 0, 0, 2), (1, 1, 1))
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from reeb_scad.errors import SourcePos

Matrix = tuple[tuple, tuple, tuple, tuple]

IDENTITY: Matrix = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))

#: Nodes whose children are united: the model is the union of what they hold.
UNIONS = frozenset({"group", "union", "color", "render"})


@dataclass(frozen=True, slots=True, eq=False)
class Node:
    """One node: a name, its resolved parameters in OpenSCAD's order, and children.

    ``modifier`` is ``"#"`` or ``"%"`` where the statement carried one (``*``
    drops the statement and ``!`` selects it as the root, so neither stays).
    """

    name: str
    params: tuple[tuple[str, object], ...] = ()
    children: tuple[Node, ...] = ()
    pos: SourcePos | None = None
    call: str = ""
    modifier: str = ""

    def param(self, name: str, default=None):
        for key, value in self.params:
            if key == name:
                return value
        return default

    @property
    def source(self) -> str:
        """The statement that made the node, for messages: ``rotate() at m.scad:3:1``."""
        where = f" at {self.pos}" if self.pos is not None else ""
        return f"{self.call or self.name}(){where}"

    def walk(self) -> Iterator[Node]:
        """Every node of the subtree, parents before children (iteratively)."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))


def translation(v) -> Matrix:
    """The matrix of ``translate(v)``, exact."""
    x, y, z = v
    return ((1, 0, 0, x), (0, 1, 0, y), (0, 0, 1, z), (0, 0, 0, 1))


def compose(a: Matrix, b: Matrix) -> Matrix:
    """The matrix product ``a @ b`` of two 4x4 matrices, in exact arithmetic."""
    columns = tuple(zip(*b))
    return tuple(
        tuple(_normal(sum(x * y for x, y in zip(row, column))) for column in columns) for row in a
    )


def _normal(value):
    denominator = getattr(value, "denominator", None)
    if denominator == 1 and type(value) is not int:
        return value.numerator
    return value
