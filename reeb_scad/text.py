"""Numbers and summaries as people read them."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import networkx as nx


def number(value: float) -> str:
    """A height or coordinate: integers without a point, others in shortest form."""
    value = float(value)
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(value)


def summary(graph: nx.MultiDiGraph, title: str | None = None) -> str:
    """Nodes in height order with kind, height, arcs below and above, and totals."""
    from reeb_scad.graph import KINDS, component_count, loop_count  # numpy: only here

    axis = graph.graph.get("axis", "z")
    lines = []
    if title:
        lines.append(title)
    header = f"{'node':>5}  {'kind':<7} {axis + ' (height)':>12}  {'down':>4}  {'up':>4}  point"
    lines.append(header)
    for node, data in graph.nodes(data=True):
        point = ", ".join(number(data[c]) for c in "xyz")
        lines.append(
            f"{node:>5}  {data['kind']:<7} {number(data['height']):>12}  "
            f"{data['down']:>4}  {data['up']:>4}  ({point})"
        )
    counts = {kind: 0 for kind in KINDS}
    for _, kind in graph.nodes(data="kind"):
        counts[kind] += 1
    by_kind = ", ".join(f"{counts[k]} {k}" for k in KINDS if counts[k])
    lines.append(
        f"{plural(graph.number_of_nodes(), 'node')} ({by_kind}), "
        f"{plural(graph.number_of_edges(), 'arc')}, {plural(loop_count(graph), 'loop')}, "
        f"{plural(component_count(graph), 'component')}"
    )
    return "\n".join(lines) + "\n"


def plural(count: int, noun: str, nouns: str | None = None) -> str:
    """``count`` and the noun, plural unless the count is one.

    >>> plural(1, "arc"), plural(3, "arc"), plural(2, "box", "boxes")
    ('1 arc', '3 arcs', '2 boxes')
    """
    return f"{count} {noun if count == 1 else nouns or noun + 's'}"
