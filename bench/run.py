"""The benchmark: every method on growing models of four families, in one run.

    make bench            (or: .venv/bin/python bench/run.py)

Each measurement runs in its own process (bench/worker.py), so peak memory
is the method's own and a slow method cannot hold up the rest.  A run under
10 s is repeated three times and the median kept (and a call under 0.1 s is
repeated within its run, as timeit does).  A method is not run at a
size where its measured growth predicts more than 60 s.  Results go to
bench/results.md (a table, each time as a ratio to the sweep's, and the
targets) and bench/scaling.png (log-log).

Before any timing, a few GB of memory are written once and freed.  On a
virtual machine whose host backs the guest's memory lazily (this one does)
the first touch of each page after boot costs about 3 ms per MB, ten times a
normal page fault; without this the first large run of the bench, whichever
method it is, would pay for the whole machine's memory.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from families import FAMILIES  # noqa: E402

SIZES = [10, 100, 1000, 10_000, 100_000, 1_000_000]
METHODS = ["sweep", "sweep-arrays", "surface", "naive", "union", "mesh", "cereeberus", "vtk"]
LABELS = {
    "sweep": "sweep (reeb-scad)",
    "sweep-arrays": "sweep, graph as arrays",
    "surface": "surface sweep (reeb-scad)",
    "naive": "paper's Algorithm 1",
    "union": "manifold3d union alone",
    "mesh": "union + ascending paths",
    "cereeberus": "cereeberus on the mesh",
    "vtk": "VTK ReebGraphFilter on the mesh",
}
LIMIT = 60.0  # seconds: do not start a run predicted to take longer
WARM_GB = 6  # memory touched once before timing: more than any run's peak
TIMEOUT = 180.0


def available(method: str) -> bool:
    if method == "vtk":
        try:
            import vtkmodules.vtkFiltersGeneral  # noqa: F401
        except ImportError:
            return False
    if method == "cereeberus":
        try:
            import cereeberus  # noqa: F401
        except ImportError:
            return False
    return True


def measure(method: str, family: str, n: int) -> dict:
    """Median of three for runs under 10 s, one run otherwise; seconds and peak MB."""
    runs = []
    for attempt in range(1, 4):
        try:
            done = subprocess.run(
                [sys.executable, str(HERE / "worker.py"), method, family, str(n)],
                capture_output=True,
                text=True,
                timeout=TIMEOUT,
            )
        except subprocess.TimeoutExpired:
            return {"status": f"timeout ({TIMEOUT:.0f} s)"}
        if done.returncode != 0:
            how = f"signal {-done.returncode}" if done.returncode < 0 else f"exit {done.returncode}"
            last = (done.stderr.strip().splitlines() or [""])[-1][:60]
            return {"status": f"crashed in run {attempt} ({how}) {last}".strip()}
        runs.append(json.loads(done.stdout.strip().splitlines()[-1]))
        if runs[-1]["seconds"] >= 10:
            break
    return {
        "status": "ok",
        "seconds": statistics.median(r["seconds"] for r in runs),
        "peak_mb": max(r["peak_mb"] for r in runs),
        "runs": len(runs),
    }


def warm_memory(gigabytes: float) -> float:
    """Write ``gigabytes`` of memory once in a child process; seconds it took."""
    code = f"import numpy as np; np.ones(int({gigabytes} * 2**30) // 8)"
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], check=True)
    return time.perf_counter() - start


def predicted(history: list[tuple[int, float]], n: int) -> float:
    """Extrapolate from the last two sizes' measured growth (at least linear)."""
    if not history:
        return 0.0
    if len(history) == 1:
        (n0, t0), exponent = history[-1], 1.5
    else:
        (n1, t1), (n0, t0) = history[-2], history[-1]
        exponent = max(1.0, _log(t0 / max(t1, 1e-6)) / _log(n0 / n1)) if t1 > 0.05 else 1.5
    return t0 * (n / n0) ** exponent


def _log(x: float) -> float:
    import math

    return math.log(max(x, 1e-12))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--families", nargs="+", default=list(FAMILIES))
    parser.add_argument("--max-n", type=int, default=SIZES[-1])
    parser.add_argument("--out", type=Path, default=HERE)
    parser.add_argument(
        "--methods", nargs="+", choices=METHODS, default=METHODS, help="a subset, in table order"
    )
    args = parser.parse_args()
    wanted = [m for m in METHODS if m in args.methods]
    methods = [m for m in wanted if available(m)]
    missing = [m for m in wanted if m not in methods]
    results: dict[tuple[str, str, int], dict] = {}
    warm = warm_memory(WARM_GB)
    print(f"bench: {WARM_GB} GB of memory touched once in {warm:.1f} s", file=sys.stderr)
    started = time.perf_counter()
    for family in args.families:
        for method in methods:
            history: list[tuple[int, float]] = []
            for n in [s for s in SIZES if s <= args.max_n]:
                guess = predicted(history, n)
                if guess > LIMIT:
                    results[family, method, n] = {"status": f"skipped (about {guess:.0f} s)"}
                    continue
                result = measure(method, family, n)
                results[family, method, n] = result
                print(family, method, n, result, file=sys.stderr, flush=True)
                if result["status"] == "ok":
                    history.append((n, result["seconds"]))
                else:
                    history.append((n, LIMIT * 10))
    print(f"bench: {time.perf_counter() - started:.0f} s", file=sys.stderr)
    report = format_report(results, methods, missing, args.families)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.md").write_text(report)
    plot(results, methods, args.families, args.out / "scaling.png")
    print(report)


