"""JSON: networkx node-link data of the directed multigraph."""

from __future__ import annotations

import json

import networkx as nx


def to_json(graph: nx.MultiDiGraph) -> str:
    """``{"directed": true, "multigraph": true, "graph": ..., "nodes": [...], "edges": [...]}``."""
    data = nx.node_link_data(graph, edges="edges")
    return json.dumps(data, indent=1) + "\n"


def from_json(text: str) -> nx.MultiDiGraph:
    """Read back what :func:`to_json` wrote."""
    return nx.node_link_graph(json.loads(text), edges="edges")
