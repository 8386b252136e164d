"""The Python API: load or parse a model, and compute its Reeb graph."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from reeb_scad import methods
from reeb_scad.gcpause import paused_gc
from reeb_scad.model import Model, as_boxes
from reeb_scad.scad.evaluate import Evaluation, evaluate_source, model_of
from reeb_scad.scad.parser import read_source

if TYPE_CHECKING:
    import networkx as nx

__all__ = ["load", "load_tree", "mesh_reeb_graph", "parse", "parse_tree", "reeb_graph"]


def parse(
    text: str,
    filename: str | None = None,
    *,
    defines: Iterable[str] = (),
    on_echo=None,
    cache: bool = False,
) -> Model:
    """Evaluate OpenSCAD source text to a :class:`~reeb_scad.model.Model`.

    Parameters
    ----------
    text : str
        The program: OpenSCAD 2021.01, or the ``.csg`` OpenSCAD exports.
    filename : str, optional
        The name messages give the source by; ``include`` and ``use`` look
        for files next to it (next to the working folder without it).
    defines : iterable of str
        Assignments ``"name=value"`` that replace the program's own, as
        OpenSCAD's ``-D``.
    on_echo : callable, optional
        Called with each ``ECHO:`` line as ``echo`` makes it (the lines are
        also kept in ``model.echoes``).
    cache : bool
        ``text`` is the file ``filename``'s: its syntax tree is looked up in,
        or kept in, the parse cache (:mod:`reeb_scad.scad.parse_cache`) as
        the included files' always are.

    Returns
    -------
    Model
        The boxes, where each came from, and the warnings of evaluation; a
        program that is not only boxes has none, and its tree is meshed
        (``model.curved`` names its first node that is not a box).

    Raises
    ------
    ReebScadError
        A :class:`~reeb_scad.errors.ScadSyntaxError`,
        :class:`~reeb_scad.errors.ScadRuntimeError` (a failed ``assert``) or
        :class:`~reeb_scad.errors.BadValueError`, with its position.

    Examples
    --------
    >>> model = parse("translate([0.1, 0, 0]) cube(0.2); translate([0.3, 0, 0]) cube(1);")
    >>> bool(model.boxes[0, 1, 0] == model.boxes[1, 0, 0])   # 0.1 + 0.2 is exactly 0.3
    True
    """
    # The syntax tree is gone once evaluated: the boxes are found without it.
    evaluation = parse_tree(text, filename, defines=defines, on_echo=on_echo, cache=cache)
    return model_of(evaluation, filename)


def parse_tree(
    text: str,
    filename: str | None = None,
    *,
    defines: Iterable[str] = (),
    on_echo=None,
    cache: bool = False,
) -> Evaluation:
    """Evaluate OpenSCAD source text to its CSG tree, whatever geometry it holds; see
    :func:`parse`.

    Examples
    --------
    >>> from reeb_scad.csg.writer import to_csg
    >>> evaluation = parse_tree("r = 2; for (i = [0:1]) translate([i * r, 0, 0]) sphere(r);")
    >>> to_csg(evaluation.tree).splitlines()[2].strip()
    'sphere($fn = 0, $fa = 12, $fs = 2, r = 2);'
    """
    return evaluate_source(text, filename, defines, on_echo=on_echo, cache=cache)


def load(path: str | Path, *, defines: Iterable[str] = (), on_echo=None) -> Model:
    """Read and evaluate a ``.scad`` (or ``.csg``) file; see :func:`parse`.

    Raises :class:`~reeb_scad.errors.InputFileError` when the file cannot be
    read or is not UTF-8.
    """
    return parse(read_source(path), str(path), defines=defines, on_echo=on_echo, cache=True)


def load_tree(path: str | Path, *, defines: Iterable[str] = (), on_echo=None) -> Evaluation:
    """Read a file and evaluate it to its CSG tree; see :func:`parse_tree`."""
    text = read_source(path)
    return parse_tree(text, str(path), defines=defines, on_echo=on_echo, cache=True)


def reeb_graph(
    model: Model | np.ndarray,
    axis: str | int = "z",
    domain: str | None = None,
    method: str = "auto",
    *,
    raw: bool = False,
    progress=None,
) -> nx.MultiDiGraph:
    """The Reeb graph of the height ``axis`` on a model or an (n, 2, 3) array of boxes.

    Parameters
    ----------
    model : Model or array of shape (n, 2, 3)
        The model, or boxes as their lower and upper corners.
    axis : {"x", "y", "z"} or {0, 1, 2}
        The height.
    domain : {"solid", "surface"}, optional
        What a level set is: the solid's cross-section, or its boundary curves.
        By default the method's own (:data:`~reeb_scad.methods.METHODS`).
    method : {"auto", "sweep", "naive", "mesh"}
        ``auto``: the exact sweep where the model is boxes, else the mesh
        route (``graph.graph["route"]`` says which and why).  ``sweep``: the
        exact sweep (either domain); ``naive``: the paper's Algorithm 1
        (solid); ``mesh``: meshed with OpenSCAD's tessellation, then ascending
        paths (surface) or cross-sections between critical heights (solid).
    raw : bool
        With ``method="mesh"``: keep the tie-broken graph (saddle pairs at ties).
    progress : callable, optional
        ``progress(done, total)``, called now and then during a long sweep.

    Returns
    -------
    networkx.MultiDiGraph
        Arcs point upward.  Nodes carry ``height``, ``kind`` (min, max, join,
        split, saddle), ``down``, ``up`` and a point ``x, y, z``;
        ``graph.graph["warnings"]`` holds :class:`~reeb_scad.errors.Diagnostic`
        objects (boxes that touch only at an edge or corner, which stay apart).

    Examples
    --------
    A square frame standing upright: it splits and joins again, a loop.

    >>> frame = parse("cube([3, 1, 1]); translate([0, 0, 2]) cube([3, 1, 1]);"
    ...               "cube([1, 1, 3]); translate([2, 0, 0]) cube([1, 1, 3]);")
    >>> graph = reeb_graph(frame, "z")
    >>> [(d["kind"], d["height"]) for _, d in graph.nodes(data=True)], graph.number_of_edges()
    ([('min', 0.0), ('split', 1.0), ('join', 2.0), ('max', 3.0)], 4)

    Anything else is meshed.  A flat ring: annuli (one arc), bounded by two circles.

    >>> ring = parse("rotate_extrude($fn=16) translate([2, 0]) circle(0.5, $fn=8);", "ring.scad")
    >>> solid, surface = reeb_graph(ring), reeb_graph(ring, domain="surface")
    >>> solid.graph["route"], solid.number_of_edges(), surface.number_of_edges()
    ('mesh: rotate_extrude() at ring.scad:1:1', 1, 2)
    """
    if not isinstance(model, Model):
        model = Model(as_boxes(model))
    with paused_gc():  # the sweep's objects, then the graph's: no collection in between
        return methods.run(model, axis, domain, method, raw=raw, progress=progress).graph()


def mesh_reeb_graph(
    mesh, axis: str | int = "z", *, raw: bool = False, domain: str = "surface"
) -> nx.MultiDiGraph:
    """The Reeb graph of a closed triangle mesh: of its surface by ascending paths,
    or (``domain="solid"``) of the solid it bounds, from cross-sections.

    ``mesh`` is a :class:`~reeb_scad.mesh.surface.TriangleMesh`.  By default
    nodes joined by arcs at one height are merged (the exact graph with ties);
    ``raw=True`` keeps the tie-broken Morse graph (surface only).

    Examples
    --------
    >>> from reeb_scad.mesh.meshing import mesh_boxes
    >>> mesh = mesh_boxes(np.array([[[0, 0, 0], [1, 1, 1]]], float)).mesh
    >>> graph = mesh_reeb_graph(mesh)
    >>> [d["kind"] for _, d in graph.nodes(data=True)], graph.graph["warnings"]
    (['min', 'max'], [])
    """
    with paused_gc():
        return methods.run(mesh, axis, domain, "mesh", raw=raw).graph()
