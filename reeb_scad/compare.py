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

from reeb_scad import methods
from reeb_scad.axes import axis_index
from reeb_scad.gcpause import paused_gc
from reeb_scad.graph import KINDS, component_count, equivalent, loop_count
from reeb_scad.methods import DOMAINS, METHODS, Variant, hole_reason
from reeb_scad.model import Model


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
    """Every variant of every method in :data:`~reeb_scad.methods.METHODS` on ``model``.

    Runs are shown solid domain first, each domain in the table's order.
    Within a domain each run is compared with the exact method's, and the
    exact solid and surface graphs with each other; a difference is fine
    when the method (or, between domains, a cross-section's hole) explains it.
    """
    axis = axis_index(axis)
    variants = sorted(
        (v for m in METHODS.values() for v in m.variants),
        key=lambda v: DOMAINS.index(v.domain),
    )
    runs = [_run(model, axis, v) for v in variants]
    result = Comparison(runs)
    reference: Run | None = None  # the exact graph of the domain before
    for domain in DOMAINS:
        mine = [
            (r, v) for r, v in zip(runs, variants) if v.domain == domain and r.graph is not None
        ]
        exact = next((r for r, v in mine if METHODS[v.method].exact), None)
        if exact is None:  # a model that is not boxes: the mesh method's graph is the one
            exact = next((r for r, v in mine if not v.note), None)
        if exact is None:
            continue
        if reference is not None:
            result.verdicts.append(_verdict(reference, exact, hole_reason, model, axis))
        for run, variant in mine:
            if run is not exact and not variant.note:
                explain = METHODS[variant.method].explain
                result.verdicts.append(_verdict(exact, run, explain, model, axis))
        reference = exact
    return result


def _run(model: Model, axis: int, variant: Variant) -> Run:
    method = METHODS[variant.method]
    if model.curved is not None and not method.reads_meshes:
        note = f"skipped: not boxes ({methods.not_a_box(model.curved)})"
        return Run(variant.label, variant.domain, None, note=note)
    if method.limit is not None and len(model) > method.limit:
        return Run(variant.label, variant.domain, None, note=f"skipped: O(n^3), n > {method.limit}")
    start = time.perf_counter()
    with paused_gc():  # one pause over the run and the graph, as reeb_graph has
        graph = methods.run(model, axis, variant.domain, variant.method, raw=variant.raw).graph()
    return Run(variant.label, variant.domain, graph, time.perf_counter() - start, variant.note)


def _verdict(first: Run, second: Run, explain, model: Model, axis: int) -> Verdict:
    agree = equivalent(first.graph, second.graph)
    reason = "" if agree or explain is None else explain(model, axis)
    return Verdict(first.label, second.label, agree, reason)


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
    table = [header, *(r for r in rows if r[3:] != [""] * (len(header) - 3))]  # notes aside
    widths = [max(len(r[i]) for r in table) for i in range(len(header))]
    widths[:2] = [max(len(r[i]) for r in [header, *rows]) for i in range(2)]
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
