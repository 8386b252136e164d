"""A built wheel carries the grammar: a plain install works away from the source tree."""

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(out),
            str(ROOT),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    (built,) = out.glob("reeb_scad-*.whl")
    return built


def test_wheel_contains_the_grammar_and_the_command(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    assert "reeb_scad/grammar/openscad.lark" in names
    entry_points = next(n for n in names if n.endswith("entry_points.txt"))
    assert "reeb-scad = reeb_scad.command:run" in zipfile.ZipFile(wheel).read(entry_points).decode()


def test_wheel_runs_outside_the_source_tree(wheel, tmp_path):
    target = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(target)
    env = dict(os.environ, PYTHONPATH=str(target))
    model = tmp_path / "m.scad"
    model.write_text("cube(1); translate([0, 0, 1]) cube(1);")
    done = subprocess.run(
        [
            sys.executable,
            "-c",
            "import reeb_scad, sys; from reeb_scad.scad import parser; "
            "print(reeb_scad.__file__); print(parser.grammar_text()[:2]); "
            "sys.argv = ['reeb-scad', sys.argv[1]]; from reeb_scad.cli import main; main()",
            str(model),
        ],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    assert first.startswith(str(target))
    assert "2 nodes (1 min, 1 max), 1 arc" in done.stdout
