"""The real-file corpus through the mesh route: graphs, OpenSCAD's own mesh, times.

For each file in ``tests/corpus/inputs.txt``, as whole processes, one run each:

* ``openscad -o out.off FILE`` (CGAL: slow; a time limit per file), and
* ``reeb-scad FILE --domain surface --json out.json`` (``--method auto``),

then the surface graph of OpenSCAD's mesh by our mesh method
(``reeb-scad out.off``), compared with ours: isomorphic with node heights
equal to 1e-5 of the model's size.  Writes ``bench/corpus_meshes.md`` and
the rows as JSON beside it (``--rows``), so a run can be reported again.

    python scripts/mesh_corpus_report.py [--limit SECONDS] [--only SUBSTRING]
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus"
sys.path.insert(0, str(ROOT / "tests"))

from oracle import close_graphs, contracted, pruned  # noqa: E402


def timed(command: list[str], env: dict, limit: float) -> tuple[float, int | None, str]:
    """Wall time, exit status (None when the time limit stopped it) and stderr."""
    start = time.perf_counter()
    try:
        done = subprocess.run(command, capture_output=True, text=True, env=env, timeout=limit)
    except subprocess.TimeoutExpired:
        return time.perf_counter() - start, None, ""
    return time.perf_counter() - start, done.returncode, done.stderr


def graph_of(path: Path) -> nx.MultiDiGraph:
    data = json.loads(path.read_text())
    return nx.node_link_graph(data, edges="edges")


def openscad_export(path: Path, env: dict, limit: float, cache: Path | None, off: Path) -> dict:
    """OpenSCAD's ``.off`` of a file, its time and outcome; kept in ``cache`` (by the
    file's name and contents) when given, since CGAL takes minutes on some."""
    key = None
    if cache is not None:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
        key = cache / f"{path.stem}-{digest}"
        if key.with_suffix(".json").exists():
            if key.with_suffix(".off").exists():
                shutil.copy(key.with_suffix(".off"), off)
            return json.loads(key.with_suffix(".json").read_text())
    seconds, status, err = timed(["openscad", "-o", str(off), str(path)], env, limit)
    exported = status == 0 and off.exists() and off.stat().st_size > 0
    row = {
        "openscad_s": seconds,
        "openscad": "mesh" if exported else ("time limit" if status is None else "no mesh"),
    }
    if not exported:
        row["openscad_why"] = next(
            (line for line in err.splitlines() if "top level" in line or "ERROR" in line), ""
        )
    else:  # an export with errors: CGAL left out the parts it could not take
        errors = [line for line in err.splitlines() if line.startswith("ERROR:")]
        if errors:
            row["openscad_errors"] = f"{errors[0]} ({len(errors)} in all)"
    if key is not None:
        cache.mkdir(parents=True, exist_ok=True)
        if exported:
            shutil.copy(off, key.with_suffix(".off"))
        key.with_suffix(".json").write_text(json.dumps(row))
    return row


def cached(path: Path, cache: Path) -> bool:
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    return (cache / f"{path.stem}-{digest}.json").exists()


