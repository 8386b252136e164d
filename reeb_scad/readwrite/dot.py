"""Graphviz DOT: nodes ranked by height (bottom to top), coloured by kind."""

from __future__ import annotations

from typing import TYPE_CHECKING

from reeb_scad.readwrite.writer import Writer
from reeb_scad.text import number

if TYPE_CHECKING:
    import networkx as nx

COLOURS = {
    "min": "#4c9be8",
    "max": "#e8604c",
    "join": "#8fd16f",
    "split": "#f2c14e",
    "saddle": "#b07cd8",
}


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(graph: nx.MultiDiGraph, name: str = "reeb") -> str:
    """The graph as a DOT digraph; nodes at one height share a rank."""
    axis = graph.graph.get("axis", "z")
    domain, method = graph.graph.get("domain", "solid"), graph.graph.get("method", "")
    title = f"Reeb graph of {axis} ({domain}, {method})"
    lines = [
        f"digraph {_quote(name)} {{",
        f"  graph [rankdir=BT, label={_quote(title)}, labelloc=t, fontname=Helvetica];",
        "  node [shape=circle, fixedsize=true, width=0.75, style=filled,"
        " fontname=Helvetica, fontsize=10];",
        "  edge [arrowsize=0.6];",
    ]
    by_height: dict[float, list[int]] = {}
    for node, data in graph.nodes(data=True):
        by_height.setdefault(data["height"], []).append(node)
        attributes = {
            "label": f"{data['kind']}\n{axis}={number(data['height'])}",
            "fillcolor": COLOURS[data["kind"]],
            # Not "height": Graphviz would read it as the node's size in inches.
            "reeb_kind": data["kind"],
            "reeb_height": number(data["height"]),
            "down": str(data["down"]),
            "up": str(data["up"]),
            "pos_xyz": ",".join(number(data[c]) for c in "xyz"),
        }
        rendered = ", ".join(f"{key}={_quote(value)}" for key, value in attributes.items())
        lines.append(f"  {node} [{rendered}];")
    for u, v in graph.edges():
        lines.append(f"  {u} -> {v};")
    for nodes in by_height.values():
        if len(nodes) > 1:
            lines.append("  { rank=same; " + " ".join(f"{v};" for v in nodes) + " }")
    lines.append("}")
    return "\n".join(lines) + "\n"


def export_dot(graph: nx.MultiDiGraph, picture=None) -> bytes:
    """:func:`to_dot` as UTF-8 bytes."""
    return to_dot(graph).encode()


WRITERS = {"dot": Writer("dot", "Graphviz DOT", export_dot)}
