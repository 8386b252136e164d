"""The reeb-scad command: exit codes, messages, stdout and stderr, atomic outputs."""

import gc
import json
import os
import re
import shutil
import stat
import subprocess
import sys

import numpy as np
import pytest
from conftest import run_cli as run

from reeb_scad.cli import main

TORUS = (
    "translate([0,2,0]) cube(4, center=true);\ntranslate([-3,4,0]) cube(4, center=true);\n"
    "translate([3,5,0]) cube(4, center=true);\ntranslate([0,7,0]) cube(4, center=true);\n"
)


@pytest.fixture
def torus(tmp_path):
    path = tmp_path / "torus.scad"
    path.write_text(TORUS)
    return path


def test_summary_on_stdout(torus):
    done = run(torus, "--axis", "y")
    assert done.returncode == 0 and done.stderr == ""
    lines = done.stdout.splitlines()
    assert lines[0] == f"{torus}: 4 boxes; Reeb graph of y (solid, method auto, sweep: boxes only)"
    assert lines[2].split() == ["0", "min", "0", "0", "1", "(0,", "0,", "0)"]
    assert lines[3].split()[:5] == ["1", "split", "4", "1", "2"]
    assert lines[-1] == "4 nodes (1 min, 1 max, 1 join, 1 split), 4 arcs, 1 loop, 1 component"


def test_help_shows_examples():
    done = run("--help")
    assert done.returncode == 0
    assert "examples:" in done.stdout and "reeb-scad model.scad --dot out.dot" in done.stdout


def test_usage_errors_exit_2(torus):
    assert run().returncode == 2
    assert run(torus, "--axis", "w").returncode == 2
    assert run(torus, "--method", "magic").returncode == 2


def test_json_to_stdout(torus):
    done = run(torus, "--axis", "y", "--json", "-")
    assert done.returncode == 0
    data = json.loads(done.stdout)
    assert data["directed"] is True and data["multigraph"] is True
    assert [n["kind"] for n in data["nodes"]] == ["min", "split", "join", "max"]
    assert data["nodes"][0] | {} == data["nodes"][0] and {
        "id",
        "height",
        "kind",
        "down",
        "up",
        "x",
        "y",
        "z",
    } <= set(data["nodes"][0])
    assert [(e["source"], e["target"]) for e in data["edges"]] == [(0, 1), (1, 2), (1, 2), (2, 3)]


def test_several_outputs_at_once(torus, tmp_path):
    dot, js, gml = tmp_path / "g.dot", tmp_path / "g.json", tmp_path / "g.graphml"
    done = run(torus, "--axis", "y", "--dot", dot, "--json", js, "--graphml", gml)
    assert done.returncode == 0 and done.stdout == ""
    assert dot.read_text().startswith('digraph "reeb"')
    assert json.loads(js.read_text())["nodes"][3]["kind"] == "max"
    assert b"<graphml" in gml.read_bytes()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no temporaries left


@pytest.mark.parametrize(
    "source, message",
    [
        (
            "cube();\npolyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]);\n",
            ":2:1: error: polyhedron() is not a closed surface",
        ),
        ("cube(1,);", ":1:8: error: syntax error: unexpected ')'"),
        ("", ": error: the model has no geometry"),
        ("cube(1e400);", ":1:6: error: number 1e400 is out of range"),
        ("{" * 20000 + "cube();" + "}" * 20000, None),
        (
            "cube(" + "[" * 100_000 + "1" + "]" * 100_000 + ");",
            ": error: the program nests too deeply to evaluate",
        ),
    ],
)
def test_bad_models_exit_1_without_traceback(tmp_path, source, message):
    path = tmp_path / "m.scad"
    path.write_text(source)
    done = run(path)
    if message is None:  # deep nesting of blocks is fine
        assert done.returncode == 0, done.stderr
        return
    assert done.returncode == 1
    assert done.stdout == ""
    said = "".join(
        line for line in done.stderr.splitlines(True) if not line.startswith("reeb-scad: ")
    )
    assert said == f"{path}{message}" + said[len(f"{path}{message}") :]
    assert said.count("\n") == 1 and "Traceback" not in done.stderr  # progress lines aside


