"""The Reeb graph model: a networkx MultiDiGraph with arcs pointing upward.

Every method (the sweep, the paper's algorithm, later the mesh methods)
produces a :class:`RawGraph` of nodes at heights and arcs between them; this
module turns it into the graph users get: regular nodes (one arc below, one
above) removed, parallel arcs kept, nodes numbered in height order and given
``height``, ``kind``, ``down``, ``up`` and a representative point ``x, y, z``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import networkx as nx

KINDS = ("min", "max", "join", "split", "saddle")


@dataclass
class RawGraph:
    """Nodes (height, representative point) and upward arcs, as a method built them."""

    heights: list[float] = field(default_factory=list)
    points: list[tuple[float, float, float]] = field(default_factory=list)
    arcs: list[tuple[int, int]] = field(default_factory=list)

    def add_node(self, height: float, point: tuple[float, float, float]) -> int:
        self.heights.append(float(height))
        self.points.append(tuple(float(c) for c in point))
        return len(self.heights) - 1


def node_kind(down: int, up: int) -> str:
    if down == 0:
        return "min"
    if up == 0:
        return "max"
    if up == 1:
        return "join"
    if down == 1:
        return "split"
    return "saddle"


def remove_regular_nodes(graph: nx.MultiDiGraph) -> None:
    """Splice out every node with exactly one arc below and one above, in place."""
    for node in list(graph.nodes):
        if graph.in_degree(node) == 1 and graph.out_degree(node) == 1:
            (below, _), (_, above) = (
                next(iter(graph.in_edges(node))),
                next(iter(graph.out_edges(node))),
            )
            graph.remove_node(node)
            graph.add_edge(below, above)


def build_graph(raw: RawGraph, *, axis: str, domain: str, method: str) -> nx.MultiDiGraph:
    """The user-facing graph of a :class:`RawGraph` (see the module docstring)."""
    work = nx.MultiDiGraph()
    work.add_nodes_from(range(len(raw.heights)))
    work.add_edges_from(raw.arcs)
    remove_regular_nodes(work)
    order = sorted(work.nodes, key=lambda v: (raw.heights[v], raw.points[v]))
    number = {old: new for new, old in enumerate(order)}
    graph = nx.MultiDiGraph(axis=axis, domain=domain, method=method)
    for old in order:
        down, up = work.in_degree(old), work.out_degree(old)
        x, y, z = raw.points[old]
        graph.add_node(
            number[old],
            height=raw.heights[old],
            kind=node_kind(down, up),
            down=down,
            up=up,
            x=x,
            y=y,
            z=z,
        )
    graph.add_edges_from(sorted((number[u], number[v]) for u, v in work.edges()))
    return graph


def loop_count(graph: nx.MultiGraph | nx.MultiDiGraph) -> int:
    """Independent cycles (first Betti number): arcs - nodes + components."""
    return graph.number_of_edges() - graph.number_of_nodes() + component_count(graph)


def component_count(graph: nx.MultiGraph | nx.MultiDiGraph) -> int:
    if graph.is_directed():
        return nx.number_weakly_connected_components(graph)
    return nx.number_connected_components(graph)
