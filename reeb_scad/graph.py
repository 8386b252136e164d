"""The Reeb graph model: a networkx MultiDiGraph with arcs pointing upward.

Every method (the solid and surface sweeps, the paper's algorithm, ascending
paths on a mesh) produces a :class:`RawGraph` of nodes at heights and arcs
between them; this module turns it into the graph users get: regular nodes (one arc below, one
above) removed, parallel arcs kept, nodes numbered in height order and given
``height``, ``kind``, ``down``, ``up`` and a representative point ``x, y, z``.

That graph is first an :class:`ArrayGraph`, which the writers read as they
read a networkx graph; networkx itself (a third of a second to import) is
loaded only when a networkx graph is asked for, so that the command line
starts without it.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from reeb_scad.connectivity import UnionFind, label_components
from reeb_scad.gcpause import paused_gc

if TYPE_CHECKING:
    import networkx as nx

KINDS = ("min", "max", "join", "split", "saddle")


@dataclass
class RawGraph:
    """Nodes (height, representative point) and upward arcs, as a method built them.

    Lists while nodes are added one by one; a method that makes them all at
    once may give arrays instead: heights (n,), points (n, 3), arcs (m, 2).
    """

    heights: list[float] | np.ndarray = field(default_factory=list)
    points: list[tuple[float, float, float]] | np.ndarray = field(default_factory=list)
    arcs: list[tuple[int, int]] | np.ndarray = field(default_factory=list)

    def add_node(self, height: float, point: tuple[float, float, float]) -> int:
        self.heights.append(float(height))
        self.points.append(tuple(float(c) for c in point))
        return len(self.heights) - 1


def node_kind(down: int, up: int) -> str:
    """What a node with ``down`` arcs below and ``up`` above is (one below and
    one above, a regular node kept for show, counts as a join)."""
    return node_kinds(np.array([down]), np.array([up]))[0]


_KINDS = ("min", "max", "join", "split", "saddle")


def node_kinds(down: np.ndarray, up: np.ndarray) -> list[str]:
    """:func:`node_kind` of every node at once: none below is a minimum, none
    above a maximum, then one above a join, one below a split, else a saddle.

    >>> node_kinds(np.array([0, 1, 1, 1, 2]), np.array([2, 0, 1, 2, 2]))
    ['min', 'max', 'join', 'split', 'saddle']
    """
    code = np.select([down == 0, up == 0, up == 1, down == 1], [0, 1, 2, 3], 4)
    return [_KINDS[c] for c in code.tolist()]


class ArrayGraph:
    """The user-facing Reeb graph as arrays, read like a networkx ``MultiDiGraph``.

    It answers what the writers ask of a graph (``graph.graph``,
    ``nodes(data=...)``, ``edges(keys=..., data=...)``, the counts) and
    :meth:`to_networkx` gives the networkx graph.  Nodes are 0..n-1 in height
    order; ``arcs`` (m, 2) are sorted, so parallel arcs are neighbours.

    Examples
    --------
    >>> graph = build_arrays(RawGraph([0.0, 1.0], [(0, 0, 0), (0, 0, 1)], [(0, 1)]),
    ...                      axis="z", domain="solid", method="sweep")
    >>> list(graph.nodes(data="kind")), list(graph.edges(keys=True))
    ([(0, 'min'), (1, 'max')], [(0, 1, 0)])
    >>> graph.to_networkx().nodes[1]["height"]
    1.0
    """

    def __init__(self, attributes: dict, heights, points, down, up, arcs: np.ndarray) -> None:
        self.graph = attributes
        self._heights, self._points = heights, points
        down, up = np.asarray(down, np.int64), np.asarray(up, np.int64)
        self._kinds = node_kinds(down, up)
        self._down, self._up = down.tolist(), up.tolist()
        self.arcs = arcs

    def number_of_nodes(self) -> int:
        return len(self._heights)

    def number_of_edges(self) -> int:
        return len(self.arcs)

    def is_directed(self) -> bool:
        return True

    def is_multigraph(self) -> bool:
        return True

    def __len__(self) -> int:
        return len(self._heights)

    def __iter__(self):
        return iter(range(len(self._heights)))

    def node_attributes(self) -> list[dict]:
        """Each node's attributes, as the networkx graph holds them."""
        return [
            {"height": hi, "kind": k, "down": di, "up": ui, "x": pi[0], "y": pi[1], "z": pi[2]}
            for hi, k, di, ui, pi in zip(
                self._heights, self._kinds, self._down, self._up, self._points
            )
        ]

    def node_columns(self) -> tuple[list[float], list[str], list[int], list[int], list]:
        """Heights, kinds, arcs below, arcs above and points of the nodes, as lists."""
        return self._heights, self._kinds, self._down, self._up, self._points

    def nodes(self, data: bool | str = False):
        """Node numbers; with ``data=True`` (node, attributes), with a name (node, value)."""
        if data is False:
            return iter(self)
        if data == "kind":  # what the summaries count: no dicts needed
            return enumerate(self._kinds)
        attributes = self.node_attributes()
        if data is True:
            return enumerate(attributes)
        return enumerate(a.get(data) for a in attributes)

    def edges(self, keys: bool = False, data: bool = False):
        """Arcs (u, v), with their key among parallel arcs and an empty attribute dict."""
        arcs = self.arcs.tolist()
        if not keys and not data:
            return map(tuple, arcs)
        out, previous, key = [], None, 0
        for u, v in arcs:
            key = key + 1 if (u, v) == previous else 0
            previous = (u, v)
            edge = (u, v, key) if keys else (u, v)
            out.append((*edge, {}) if data else edge)
        return iter(out)

    def component_count(self) -> int:
        """Connected components, arcs taken both ways."""
        return int(label_components(len(self), self.arcs).max(initial=-1)) + 1

    def to_networkx(self) -> nx.MultiDiGraph:
        """The same graph as a networkx ``MultiDiGraph`` (what the API returns)."""
        import networkx as nx

        graph = nx.MultiDiGraph(**self.graph)
        with paused_gc():  # millions of attribute dicts, no cycles
            _fill(graph, self.node_attributes(), self.arcs.tolist())
        return graph


