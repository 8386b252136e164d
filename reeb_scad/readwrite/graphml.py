"""GraphML, through networkx; graph attributes that are not scalars are joined into text."""

from __future__ import annotations

import io

import networkx as nx

from reeb_scad.readwrite.writer import Writer


def to_graphml(graph: nx.MultiDiGraph, picture=None) -> bytes:
    """The graph as GraphML (UTF-8 XML): attribute lists, such as the warnings,
    become one string each, a line per item."""
    copy = graph.copy()
    for key, value in list(copy.graph.items()):
        if isinstance(value, (list, tuple)):
            copy.graph[key] = "\n".join(map(str, value))
    buffer = io.BytesIO()
    nx.write_graphml(copy, buffer)
    return buffer.getvalue()


WRITERS = {"graphml": Writer("graphml", "GraphML", to_graphml)}