def test_binary_junk_is_a_clean_error(tmp_path):
    path = tmp_path / "junk.scad"
    path.write_bytes(bytes(range(256)) * 4)
    done = run(path)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr == (
        f"{path}:1:1: error: not a text file (a NUL byte); an OpenSCAD model is text\n"
    )
    path.write_bytes(bytes(range(1, 256)) * 4)
    done = run(path)
    assert done.stderr == f"{path}:2:118: error: invalid UTF-8 byte 0x80\n"


def test_missing_file(tmp_path):
    done = run(tmp_path / "nope.scad")
    assert done.returncode == 1
    assert (
        done.stderr
        == f"{tmp_path / 'nope.scad'}: error: cannot read the file: No such file or directory\n"
    )


def test_model_from_stdin():
    done = run("-", "--json", "-", stdin="cube(1); translate([0,0,1]) cube(1);")
    assert done.returncode == 0
    assert len(json.loads(done.stdout)["nodes"]) == 2


def test_errors_leave_existing_outputs_untouched(tmp_path):
    out = tmp_path / "out.json"
    out.write_text("precious")
    bad = tmp_path / "bad.scad"
    bad.write_text("cube(); polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]);")
    assert run(bad, "--json", out).returncode == 1
    assert out.read_text() == "precious"
    new = tmp_path / "new.dot"
    assert run(bad, "--dot", new).returncode == 1 and not new.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.scad", "out.json"]


def test_unwritable_output_is_a_clean_error(torus, tmp_path):
    done = run(torus, "--json", tmp_path / "no" / "such" / "dir" / "g.json")
    assert done.returncode == 1 and "cannot write the output" in done.stderr
    assert "Traceback" not in done.stderr
    done = run(torus, "--json", tmp_path)
    assert done.returncode == 1 and "is a directory" in done.stderr


def test_failed_second_output_writes_neither(torus, tmp_path):
    good = tmp_path / "good.json"
    done = run(torus, "--json", good, "--dot", tmp_path / "missing" / "g.dot")
    assert done.returncode == 1 and not good.exists()


def test_output_under_a_file_is_a_clean_error(torus, tmp_path):
    done = run(torus, "--dot", torus / "g.dot")  # the parent is a file: even root cannot
    assert done.returncode == 1 and done.stderr.startswith(
        f"{torus / 'g.dot'}: error: cannot write"
    )
    assert "Traceback" not in done.stderr


def test_overwrite_keeps_file_mode(torus, tmp_path):
    out = tmp_path / "g.json"
    out.write_text("old")
    out.chmod(0o640)
    assert run(torus, "--json", out).returncode == 0
    assert out.stat().st_mode & 0o777 == 0o640 and out.read_text().startswith("{")


def test_warnings_go_to_stderr_and_strict_makes_them_errors(tmp_path):
    path = tmp_path / "w.scad"
    path.write_text(
        'cube();\ntranslate([1, 1, 0]) cube();\ntranslate([5, 5, 0]) cube([2, "a", 3]);\n'
    )
    done = run(path)
    assert done.returncode == 0
    assert f'{path}:3:22: warning: cube(size=[2, "a", 3])' in done.stderr
    assert (
        f"{path}:1:1: warning: this cube and the cube at {path}:2:22 touch only at an edge"
        in done.stderr
    )
    assert done.stdout.endswith("6 nodes (3 min, 3 max), 3 arcs, 0 loops, 3 components\n")
    out = tmp_path / "g.json"
    done = run(path, "--strict", "--json", out)
    assert done.returncode == 1 and not out.exists()
    assert f"{path}:3:22: error: cube(size=" in done.stderr and "[--strict]" in done.stderr


def test_naive_method_from_the_command_line(tmp_path):
    path = tmp_path / "stacked.scad"
    path.write_text("cube(1); translate([0, 0, 1]) cube(1);")
    assert "2 components" in run(path, "--method", "naive").stdout
    assert "1 component" in run(path).stdout