def build_arrays(
    raw: RawGraph, *, axis: str, domain: str, method: str, keep_regular: bool = False
) -> ArrayGraph:
    """The user-facing graph of a :class:`RawGraph` (see the module docstring).

    ``keep_regular`` leaves nodes with one arc below and one above in place,
    for showing a method's own output as it is.  Works on arrays, so graphs of
    millions of nodes are built in seconds.
    """
    count = len(raw.heights)
    arcs = np.asarray(raw.arcs, dtype=np.int64).reshape(-1, 2)
    keep = np.ones(count, bool)
    if not keep_regular and len(arcs):
        arcs, keep = _splice_regular(arcs, count)
    heights = np.asarray(raw.heights, dtype=np.float64)
    points = np.asarray(raw.points, dtype=np.float64).reshape(-1, 3)
    kept = np.nonzero(keep)[0]
    order = _height_order(heights, points, kept)
    number = np.full(count, -1, np.int64)
    number[order] = np.arange(len(order))
    arcs = number[arcs]
    arcs = arcs[np.argsort(arcs[:, 0] * len(order) + arcs[:, 1], kind="stable")]
    down = np.bincount(arcs[:, 1], minlength=len(order))
    up = np.bincount(arcs[:, 0], minlength=len(order))
    attributes = {"axis": axis, "domain": domain, "method": method}
    with paused_gc():  # a list per point, no cycles
        h, p = heights[order].tolist(), points[order].tolist()
    return ArrayGraph(attributes, h, p, down, up, arcs)


def as_networkx(graph: nx.MultiDiGraph | ArrayGraph) -> nx.MultiDiGraph:
    """The graph as networkx holds it (an :class:`ArrayGraph` converted, others as given)."""
    return graph.to_networkx() if isinstance(graph, ArrayGraph) else graph


def build_graph(
    raw: RawGraph, *, axis: str, domain: str, method: str, keep_regular: bool = False
) -> nx.MultiDiGraph:
    """:func:`build_arrays` as a networkx graph."""
    arrays = build_arrays(raw, axis=axis, domain=domain, method=method, keep_regular=keep_regular)
    return arrays.to_networkx()


def _height_order(heights: np.ndarray, points: np.ndarray, kept: np.ndarray) -> np.ndarray:
    """``kept`` sorted by height, then x, y, z, then number.

    One sort by height; only runs of equal heights are sorted again by point
    (a full four-key sort costs several times more on millions of nodes).
    """
    order = kept[np.argsort(heights[kept], kind="stable")]
    h = heights[order]
    same = h[1:] == h[:-1]
    tied = np.zeros(len(order), bool)
    tied[1:] = same
    tied[:-1] |= same
    if tied.any():
        runs = order[tied]  # in height order, each run in number order
        p = points[runs]
        order[tied] = runs[np.lexsort((p[:, 2], p[:, 1], p[:, 0], h[tied]))]
    return order


def _fill(graph: nx.MultiDiGraph, attributes: list[dict], arcs: list[list[int]]) -> None:
    """Nodes 0..n-1 with ``attributes`` and the ``arcs`` (keys 0, 1, ... per pair).

    The same graph as ``add_nodes_from`` and ``add_edges_from`` make (a test
    checks it), written straight into the adjacency dicts of the new, empty
    graph: for 1.6 million nodes and arcs that took 2.4 s here where the
    public calls took 7.2 s (their checks per node and arc), and the graph
    build is most of what ``reeb_graph`` costs beyond the sweep.
    """
    count = len(attributes)
    graph._node.update(zip(range(count), attributes))
    succ = [{} for _ in range(count)]
    pred = [{} for _ in range(count)]
    for a, b in arcs:
        keys = succ[a].get(b)
        if keys is None:
            keys = succ[a][b] = pred[b][a] = {}
        keys[len(keys)] = {}
    graph._succ.update(zip(range(count), succ))  # _succ is _adj
    graph._pred.update(zip(range(count), pred))


