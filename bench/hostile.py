"""Hostile inputs, measured: what must stay fast and small however bad the input.

Each case is the whole command line in its own process (wall time, peak
memory of the process and its children), one run each:

- a model that is a literal vector of 3*10^5 numbers (parsing must be linear);
- ``/dev/zero`` as the model (it must be refused at once, not read to the end);
- a 20,000-cube checkerboard drawn to PNG (20,000 separate pieces: a graph of
  40,000 nodes and 20,000 arcs).

and, in-process, the parse of the vector alone.

Writes bench/hostile.md.

    .venv/bin/python bench/hostile.py
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from processes import child_output, whole_process  # noqa: E402


def measure(args: list[str], cwd: Path) -> tuple[float, float, int]:
    """(seconds, peak MB, exit status) of ``reeb-scad ARGS`` as a whole process."""
    return whole_process([sys.executable, "-m", "reeb_scad", *args], cwd, timeout=600)


_PARSE_ONLY = (
    "import sys, time\n"
    "from reeb_scad.scad.parser import parse_program\n"
    "text = open(sys.argv[1]).read()\n"
    "start = time.perf_counter()\n"
    "parse_program(text, sys.argv[1])\n"
    "print(time.perf_counter() - start)\n"
)


def parse_seconds(path: Path) -> float:
    """Seconds that ``parse_program`` alone takes on PATH, in a fresh process."""
    return float(child_output(_PARSE_ONLY, str(path), timeout=600))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=HERE)
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        vector = work / "vector.scad"
        vector.write_text("cube([" + ",".join(["1"] * 300_000) + "]);\n")
        board = work / "board.scad"
        board.write_text(
            "for (i = [0:199], j = [0:199]) if ((i + j) % 2 == 0) translate([i, j, 0]) cube(1);\n"
        )
        cases = [
            ("a vector of 3*10^5 number literals (parse, evaluate, warn)", [str(vector)]),
            ("/dev/zero as the model (refused)", ["/dev/zero"]),
            ("a 20,000-cube checkerboard to PNG", [str(board), "--png", str(work / "b.png")]),
        ]
        for label, command in cases:
            seconds, peak, status = measure(command, work)
            rows.append((label, seconds, peak, status))
            print(f"{label}: {seconds:.2f} s, {peak:.0f} MB, exit {status}", file=sys.stderr)
        parsing = parse_seconds(vector)
        print(f"parsing the vector alone: {parsing:.2f} s", file=sys.stderr)
    lines = [
        "# Hostile inputs",
        "",
        "One run of `bench/hostile.py` on 2 shared cores: the whole command line, start-up",
        "included (about 0.6 s), and its peak memory.",
        "",
        "| case | time | peak memory | exit |",
        "|---|---:|---:|---:|",
    ]
    lines += [f"| {label} | {s:.2f} s | {mb:.0f} MB | {rc} |" for label, s, mb, rc in rows]
    lines += ["", f"Parsing the 3*10^5-number vector alone (`parse_program`): {parsing:.2f} s."]
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "hostile.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
