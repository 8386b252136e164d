"""Whole pictures: a model (or a mesh) in 3D beside its Reeb graph, as the CLI writes them."""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx

from reeb_scad.draw import new_figure
from reeb_scad.draw.graph import draw_reeb_graph
from reeb_scad.draw.model import draw_boxes, draw_mesh
from reeb_scad.model import Model


@dataclass
class Drawing:
    """A figure and its panels' axes by name, for checking what was drawn."""

    figure: object  # matplotlib Figure
    panels: dict


def model_and_graph(model: Model, graph: nx.MultiDiGraph, axis: int, title: str = "") -> Drawing:
    """The model in 3D beside its Reeb graph (what ``reeb-scad --png`` draws).

    Examples
    --------
    >>> from reeb_scad import parse, reeb_graph
    >>> from reeb_scad.draw import render
    >>> model = parse("cube(1);")
    >>> drawing = model_and_graph(model, reeb_graph(model), 2, "one cube")
    >>> sorted(drawing.panels), render(drawing.figure, "png")[:4]
    (['boxes', 'graph'], b'\\x89PNG')
    """
    fig = new_figure(figsize=(10, 5))
    ax3d = draw_boxes(model.boxes, axis, fig.add_subplot(1, 2, 1, projection="3d"))
    ax3d.set_title(title or "model", fontsize=10)
    ax = draw_reeb_graph(graph, fig.add_subplot(1, 2, 2), title=graph_title(graph))
    return Drawing(fig, {"boxes": ax3d, "graph": ax})


def mesh_and_graph(mesh, graph: nx.MultiDiGraph, axis: int, title: str = "") -> Drawing:
    """A triangle mesh in 3D beside its Reeb graph."""
    fig = new_figure(figsize=(10, 5))
    ax3d = draw_mesh(mesh.vertices, mesh.triangles, axis, fig.add_subplot(1, 2, 1, projection="3d"))
    ax3d.set_title(title or "mesh", fontsize=10)
    ax = draw_reeb_graph(graph, fig.add_subplot(1, 2, 2), title=graph_title(graph))
    return Drawing(fig, {"triangles": ax3d, "graph": ax})


def graph_alone(graph: nx.MultiDiGraph, title: str = "") -> Drawing:
    """A Reeb graph on its own, when there is no model to draw beside it."""
    fig = new_figure(figsize=(5, 5))
    ax = draw_reeb_graph(graph, fig.add_subplot(), title=title or graph_title(graph))
    return Drawing(fig, {"graph": ax})


def graph_title(graph: nx.MultiDiGraph) -> str:
    method = {"mesh-raw": "tri mesh, tie-broken"}.get(graph.graph["method"], graph.graph["method"])
    return f"Reeb graph of {graph.graph['axis']} ({graph.graph['domain']}, {method})"
