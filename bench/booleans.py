"""Exact booleans of boxes against manifold3d's booleans of the same CSG trees, in one run.

For each family and size: the exact evaluation of the tree to boxes
(:func:`reeb_scad.csg.boxes.tree_boxes` and the rounding to float64), the
number of boxes it makes, the solid sweep of those boxes (graph included),
and manifold3d's booleans of the same tree (cubes made before the clock
starts; the clock stops when the result is computed).  Median of 3 runs
where a run takes under 10 s.  Writes bench/booleans.md and bench/booleans.png.

    .venv/bin/python bench/booleans.py
"""

from __future__ import annotations

import argparse
import math
import random
import sys
from fractions import Fraction
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

import reeb_scad  # noqa: E402
from reeb_scad.csg.boxes import tree_boxes  # noqa: E402
from reeb_scad.csg.tree import Node, translation  # noqa: E402
from reeb_scad.model import Model  # noqa: E402

sys.path.insert(0, str(HERE))
from surface_vs_solid import timed  # noqa: E402  (median of 3 runs under 10 s)


def _cube(lo, size) -> Node:
    cube = Node("cube", (("size", tuple(size)), ("center", False)))
    return Node("multmatrix", (("m", translation(tuple(lo))),), (cube,))


def plate(n: int) -> Node:
    """A plate minus a k x k grid of square holes through it (n = k^2 holes)."""
    k = round(n**0.5)
    holes = [_cube((2 * i + 1, 2 * j + 1, -1), (1, 1, 3)) for i in range(k) for j in range(k)]
    return Node("difference", (), (_cube((0, 0, 0), (2 * k + 1, 2 * k + 1, 1)), *holes))


def lattice(n: int) -> Node:
    """A cube carved by m^2 bars along each axis into an m x m x m lattice (n = 3 m^2 bars)."""
    m = round((n / 3) ** 0.5)
    bars = []
    for i in range(m):
        for j in range(m):
            bars.append(_cube((-1, 3 * i + 1, 3 * j + 1), (3 * m + 2, 1, 1)))
            bars.append(_cube((3 * i + 1, -1, 3 * j + 1), (1, 3 * m + 2, 1)))
            bars.append(_cube((3 * i + 1, 3 * j + 1, -1), (1, 1, 3 * m + 2)))
    return Node("difference", (), (_cube((0, 0, 0), (3 * m,) * 3), *bars))


