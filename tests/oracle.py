"""A brute-force Reeb graph of the solid on the compressed-coordinate grid.

Independent of the sweep: every cell of the grid of distinct x, y, z values
is inside or outside the union.  Slab k (between heights z[k] and z[k+1]) is
a 2D layer of cells joined across shared edges.  The level set at z[k] is the
set of 2D cells covered from below or from above; two neighbouring level
cells are joined when both are covered from the same side (so boxes meeting
only along an edge stay apart, as the rules require).  A slab component is
an arc from the level component under it to the one over it; regular nodes
are then removed by the shared graph model.
"""

from __future__ import annotations

import networkx as nx
import numpy as np

from reeb_scad.graph import RawGraph, build_graph, signature

__all__ = ["oracle_graph", "same_graph", "signature"]

AXES = "xyz"


def grid_inside(boxes: np.ndarray, axis: int):
    """Cell coordinates (u, v, height) and the inside mask, height axis last."""
    order = [a for a in range(3) if a != axis] + [axis]
    b = boxes[:, :, order]
    coords = [np.unique(b[:, :, a]) for a in range(3)]
    inside = np.zeros([len(c) - 1 for c in coords], bool)
    for lo, hi in zip(b[:, 0], b[:, 1]):
        i0, j0, k0 = (int(np.searchsorted(coords[a], lo[a])) for a in range(3))
        i1, j1, k1 = (int(np.searchsorted(coords[a], hi[a])) for a in range(3))
        inside[i0:i1, j0:j1, k0:k1] = True
    return coords, inside, order


def _label(present: np.ndarray, join_u: np.ndarray, join_v: np.ndarray) -> np.ndarray:
    """Component labels of present 2D cells (-1 elsewhere); join_u[i, j] joins (i, j)-(i+1, j)."""
    nu, nv = present.shape
    parent = list(range(nu * nv))

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for i, j in zip(*np.nonzero(join_u)):
        parent[find(i * nv + j)] = find((i + 1) * nv + j)
    for i, j in zip(*np.nonzero(join_v)):
        parent[find(i * nv + j)] = find(i * nv + j + 1)
    labels = np.full((nu, nv), -1)
    for i, j in zip(*np.nonzero(present)):
        labels[i, j] = find(i * nv + j)
    return labels


def oracle_raw(boxes: np.ndarray, axis: int = 2) -> RawGraph:
    coords, inside, order = grid_inside(boxes, axis)
    nu, nv, nk = inside.shape
    empty = np.zeros((nu, nv), bool)
    raw = RawGraph()
    level_nodes: list[dict[int, int]] = []
    level_labels = []
    for k in range(nk + 1):
        below = inside[:, :, k - 1] if k > 0 else empty
        above = inside[:, :, k] if k < nk else empty
        join_u = (below[:-1] & below[1:]) | (above[:-1] & above[1:])
        join_v = (below[:, :-1] & below[:, 1:]) | (above[:, :-1] & above[:, 1:])
        labels = _label(below | above, join_u, join_v)
        nodes = {}
        for i, j in zip(*np.nonzero(labels >= 0)):
            lab = int(labels[i, j])
            if lab not in nodes:
                point = [0.0, 0.0, 0.0]
                point[order[0]] = (coords[0][i] + coords[0][i + 1]) / 2
                point[order[1]] = (coords[1][j] + coords[1][j + 1]) / 2
                point[order[2]] = coords[2][k]
                nodes[lab] = raw.add_node(coords[2][k], tuple(point))
        level_nodes.append(nodes)
        level_labels.append(labels)
    for k in range(nk):
        layer = inside[:, :, k]
        labels = _label(layer, layer[:-1] & layer[1:], layer[:, :-1] & layer[:, 1:])
        seen = set()
        for i, j in zip(*np.nonzero(labels >= 0)):
            lab = int(labels[i, j])
            if lab in seen:
                continue
            seen.add(lab)
            low = level_nodes[k][int(level_labels[k][i, j])]
            high = level_nodes[k + 1][int(level_labels[k + 1][i, j])]
            raw.arcs.append((low, high))
    return raw


def oracle_graph(boxes, axis: int = 2) -> nx.MultiDiGraph:
    boxes = np.asarray(boxes, dtype=np.float64)
    return build_graph(oracle_raw(boxes, axis), axis=AXES[axis], domain="solid", method="oracle")


