"""Time the surface sweep beside the solid sweep and the mesh route, in one run.

For each model family and size: the solid sweep and the surface sweep
(through the API, graph included), and the mesh route to the same surface
graph (manifold3d's union, then ascending paths), with a check that the
surface sweep and the mesh route agree.  Median of 3 runs under 10 s.
Writes bench/surface_vs_solid.md.

    .venv/bin/python bench/surface_vs_solid.py
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))

from families import FAMILIES  # noqa: E402

import reeb_scad  # noqa: E402
from reeb_scad.contacts import touching_pairs  # noqa: E402
from reeb_scad.graph import component_count, equivalent  # noqa: E402

SIZES = {
    "sparse": [1000, 10000, 100000],
    "dense": [100, 300, 1000, 3000, 10000, 30000],
    "lattice": [1000, 10000],
    "bars": [30, 100],
}
MESH_LIMIT = 20000  # boxes: beyond this the mesh route takes minutes


def timed(compute):
    """(value, median seconds): one run, or three when it takes under 10 s."""
    times, value = [], None
    for _ in range(3):
        start = time.perf_counter()
        value = compute()
        times.append(time.perf_counter() - start)
        if times[0] >= 10:
            break
    return value, statistics.median(times)


def _why_not(boxes, mesh, solid) -> str:
    """What is known to make the mesh route differ, or NO."""
    parts, solids = component_count(mesh), component_count(solid)
    if parts != solids:
        return f"no: manifold3d's mesh has {parts} parts, the union {solids}"
    _, dims = touching_pairs(boxes)
    return "no: edge or corner contacts" if (dims < 2).any() else "NO"


def measure(family: str, n: int) -> str:
    """One table row: both sweeps and the mesh route on one model."""
    boxes = FAMILIES[family](n)
    solid, t_solid = timed(lambda: reeb_scad.reeb_graph(boxes))
    surface, t_surface = timed(lambda: reeb_scad.reeb_graph(boxes, domain="surface"))
    mesh_cell, agree = "", ""
    if n <= MESH_LIMIT:
        mesh, t_mesh = timed(lambda: reeb_scad.reeb_graph(boxes, method="mesh"))
        mesh_cell = f"{t_mesh:.3g} s"
        agree = "yes" if equivalent(surface, mesh) else _why_not(boxes, mesh, solid)
    return (
        f"| {family} | {n} | {t_solid:.3g} s | {t_surface:.3g} s "
        f"| {t_surface / t_solid:.1f} | {mesh_cell} | {surface.number_of_nodes()} "
        f"| {solid.number_of_nodes()} | {agree} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "surface_vs_solid.md")
    args = parser.parse_args()
    rows = []
    for family, sizes in SIZES.items():
        for n in sizes:
            rows.append(measure(family, n))
            print(rows[-1], flush=True)
    text = "\n".join(
        [
            "# Surface sweep beside the solid sweep (one run)",
            "",
            "Times through the API (graph included), median of 3 where a run takes under",
            "10 s; the mesh route is manifold3d's union plus ascending paths. `agree`:",
            "the surface sweep's graph equals the mesh route's. Written by",
            "`bench/surface_vs_solid.py`.",
            "",
            "| family | n | solid sweep | surface sweep | surface / solid | mesh route "
            "| surface nodes | solid nodes | agree |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---|",
            *rows,
            "",
        ]
    )
    args.out.write_text(text)


if __name__ == "__main__":
    main()