def _splice_regular(arcs: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
    """Arcs with every chain through regular nodes (one arc in, one out) made one arc."""
    down = np.bincount(arcs[:, 1], minlength=count)
    up = np.bincount(arcs[:, 0], minlength=count)
    regular = (down == 1) & (up == 1)
    # For a regular node, the node its one arc above leads to; follow the chain
    # by pointer doubling until it reaches a node that is not regular.
    ahead = np.arange(count)
    out_of_regular = regular[arcs[:, 0]]
    ahead[arcs[out_of_regular, 0]] = arcs[out_of_regular, 1]
    for _ in range(64):  # doubling: 64 rounds cover any chain
        step = np.where(regular[ahead], ahead[ahead], ahead)
        if np.array_equal(step, ahead):
            break
        ahead = step
    else:
        raise ValueError("arcs through regular nodes form a cycle: arcs must point upward")
    start_arcs = arcs[~out_of_regular]
    end = np.where(regular[start_arcs[:, 1]], ahead[start_arcs[:, 1]], start_arcs[:, 1])
    return np.stack([start_arcs[:, 0], end], axis=1), ~regular


def loop_count(graph: nx.MultiGraph | nx.MultiDiGraph | ArrayGraph) -> int:
    """Independent cycles (first Betti number): arcs - nodes + components."""
    return graph.number_of_edges() - graph.number_of_nodes() + component_count(graph)


def component_count(graph: nx.MultiGraph | nx.MultiDiGraph | ArrayGraph) -> int:
    if isinstance(graph, ArrayGraph):
        return graph.component_count()
    import networkx as nx

    if graph.is_directed():
        return nx.number_weakly_connected_components(graph)
    return nx.number_connected_components(graph)


def contract_flat_arcs(raw: RawGraph) -> RawGraph:
    """Merge nodes joined by an arc that lies at one height; drop the loops this closes.

    Tie-breaking turns a flat critical area into several critical points at
    one height, joined by flat arcs.  Points connected through such arcs are
    one critical area, hence one node, and a loop lying inside one level set
    collapses.  Regular nodes are removed later by :func:`build_graph`.
    """
    areas = UnionFind()
    find = areas.find
    for u, v in raw.arcs:
        if raw.heights[u] == raw.heights[v]:
            ru, rv = find(u), find(v)
            areas.union(min(ru, rv), max(ru, rv))  # the lowest node stands for the area
    merged = RawGraph()
    new_id: dict[int, int] = {}
    for v in range(len(raw.heights)):
        root = find(v)
        if root not in new_id:
            new_id[root] = merged.add_node(raw.heights[root], raw.points[root])
    for u, v in raw.arcs:
        a, b = new_id[find(u)], new_id[find(v)]
        if a != b:
            merged.arcs.append((a, b))
    return merged


def signature(graph: nx.MultiDiGraph) -> list[tuple[float, str, int, int]]:
    """Nodes as sorted (height, kind, down, up)."""
    return sorted((d["height"], d["kind"], d["down"], d["up"]) for _, d in graph.nodes(data=True))


def equivalent(g1: nx.MultiDiGraph, g2: nx.MultiDiGraph, exact_up_to: int = 300) -> bool:
    """Same Reeb graph: isomorphic with equal node heights and kinds.

    Exact (VF2) up to ``exact_up_to`` nodes; beyond that, equal node
    signatures, arc counts and Weisfeiler-Lehman hashes (VF2 is too slow there).
    """
    import networkx as nx

    if signature(g1) != signature(g2) or g1.number_of_edges() != g2.number_of_edges():
        return False
    if g1.number_of_nodes() <= exact_up_to:
        return nx.is_isomorphic(
            g1, g2, node_match=lambda a, b: (a["height"], a["kind"]) == (b["height"], b["kind"])
        )
    return _wl_hash(g1) == _wl_hash(g2)


def _wl_hash(graph: nx.MultiDiGraph) -> str:
    import networkx as nx

    simple = nx.DiGraph()
    for node, data in graph.nodes(data=True):
        simple.add_node(node, label=f"{data['height']!r}/{data['kind']}")
    for u, v in set(graph.edges()):
        simple.add_edge(u, v, label=str(graph.number_of_edges(u, v)))
    with warnings.catch_warnings():  # a note that hashes changed across versions: both are ours
        warnings.simplefilter("ignore", UserWarning)
        return nx.weisfeiler_lehman_graph_hash(simple, node_attr="label", edge_attr="label")