def same_graph(g1: nx.MultiDiGraph, g2: nx.MultiDiGraph) -> bool:
    """Isomorphic as directed multigraphs with equal node heights and kinds."""
    if sorted(d["height"] for _, d in g1.nodes(data=True)) != sorted(
        d["height"] for _, d in g2.nodes(data=True)
    ):
        return False
    if g1.number_of_edges() != g2.number_of_edges():
        return False
    return nx.is_isomorphic(
        g1, g2, node_match=lambda a, b: a["height"] == b["height"] and a["kind"] == b["kind"]
    )


def close_graphs(g1: nx.MultiDiGraph, g2: nx.MultiDiGraph, tol: float) -> bool:
    """Isomorphic, with node kinds equal and heights within ``tol`` (for graphs of two
    meshes of one model, one of them printed to 6 digits)."""
    if g1.number_of_nodes() != g2.number_of_nodes() or g1.number_of_edges() != g2.number_of_edges():
        return False
    h1 = sorted(d["height"] for _, d in g1.nodes(data=True))
    h2 = sorted(d["height"] for _, d in g2.nodes(data=True))
    if any(abs(a - b) > tol for a, b in zip(h1, h2)):
        return False
    return nx.is_isomorphic(
        g1,
        g2,
        node_match=lambda a, b: a["kind"] == b["kind"] and abs(a["height"] - b["height"]) <= tol,
    )


def pruned(graph: nx.MultiDiGraph, tol: float) -> nx.MultiDiGraph:
    """The graph with every leaf arc (a min or a max on a single arc) of height span at
    most ``tol`` cut off, again until none is left, and the nodes left with one arc
    below and one above spliced out; kinds as the degrees now say.

    Two meshes of one model, one printed to 6 digits, may differ by such pairs
    of critical points: a tie the rounding makes or breaks.
    """
    from reeb_scad.graph import node_kind

    g = nx.MultiDiGraph(graph)
    height = nx.get_node_attributes(g, "height")

    def splice(node) -> None:
        if g.in_degree(node) == 1 and g.out_degree(node) == 1:
            [(below, _)], [(_, above)] = list(g.in_edges(node)), list(g.out_edges(node))
            if below != node:
                g.remove_node(node)
                g.add_edge(below, above)

    changed = True
    while changed:
        changed = False
        for node in list(g):
            if node not in g:
                continue
            down, up = g.in_degree(node), g.out_degree(node)
            if down + up != 1:
                continue
            other = next(iter(g.successors(node) if up else g.predecessors(node)))
            if other != node and abs(height[node] - height[other]) <= tol:
                g.remove_node(node)
                splice(other)
                changed = True
    for node in list(g):
        if node in g:
            splice(node)
    for node in g:
        g.nodes[node]["kind"] = node_kind(g.in_degree(node), g.out_degree(node))
    return g


def contracted(graph: nx.MultiDiGraph, tol: float) -> nx.MultiDiGraph:
    """The graph with every arc of height span at most ``tol`` contracted (its upper
    end merged into its lower one), the loops that leaves on a node dropped, then
    :func:`pruned`.

    The graph of a model with exact ties (a Menger sponge turned so that a body
    diagonal is vertical: thousands of vertices at each of a few heights) has
    degenerate nodes where one level set does several things at once.  A mesh
    of it whose operands were turned in floats (OpenSCAD's) breaks those ties by
    a millionth: one split into seven arcs becomes a split into three and one
    into five, 10^-5 apart, and short loops open between them.  Contracting
    what is shorter than the tolerance undoes that unfolding; what is longer is
    kept.
    """
    g = nx.MultiDiGraph(graph)
    height = nx.get_node_attributes(g, "height")
    while True:
        short = next(
            ((u, v) for u, v in g.edges() if u != v and abs(height[u] - height[v]) <= tol), None
        )
        if short is None:
            break
        keep, gone = short
        for below, _ in list(g.in_edges(gone)):
            if below not in (gone, keep):  # the arcs between the two become no loop
                g.add_edge(below, keep)
        for _, above in list(g.out_edges(gone)):
            if above not in (gone, keep):
                g.add_edge(keep, above)
        g.remove_node(gone)
    return pruned(g, tol)