def measure(name: str, env: dict, limit: float, cache: Path | None = None) -> dict:
    path = CORPUS / name
    row: dict = {"name": name}
    with tempfile.TemporaryDirectory() as folder:
        off, ours, theirs = (Path(folder) / f for f in ("t.off", "o.json", "t.json"))
        row.update(openscad_export(path, env, limit, cache, off))
        exported = row["openscad"] == "mesh"
        command = [sys.executable, "-m", "reeb_scad", str(path), "--domain", "surface"]
        row["reeb_scad_s"], status, err = timed([*command, "--json", str(ours)], env, limit)
        row["ours"] = "graph" if status == 0 else ("time limit" if status is None else "error")
        if status == 0:
            graph = graph_of(ours)
            row["route"] = graph.graph.get("route", "")
            row["nodes"], row["arcs"] = graph.number_of_nodes(), graph.number_of_edges()
        elif status is not None:
            row["why"] = err.strip().splitlines()[-1] if err.strip() else ""
        if exported and status == 0:
            command = [sys.executable, "-m", "reeb_scad", str(off), "--json", str(theirs)]
            _, _, err = timed(command, env, limit)
            if theirs.exists():
                other = graph_of(theirs)
                heights = [d["height"] for _, d in other.nodes(data=True)] or [1.0]
                tol = 1e-5 * max(1.0, max(abs(h) for h in heights))
                row["same"] = close_graphs(graph, other, tol)
                if not row["same"]:  # ties that OpenSCAD's 6 digits make or break
                    row["same_pruned"] = close_graphs(pruned(graph, tol), pruned(other, tol), tol)
                if not row["same"] and not row["same_pruned"]:  # or its float turns unfold
                    mine, theirs_ = contracted(graph, tol), contracted(other, tol)
                    row["same_contracted"] = close_graphs(mine, theirs_, tol)
            else:  # our reader refused OpenSCAD's mesh (CGAL writes edges of 4 faces)
                row["same"] = None
                row["their_mesh"] = err.strip().splitlines()[-1].split("error: ")[-1] if err else ""
    return row


