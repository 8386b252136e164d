"""What a writer is: a format's name (the command line's flag), its help, and how
it renders a graph to bytes."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import networkx as nx

#: Gives the picture of the model beside its graph, drawn when first asked for.
Picture = Callable[[], object]


@dataclass(frozen=True)
class Writer:
    """A format: ``export(graph, picture)`` renders the graph to bytes.

    ``picture`` (a function giving a :class:`~reeb_scad.draw.pictures.Drawing`
    of the model beside its graph, or None) is read only by picture formats.
    """

    name: str
    help: str
    export: Callable[[nx.MultiDiGraph, Picture | None], bytes]