@pytest.mark.skipif(shutil.which("dot") is None and not os.environ.get("CI"), reason="no Graphviz")
def test_dot_renders_with_graphviz(torus):
    done = run(torus, "--axis", "y", "--dot", "-")
    svg = subprocess.run(["dot", "-Tsvg"], input=done.stdout, capture_output=True, text=True)
    assert svg.returncode == 0, svg.stderr
    assert svg.stdout.count('class="node"') == 4 and svg.stdout.count('class="edge"') == 4
    # Every node is drawn the same size, whatever its height in the model.
    sizes = set(re.findall(r'<ellipse [^>]*rx="([0-9.]+)"', svg.stdout))
    assert len(sizes) == 1


def test_main_returns_status(torus, capsys):
    assert main([str(torus), "--axis", "y"]) == 0
    assert "1 loop" in capsys.readouterr().out


def test_mesh_method_and_raw(tmp_path, models_dir):
    lattice = models_dir / "lattice.scad"
    done = run(lattice, "--axis", "y", "--method", "mesh", "--raw")
    assert done.returncode == 0, done.stderr
    assert "(surface, method mesh --raw)" in done.stdout.splitlines()[0]
    joins_at_1 = [ln.split() for ln in done.stdout.splitlines()[2:-1] if ln.split()[2] == "1"]
    assert [row[1:5] for row in joins_at_1] == [["join", "1", "2", "1"]] * 2
    done = run(lattice, "--axis", "y", "--method", "mesh")
    assert any(ln.split()[1:5] == ["join", "1", "3", "1"] for ln in done.stdout.splitlines()[2:-1])


def test_mesh_file_input(tmp_path):
    off = tmp_path / "cube.off"
    off.write_text(
        "OFF\n8 12 0\n0 0 0\n0 0 1\n0 1 0\n0 1 1\n1 0 0\n1 0 1\n1 1 0\n1 1 1\n"
        "3 0 1 3\n3 0 3 2\n3 4 6 7\n3 4 7 5\n3 0 4 5\n3 0 5 1\n"
        "3 2 3 7\n3 2 7 6\n3 0 2 6\n3 0 6 4\n3 1 5 7\n3 1 7 3\n"
    )
    done = run(off, "--json", "-")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert [n["kind"] for n in data["nodes"]] == ["min", "max"]
    assert data["graph"]["domain"] == "surface"
    assert run(off, "--method", "sweep").returncode == 2


def test_bad_mesh_files(tmp_path):
    open_mesh = tmp_path / "open.off"
    open_mesh.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    done = run(open_mesh)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr.startswith(
        f"{open_mesh}: error: the mesh is not a closed 2-manifold: "
        "an open boundary, the edge between vertices 0 and 1 at"
    )
    junk = tmp_path / "junk.stl"
    junk.write_bytes(b"\x00\x01 not a mesh")
    done = run(junk)
    assert done.returncode == 1 and done.stderr.startswith(f"{junk}: error: ")
    assert "Traceback" not in done.stderr
    assert run(tmp_path / "missing.off").returncode == 1


def test_usage_errors_for_mesh_options(torus):
    assert run(torus, "--raw").returncode == 2
    assert run(torus, "--method", "mesh", "--domain", "solid", "--raw").returncode == 2
    assert run(torus, "--compare", "--json", "-").returncode == 2


