"""The real-file corpus, measured: same tree as OpenSCAD, boxes, Reeb graphs, times.

For each file in ``tests/corpus/inputs.txt``: whether our CSG tree is
OpenSCAD 2021.01's (the comparison of crosschecks/test_openscad_corpus),
whether the tree is boxes, booleans and quarter turns included (then its Reeb graph, as
the summary line gives it), and the wall time of ``openscad -o out.csg``
against ``reeb-scad FILE --csg out.csg`` on the same file, each a whole
process, one run each, on this machine: reeb-scad twice, with its parse cache
off and with a cache that starts the run empty (so a library is parsed the
first time a file includes it, as on a user's first run over these files).
The package's bytecode is compiled first, as pip does when it installs it.
Writes ``bench/corpus.md``.

    python scripts/corpus_report.py [--out bench/corpus.md]
"""

from __future__ import annotations

import argparse
import collections
import compileall
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus"
sys.path.insert(0, str(ROOT / "tests"))

from differential import compare  # noqa: E402

import reeb_scad  # noqa: E402
from reeb_scad.errors import ReebScadError  # noqa: E402
from reeb_scad.text import summary  # noqa: E402


def timed(command: list[str], env: dict) -> float:
    start = time.perf_counter()
    subprocess.run(command, capture_output=True, env=env, timeout=600, check=False)
    return time.perf_counter() - start


def measure(name: str, env: dict, cache: Path) -> dict:
    path = CORPUS / name
    with tempfile.TemporaryDirectory() as folder:
        problems = compare(path, Path(folder))
        theirs = timed(["openscad", "-o", f"{folder}/t.csg", str(path)], env)
        command = [sys.executable, "-m", "reeb_scad", str(path), "--csg", f"{folder}/o.csg"]
        uncached = timed(command, dict(env, REEB_SCAD_CACHE="off"))
        ours = timed(command, dict(env, REEB_SCAD_CACHE=str(cache)))
    row = {
        "name": name,
        "same": not problems,
        "openscad_s": theirs,
        "uncached_s": uncached,
        "reeb_scad_s": ours,
    }
    try:
        model = reeb_scad.load(path)
        if model.curved is not None:  # meshed: the first node that is not a box
            raise model.curved
    except ReebScadError as exc:
        row["boxes"] = None
        row["why"] = exc.message.split(";")[0]
    else:
        graph = reeb_scad.reeb_graph(model, "z")
        row["boxes"] = len(model)
        row["graph"] = summary(graph, "").strip().splitlines()[-1]
    return row


def report(rows: list[dict], repositories: dict) -> str:
    by_repo = collections.defaultdict(list)
    for row in rows:
        by_repo[row["name"].split("/")[0]].append(row)
    lines = [
        "# The real-file corpus",
        "",
        "Every file of `tests/corpus/inputs.txt`, evaluated by OpenSCAD 2021.01 (`-o out.csg`)",
        "and by reeb-scad (`--csg out.csg`), one run of `python scripts/corpus_report.py` on",
        "2 shared cores: trees compared as in crosschecks/test_openscad_corpus, and each",
        "command's wall time as a whole process (Python's start-up included). reeb-scad",
        "runs twice: with its parse cache off, and with a cache that starts the run empty",
        "(each library is parsed the first time a file includes it); the ratio is the",
        "second's time over OpenSCAD's.",
        "",
        "| repository | license | files | same tree as OpenSCAD | boxes | "
        "OpenSCAD, total | reeb-scad, no cache | reeb-scad | ratio |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for folder, group in sorted(by_repo.items()):
        source = repositories[folder]
        lines.append(
            f"| [{source['repository']}](https://github.com/{source['repository']}) "
            f"| {source['license']} | {len(group)} | {sum(r['same'] for r in group)} "
            f"| {sum(r['boxes'] is not None for r in group)} | {_times(group)} |"
        )
    lines.append(
        f"| **all** | | **{len(rows)}** | **{sum(r['same'] for r in rows)}** "
        f"| **{sum(r['boxes'] is not None for r in rows)}** | {_times(rows)} |"
    )
    per_file = sum(r["reeb_scad_s"] for r in rows) / len(rows)
    theirs = sum(r["openscad_s"] for r in rows) / len(rows)
    lines += ["", f"Per file: reeb-scad {per_file:.3f} s, OpenSCAD {theirs:.3f} s."]
    lines += ["", "## The models of boxes and their Reeb graphs (height z)", ""]
    lines += ["| file | boxes | Reeb graph |", "|---|---:|---|"]
    for row in rows:
        if row["boxes"] is not None:
            lines.append(f"| `{row['name']}` | {row['boxes']} | {row['graph']} |")
    lines += ["", "## What the other files hold first (why the sweep does not read them yet)", ""]
    reasons = collections.Counter(r["why"] for r in rows if r["boxes"] is None)
    lines += ["| first node that is not a box | files |", "|---|---:|"]
    for why, count in reasons.most_common():
        lines.append(f"| {why.split(' at ')[0].split(' is ')[0]} | {count} |")
    lines += ["", "## Files whose tree differs", ""]
    lines += [f"- `{r['name']}`" for r in rows if not r["same"]] or ["None."]
    return "\n".join(lines) + "\n"


def _times(rows: list[dict]) -> str:
    theirs, uncached, ours = (
        sum(r[k] for r in rows) for k in ("openscad_s", "uncached_s", "reeb_scad_s")
    )
    return f"{theirs:.1f} s | {uncached:.1f} s | {ours:.1f} s | {ours / theirs:.1f}x"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "corpus.md")
    args = parser.parse_args()
    compileall.compile_dir(ROOT / "reeb_scad", quiet=1)  # as pip does on install
    os.environ["REEB_SCAD_CACHE"] = "off"  # this process's comparisons fill no cache
    library = [CORPUS / "libraries", CORPUS / "JustinSDK+dotSCAD" / "src"]
    os.environ["OPENSCADPATH"] = os.pathsep.join(map(str, library))
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    names = (CORPUS / "inputs.txt").read_text().split("\n")[:-1]
    repositories = json.loads((CORPUS / "repositories.json").read_text())
    rows = []
    with tempfile.TemporaryDirectory() as cache:
        for number, name in enumerate(names, 1):
            rows.append(measure(name, env, Path(cache)))
            print(f"{number}/{len(names)} {name}", file=sys.stderr, flush=True)
    args.out.write_text(report(rows, repositories))
    print(f"wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
