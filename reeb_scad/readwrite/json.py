"""JSON: networkx node-link data of the directed multigraph."""

from __future__ import annotations

import json

import networkx as nx

from reeb_scad.errors import Diagnostic
from reeb_scad.readwrite.writer import Writer


def to_json(graph: nx.MultiDiGraph) -> str:
    """``{"directed": true, "multigraph": true, "graph": ..., "nodes": [...], "edges": [...]}``.

    One line per node, edge and warning, each written by the C encoder: a
    graph of 10^5 nodes is written in about a second, where ``indent``
    (Python's encoder) takes several.

    Examples
    --------
    >>> import networkx as nx
    >>> graph = nx.MultiDiGraph(axis="z")
    >>> graph.add_edge(0, 1)
    0
    >>> print(to_json(graph))
    {
     "directed": true,
     "multigraph": true,
     "graph": {
      "axis": "z"
     },
     "nodes": [
      {"id": 0},
      {"id": 1}
     ],
     "edges": [
      {"source": 0, "target": 1, "key": 0}
     ]
    }
    <BLANKLINE>
    """
    data = nx.node_link_data(graph, edges="edges")
    encode = json.JSONEncoder(separators=(", ", ": ")).encode
    graph_lines = []
    for key, value in data["graph"].items():
        value = _plain(value)
        if isinstance(value, list) and value:
            shown = "[\n" + _one_per_line(value, encode, "   ") + "\n  ]"
        else:
            shown = encode(value)
        graph_lines.append(f"  {encode(key)}: {shown}")
    parts = [
        "{",
        f' "directed": {encode(data["directed"])},',
        f' "multigraph": {encode(data["multigraph"])},',
        ' "graph": {' + ("\n" + ",\n".join(graph_lines) + "\n }," if graph_lines else "},"),
        _list("nodes", data["nodes"], encode) + ",",
        _list("edges", data["edges"], encode),
        "}",
    ]
    return "\n".join(parts) + "\n"


def _list(name: str, items: list, encode) -> str:
    if not items:
        return f' "{name}": []'
    return f' "{name}": [\n' + _one_per_line(items, encode, "  ") + "\n ]"


# Between two items of a list of objects, or of strings, as the encoder writes them.
_BETWEEN = {dict: ("}, {", "},\n{"), str: ('", "', '",\n"')}


def _one_per_line(items: list, encode, indent: str) -> str:
    """The items encoded one per line, each after ``indent``.

    A list of objects (or of strings) is encoded at once, which is twice as
    fast as item by item, and broken at the separators between items; that
    is done only when the separator occurs exactly once between each two
    items and nowhere else (not inside a string, not in a nested object).
    """
    kinds = {type(item) for item in items}
    if len(kinds) == 1 and (kind := kinds.pop()) in _BETWEEN:
        between, broken = _BETWEEN[kind]
        text = encode(items)[1:-1]
        if text.count(between) == len(items) - 1:
            return indent + text.replace(between, broken.replace("\n", "\n" + indent))
    return indent + f",\n{indent}".join(map(encode, items))


def _plain(value):
    """Diagnostics as the lines they print, in lists too."""
    if isinstance(value, list):
        return [_plain(item) for item in value]
    return str(value) if isinstance(value, Diagnostic) else value


def export_json(graph: nx.MultiDiGraph, picture=None) -> bytes:
    """:func:`to_json` as UTF-8 bytes."""
    return to_json(graph).encode()


def from_json(text: str) -> nx.MultiDiGraph:
    """Read back what :func:`to_json` wrote."""
    return nx.node_link_graph(json.loads(text), edges="edges")


WRITERS = {"json": Writer("json", "JSON, networkx node-link data", export_json)}
