"""Time the mesh route against cereeberus on the same meshes, in one run.

For random box unions of 10^3 and 10^4 boxes (about 15k and 150k
triangles): manifold3d's union, our ascending paths (critical points with
numpy, then paths and critical sets), and cereeberus' computeReeb on the same
mesh, with a check that the two graphs agree.  Writes bench/mesh_vs_cereeberus.md.

    .venv/bin/python bench/mesh_vs_cereeberus.py [--sizes 1000 10000]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from peers import cereeberus_graph  # noqa: E402

from reeb_scad.api import mesh_reeb_graph  # noqa: E402
from reeb_scad.graph import equivalent  # noqa: E402
from reeb_scad.mesh.meshing import mesh_boxes  # noqa: E402


def random_boxes(n: int, integer: bool, seed: int = 0) -> np.ndarray:
    """Boxes at a density where most touch a few others; integer ones tie often."""
    rng = np.random.default_rng(seed)
    side = 2.4 * n ** (1 / 3)
    if integer:
        lo = rng.integers(0, int(side), (n, 3)).astype(float)
        hi = lo + rng.integers(1, 3, (n, 3))
    else:
        lo = rng.uniform(0, side, (n, 3))
        hi = lo + rng.uniform(0.3, 1.5, (n, 3))
    return np.stack([lo, hi], axis=1)


def timed(fn, *args):
    start = time.perf_counter()
    value = fn(*args)
    return value, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "mesh_vs_cereeberus.md")
    args = parser.parse_args()
    rows = []
    for family in ("random", "integer"):
        for n in args.sizes:
            boxes = random_boxes(n, family == "integer")
            meshed, t_union = timed(mesh_boxes, boxes)
            ours, t_ours = timed(mesh_reeb_graph, meshed.mesh, 2)
            theirs, t_cer = timed(cereeberus_graph, meshed.mesh, 2)
            same = equivalent(ours, theirs)
            row = (
                family,
                n,
                len(meshed.mesh.triangles),
                t_union,
                t_ours,
                t_cer,
                t_cer / t_ours,
                ours.number_of_nodes(),
                same,
            )
            rows.append(row)
            print(*row, sep="\t", file=sys.stderr)
    lines = [
        "# Mesh route: ascending paths against cereeberus",
        "",
        "Measured in one run by `bench/mesh_vs_cereeberus.py` (2 cores, shared machine).",
        "Times in seconds; the last columns say whether the two graphs are the same.",
        "",
        "| boxes | n | triangles | manifold3d union | ascending paths | cereeberus "
        "| cereeberus / ours | nodes | equal |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for family, n, tris, tu, to, tc, ratio, nodes, same in rows:
        lines.append(
            f"| {family} | {n} | {tris} | {tu:.2f} | {to:.2f} | {tc:.2f} | "
            f"{ratio:.0f}x | {nodes} | {'yes' if same else 'NO'} |"
        )
    args.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