def report(rows: list[dict], limit: float) -> str:
    meshed = [r for r in rows if r["openscad"] == "mesh"]
    lines = [
        "# The real-file corpus through the mesh route",
        "",
        "One run of `python scripts/mesh_corpus_report.py` on 2 shared cores: every file of",
        "`tests/corpus/inputs.txt` through `openscad -o out.off` (CGAL) and through",
        "`reeb-scad FILE --domain surface --json out.json` (the default route), each a whole",
        f"process with a limit of {limit:.0f} s; then OpenSCAD's mesh through `reeb-scad out.off`",
        "and the two surface graphs compared (isomorphic, heights to 1e-5 of the model's size).",
        "",
        f"- files: {len(rows)}; OpenSCAD exports a 3D mesh of {len(meshed)}",
        f"  ({sum(r['openscad'] == 'time limit' for r in rows)} hit the time limit,"
        f" {sum(r['openscad'] == 'no mesh' for r in rows)} have no 3D geometry);",
        f"- of those {len(meshed)}, reeb-scad gives a graph of "
        f"{sum(r['ours'] == 'graph' for r in meshed)}, the same as the graph of OpenSCAD's mesh "
        f"for {sum(bool(r.get('same')) for r in meshed)} (OpenSCAD's own mesh is not a closed "
        f"2-manifold for {sum(r.get('same', 0) is None for r in meshed)}; another "
        f"{sum(bool(r.get('same_pruned')) for r in meshed)} are the same once pairs of "
        "critical points closer than 1e-5 of the size are cancelled, and "
        f"{sum(bool(r.get('same_contracted')) for r in meshed)} once arcs shorter than that "
        "are contracted);",
        f"- of all files, reeb-scad gives a graph of {sum(r['ours'] == 'graph' for r in rows)}.",
        "",
    ]
    both = [r for r in meshed if r["ours"] == "graph"]
    if both:
        theirs = sum(r["openscad_s"] for r in both)
        ours = sum(r["reeb_scad_s"] for r in both)
        faster = sum(r["reeb_scad_s"] < r["openscad_s"] for r in both)
        lines += [
            f"Time, on the {len(both)} files both finish: OpenSCAD's `.off` export {theirs:.1f} s,",
            f"reeb-scad {ours:.1f} s ({ours / theirs:.2f}x); reeb-scad is faster on {faster}.",
            "",
        ]
    by_repo = collections.defaultdict(list)
    for row in rows:
        by_repo[row["name"].split("/")[0]].append(row)
    lines += [
        "| repository | files | OpenSCAD meshes | reeb-scad graphs | same graph | "
        "OpenSCAD .off | reeb-scad |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for folder, group in sorted(by_repo.items()):
        lines.append(
            f"| {folder} | {len(group)} | {sum(r['openscad'] == 'mesh' for r in group)} "
            f"| {sum(r['ours'] == 'graph' for r in group)} "
            f"| {sum(bool(r.get('same')) for r in group)} "
            f"| {sum(r['openscad_s'] for r in group):.1f} s "
            f"| {sum(r['reeb_scad_s'] for r in group):.1f} s |"
        )
    lines += ["", "## Files where the graphs differ or reeb-scad gives none", ""]
    odd = [r for r in meshed if not r.get("same")]
    for r in odd:
        what = r.get("why") or ("graphs differ" if r["ours"] == "graph" else r["ours"])
        if r.get("same_pruned"):
            what = (
                "graphs differ only by pairs of critical points closer than 1e-5 of the size "
                "(the same once those are cancelled: ties that OpenSCAD's 6 digits make or break)"
            )
        if r.get("same_contracted"):
            what = (
                "graphs differ only by arcs shorter than 1e-5 of the size (the same once those "
                "are contracted: critical points tied in ours that OpenSCAD's mesh spreads "
                "over less than the tolerance)"
            )
        if r.get("openscad_errors") and r["ours"] == "graph":
            what += f"; OpenSCAD's export left parts out: {r['openscad_errors']}"
        if r.get("same") is None and r["ours"] == "graph":
            what = f"OpenSCAD's mesh cannot be read: {r.get('their_mesh', '')}"
        lines.append(f"- `{r['name']}`: {what}")
    if not odd:
        lines.append("None.")
    lines += ["", "## Routes the default took", ""]
    routes = collections.Counter(
        r["route"].split(" at ")[0] for r in rows if r["ours"] == "graph" and r.get("route")
    )
    lines += ["| route | files |", "|---|---:|"]
    lines += [f"| {route} | {count} |" for route, count in routes.most_common()]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "corpus_meshes.md")
    parser.add_argument("--rows", type=Path, default=ROOT / "bench" / "corpus_meshes.json")
    parser.add_argument("--limit", type=float, default=300.0, help="seconds per command")
    parser.add_argument("--only", default="", help="files whose name holds this")
    parser.add_argument("--from", dest="start", type=int, default=0, help="skip the first N files")
    parser.add_argument("--to", dest="stop", type=int, default=None, help="stop before file N")
    parser.add_argument(
        "--cache", type=Path, default=None, help="keep OpenSCAD's exports here, for re-runs"
    )
    parser.add_argument(
        "--cached-only", action="store_true", help="only the files whose export is cached"
    )
    parser.add_argument(
        "--report-only", nargs="*", type=Path, metavar="ROWS", help="report saved rows (JSON files)"
    )
    args = parser.parse_args()
    if args.report_only is not None:
        found = {}
        for path in args.report_only:  # a file measured twice: its first row
            for row in json.loads(path.read_text()):
                found.setdefault(row["name"], row)
        rows = list(found.values())
        order = (CORPUS / "inputs.txt").read_text().split("\n")
        rows.sort(key=lambda row: order.index(row["name"]))
        args.out.write_text(report(rows, args.limit))
        return
    library = [CORPUS / "libraries", CORPUS / "JustinSDK+dotSCAD" / "src"]
    os.environ["OPENSCADPATH"] = os.pathsep.join(map(str, library))
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    names = [n for n in (CORPUS / "inputs.txt").read_text().split("\n")[:-1] if args.only in n]
    names = names[args.start : args.stop]
    if args.cached_only:
        names = [n for n in names if cached(CORPUS / n, args.cache)]
    rows = []
    for number, name in enumerate(names, 1):
        rows.append(measure(name, env, args.limit, args.cache))
        args.rows.write_text(json.dumps(rows, indent=1))
        last = rows[-1]
        print(
            f"{number}/{len(names)} {name}: openscad {last['openscad']} {last['openscad_s']:.1f} s,"
            f" ours {last['ours']} {last['reeb_scad_s']:.1f} s, same {last.get('same')}",
            file=sys.stderr,
            flush=True,
        )
    args.out.write_text(report(rows, args.limit))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
