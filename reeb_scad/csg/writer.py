r"""The CSG tree written in OpenSCAD's ``.csg`` format.

The text is what ``openscad -o out.csg`` writes for the same program: one
node per line, children indented by tabs, parameters as ``name = value``
with numbers at 6 significant digits, so the file reads back into the same
tree (by reeb-scad or by OpenSCAD).

>>> from reeb_scad.csg.tree import Node, translation
>>> cube = Node("cube", (("size", (1, 1, 1)), ("center", False)))
>>> moved = Node("multmatrix", (("m", translation((2, 0, 0))),), (cube,))
>>> for line in to_csg(Node("group", children=(moved,))).splitlines():
...     print(line.replace("\t", "    "))
multmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {
    cube(size = [1, 1, 1], center = false);
}
"""

from __future__ import annotations

from reeb_scad.csg.tree import Node
from reeb_scad.values import literal


def to_csg(root: Node) -> str:
    """The ``.csg`` text of a tree; the root's own group is not written, as in OpenSCAD."""
    lines: list[str] = []
    for child in root.children:
        _write(child, 0, lines)
    return "".join(lines)


def _write(node: Node, depth: int, lines: list[str]) -> None:
    # An explicit stack: trees from recursive modules nest deeply.
    stack: list[tuple[Node | None, int]] = [(node, depth)]
    while stack:
        item, level = stack.pop()
        indent = "\t" * level
        if item is None:
            lines.append(indent + "}\n")
            continue
        head = f"{indent}{item.modifier}{item.name}({_params(item)})"
        if not item.children:
            lines.append(head + ";\n")
            continue
        lines.append(head + " {\n")
        stack.append((None, level))
        stack.extend((child, level + 1) for child in reversed(item.children))


def _params(node: Node) -> str:
    if node.name == "multmatrix":
        return literal(node.param("m"))
    return ", ".join(f"{name} = {literal(value)}" for name, value in node.params)