def random_tree(n: int, seed: int = 1) -> Node:
    """n cubes on a quarter grid under a random binary tree: 30% differences, 70% unions."""
    rng = random.Random(seed)
    side = max(4, round(2 * n ** (1 / 3))) * 4

    def build(m: int) -> Node:
        if m == 1:
            lo = [Fraction(rng.randint(0, side), 4) for _ in range(3)]
            return _cube(lo, [Fraction(rng.randint(4, 12), 4) for _ in range(3)])
        a = rng.randint(max(1, m // 4), max(1, 3 * m // 4)) if m > 3 else rng.randint(1, m - 1)
        left, right = build(a), build(m - a)
        return Node("difference" if rng.random() < 0.3 else "union", (), (left, right))

    return build(n)


FAMILIES = {
    "plate": (plate, [100, 1000, 10_000, 100_000], "a plate minus k x k holes"),
    "lattice": (lattice, [300, 1200, 2700], "a cube carved into a lattice by bars"),
    "random": (random_tree, [1000, 10_000, 100_000], "random trees, 30% differences"),
}


LIMIT = 60.0  # seconds: manifold3d is not run where its growth predicts more


def predicted(history: list[tuple[int, float]], n: int) -> float:
    """Seconds at size n, extrapolated from the last two sizes on a log-log line."""
    if len(history) < 2:
        return 0.0
    (n0, t0), (n1, t1) = history[-2:]
    slope = max(1.0, math.log(t1 / t0) / math.log(n1 / n0))
    return t1 * (n / n1) ** slope


def exact(tree: Node):
    found = tree_boxes(tree)
    boxes, sources = found.array(None)
    return Model(boxes, sources)


def manifold_booleans(tree: Node) -> float:
    """manifold3d's booleans of the tree, with its cubes made first: seconds."""
    from manifold3d import Manifold, OpType

    def leaves(node):
        if node.name == "multmatrix":
            (cube,) = node.children
            size = [float(s) for s in cube.param("size")]
            shift = [float(row[3]) for row in node.param("m")[:3]]
            return Manifold.cube(size).translate(shift)
        return (node.name, [leaves(child) for child in node.children])

    def evaluate(item):
        if isinstance(item, Manifold):
            return item
        name, parts = item
        parts = [evaluate(p) for p in parts]
        if name == "difference":
            rest = parts[1] if len(parts) == 2 else Manifold.batch_boolean(parts[1:], OpType.Add)
            return parts[0] - rest
        return Manifold.batch_boolean(parts, OpType.Add)

    built = leaves(tree)

    def run():
        result = evaluate(built)
        result.num_vert()  # booleans are lazy: this computes them
        return result

    return timed(run)[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=HERE)
    parser.add_argument("--max-n", type=int, default=100_000)
    args = parser.parse_args()
    sys.setrecursionlimit(100_000)
    rows, history, skipped = [], {}, {}
    for family, (make, sizes, about) in FAMILIES.items():
        for n in [s for s in sizes if s <= args.max_n]:
            tree = make(n)
            model, evaluation = timed(lambda tree=tree: exact(tree))
            boxes, sources = model.boxes, model.sources
            _, sweep = timed(lambda b=boxes, s=sources: reeb_scad.reeb_graph(Model(b, s)))
            guess = predicted(history.get(family, []), n)
            booleans = manifold_booleans(tree) if guess <= LIMIT else None
            if booleans is not None:
                history.setdefault(family, []).append((n, booleans))
            else:
                skipped[(family, n)] = guess
            rows.append((family, about, n, evaluation, len(model), sweep, booleans))
            print(
                f"{family} {n}: evaluation {evaluation:.3g} s, {len(model)} boxes, "
                f"sweep {sweep:.3g} s, manifold3d {booleans or guess:.3g} s",
                file=sys.stderr,
            )
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "booleans.md").write_text(report(rows, skipped))
    plot(rows, args.out / "booleans.png")


def report(rows, skipped) -> str:
    lines = [
        "# Exact booleans of boxes against manifold3d's",
        "",
        "Measured in one run of `bench/booleans.py` (part of `make bench`) on 2 cores, a",
        "shared, noisy machine.  Evaluation is the CSG tree to float64 boxes, exact",
        "(`tree_boxes`); the sweep is the solid graph along z with networkx graph; manifold3d",
        "is its booleans of the same tree, on cubes made before the clock starts.  Median",
        "of 3 runs under 10 s.  The goal: evaluation plus sweep at most 0.1 times",
        "manifold3d's booleans at 10^4 primitives, and near-linear growth.",
        "",
        "| family | primitives | evaluation | boxes | sweep | evaluation + sweep"
        " | manifold3d booleans | ratio |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for family, about, n, evaluation, boxes, sweep, booleans in rows:
        ours = evaluation + sweep
        if booleans is None:
            theirs, ratio = f"skipped (about {skipped[(family, n)]:.0f} s)", ""
        else:
            theirs, ratio = f"{booleans:.3g} s", f"{ours / booleans:.2g}x"
        lines.append(
            f"| {family} ({about}) | {n + 1 if family != 'random' else n} | {evaluation:.3g} s"
            f" | {boxes} | {sweep:.3g} s | {ours:.3g} s | {theirs} | {ratio} |"
        )
    lines += ["", "Growth of evaluation plus sweep, per family (time ratio over size ratio):", ""]
    for family in FAMILIES:
        mine = [(n, e + s) for f, _, n, e, _, s, _ in rows if f == family]
        for (n0, t0), (n1, t1) in zip(mine, mine[1:]):
            lines.append(
                f"- {family}: {n0} to {n1} primitives, time x{t1 / t0:.3g} for size x{n1 / n0:.3g}"
            )
    return "\n".join(lines) + "\n"


def plot(rows, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for family in FAMILIES:
        mine = [r for r in rows if r[0] == family]
        if not mine:
            continue
        sizes = [r[2] for r in mine]
        line = ax.loglog(sizes, [r[3] + r[5] for r in mine], "o-", label=f"{family}: exact + sweep")
        done = [r for r in mine if r[6] is not None]
        ax.loglog([r[2] for r in done], [r[6] for r in done], "s--", color=line[0].get_color(),
                  label=f"{family}: manifold3d booleans")  # fmt: skip
    ax.set_xlabel("primitives")
    ax.set_ylabel("seconds")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
