"""GraphML, through networkx; graph attributes that are not scalars are joined into text."""

from __future__ import annotations

import io

from reeb_scad.errors import Diagnostic, warning_lines
from reeb_scad.readwrite.writer import Writer


def to_graphml(graph, picture=None) -> bytes:
    """The graph as GraphML (UTF-8 XML): attribute lists, such as the warnings,
    become one string each, a line per item."""
    import networkx as nx

    from reeb_scad.graph import as_networkx  # numpy, only when GraphML is written

    copy = as_networkx(graph).copy()
    for key, value in list(copy.graph.items()):
        if isinstance(value, (list, tuple)):
            if value and all(type(item) is Diagnostic for item in value):
                value = warning_lines(value)
            copy.graph[key] = "\n".join(map(str, value))
    buffer = io.BytesIO()
    nx.write_graphml(copy, buffer)
    return buffer.getvalue()


WRITERS = {"graphml": Writer("graphml", "GraphML", to_graphml)}
