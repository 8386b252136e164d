"""The front end against OpenSCAD 2021.01: parse, evaluate and the whole command line.

For each program, in one run:

- reeb-scad's parse (``parse_program``) and evaluation to boxes
  (``evaluate``), timed in a fresh process with the collector paused as the
  command line pauses it;
- the whole command line, ``reeb-scad FILE --json out.json`` (start-up,
  parse, evaluation, the sweep and the JSON), wall time and peak memory;
- ``openscad -o out.csg FILE``, wall time and peak memory;

and the ratio of the command line's time to OpenSCAD's (below 1: reeb-scad
is faster).  The programs: 10^4, 10^5 and 10^6 literal statements
``translate([x, y, z]) cube([1, 1, 1]);`` (x, y in 0..300, z in 0..30, seed
1); 10^5 statements of the main bench's sparse family, whose coordinates
(to 1/1000) are exact rationals; a triple ``for`` making 10^4 and 10^5
cubes; and a Menger sponge of level 3 (a recursive module, 8000 cubes).

Writes bench/frontend.md.

    .venv/bin/python bench/frontend.py [--skip-million]
"""

from __future__ import annotations

import argparse
import random
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import numpy as np  # noqa: E402
from families import FAMILIES  # noqa: E402
from processes import child_output, whole_process  # noqa: E402
from run import warm_memory  # noqa: E402

WARM_GB = 8  # touched once before timing (the virtual machine's first touch is slow)

MENGER = """module menger(n, s) {
  if (n == 0) cube(s);
  else
    for (i = [0:2], j = [0:2], k = [0:2])
      if ((i == 1 ? 1 : 0) + (j == 1 ? 1 : 0) + (k == 1 ? 1 : 0) < 2)
        translate([i, j, k] * s / 3) menger(n - 1, s / 3);
}
menger(3, 81);
"""


def write_programs(folder: Path, million: bool) -> list[tuple[str, Path]]:
    """The benchmark's programs, written into ``folder``: (label, path)."""
    programs = []
    for count in (10_000, 100_000, 1_000_000):
        if count == 1_000_000 and not million:
            continue
        rng = random.Random(1)
        path = folder / f"cubes{count}.scad"
        with path.open("w") as out:
            for _ in range(count):
                x, y, z = rng.randint(0, 300), rng.randint(0, 300), rng.randint(0, 30)
                out.write(f"translate([{x},{y},{z}]) cube([1,1,1]);\n")
        programs.append((f"{count:,} literal cube statements", path))
    path = folder / "sparse100000.scad"
    with path.open("w") as out:  # the main bench's sparse family, coordinates to 1/1000
        for lo, hi in FAMILIES["sparse"](100_000).round(3):
            size = np.maximum(hi - lo, 0.001)
            out.write(
                f"translate([{lo[0]:.3f}, {lo[1]:.3f}, {lo[2]:.3f}]) "
                f"cube([{size[0]:.3f}, {size[1]:.3f}, {size[2]:.3f}]);\n"
            )
    programs.append(("100,000 cube statements, decimal coordinates", path))
    for inner, label in ((9, "10^4"), (99, "10^5")):
        path = folder / f"loop{label[-1]}.scad"
        path.write_text(
            f"for (i = [0:99], j = [0:{inner}], k = [0:9]) translate([i, j, k] * 2) cube(1);\n"
        )
        programs.append((f"a triple for loop, {label} cubes", path))
    path = folder / "menger.scad"
    path.write_text(MENGER)
    programs.append(("Menger sponge, level 3 (8000 cubes)", path))
    return programs


_STAGES = (
    "import gc, sys, time\n"
    "from reeb_scad.scad.parser import parse_program, read_source\n"
    "from reeb_scad.scad.evaluate import evaluate\n"
    "gc.disable()\n"
    "text = read_source(sys.argv[1])\n"
    "start = time.perf_counter()\n"
    "program = parse_program(text, sys.argv[1])\n"
    "parsed = time.perf_counter()\n"
    "model = evaluate(program)\n"
    "print(parsed - start, time.perf_counter() - parsed, len(model.boxes))\n"
)


