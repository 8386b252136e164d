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

from dataclasses import dataclass

from reeb_scad.errors import SourcePos

Matrix = tuple[tuple, tuple, tuple, tuple]

IDENTITY: Matrix = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))

#: Nodes whose children are united: the model is the union of what they hold.
UNIONS = frozenset({"group", "union", "color", "render"})


@dataclass(slots=True, eq=False)
class Node:
    """One node: a name, its resolved parameters in OpenSCAD's order, and children.

    ``modifier`` is ``"#"`` or ``"%"`` where the statement carried one (``*``
    drops the statement and ``!`` selects it as the root, so neither stays).
    Nodes are never changed once made (not frozen only because frozen
    dataclasses cost three times as much to build).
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


def translation(v) -> Matrix:
    """The matrix of ``translate(v)``, exact."""
    x, y, z = v
    return ((1, 0, 0, x), (0, 1, 0, y), (0, 0, 1, z), (0, 0, 0, 1))