@pytest.mark.parametrize("domain", ["solid", "surface"])
def test_progress_on_stderr_for_long_sweeps(capsys, monkeypatch, tmp_path, domain):
    from reeb_scad import cli
    from reeb_scad.sweep import solid
    from reeb_scad.sweep.surface import sweep as surface

    monkeypatch.setattr(cli, "PROGRESS_AFTER", 0.0)
    monkeypatch.setattr(cli, "PROGRESS_PERIOD", 0.0)
    monkeypatch.setattr(solid if domain == "solid" else surface, "PROGRESS_EVERY", 50)
    path = tmp_path / "row.scad"
    # A staircase: each cube rests on half of the one below (boxes touching
    # nothing are not swept one by one, so they would report no progress).
    path.write_text("".join(f"translate([{i / 2}, 0, {i}]) cube(1);\n" for i in range(100)))
    args = [str(path), "--domain", domain, "--json", str(tmp_path / "g.json")]
    assert cli.main(args) == 0
    # Only the sweep's lines: with PROGRESS_AFTER at 0 other stages may report too.
    err = [e for e in capsys.readouterr().err.splitlines() if e.startswith("reeb-scad: sweep ")]
    assert err == [f"reeb-scad: sweep {p}% ({d} of 101 heights)" for p, d in ((49, 50), (99, 100))]
    # A sweep that ends before PROGRESS_AFTER says nothing.
    monkeypatch.setattr(cli, "PROGRESS_AFTER", 60.0)
    assert cli.main(args) == 0
    assert capsys.readouterr().err == ""


def test_surface_domain_of_the_sweep(models_dir):
    done = run(models_dir / "frame_flat.scad", "--domain", "surface", "--json", "-")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert (data["graph"]["domain"], data["graph"]["method"]) == ("surface", "sweep")
    assert [(n["kind"], n["down"], n["up"]) for n in data["nodes"]] == [
        ("min", 0, 2),
        ("max", 2, 0),
    ]
    text = run(models_dir / "cup.scad", "--domain", "surface").stdout
    assert "(surface, method auto, sweep: boxes only)" in text and "2 min, 2 max" in text
    assert run(models_dir / "cup.scad", "--domain", "surface", "--method", "naive").returncode == 2
    assert run(models_dir / "cup.scad", "--domain", "surface", "--trace").returncode == 2


# -- what the hostile-input survey found (each failed before it was fixed) ---------------------


@pytest.mark.parametrize("method", ["sweep", "naive", "mesh"])
def test_coordinates_spanning_more_than_a_double_are_an_error(tmp_path, method):
    model = tmp_path / "far.scad"
    model.write_text("cube(1e308);\ntranslate([-1e308, 0, 0]) cube(1e308);\n")
    done = run(model, "--method", method)
    assert done.returncode == 1, done.stderr
    assert f"{model}:1:1: error: the model spans more than a double can hold along x" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_closed_standard_output_stops_quietly(tmp_path, models_dir):
    reading, writing = os.pipe()
    os.close(reading)  # nobody reads: every write is EPIPE
    done = subprocess.run(
        [sys.executable, "-m", "reeb_scad", models_dir / "torus.scad", "--dot", "-"],
        stdout=writing,
        stderr=subprocess.PIPE,
        text=True,
        timeout=120,
    )
    os.close(writing)
    assert done.returncode == 1 and done.stderr == ""


@pytest.mark.skipif(os.geteuid() != 0, reason="making a device node needs root")
def test_a_full_standard_output_is_an_error(tmp_path, models_dir):
    full = tmp_path / "full"
    os.mknod(full, 0o666 | stat.S_IFCHR, os.makedev(1, 7))  # our own /dev/full, in tmp
    for extra in ([], ["--dot", "-"]):
        with open(full, "wb") as stdout:
            done = subprocess.run(
                [sys.executable, "-m", "reeb_scad", models_dir / "torus.scad", *extra],
                stdout=stdout,
                stderr=subprocess.PIPE,
                text=True,
                timeout=120,
            )
        assert done.returncode == 1
        assert done.stderr == (
            "<stdout>: error: cannot write to standard output: No space left on device\n"
        )


def test_compare_keeps_the_contact_warnings_and_strict_stops_on_them(tmp_path):
    model = tmp_path / "edge.scad"
    model.write_text("cube(1);\ntranslate([1, 1, 0]) cube(1);\n")
    done = run(model, "--compare")
    assert done.returncode == 0 and "touch only at an edge" in done.stderr
    done = run(model, "--compare", "--strict")
    assert done.returncode == 1 and "error: this cube and the cube at" in done.stderr


