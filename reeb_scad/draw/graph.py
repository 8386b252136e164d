"""A Reeb graph drawn with its height as the vertical axis.

Each node sits at its true height; the horizontal order comes from Graphviz's
``dot`` layout when it is installed (a readable order for graphs of hundreds
of nodes), else from the nodes' representative points.  Arcs are curves and
parallel arcs bow apart, so loops are visible.  Nodes are coloured by kind,
with a legend.  Every node and arc artist has a ``gid`` (``NAME-node-N``,
``NAME-arc-U-V-K``), which SVG output keeps as element ids; graphs of more
than :data:`ARTIST_LIMIT` nodes or arcs are drawn as one collection of arcs
(``NAME-arcs``) and one of nodes per kind (``NAME-nodes-KIND``), fast.
"""

from __future__ import annotations

import shutil
import subprocess

import networkx as nx

from reeb_scad.axes import AXES, axis_index, plane_axes
from reeb_scad.draw import axes
from reeb_scad.graph import KINDS, as_networkx
from reeb_scad.readwrite.dot import COLOURS, to_dot

DOT_LIMIT = 3000  # larger graphs are laid out from their points (dot gets slow)
ARTIST_LIMIT = 2000  # larger graphs are drawn as a few collections, not an artist each


def horizontal_order(graph: nx.MultiDiGraph) -> dict[int, float]:
    """An x coordinate per node: Graphviz dot's, or the representative point's."""
    if shutil.which("dot") and 0 < graph.number_of_nodes() <= DOT_LIMIT:
        try:
            done = subprocess.run(
                ["dot", "-Tplain"],
                input=to_dot(graph),
                capture_output=True,
                text=True,
                timeout=60,
                check=True,
            )
            x = {}
            for line in done.stdout.splitlines():
                fields = line.split()
                if fields and fields[0] == "node":
                    x[int(fields[1])] = float(fields[2])
            if len(x) == graph.number_of_nodes():
                return x
        except (subprocess.SubprocessError, ValueError, OSError):
            pass
    first = AXES[plane_axes(axis_index(graph.graph.get("axis", "z")))[0]]
    return {v: float(d[first]) for v, d in graph.nodes(data=True)}


def draw_reeb_graph(
    graph: nx.MultiDiGraph,
    ax=None,
    *,
    title: str | None = None,
    highlight_nodes=(),
    highlight_arcs=(),
    faded_nodes=(),
    faded_arcs=(),
    legend: bool = True,
    node_size: float | None = None,
    name: str = "reeb",
):
    """Draw ``graph`` with its height as the vertical axis; returns the axes.

    Parameters
    ----------
    graph : networkx.MultiDiGraph or ArrayGraph
        A Reeb graph, as :func:`reeb_scad.reeb_graph` returns it.
    ax : matplotlib Axes, optional
        Where to draw; new axes on a new pyplot figure when not given.
    title : str, optional
    highlight_nodes, highlight_arcs, faded_nodes, faded_arcs
        Nodes, and arcs as ``(u, v, key)``, drawn in red or greyed out.
    legend : bool
        A legend of the kinds of node present.
    node_size : float, optional
        Marker area; by default smaller as the graph grows.
    name : str
        Artists get gids ``{name}-node-N`` and ``{name}-arc-U-V-K``: give
        each graph of one figure its own ``name`` so that SVG ids stay unique.

    Examples
    --------
    >>> from reeb_scad import parse, reeb_graph
    >>> from reeb_scad.draw import new_figure
    >>> graph = reeb_graph(parse("cube(1); translate([0, 0, 1]) cube(1);"))
    >>> ax = draw_reeb_graph(graph, new_figure().add_subplot())
    >>> drawn_counts(ax)
    (2, 1)
    """
    graph = as_networkx(graph)
    ax = axes(ax)
    x = horizontal_order(graph)
    xs = sorted(set(x.values()))
    spread = (xs[-1] - xs[0]) if len(xs) > 1 else 1.0
    # Parallel arcs bow apart by a fixed amount of the drawing's width, so a
    # loop between two close heights is as visible as one between far ones.
    bow = 0.2 * max(spread, 2.0)
    _draw_arcs(graph, ax, x, bow, set(highlight_arcs), set(faded_arcs), name)
    size = node_size or max(12.0, min(120.0, 2400.0 / max(graph.number_of_nodes(), 1)))
    _draw_nodes(graph, ax, x, size, set(highlight_nodes), set(faded_nodes), name)
    widest = max((graph.number_of_edges(u, v) for u, v in graph.edges()), default=1)
    margin = 0.15 * spread + bow * max(1.0, (widest - 1) / 2 + 0.5)
    _frame(graph, ax, (xs[0] - margin, xs[-1] + margin))
    if title:
        ax.set_title(title, fontsize=10)
    if legend:
        _legend(graph, ax)
    return ax


