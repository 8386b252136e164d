"""Whole programs through the interpreter: files, libraries, -D, --csg and errors.

What each construct means is checked against OpenSCAD itself in
crosschecks/test_openscad_programs; here are the parts a user meets around
it: finding included files, echo and warning lines, the .csg round trip,
and errors that name the file they are in.
"""

import json

import pytest
from conftest import run_cli as run

import reeb_scad
from reeb_scad import api
from reeb_scad.csg.writer import to_csg
from reeb_scad.errors import ScadRuntimeError
from reeb_scad.scad import evaluate_tree, parse_program
from reeb_scad.scad.libraries import Libraries, search_path

PIXELS = """
// pixel art: a module, loops and a table, as exporters write them
rows = ["#..#", "####", ".##."];
module pixel(x, y) translate([x, -y, 0]) cube([1, 1, 1 + (x + y) % 2]);
for (y = [0:len(rows) - 1], x = [0:len(rows[y]) - 1])
    if (rows[y][x] == "#") pixel(x, y);
"""


def write(folder, name, text):
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_a_program_of_modules_and_loops_is_boxes():
    model = reeb_scad.parse(PIXELS, "pixels.scad")
    assert len(model) == 8
    assert model.sources[0].line == 4  # the cube inside the module
    graph = reeb_scad.reeb_graph(model, "z")
    assert [d["kind"] for _, d in graph.nodes(data=True)].count("max") == 4


def test_exact_through_loops():
    # 0.1 * i is exact, so ten cubes of 0.1 make one bar (one min, one max along x).
    model = reeb_scad.parse("for (i = [0:9]) translate([i * 0.1, 0, 0]) cube(0.1);")
    assert sorted(model.boxes[:, 1, 0].tolist())[-1] == 1.0
    assert reeb_scad.reeb_graph(model, "x").number_of_nodes() == 2


def test_include_finds_files_next_to_the_includer_then_on_openscadpath(tmp_path, monkeypatch):
    write(tmp_path, "lib/shapes.scad", "module block(s) cube(s); size = 2;")
    write(tmp_path, "path/extra.scad", "function twice(x) = 2 * x;")
    main = write(
        tmp_path,
        "lib/../main.scad",
        "include <lib/shapes.scad>\nuse <extra.scad>\nblock(twice(size));",
    )
    monkeypatch.setenv("OPENSCADPATH", str(tmp_path / "path"))
    model = reeb_scad.load(main)
    assert model.boxes[0, 1].tolist() == [4, 4, 4]
    assert search_path()[0] == tmp_path / "path"


def test_use_brings_modules_and_functions_but_not_variables(tmp_path):
    write(tmp_path, "lib.scad", "size = 5; module block() cube(size); cube(99);")
    main = write(tmp_path, "main.scad", "use <lib.scad>\nblock(); echo(size);")
    model = reeb_scad.load(main)
    assert model.boxes.tolist() == [[[0, 0, 0], [5, 5, 5]]]  # lib's own cube(99) is not drawn
    assert model.echoes == ("ECHO: undef",)
    assert any("unknown variable 'size'" in w.message for w in model.warnings)


def test_a_missing_include_is_a_positioned_warning(tmp_path):
    main = write(tmp_path, "main.scad", "cube();\n  include <nowhere.scad>\n")
    (warning,) = reeb_scad.load(main).warnings
    assert str(warning) == f"{main}:2:3: warning: Can't open include file 'nowhere.scad'."


def test_an_error_in_an_included_file_names_that_file(tmp_path):
    write(tmp_path, "lib.scad", "module m() {\n  cube(;\n}")
    main = write(tmp_path, "main.scad", "include <lib.scad>\nm();")
    done = run(main, "--json", str(tmp_path / "out.json"))
    assert done.returncode == 1
    assert done.stderr.startswith(f"{tmp_path / 'lib.scad'}:2:8: error: syntax error")
    assert not (tmp_path / "out.json").exists()


def test_a_file_that_includes_itself_is_an_error(tmp_path):
    main = write(tmp_path, "main.scad", "include <main.scad>\ncube();")
    done = run(main)
    assert done.returncode == 1 and "nested more than 100 deep" in done.stderr


def test_assert_and_runaway_recursion_are_positioned_errors(tmp_path):
    main = write(tmp_path, "main.scad", 'x = 3;\nassert(x < 2, str("x is ", x));\ncube();')
    done = run(main)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr == f"{main}:2:1: error: Assertion '(x < 2)' failed: \"x is 3\"\n"
    with pytest.raises(ScadRuntimeError, match="Recursion detected calling module 'm'"):
        reeb_scad.parse("module m() m(); m();")


def test_tail_recursion_runs_as_a_loop():
    model = reeb_scad.parse(
        "function count(n, k = 0) = n == 0 ? k : count(n - 1, k + 1);\ncube(count(100000));"
    )
    assert model.boxes[0, 1, 0] == 100000


def test_echo_lines_go_to_stderr_in_order(tmp_path):
    main = write(tmp_path, "main.scad", 'echo("first", 1/3);\ncube();\necho(x = [1, 2]);')
    done = run(main)
    assert done.returncode == 0
    assert done.stderr.splitlines() == ['ECHO: "first", 0.333333', "ECHO: x = [1, 2]"]


def test_defines_override_assignments(tmp_path):
    main = write(tmp_path, "main.scad", "n = 1;\nfor (i = [1:n]) translate([2 * i, 0, 0]) cube();")
    done = run(main, "-D", "n=3", "--json", "-")
    assert done.returncode == 0
    assert len(json.loads(done.stdout)["nodes"]) == 6  # three apart: three mins, three maxes
    assert run(main, "-D", "n=").returncode == 1


def test_csg_alone_needs_no_boxes(tmp_path):
    main = write(tmp_path, "main.scad", "$fn = 8; sphere(2);")
    done = run(main, "--csg", "-")
    assert done.returncode == 0
    assert done.stdout == "sphere($fn = 8, $fa = 12, $fs = 2, r = 2);\n"
    done = run(main)  # and the graph, through the mesh route
    assert done.returncode == 0 and f"mesh: sphere() at {main}:1:10" in done.stdout


def test_csg_round_trip_gives_the_same_graph(tmp_path):
    main = write(tmp_path, "pixels.scad", PIXELS)
    csg = tmp_path / "pixels.csg"
    assert run(main, "--csg", str(csg), "--json", str(tmp_path / "a.json")).returncode == 0
    assert run(csg, "--json", str(tmp_path / "b.json")).returncode == 0
    a, b = (json.loads((tmp_path / name).read_text()) for name in ("a.json", "b.json"))
    # The same graph; only the positions in the warnings differ (.scad lines, .csg lines).
    assert len(a["graph"].pop("warnings")) == len(b["graph"].pop("warnings")) > 0
    assert a == b
    again = api.load_tree(csg).tree
    assert to_csg(again) == csg.read_text()


def test_libraries_read_each_file_once(tmp_path):
    write(tmp_path, "lib.scad", "module a() cube();")
    main = write(
        tmp_path, "main.scad", "include <lib.scad>\ninclude <lib.scad>\nuse <lib.scad>\na();"
    )
    libraries = Libraries(folders=())
    evaluation = evaluate_tree(parse_program(main.read_text(), str(main)), libraries=libraries)
    assert len(libraries._programs) == 1 and len(evaluation.tree.children) == 1