def test_a_model_of_dropped_cubes_says_which_and_where(tmp_path):
    model = tmp_path / "flat.scad"
    model.write_text("cube(-1);\ncube(0);\n")
    done = run(model)
    assert done.returncode == 1
    assert done.stderr.strip() == (
        f"{model}:1:1: error: the model has no geometry: "
        "cube(size=[-1, -1, -1]) has no volume and adds no geometry"
    )


def test_messages_do_not_repeat_a_huge_value(tmp_path):
    model = tmp_path / "huge.scad"
    model.write_text("x = [" + ",".join(["1"] * 100_000) + "];\ncube(x);\n")
    done = run(model)
    assert done.returncode == 0 and "warning: cube(size=[1, 1, 1" in done.stderr
    assert max(len(line) for line in done.stderr.splitlines()) < 600
    model.write_text("cube(" + "b" * 10**6 + ");\n")
    done = run(model)
    assert max(len(line) for line in done.stderr.splitlines()) < 600


def test_long_stages_report_progress(tmp_path, monkeypatch, capsys):
    """Every stage says it is running once it runs PROGRESS_AFTER seconds (here: at once)."""
    from reeb_scad import cli

    monkeypatch.setattr(cli, "PROGRESS_AFTER", 0.0)
    monkeypatch.setattr(cli, "HEARTBEAT_POLL", 0.002)  # each stage below runs far longer
    model = tmp_path / "many.scad"
    model.write_text(
        "function s(n) = n == 0 ? 0 : n + s(n - 1);\nk = [for (i = [0:300]) s(200)];\n"
        "for (i = [0:599]) translate([2 * i, 0, 0]) cube(1);\n"
    )
    assert main([str(model), "--method", "naive", "--json", str(tmp_path / "g.json")]) == 0
    said = capsys.readouterr().err
    assert "reeb-scad: evaluating the program (" in said
    assert "note: --method naive is the paper's Algorithm 1, O(n^3): 600 boxes" in said
    assert "reeb-scad: running --method naive (" in said


TETRAHEDRON = "3 0 1 2\n3 0 3 1\n3 1 3 2\n3 0 2 3\n"


@pytest.mark.parametrize(
    "name, data, message",
    [
        ("nan.off", "OFF\n4 4 0\nnan 0 0\n1 0 0\n0 1 0\n0 0 1\n" + TETRAHEDRON,
         "error: the mesh has vertices that are not finite numbers"),
        ("huge.off", "OFF\n1000000000000 1 0\n0 0 0\n",
         "error: the OFF header promises 1000000000000 vertices and 1 face, "
         "but the file holds only 3 numbers after it"),
        ("short.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
         "error: the OFF header promises 4 vertices and 4 faces, "
         "but the file holds only 16 numbers after it"),
        ("extra.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + TETRAHEDRON,
         "error: the OFF header promises 4 vertices and 3 faces, "
         "but 8 lines of vertices and faces follow it"),
        ("junk.off", "OFF\n4 4 0\n0 0 0\n1 0 x\n0 1 0\n0 0 1\n" + TETRAHEDRON,
         "error: cannot read the mesh: the file is not a valid OFF file"),
        ("junk.stl", b"\xff" * 80 + (5).to_bytes(4, "little") + b"\x01" * 30,
         "error: the file holds no triangles"),
        ("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n",
         "error: the mesh's vertices are not points in 3D (x, y, z)"),  # found by the fuzz
    ],
)  # fmt: skip
def test_bad_mesh_files_say_so_in_our_words(tmp_path, name, data, message):
    path = tmp_path / name
    path.write_bytes(data if isinstance(data, bytes) else data.encode())
    done = run(path)
    assert done.returncode == 1 and done.stderr == f"{path}: {message}\n"