def _frame(graph, ax, x_limits) -> None:
    """Limits with room round the drawing, the height axis labelled, no box."""
    heights = [d["height"] for _, d in graph.nodes(data=True)]
    h_span = (max(heights) - min(heights)) or 1.0
    ax.set_xlim(*x_limits)
    ax.set_ylim(min(heights) - 0.08 * h_span, max(heights) + 0.08 * h_span)
    ax.set_xticks([])
    ax.set_ylabel(graph.graph.get("axis", "z"))
    for side in ("top", "right", "bottom"):
        ax.spines[side].set_visible(False)


def _draw_arcs(graph, ax, x, bow: float, highlight: set, faded: set, name: str) -> None:
    """Every arc as a quadratic curve, parallel arcs bowed apart by ``bow``.

    Up to :data:`ARTIST_LIMIT` arcs each is its own arrow (with its own gid);
    beyond, all of them are one collection of curves, which draws in seconds.
    """
    from matplotlib.patches import FancyArrowPatch
    from matplotlib.path import Path

    if graph.number_of_edges() > ARTIST_LIMIT:
        _draw_arc_collection(graph, ax, x, bow, name)
        return
    for u, v in sorted(set(graph.edges())):
        count = graph.number_of_edges(u, v)
        (x0, y0), (x1, y1) = (x[u], graph.nodes[u]["height"]), (x[v], graph.nodes[v]["height"])
        for k in range(count):
            offset = (k - (count - 1) / 2) * bow
            control = ((x0 + x1) / 2 + 2 * offset, (y0 + y1) / 2)
            grey = (u, v, k) in faded
            strong = (u, v, k) in highlight
            arrow = FancyArrowPatch(
                path=Path([(x0, y0), control, (x1, y1)], [Path.MOVETO, Path.CURVE3, Path.CURVE3]),
                arrowstyle="-|>",
                mutation_scale=8,
                color="#bbbbbb" if grey else ("#d62728" if strong else "#444444"),
                linewidth=2.4 if strong else 1.0,
                linestyle="--" if grey else "-",
                zorder=1,
                gid=f"{name}-arc-{u}-{v}-{k}",
            )
            ax.add_patch(arrow)


def _draw_arc_collection(graph, ax, x, bow: float, name: str) -> None:
    from matplotlib.collections import PathCollection
    from matplotlib.path import Path

    paths = []
    codes = [Path.MOVETO, Path.CURVE3, Path.CURVE3]
    for u, v in sorted(set(graph.edges())):
        count = graph.number_of_edges(u, v)
        (x0, y0), (x1, y1) = (x[u], graph.nodes[u]["height"]), (x[v], graph.nodes[v]["height"])
        for k in range(count):
            control = ((x0 + x1) / 2 + 2 * (k - (count - 1) / 2) * bow, (y0 + y1) / 2)
            paths.append(Path([(x0, y0), control, (x1, y1)], codes))
    arcs = PathCollection(paths, facecolors="none", edgecolors="#444444", linewidths=0.6, zorder=1)
    arcs.set_gid(f"{name}-arcs")
    ax.add_collection(arcs)


def _draw_nodes(graph, ax, x, size: float, highlight: set, faded: set, name: str) -> None:
    """Every node at its height, coloured by kind (one collection per kind for big graphs)."""
    if graph.number_of_nodes() > ARTIST_LIMIT:
        for kind in KINDS:
            mine = [n for n, k in graph.nodes(data="kind") if k == kind]
            if mine:
                ax.scatter(
                    [x[n] for n in mine],
                    [graph.nodes[n]["height"] for n in mine],
                    s=size,
                    zorder=3,
                    gid=f"{name}-nodes-{kind}",
                    color=COLOURS[kind],
                    edgecolors="black",
                    linewidths=0.3,
                )
        return
    for node, data in graph.nodes(data=True):
        ax.scatter(
            [x[node]],
            [data["height"]],
            s=size,
            zorder=3,
            gid=f"{name}-node-{node}",
            color="#dddddd" if node in faded else COLOURS[data["kind"]],
            edgecolors="#d62728" if node in highlight else "black",
            linewidths=2.2 if node in highlight else 0.6,
        )


def _legend(graph, ax) -> None:
    present = [k for k in KINDS if any(d == k for _, d in graph.nodes(data="kind"))]
    handles = [
        ax.scatter([], [], s=40, color=COLOURS[k], edgecolors="black", linewidths=0.6, label=k)
        for k in present
    ]
    ax.legend(
        handles=handles, loc="upper left", fontsize=7, frameon=False, bbox_to_anchor=(1.0, 1.0)
    )


def drawn_counts(ax) -> tuple[int, int]:
    """The nodes and arcs of Reeb graphs drawn on ``ax`` (counted by their gids)."""
    nodes = sum("-node-" in (c.get_gid() or "") for c in ax.collections)
    nodes += sum(len(c.get_offsets()) for c in ax.collections if "-nodes-" in (c.get_gid() or ""))
    arcs = sum("-arc-" in (p.get_gid() or "") for p in ax.patches)
    arcs += sum(len(c.get_paths()) for c in ax.collections if (c.get_gid() or "").endswith("-arcs"))
    return nodes, arcs
