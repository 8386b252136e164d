"""JSON: networkx node-link data of the directed multigraph."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

from reeb_scad.errors import Diagnostic, warning_lines
from reeb_scad.readwrite.writer import Writer

if TYPE_CHECKING:
    import networkx as nx


def to_json(graph: nx.MultiDiGraph) -> str:
    """``{"directed": true, "multigraph": true, "graph": ..., "nodes": [...], "edges": [...]}``.

    The data is networkx's ``node_link_data(graph, edges="edges")``, gathered
    here so that an :class:`~reeb_scad.graph.ArrayGraph` is written without
    networkx.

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
    data = _array_node_link_data(graph) or node_link_data(graph)
    encode = json.JSONEncoder(separators=(", ", ": ")).encode
    out = ["{\n", ' "directed": ', encode(data["directed"]), ",\n"]
    out += [' "multigraph": ', encode(data["multigraph"]), ",\n", ' "graph": {']
    for n, (key, value) in enumerate(data["graph"].items()):
        out += [",\n" if n else "\n", "  ", encode(key), ": "]
        if isinstance(value, list) and value and all(type(d) is Diagnostic for d in value):
            out += ["[\n", *_warning_lines(value, "   "), "\n  ]"]
            continue
        value = _plain(value)
        if isinstance(value, list) and value:
            out += ["[\n", *_one_per_line(value, encode, "   "), "\n  ]"]
        else:
            out.append(encode(value))
    out.append("\n }," if data["graph"] else "},")
    for name, end in (("nodes", ","), ("edges", "\n")):
        items = data[name]
        out += ["\n", f' "{name}": [']
        if isinstance(items, _Encoded):
            out += ["\n  ", items, "\n ]", end] if items else ["]", end]
            continue
        out += ["\n", *_one_per_line(items, encode, "  "), "\n ]", end] if items else ["]", end]
    out.append("}\n")
    # Joined once: for 10^6 warnings each copy of the text is 400 MB.
    return "".join(out)


def node_link_data(graph) -> dict:
    """What ``networkx.node_link_data(graph, edges="edges")`` gives, from any graph that
    answers ``nodes(data=True)`` and ``edges(keys=True, data=True)``."""
    multigraph = graph.is_multigraph()
    if multigraph:
        edges = [{**d, "source": u, "target": v, "key": k}
                 for u, v, k, d in graph.edges(keys=True, data=True)]  # fmt: skip
    else:
        edges = [{**d, "source": u, "target": v} for u, v, d in graph.edges(data=True)]
    return {
        "directed": graph.is_directed(),
        "multigraph": multigraph,
        "graph": graph.graph,
        "nodes": [{**d, "id": n} for n, d in graph.nodes(data=True)],
        "edges": edges,
    }


class _Encoded(str):
    """Nodes or edges already encoded: one line each, joined."""


_NODE = '{"height": %r, "kind": "%s", "down": %d, "up": %d, "x": %r, "y": %r, "z": %r, "id": %d}'
_EDGE = '{"source": %d, "target": %d, "key": %d}'


def _array_node_link_data(graph) -> dict | None:
    """:func:`node_link_data` of an :class:`~reeb_scad.graph.ArrayGraph`, its nodes
    and edges encoded from the columns by one format each, byte for byte as the
    encoder writes them (in a third of the time); ``None`` for any other graph,
    and where a coordinate is not finite (the encoder writes ``NaN`` and
    ``Infinity`` where ``%r`` writes ``nan`` and ``inf``)."""
    from reeb_scad.graph import ArrayGraph

    if type(graph) is not ArrayGraph:
        return None
    heights, kinds, down, up, points = graph.node_columns()
    nodes = ",\n  ".join(
        [
            _NODE % (h, k, d, u, p[0], p[1], p[2], n)
            for n, (h, k, d, u, p) in enumerate(zip(heights, kinds, down, up, points))
        ]
    )
    if "inf" in nodes or "nan" in nodes:  # no key or kind holds either
        return None
    edges = ",\n  ".join([_EDGE % edge for edge in graph.edges(keys=True)])
    return {
        "directed": True,
        "multigraph": True,
        "graph": graph.graph,
        "nodes": _Encoded(nodes),
        "edges": _Encoded(edges),
    }


# Between two items of a list of objects, as the encoder writes them, and broken.
_BETWEEN = {dict: ("}, {", "},\n{")}


def _one_per_line(items: list, encode, indent: str) -> list[str]:
    """The items encoded one per line, each after ``indent``, as pieces to join.

    A list of strings is encoded at once with the line break as the item
    separator.  A list of objects is encoded at once too, which is twice as
    fast as item by item, and broken at the separators between items; that
    is done only when the separator occurs exactly once between each two
    items and nowhere else (not inside a string, not in a nested object).
    """
    kinds = {type(item) for item in items}
    if kinds == {str}:
        return _string_lines(items, indent)
    if len(kinds) == 1 and (kind := kinds.pop()) in _BETWEEN:
        between, broken = _BETWEEN[kind]
        text = encode(items)
        if text.count(between) == len(items) - 1:
            text = text.replace(between, broken.replace("\n", "\n" + indent))
            return [indent, text[1:-1]]
    return [indent, f",\n{indent}".join(map(encode, items))]


#: Warnings encoded this many at a time: the lines of 10^6 would hold 500 MB at once.
WARNINGS_AT_ONCE = 100_000


def _string_lines(strings: list[str], indent: str) -> list[str]:
    """Strings encoded one per line, after ``indent``, as pieces to join: at once,
    the line break the encoder's item separator (strings hold none of their own)."""
    return [indent, json.JSONEncoder(separators=(",\n" + indent, ": ")).encode(strings)[1:-1]]


def _warning_lines(diagnostics: list, indent: str) -> list[str]:
    """Diagnostics as JSON strings one per line, after ``indent``, as pieces to join."""
    pieces = []
    for start in range(0, len(diagnostics), WARNINGS_AT_ONCE):
        lines = warning_lines(diagnostics[start : start + WARNINGS_AT_ONCE])
        pieces += [",\n" if start else "", *_string_lines(lines, indent)]
    return pieces


def _plain(value):
    """Diagnostics as the lines they print, in lists too."""
    if isinstance(value, list):
        return [
            str(item) if type(item) is Diagnostic else _plain(item) if type(item) is list else item
            for item in value
        ]
    return str(value) if isinstance(value, Diagnostic) else value


def export_json(graph: nx.MultiDiGraph, picture=None) -> bytes:
    """:func:`to_json` as UTF-8 bytes."""
    return to_json(graph).encode()


def from_json(text: str) -> nx.MultiDiGraph:
    """Read back what :func:`to_json` wrote."""
    import networkx as nx

    return nx.node_link_graph(json.loads(text), edges="edges")


WRITERS = {"json": Writer("json", "JSON, networkx node-link data", export_json)}