def _seconds(results, family, method, n):
    r = results.get((family, method, n))
    return r["seconds"] if r and r["status"] == "ok" else None


def format_report(results, methods, missing, families) -> str:
    lines = [
        "# Benchmark",
        "",
        f"Measured in one run of `make bench` on {os.cpu_count()} cores (a shared, noisy machine):",
        "wall time of the method alone (models are built first), median of 3 runs where a",
        "run takes under 10 s (a call under 0.1 s is repeated within its run for 0.5 s and",
        "the median call kept), peak memory of the worker process, and in brackets each time",
        "as a ratio to the sweep's at the same size.  'sweep' is `reeb_scad.reeb_graph`, which",
        "includes building the networkx graph users get; 'sweep, graph as arrays' is the sweep",
        "alone (`sweep_solid`).  The mesh peers are timed on a mesh made before the clock starts.",
        f"Before timing, {WARM_GB} GB of memory were written once, so that no run pays the",
        "virtual machine's first touch of its pages (about 3 ms per MB, once per boot).",
        "",
    ]
    if missing:
        lines += [
            f"Not installed, so not run: {', '.join(missing)} "
            "(`pip install 'reeb-scad[bench]'` brings VTK).",
            "",
        ]
    for family in families:
        doc = (FAMILIES[family].__doc__ or "").strip()
        lines += [
            f"## {family}: {doc}",
            "",
            "| n | " + " | ".join(LABELS[m] for m in methods) + " |",
            "|---:|" + "---:|" * len(methods),
        ]
        for n in SIZES:
            cells = []
            base = _seconds(results, family, "sweep", n)
            for method in methods:
                r = results.get((family, method, n))
                if r is None:
                    cells.append("")
                elif r["status"] != "ok":
                    cells.append(r["status"])
                else:
                    ratio = f" ({r['seconds'] / base:.3g}x)" if base and method != "sweep" else ""
                    cells.append(f"{r['seconds']:.3g} s, {r['peak_mb']:.0f} MB{ratio}")
            if any(cells):
                lines.append(f"| {n} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Targets", ""] + targets(results) + [""]
    return "\n".join(lines)


def targets(results) -> list[str]:
    out = []

    def check(text, ok):
        out.append(f"- {'met' if ok else 'NOT met'}: {text}")

    for n in (10_000, 100_000):
        for family in ("sparse", "dense"):
            u = _seconds(results, family, "union", n)
            for method in ("sweep", "sweep-arrays"):
                s = _seconds(results, family, method, n)
                if s and u:
                    check(
                        f"{family}, n = {n}: {LABELS[method]} {s:.3g} s = {s / u:.3f} x the "
                        f"union's {u:.3g} s (target at most 0.1)",
                        s <= 0.1 * u,
                    )
    v = _seconds(results, "dense", "naive", 1000)
    for method in ("sweep", "sweep-arrays"):
        s = _seconds(results, "dense", method, 1000)
        if s and v:
            check(
                f"dense, n = 1000: the paper's algorithm {v:.3g} s = {v / s:.0f} x the "
                f"{LABELS[method]}'s {s:.3g} s (target at least 1000)",
                v >= 1000 * s,
            )
    for method in ("sweep", "sweep-arrays"):
        r = results.get(("sparse", method, 1_000_000))
        if r and r["status"] == "ok":
            check(
                f"sparse, n = 10^6: {LABELS[method]} {r['seconds']:.3g} s and "
                f"{r['peak_mb']:.0f} MB (target under 60 s and 4096 MB)",
                r["seconds"] < 60 and r["peak_mb"] < 4096,
            )
        a = _seconds(results, "sparse", method, 100_000)
        b = _seconds(results, "sparse", method, 1_000_000)
        if a and b:
            check(
                f"sparse, 10^5 to 10^6: {LABELS[method]} time grows {b / a:.1f}-fold "
                "(target at most 13)",
                b / a <= 13,
            )
    return out


def plot(results, methods, families, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(families), figsize=(4.2 * len(families), 4), squeeze=False)
    for ax, family in zip(axes[0], families):
        for method in methods:
            points = [(n, _seconds(results, family, method, n)) for n in SIZES]
            points = [(n, t) for n, t in points if t]
            if points:
                ax.loglog(*zip(*points), marker="o", label=LABELS[method])
        ax.set_title(family)
        ax.set_xlabel("boxes")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("seconds")
    axes[0][-1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