def stages(path: Path) -> tuple[float, float, int]:
    """(parse seconds, evaluate seconds, boxes) in a fresh process."""
    parse, evaluate, boxes = child_output(_STAGES, str(path)).split()
    return float(parse), float(evaluate), int(boxes)


#: Runs of each command, the two taking turns; the fastest of each is kept, since on a
#: shared machine a run is only ever slowed.  A row whose first run is longer than
#: ``LONG`` seconds is run once.
ROUNDS = 3
LONG = 10.0


def best_of(ours: list[str], theirs: list[str] | None, work: Path):
    """The fastest of :data:`ROUNDS` whole-process runs of ours and of theirs, in turns."""
    mine, other = [], []
    for round_ in range(ROUNDS):
        mine.append(whole_process(ours, work))
        if theirs is not None:
            other.append(whole_process(theirs, work))
        if round_ == 0 and mine[0][0] > LONG:
            break
    fastest = lambda runs: min(runs, key=lambda run: run[0]) if runs else None  # noqa: E731
    return fastest(mine), fastest(other)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=HERE)
    parser.add_argument("--skip-million", action="store_true", help="leave out 10^6 statements")
    args = parser.parse_args()
    openscad = shutil.which("openscad")
    warm = warm_memory(WARM_GB)
    print(f"bench: {WARM_GB} GB of memory touched once in {warm:.1f} s", file=sys.stderr)
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        for label, path in write_programs(work, million=not args.skip_million):
            runs = [stages(path)]
            while len(runs) < ROUNDS and runs[0][0] + runs[0][1] <= LONG:
                runs.append(stages(path))
            parse, evaluate, boxes = min(r[0] for r in runs), min(r[1] for r in runs), runs[0][2]
            ours_cli = [sys.executable, "-m", "reeb_scad", str(path), "--json", "out.json"]
            theirs_cli = [openscad, "-o", "out.csg", str(path)] if openscad else None
            cli, ours = best_of(ours_cli, theirs_cli, work)
            rows.append((label, boxes, parse, evaluate, cli, ours))
            theirs = f"{ours[0]:.2f} s" if ours else "no openscad"
            print(
                f"{label}: parse {parse:.2f} s, evaluate {evaluate:.2f} s, "
                f"CLI {cli[0]:.2f} s {cli[1]:.0f} MB (exit {cli[2]}), OpenSCAD {theirs}",
                file=sys.stderr,
            )
    lines = [
        "# The front end against OpenSCAD 2021.01",
        "",
        "One run of `bench/frontend.py` on 2 shared cores. Parse and evaluate are",
        "reeb-scad's own stages in one process; the command line is",
        "`reeb-scad FILE --json out.json` as a whole process (start-up, parse,",
        "evaluation, the sweep, the JSON), and OpenSCAD's is `openscad -o out.csg FILE`",
        "(Debian's 2021.01); the parse cache is off, so each run parses its file.",
        f"Each command runs {ROUNDS} times, ours and OpenSCAD's in turns, and the fastest",
        f"run of each is shown (once, for a row whose first run takes over {LONG:.0f} s).",
        "Ratio: the command line's time over OpenSCAD's (below 1:",
        "reeb-scad is faster). The goal: below 1 on every row, and 10^6 statements end",
        "to end in under 60 s and 4 GB.",
        "",
        "| program | boxes | parse | evaluate | reeb-scad CLI | peak | OpenSCAD .csg | peak "
        "| ratio |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for label, boxes, parse, evaluate, cli, ours in rows:
        theirs = f"{ours[0]:.2f} s | {ours[1]:.0f} MB" if ours else "— | —"
        ratio = f"{cli[0] / ours[0]:.1f}" if ours else "—"
        status = "" if cli[2] == 0 else f" (exit {cli[2]})"
        lines.append(
            f"| {label} | {boxes:,} | {parse:.2f} s | {evaluate:.2f} s | {cli[0]:.2f} s{status} "
            f"| {cli[1]:.0f} MB | {theirs} | {ratio} |"
        )
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "frontend.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
