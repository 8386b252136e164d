"""The Python API: load or parse a model, and compute its Reeb graph."""

from __future__ import annotations

import gc
from pathlib import Path

import networkx as nx
import numpy as np

from reeb_scad.errors import Diagnostic, ReebScadError
from reeb_scad.graph import build_graph
from reeb_scad.model import AXES, Model, as_boxes
from reeb_scad.scad import decode_source, evaluate, parse_program

METHODS = ("sweep", "naive", "mesh")
DOMAINS = ("solid", "surface")
# The domain each method computes when none is asked for.
DEFAULT_DOMAIN = {"sweep": "solid", "naive": "solid", "mesh": "surface"}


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
    model: Model | np.ndarray,
    axis: str | int = "z",
    domain: str | None = None,
    method: str = "sweep",
    *,
    raw: bool = False,
    progress=None,
) -> nx.MultiDiGraph:
    """The Reeb graph of the height ``axis`` on a model or an (n, 2, 3) array of boxes.

    Nodes carry ``height``, ``kind`` (min, max, join, split, saddle), ``down``,
    ``up`` and a representative point ``x, y, z``; arcs point upward.
    ``graph.graph["warnings"]`` lists contacts through an edge or corner only,
    where they leave two boxes apart.

    ``domain`` is ``"solid"`` (level sets are cross-sections) or ``"surface"``
    (level sets are their boundary curves); the sweep computes either from the
    boxes, the paper's algorithm the solid graph only, and ``method="mesh"``
    (manifold3d's union, then ascending paths) the surface graph only.
    ``raw=True`` (mesh only) keeps the tie-broken graph with its extra saddle
    pairs at tied heights instead of merging them.  ``progress(done, total)``
    is called now and then during a long sweep.
    """
    paused = gc.isenabled()
    gc.disable()  # results are large and acyclic: collections would only slow them down
    try:
        return _reeb_graph(model, axis, domain, method, raw, progress)
    finally:
        if paused:
            gc.enable()


def _reeb_graph(model, axis, domain, method, raw, progress) -> nx.MultiDiGraph:
    if not isinstance(model, Model):
        model = Model(as_boxes(model))
    axis_index = _axis_index(axis)
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, not {method!r}")
    domain = DEFAULT_DOMAIN[method] if domain is None else domain
    if domain not in DOMAINS:
        raise ValueError(f"domain must be one of {DOMAINS}, not {domain!r}")
    if (method, domain) not in SUPPORTED:
        raise ValueError(f"method {method!r} computes the {DEFAULT_DOMAIN[method]} domain only")
    if raw and method != "mesh":
        raise ValueError("raw=True applies to method='mesh' only")
    if method == "mesh":
        from reeb_scad.mesh.meshing import mesh_boxes

        graph = mesh_reeb_graph(mesh_boxes(model.boxes).mesh, axis_index, raw=raw)
        graph.graph["warnings"] = []
        return graph
    if method == "sweep" and domain == "surface":
        from reeb_scad.contacts import touching_pairs
        from reeb_scad.sweep.surface import sweep_surface

        contacts = touching_pairs(model.boxes)
        raw = sweep_surface(model.boxes, axis_index, contacts=contacts, progress=progress)
        warnings = _thin_contact_warnings(model, axis_index, contacts[1])
    elif method == "sweep":
        from reeb_scad.sweep.solid import sweep_solid

        result = sweep_solid(model.boxes, axis_index, progress=progress)
        raw, warnings = (
            result.graph,
            [_contact_warning(model, c, axis_index) for c in result.weak_contacts],
        )
    elif method == "naive":
        from reeb_scad.sweep.naive import naive_reeb

        raw, warnings = naive_reeb(model.boxes, axis_index), []
    graph = build_graph(raw, axis=AXES[axis_index], domain=domain, method=method)
    graph.graph["warnings"] = [str(w) for w in warnings]
    return graph


SUPPORTED = {("sweep", "solid"), ("sweep", "surface"), ("naive", "solid"), ("mesh", "surface")}


def mesh_reeb_graph(mesh, axis: str | int = "z", *, raw: bool = False) -> nx.MultiDiGraph:
    """The surface Reeb graph of a closed triangle mesh, by ascending paths.

    ``mesh`` is a :class:`~reeb_scad.mesh.surface.TriangleMesh`.  By default
    nodes joined by arcs at one height are merged (the exact graph with ties);
    ``raw=True`` keeps the tie-broken Morse graph.
    """
    from reeb_scad.graph import contract_flat_arcs
    from reeb_scad.mesh.ascending import ascending_paths

    axis_index = _axis_index(axis)
    result, _ = ascending_paths(mesh, mesh.vertices[:, axis_index])
    if raw:
        return build_graph(
            result, axis=AXES[axis_index], domain="surface", method="mesh-raw", keep_regular=True
        )
    return build_graph(
        contract_flat_arcs(result), axis=AXES[axis_index], domain="surface", method="mesh"
    )


def _axis_index(axis: str | int) -> int:
    if axis in AXES:
        return AXES.index(axis)
    if axis in (0, 1, 2):
        return int(axis)
    raise ValueError(f"axis must be one of x, y, z, not {axis!r}")


def _thin_contact_warnings(model: Model, axis: int, dims: np.ndarray) -> list[Diagnostic]:
    """The edge and corner contacts the solid sweep warns about (only run when there are any).

    ``dims`` are the dimensions of the boxes' contacts (from ``touching_pairs``).
    """
    from reeb_scad.sweep.solid import sweep_solid

    if not (dims < 2).any():
        return []
    weak = sweep_solid(model.boxes, axis).weak_contacts
    return [_contact_warning(model, c, axis) for c in weak]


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
