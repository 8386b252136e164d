"""GraphML, through networkx; graph attributes that are not scalars are joined into text."""

from __future__ import annotations

import io

import networkx as nx


def to_graphml(graph: nx.MultiDiGraph) -> bytes:
    copy = graph.copy()
    for key, value in list(copy.graph.items()):
        if isinstance(value, (list, tuple)):
            copy.graph[key] = "\n".join(map(str, value))
    buffer = io.BytesIO()
    nx.write_graphml(copy, buffer)
    return buffer.getvalue()