def test_too_many_touching_pairs_are_an_error_not_a_machine_out_of_memory(
    tmp_path, monkeypatch, capsys
):
    """50,000 copies of one cube are 1.25*10^9 touching pairs: it stops, and says why."""
    from reeb_scad import contacts

    monkeypatch.setattr(contacts, "MAX_CONTACTS", 100)
    model = tmp_path / "copies.scad"
    model.write_text("cube(1);\n" * 30)  # 435 pairs
    assert main([str(model), "--json", str(tmp_path / "g.json")]) == 1
    said = capsys.readouterr().err
    assert f"{model}: error: more than 100 pairs of boxes touch" in said
    assert not (tmp_path / "g.json").exists()
    model.write_text("cube(1);\n" * 14)  # 91 pairs: fine
    assert main([str(model)]) == 0


def test_a_mesh_of_huge_coordinates_is_read_and_a_needle_is_not_flat(tmp_path):
    """A vertex at 1e300: trimesh's merge would overflow, and so would extent ** 3."""
    path = tmp_path / "needle.off"
    path.write_text("OFF\n4 4 0\n1e300 0 0\n1 0 0\n0 1 0\n0 0 1\n" + TETRAHEDRON)
    done = run(path, "--strict")
    assert done.returncode == 0 and done.stderr == "", done.stderr
    assert "2 nodes (1 min, 1 max), 1 arc" in done.stdout


def test_a_flat_mesh_is_warned_of(tmp_path):
    path = tmp_path / "flat.off"  # a tetrahedron pressed flat: closed, and no volume
    path.write_text("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0.3 0.3 0\n" + TETRAHEDRON)
    done = run(path)
    assert done.returncode == 0
    assert f"{path}: warning: the mesh encloses no volume" in done.stderr
    assert run(path, "--strict").returncode == 1
    tilted = tmp_path / "tilted.off"  # flat too, in the plane x + y = z
    tilted.write_text("OFF\n4 4 0\n0 0 0\n1 0 1\n0 1 1\n0.5 0.5 1\n" + TETRAHEDRON)
    assert "the mesh encloses no volume" in run(tilted).stderr


def _fresh_main(calls: str, absent: set[str], folder) -> subprocess.CompletedProcess:
    """``calls`` of ``main`` in a fresh interpreter in ``folder``, which then fails
    if any module of ``absent`` was loaded."""
    script = (
        "import sys, contextlib, io\n"
        "from reeb_scad.cli import main\n"
        f"{calls}"
        f"loaded = set({sorted(absent)!r}) & set(sys.modules)\n"
        "assert not loaded, loaded\n"
    )
    return subprocess.run(
        [sys.executable, "-c", script], cwd=folder, capture_output=True, text=True
    )


def test_the_command_line_starts_without_networkx_or_the_mesh_libraries(tmp_path):
    """Start-up is most of a small model's time: networkx is loaded for the API's
    graphs and the drawings only, manifold3d and trimesh for meshes only."""
    (tmp_path / "m.scad").write_text("cube(1); translate([1, 0, 0]) cube(1);")
    calls = (
        "for outputs in ([], ['--json', 'g.json', '--dot', 'g.dot'], ['--csg', 'm.csg']):\n"
        "    assert main(['m.scad', *outputs]) == 0\n"
    )
    done = _fresh_main(calls, {"networkx", "manifold3d", "trimesh", "matplotlib"}, tmp_path)
    assert done.returncode == 0, done.stderr
    assert json.loads((tmp_path / "g.json").read_text())["nodes"][0]["kind"] == "min"


def test_the_tree_alone_is_written_without_numpy(tmp_path):
    """``--csg`` alone, ``--help`` and a syntax error need no boxes: numpy (half of
    the start-up) is not loaded for them."""
    (tmp_path / "m.scad").write_text("include <lib.scad>\nrotate(30) cylinder(1);\n")
    (tmp_path / "lib.scad").write_text("module m() cube(1);\n")
    (tmp_path / "bad.scad").write_text("cube(1)\n}")
    calls = (
        "assert main(['m.scad', '--csg', 'm.csg']) == 0\n"
        "with contextlib.redirect_stderr(io.StringIO()):\n"
        "    assert main(['bad.scad', '--csg', 'bad.csg']) == 1\n"
        "    assert main(['bad.scad']) == 1\n"
        "with contextlib.suppress(SystemExit), contextlib.redirect_stdout(io.StringIO()):\n"
        "    main(['--help'])\n"
    )
    absent = {"numpy", "networkx", "reeb_scad.graph", "reeb_scad.model"}
    done = _fresh_main(calls, absent, tmp_path)
    assert done.returncode == 0, done.stderr
    assert "cylinder($fn = 0" in (tmp_path / "m.csg").read_text()


