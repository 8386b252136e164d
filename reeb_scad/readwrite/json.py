"""JSON: networkx node-link data of the directed multigraph."""

from __future__ import annotations

import json

import networkx as nx

from reeb_scad.errors import Diagnostic
from reeb_scad.readwrite.writer import Writer


def to_json(graph: nx.MultiDiGraph) -> str:
    """``{"directed": true, "multigraph": true, "graph": ..., "nodes": [...], "edges": [...]}``."""
    data = nx.node_link_data(graph, edges="edges")
    data["graph"] = {key: _plain(value) for key, value in data["graph"].items()}
    return json.dumps(data, indent=1) + "\n"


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
