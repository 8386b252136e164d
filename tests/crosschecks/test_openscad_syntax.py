"""Our grammar against OpenSCAD 2021.01's parser: the same programs parse.

Each snippet below is run through Debian's openscad (``-o out.echo``, which
parses and evaluates without meshing); we must accept exactly what it
accepts.  The examples and the MCAD library that Debian's openscad ships
must all parse too.
"""

import subprocess
from pathlib import Path

import pytest
from openscad import openscad

from reeb_scad.errors import ReebScadError
from reeb_scad.scad import decode_source, parse_program

SNIPPETS = [
    # numbers, names and their boundary
    "x = 1e5; y = 1e+5; z = 1.5e-3; w = .5; v = 1.;",
    "8bit_char = 3; echo(8bit_char);",
    "echo(1e5x, 1e, 12x);",
    "x = 12.5abc;",
    "x = 1.5.5;",
    "$fn = 20; echo($fn);",
    # vectors, empty elements and trailing commas
    "echo([1, , 2, , ]);",
    "echo([,]);",
    "echo([]);",
    "echo([, 1]);",
    "echo(1, , 2);",
    "cube(1,);",
    "module m(a, , b = 2, ) cube(); m();",
    "module m(,) cube(); m();",
    "function f(a,) = a; echo(f(1));",
    # operators and precedence
    "echo(2 ^ 3 ^ 2, -2 ^ 2, 2 ^ -1);",
    "echo(!true && false || true == false != true < 1 <= 2 > 3 >= 4);",
    "echo(5 % 3, -5 % 3, 7 / 2, 2 * 3 + 1 - 4);",
    "echo(true ? 1 : false ? 2 : 3);",
    "echo([1, 2, 3][1], [[1, 2]][0][1], [1, 2, 3].x);",
    "f = function (x) function (y) x + y; echo(f(1)(2));",
    "echo(let (a = 1, b = a + 1) a + b);",
    "echo(let (a = 1,) a);",
    "x = assert(true) 5; y = echo(1) echo(2) 3; z = echo(4);",
    "echo(+-+-1, !!true);",
    "x = 1 ++ 2;",
    "x = 1 +;",
    # list comprehensions
    "echo([for (i = [0:2]) if (i > 0) i else -i]);",
    "echo([for (i = [0:2], j = [0:1]) [i, j]]);",
    "echo([for (i = 0; i < 3; i = i + 1) i]);",
    "echo([for (i = 0, j = 1; i < 3; i = i + 1, j = j * 2) j]);",
    "echo([each [1, 2], 3, each [4:6]]);",
    "echo([let (a = 1) for (i = [0:a]) i]);",
    "echo([let (a = 1,) for (i = [0:a]) i]);",
    "echo([let (a = 1) a]);",
    "echo([let (a = 1) (for (i = [0:a]) i)]);",
    "echo([(for (i = [0:1]) i)]);",
    "echo([1, (for (i = [0:1]) i)]);",
    "echo([if (true) 1, 2]);",
    "echo([for (i = [0:3]) if (i % 2) if (i > 1) i]);",
    "echo([for (i = [0:3]) each [i, i]]);",
    # statements
    "if (true) cube(); else sphere();",
    "if (true) if (false) cube(); else sphere();",
    "if (1) { x = 1; cube(x); } else if (2) sphere(); else { }",
    "for (i = [0:1]) translate([i, 0, 0]) { x = 1; cube(x); { sphere(); } }",
    "translate([1, 0, 0]) { module m() cube(); }",
    "{ module m() cube(); } m();",
    "!#%*cube(); %sphere();",
    "let (a = 1) echo(a); each(1) cube(); assert(true) cube(); echo(1) cube();",
    "module m() { children(); } m() { cube(); }",
    "module m() echo($children); m() cube(); m();",
    "function f(x) = x > 0 ? f(x - 1) + 1 : 0; echo(f(3));",
    "x = 1; x = 2; echo(x);",
    "echo(\"a\\x41\\u00e9\\U01F600\\n\\t\\\"\\\\\");",
    "/* a /* b */ cube(); // c",
    "/* a /* b */ c */ cube();",
    "cube() cube();",
    "cube(1) { }",
    "x = ;",
    "= 1;",
    "cube(1) }",
    "function f() = ;",
    "module () cube();",
    "include_dir = 2; use_me = 3; echo(include_dir + use_me);",
]


def openscad_parses(source: str, workdir: Path) -> bool:
    model, out = workdir / "model.scad", workdir / "out.echo"
    model.write_text(source)
    done = subprocess.run(
        [openscad(), "-o", str(out), str(model)], capture_output=True, text=True, timeout=60
    )
    # With an .echo output, OpenSCAD writes its messages, errors too, into it.
    messages = done.stderr + (out.read_text() if out.exists() else "")
    return "Parser error" not in messages


def we_parse(source: str, name: str = "model.scad") -> bool:
    try:
        parse_program(source, name)
    except ReebScadError:
        return False
    return True


@pytest.mark.parametrize("source", SNIPPETS)
def test_we_accept_what_openscad_accepts(source, tmp_path):
    assert we_parse(source) == openscad_parses(source, tmp_path)


SHIPPED = sorted(Path("/usr/share/openscad").rglob("*.scad"))


@pytest.mark.skipif(not SHIPPED, reason="no openscad examples or libraries installed")
def test_the_files_openscad_ships_parse():
    openscad()
    failed = []
    for path in SHIPPED:
        try:
            parse_program(decode_source(path.read_bytes(), str(path)), str(path))
        except ReebScadError as exc:
            failed.append(str(exc))
    assert not failed and len(SHIPPED) > 50
