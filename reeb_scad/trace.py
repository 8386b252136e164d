"""The sweep's steps as a table: height, components below and above, event, graph change."""

from __future__ import annotations

from reeb_scad import methods
from reeb_scad.graph import node_kind
from reeb_scad.model import AXES, Model
from reeb_scad.sweep.solid import Step
from reeb_scad.text import number, plural


def trace_steps(model: Model, axis: int, labels: bool = False) -> list[Step]:
    """The solid sweep's steps on ``model`` (with each box's component if ``labels``)."""
    return methods.run(model, axis, "solid", "sweep", trace=True, trace_labels=labels).steps


def describe_event(step: Step) -> str:
    parts = []
    if step.starts:
        parts.append(f"{plural(len(step.starts), 'box', 'boxes')} begin")
    if step.ends:
        parts.append(f"{plural(len(step.ends), 'box', 'boxes')} end")
    return ", ".join(parts)


def describe_change(step: Step) -> str:
    if not step.nodes:
        return "none (regular)"
    return ", ".join(
        f"new {node_kind(down, up)} ({down} below, {up} above)" for down, up in step.nodes
    )


def format_trace(steps: list[Step], axis: int, title: str = "") -> str:
    header = ("step", AXES[axis], "below", "above", "event", "graph change")
    rows = [
        (
            str(i),
            number(s.height),
            str(s.below),
            str(s.above),
            describe_event(s),
            describe_change(s),
        )
        for i, s in enumerate(steps, 1)
    ]
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    lines = [title] if title else []
    for row in [header, *rows]:
        numeric = [c.rjust(w) for c, w in zip(row[:4], widths[:4])]
        lines.append("  ".join(numeric + [row[4].ljust(widths[4]), row[5]]).rstrip())
    return "\n".join(lines) + "\n"
