"""Pictures as outputs: the model beside its Reeb graph, as PNG or SVG."""

from __future__ import annotations

from typing import TYPE_CHECKING

from reeb_scad.readwrite.writer import Picture, Writer

if TYPE_CHECKING:
    import networkx as nx


def _exporter(fmt: str):
    def export(graph: nx.MultiDiGraph, picture: Picture | None = None) -> bytes:
        """The picture (the graph alone when there is none) as ``fmt`` bytes."""
        from reeb_scad.draw import render
        from reeb_scad.draw.pictures import graph_alone

        drawing = picture() if picture is not None else graph_alone(graph)
        return render(drawing.figure, fmt)

    return export


export_png = _exporter("png")
export_svg = _exporter("svg")

WRITERS = {
    "png": Writer("png", "a picture: the model beside its Reeb graph", export_png),
    "svg": Writer("svg", "the same picture as SVG", export_svg),
}
