"""The mesh route on large curved models, stage by stage, against OpenSCAD's own export.

For each model, in one run on this machine:

* reeb-scad's stages in one fresh process: evaluate (parse and interpret to
  the CSG tree), mesh (manifold3d, OpenSCAD's tessellation), the solid graph
  (cross-sections) and the surface graph (ascending paths), each with its
  wall time and the process's peak memory once it is done;
* the whole command ``reeb-scad FILE --json out.json`` (the default route);
* ``openscad -o out.off FILE`` (CGAL), stopped at ``LIMIT`` seconds.

Writes bench/curved.md.

    python bench/curved.py [--limit SECONDS] [--only NAME]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from processes import child_output, whole_process

HERE = Path(__file__).resolve().parent

MODELS = {
    "plate, 10^3 holes": (
        "difference() {\n  cube([96, 96, 2]);\n"
        "  for (i = [0:31], j = [0:31]) translate([3 * i + 1.5, 3 * j + 1.5, -1])"
        " cylinder(h=4, r=1, $fn=16);\n}\n"
    ),
    "plate, 10^4 holes": (
        "difference() {\n  cube([300, 300, 2]);\n"
        "  for (i = [0:99], j = [0:99]) translate([3 * i + 1.5, 3 * j + 1.5, -1])"
        " cylinder(h=4, r=1, $fn=16);\n}\n"
    ),
    "row of 10^3 spheres": "for (i = [0:999]) translate([3 * i, 0, 0]) sphere(1, $fn=16);\n",
    "twist, 10^3 slices": (
        "linear_extrude(height=100, twist=3600, slices=1000) square([10, 2], center=true);\n"
    ),
}

_STAGES = """
import resource, sys, time
t = time.perf_counter()
def mark(stage):
    global t
    now = time.perf_counter()
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(stage, now - t, peak, flush=True)
    t = time.perf_counter()
from reeb_scad.api import load_tree
from reeb_scad.mesh.meshing import mesh_tree
from reeb_scad.mesh.slabs import slab_graphs
from reeb_scad.mesh.ascending import ascending_paths
from reeb_scad.graph import contract_flat_arcs
mark("start-up")
tree = load_tree(sys.argv[1]).tree
mark("evaluate")
mesh = mesh_tree(tree).mesh
mark("mesh")
print("triangles", len(mesh.triangles), 0)
slab_graphs(mesh, 2)
mark("solid graph")
contract_flat_arcs(ascending_paths(mesh, mesh.vertices[:, 2])[0])
mark("surface graph")
"""


def measure(name: str, source: str, folder: Path, limit: float) -> dict:
    path = folder / "model.scad"
    path.write_text(source)
    row: dict = {"name": name}
    for line in child_output(_STAGES, str(path)).splitlines():
        stage, seconds, peak = line.rsplit(" ", 2)
        row[stage] = (float(seconds), float(peak))
    command = [sys.executable, "-m", "reeb_scad", str(path), "--json", str(folder / "out.json")]
    row["cli"] = whole_process(command, folder)
    try:
        row["openscad"] = whole_process(
            ["openscad", "-o", str(folder / "out.off"), str(path)], folder, timeout=limit
        )
    except subprocess.TimeoutExpired:
        row["openscad"] = None
    return row


def report(rows: list[dict], limit: float) -> str:
    lines = [
        "# Curved models through the mesh route",
        "",
        "One run of `python bench/curved.py` on 2 shared cores.  Stages in one fresh process",
        "(time, and the process's peak memory when the stage is done); the whole",
        "`reeb-scad FILE --json out.json`; and `openscad -o out.off FILE` (CGAL), stopped at",
        f"{limit:.0f} s.",
        "",
        "| model | triangles | evaluate | mesh | solid graph | surface graph | "
        "reeb-scad, whole | OpenSCAD `.off` | ratio |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        cell = lambda stage, row=row: "{:.2f} s, {:.0f} MB".format(*row[stage])  # noqa: E731
        cli = row["cli"][0]
        if row["openscad"] is None:
            theirs, ratio = f"> {limit:.0f} s", f"< {cli / limit:.3f}"
        else:
            theirs = f"{row['openscad'][0]:.1f} s, {row['openscad'][1]:.0f} MB"
            ratio = f"{cli / row['openscad'][0]:.3f}"
        lines.append(
            f"| {row['name']} | {int(row['triangles'][0])} | {cell('evaluate')} | "
            f"{cell('mesh')} | {cell('solid graph')} | {cell('surface graph')} | "
            f"{cli:.2f} s, {row['cli'][1]:.0f} MB | {theirs} | {ratio} |"
        )
    lines += [
        "",
        "The ratio is reeb-scad's whole command over OpenSCAD's export: below 1, faster.",
    ]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=float, default=900.0)
    parser.add_argument("--only", default="")
    parser.add_argument("--out", type=Path, default=HERE / "curved.md")
    args = parser.parse_args()
    rows = []
    for name, source in MODELS.items():
        if args.only in name:
            with tempfile.TemporaryDirectory() as folder:
                rows.append(measure(name, source, Path(folder), args.limit))
            print(name, rows[-1], flush=True)
    args.out.write_text(report(rows, args.limit))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