def test_triangles_folded_by_printed_digits_are_dropped_with_a_warning(tmp_path):
    """OpenSCAD prints 6 significant digits: two corners of a sliver can print alike.
    Here vertex 4 prints as vertex 0 and splits the edge 0-1 of a tetrahedron; once
    they are merged, the two slivers repeat a vertex and are dropped, with a warning,
    and what is left is the tetrahedron."""
    sliver = tmp_path / "sliver.off"
    sliver.write_text(
        "OFF\n5 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n"
        "3 0 4 2\n3 4 1 2\n3 0 3 4\n3 4 3 1\n3 0 2 3\n3 1 3 2\n"
    )
    done = run(sliver, "--json", "-")
    assert done.returncode == 0, done.stderr
    assert done.stderr == (
        f"{sliver}: warning: 2 triangles with two equal corners (after merging equal "
        "vertices) were dropped\n"
    )
    graph = json.loads(done.stdout)
    assert [n["kind"] for n in graph["nodes"]] == ["min", "max"]
    strict = run(sliver, "--strict", "--json", tmp_path / "out.json")
    assert strict.returncode == 1 and "error: 2 triangles" in strict.stderr
    assert not (tmp_path / "out.json").exists()


def test_solids_touching_along_an_edge_in_a_mesh_file_are_told_apart(tmp_path):
    """Two cubes that share an edge, written with shared vertices (as OpenSCAD's OFF
    of ``cube(1); translate([1, 1, 0]) cube(1);`` is): four triangles meet at that
    edge; paired across each solid, the cubes are two parts, as the sweep says."""
    import trimesh

    corners = ([0, 0, 0], [1, 1, 0])
    boxes = [trimesh.creation.box(bounds=[lo, [c + 1 for c in lo]]) for lo in corners]
    both = trimesh.util.concatenate(boxes)
    both.merge_vertices()
    assert (np.unique(np.sort(both.edges, axis=1), axis=0, return_counts=True)[1] == 4).any()
    lines = ["OFF", f"{len(both.vertices)} {len(both.faces)} 0"]
    lines += [" ".join(map(repr, map(float, p))) for p in both.vertices]
    lines += ["3 " + " ".join(map(str, f)) for f in both.faces]
    mesh = tmp_path / "touching.off"
    mesh.write_text("\n".join(lines) + "\n")
    for domain in ("solid", "surface"):
        done = run(mesh, "--domain", domain)
        assert done.returncode == 0, done.stderr
        assert done.stdout.splitlines()[-1].endswith("0 loops, 2 components"), done.stdout


def test_the_command_starts_numpy_with_one_blas_thread_unless_told(monkeypatch, capsys):
    """``reeb_scad.command.run`` sets OPENBLAS_NUM_THREADS for its own process only
    where the user has not; importing the library sets nothing."""
    import reeb_scad
    from reeb_scad import command

    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    reeb_scad.parse("cube(1);")
    assert "OPENBLAS_NUM_THREADS" not in os.environ
    monkeypatch.setattr(sys, "argv", ["reeb-scad", "--version"])
    with pytest.raises(SystemExit) as done:
        command.run()
    assert done.value.code == 0 and os.environ["OPENBLAS_NUM_THREADS"] == "1"
    assert gc.get_freeze_count() > 0  # the run's objects, left to the process's exit
    gc.unfreeze()
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "4")
    with pytest.raises(SystemExit):
        command.run()
    gc.unfreeze()
    assert os.environ["OPENBLAS_NUM_THREADS"] == "4"
    assert reeb_scad.__version__ in capsys.readouterr().out
