"""The Python API: load or parse a model, and compute its Reeb graph."""

from __future__ import annotations

from pathlib import Path

import networkx as nx
import numpy as np

from reeb_scad.errors import Diagnostic, ReebScadError
from reeb_scad.graph import build_graph
from reeb_scad.model import AXES, Model, as_boxes
from reeb_scad.scad import decode_source, evaluate, parse_program

METHODS = ("sweep", "naive")
DOMAINS = ("solid",)


def parse(text: str, filename: str | None = None) -> Model:
    """Evaluate OpenSCAD source text to a :class:`Model`; raises :class:`ReebScadError`."""
    return evaluate(parse_program(text, filename))


def load(path: str | Path) -> Model:
    """Read and evaluate a ``.scad`` file."""
    name = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise ReebScadError(f"cannot read the file: {exc.strerror or exc}", file=name) from None
    return parse(decode_source(data, name), name)


def reeb_graph(
    model: Model | np.ndarray, axis: str | int = "z", domain: str = "solid", method: str = "sweep"
) -> nx.MultiDiGraph:
    """The Reeb graph of the height ``axis`` on a model or an (n, 2, 3) array of boxes.

    Nodes carry ``height``, ``kind`` (min, max, join, split, saddle), ``down``,
    ``up`` and a representative point ``x, y, z``; arcs point upward.
    ``graph.graph["warnings"]`` lists contacts through an edge or corner only,
    where they leave two boxes apart.
    """
    if not isinstance(model, Model):
        model = Model(as_boxes(model))
    axis_index = _axis_index(axis)
    if domain not in DOMAINS:
        raise ValueError(f"domain must be one of {DOMAINS}, not {domain!r}")
    if method == "sweep":
        from reeb_scad.sweep.solid import sweep_solid

        result = sweep_solid(model.boxes, axis_index)
        raw, warnings = (
            result.graph,
            [_contact_warning(model, c, axis_index) for c in result.weak_contacts],
        )
    elif method == "naive":
        from reeb_scad.sweep.naive import naive_reeb

        raw, warnings = naive_reeb(model.boxes, axis_index), []
    else:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    graph = build_graph(raw, axis=AXES[axis_index], domain=domain, method=method)
    graph.graph["warnings"] = [str(w) for w in warnings]
    return graph


def _axis_index(axis: str | int) -> int:
    if axis in AXES:
        return AXES.index(axis)
    if axis in (0, 1, 2):
        return int(axis)
    raise ValueError(f"axis must be one of x, y, z, not {axis!r}")


def _contact_warning(model: Model, contact, axis: int) -> Diagnostic:
    where = "a corner" if contact.dimension == 0 else "an edge"
    other = model.describe_box(contact.second)
    first = (
        "this cube"
        if model.sources[contact.first] is not None
        else model.describe_box(contact.first)
    )
    height = f"{AXES[axis]}={contact.height:g}"
    return Diagnostic(
        f"{first} and {other} touch only at {where}; at {height} they are not connected "
        "(boxes connect through a shared face or volume, not an edge or corner)",
        model.sources[contact.first],
        model.file,
    )
