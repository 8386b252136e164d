"""Run every method that applies to a model, side by side, and say which agree.

Methods may legitimately differ: the solid and the surface graph differ
where a cross-section has a hole, and the paper's Algorithm 1 misses links
through a plane that no box spans.  Each difference is either explained by
pointing at such a place, or reported as a failure.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from reeb_scad import api
from reeb_scad.contacts import touching_pairs
from reeb_scad.graph import KINDS, component_count, equivalent, loop_count
from reeb_scad.model import AXES, Model
from reeb_scad.sections import find_hole
from reeb_scad.text import number

NAIVE_LIMIT = 1500  # the paper's algorithm is O(n^3): beyond this it takes too long


@dataclass
class Run:
    label: str
    domain: str
    graph: nx.MultiDiGraph | None
    seconds: float = 0.0
    note: str = ""


@dataclass
class Verdict:
    first: str
    second: str
    agree: bool
    reason: str = ""  # why they differ, when they may

    @property
    def ok(self) -> bool:
        return self.agree or bool(self.reason)


@dataclass
class Comparison:
    runs: list[Run]
    verdicts: list[Verdict] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(v.ok for v in self.verdicts)


def compare(model: Model, axis: str | int = "z") -> Comparison:
    axis_index = AXES.index(axis) if isinstance(axis, str) else int(axis)
    runs = {
        "sweep": _run("sweep", "solid", lambda: api.reeb_graph(model, axis_index)),
        "surface sweep": _run(
            "surface sweep", "surface", lambda: api.reeb_graph(model, axis_index, "surface")
        ),
        "mesh": _run("mesh", "surface", lambda: api.reeb_graph(model, axis_index, method="mesh")),
        "mesh --raw": _run(
            "mesh --raw",
            "surface",
            lambda: api.reeb_graph(model, axis_index, method="mesh", raw=True),
            note="tie-broken: extra saddle pairs at tied heights",
        ),
    }
    if len(model) <= NAIVE_LIMIT:
        runs["naive"] = _run(
            "naive", "solid", lambda: api.reeb_graph(model, axis_index, "solid", "naive")
        )
    else:
        runs["naive"] = Run("naive", "solid", None, note=f"skipped: O(n^3), n > {NAIVE_LIMIT}")
    order = ["sweep", "naive", "surface sweep", "mesh", "mesh --raw"]
    result = Comparison([runs[k] for k in order])
    graphs = {k: run.graph for k, run in runs.items()}
    if graphs["naive"] is not None:
        agree = equivalent(graphs["sweep"], graphs["naive"])
        reason = "" if agree else _naive_reason(model, axis_index)
        result.verdicts.append(Verdict("sweep", "naive", agree, reason))
    agree = equivalent(graphs["sweep"], graphs["surface sweep"])
    reason = "" if agree else _domain_reason(model, axis_index)
    result.verdicts.append(Verdict("sweep", "surface sweep", agree, reason))
    agree = equivalent(graphs["surface sweep"], graphs["mesh"])
    reason = "" if agree else _contact_reason(model)
    result.verdicts.append(Verdict("surface sweep", "mesh", agree, reason))
    return result


def _run(label, domain, compute, note="") -> Run:
    start = time.perf_counter()
    graph = compute()
    return Run(label, domain, graph, time.perf_counter() - start, note)


def _naive_reason(model: Model, axis: int) -> str:
    """Two boxes meeting face to face through a plane: the paper's blind spot."""
    pairs, dims = touching_pairs(model.boxes)
    faces = pairs[dims == 2]
    boxes = model.boxes
    overlap = np.minimum(boxes[faces[:, 0], 1, axis], boxes[faces[:, 1], 1, axis]) - np.maximum(
        boxes[faces[:, 0], 0, axis], boxes[faces[:, 1], 0, axis]
    )
    through_plane = faces[overlap == 0]
    if not len(through_plane):
        return ""
    a, b = (int(i) for i in through_plane[0])
    height = max(boxes[a, 0, axis], boxes[b, 0, axis])
    return (
        f"{model.describe_box(a)} and {model.describe_box(b)} meet face to face at "
        f"{AXES[axis]}={number(height)}; the paper's algorithm links components across a "
        "height only through a box that spans it"
    )


def _domain_reason(model: Model, axis: int) -> str:
    hole = find_hole(model.boxes, axis)
    if hole is None:
        return ""
    u, v = (AXES[a] for a in range(3) if a != axis)
    return (
        f"solid vs surface: the cross-section at {number(hole.low)} < {AXES[axis]} < "
        f"{number(hole.high)} has a hole (around {u}={number(hole.point[0])}, "
        f"{v}={number(hole.point[1])}); its rim is a second boundary loop, so the surface "
        "graph has an arc there that the solid graph has not"
    )


def _contact_reason(model: Model) -> str:
    """Edge or corner contacts: manifold3d decides their topology its own way."""
    pairs, dims = touching_pairs(model.boxes)
    thin = pairs[dims < 2]
    if not len(thin):
        return ""
    a, b = (int(i) for i in thin[0])
    return (
        f"{model.describe_box(a)} and {model.describe_box(b)} touch only at an edge or corner "
        f"({len(thin)} such contact{'s' if len(thin) > 1 else ''}); manifold3d makes such a "
        "mesh manifold in its own way and may join what contact through area keeps apart"
    )


def format_comparison(result: Comparison, title: str = "") -> str:
    header = ["method", "domain", "nodes", *KINDS, "arcs", "loops", "parts", "time"]
    rows = []
    for run in result.runs:
        if run.graph is None:
            rows.append([run.label, run.domain, run.note] + [""] * (len(header) - 3))
            continue
        kinds = [d for _, d in run.graph.nodes(data="kind")]
        rows.append(
            [run.label, run.domain, str(run.graph.number_of_nodes())]
            + [str(kinds.count(k)) for k in KINDS]
            + [
                str(run.graph.number_of_edges()),
                str(loop_count(run.graph)),
                str(component_count(run.graph)),
                f"{run.seconds:.3f}s",
            ]
        )
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    lines = [title] if title else []
    for row in [header, *rows]:
        cells = [row[0].ljust(widths[0]), row[1].ljust(widths[1])]
        if len(row) > 2 and row[3:] == [""] * (len(header) - 3):
            cells.append(row[2])
        else:
            cells += [c.rjust(w) for c, w in zip(row[2:], widths[2:])]
        lines.append("  ".join(cells).rstrip())
    for run in result.runs:
        if run.graph is not None and run.note:
            lines.append(f"{run.label}: {run.note} (not compared)")
    for v in result.verdicts:
        if v.agree:
            lines.append(f"{v.first} = {v.second}: agree")
        elif v.reason:
            lines.append(f"{v.first} != {v.second}: expected, {v.reason}")
        else:
            lines.append(f"{v.first} != {v.second}: DISAGREE (no known reason; this is a bug)")
    return "\n".join(lines) + "\n"
