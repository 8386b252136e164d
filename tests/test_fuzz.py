"""Fuzzing the command line: mutated programs and mesh files never crash it.

Valid programs are mutated token by token (deleted, repeated, swapped, or
replaced by tokens that matter to the language: brackets, operators,
keywords, extreme numbers) and byte by byte; mesh files byte by byte.
Every run must exit 0 or 1, with no traceback, with an ``error:`` line
when it exits 1, and without writing its output then.
"""

import contextlib
import io
import re
import tempfile
from pathlib import Path

import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from reeb_scad.cli import main

SEEDS = [
    "cube(1); translate([1, 0, 0]) cube([2, 1, 1]);",
    "difference() { cube([3, 3, 1]); translate([1, 1, -1]) cube([1, 1, 3]); }",
    "for (i = [0:3]) translate([i * 1.5, 0, 0]) rotate([0, 0, 90 * i]) cube(1);",
    "module bar(n = 2, h = 1) { cube([n, 1, h]); }\nbar(3); translate([0, 2, 0]) bar(h = 2);",
    "function f(x) = x < 1 ? 1 : x * f(x - 1);\nv = [for (k = [1:3]) f(k)];\n"
    "intersection() { cube(v[2], center = true); rotate(a = 180) cube(5); }",
    's = 0.1 + 0.2; echo(s, str("a", s)); if (s == 0.3) scale([2, 1, 1]) cube(s);\n'
    "else mirror([1, 0, 0]) cube(1); hull() { cube(1); translate([0, 0, 2]) cube(1); }",
    "resize([4, 0, 0], auto = true) { cube([1, 2, 3]); } let (a = [1, 2]) cube([a[0], a[1], 1]);",
]

VOCABULARY = [
    "(", ")", "[", "]", "{", "}", ";", ",", ":", "=", "?", "+", "-", "*", "/", "%", "^",
    "!", "<", ">", "==", "&&", "||", "#", "%", "*", ".", "0", "-0", "1", "0.5", "1e308",
    "1e-320", "nan", "inf", "undef", "true", '"x"', '"', "for", "if", "else", "let",
    "each", "module", "function", "children", "cube", "sphere", "difference", "union",
    "intersection", "hull", "rotate", "scale", "mirror", "multmatrix", "translate", "echo",
    "assert", "include <nothing.scad>", "use <nothing.scad>", "$fn", "$children", "/*", "//",
]  # fmt: skip

_TOKENS = re.compile(
    r'"(?:[^"\\]|\\.)*"|\d+\.?\d*(?:[eE][+-]?\d+)?|\$?\w+|==|&&|\|\||<=|>=|!=|//|/\*|\*/|\S'
)


def _cube_meshes() -> dict[str, bytes]:
    box = trimesh.creation.box((1, 2, 3))
    return {
        ".off": box.export(file_type="off").encode(),
        ".stl": box.export(file_type="stl"),
        ".obj": box.export(file_type="obj").encode(),
    }


MESHES = _cube_meshes()


def _run(source: bytes, suffix: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        model = Path(folder) / f"model{suffix}"
        model.write_bytes(source)
        out = Path(folder) / "out.json"
        stdout, stderr = io.TextIOWrapper(io.BytesIO(), encoding="utf-8"), io.StringIO()
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            status = main([str(model), "--json", str(out)])
        message = stderr.getvalue()
        assert status in (0, 1), message
        assert "Traceback" not in message
        if status == 1:
            assert "error:" in message, message
            assert not out.exists()
        else:
            assert out.read_text().startswith("{")


@st.composite
def mutated_programs(draw):
    tokens = _TOKENS.findall(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(tokens) - 1)) if tokens else 0
        action = draw(st.sampled_from(["delete", "repeat", "swap", "replace", "insert"]))
        if action == "delete" and tokens:
            del tokens[at]
        elif action == "repeat" and tokens:
            tokens.insert(at, tokens[at])
        elif action == "swap" and len(tokens) > 1:
            other = draw(st.integers(0, len(tokens) - 1))
            tokens[at], tokens[other] = tokens[other], tokens[at]
        elif action == "replace" and tokens:
            tokens[at] = draw(st.sampled_from(VOCABULARY))
        else:
            tokens.insert(at, draw(st.sampled_from(VOCABULARY)))
    return " ".join(tokens)


@st.composite
def mutated_bytes(draw, seed: bytes):
    data = bytearray(seed)
    for _ in range(draw(st.integers(1, 6))):
        at = draw(st.integers(0, max(0, len(data) - 1)))
        action = draw(st.sampled_from(["flip", "insert", "delete", "cut"]))
        if action == "flip" and data:
            data[at] = draw(st.integers(0, 255))
        elif action == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        elif action == "delete" and data:
            del data[at : at + draw(st.integers(1, 16))]
        elif data:
            del data[at:]
    return bytes(data)


FUZZ = settings(max_examples=300, suppress_health_check=[HealthCheck.too_slow])


@FUZZ
@given(mutated_programs())
def test_mutated_programs_never_crash(source):
    _run(source.encode(), ".scad")


@FUZZ
@given(st.sampled_from(SEEDS).flatmap(lambda seed: mutated_bytes(seed.encode())))
def test_mutated_program_bytes_never_crash(source):
    _run(source, ".scad")


@FUZZ
@given(
    st.sampled_from(sorted(MESHES)).flatmap(
        lambda s: st.tuples(st.just(s), mutated_bytes(MESHES[s]))
    )
)
def test_mutated_mesh_files_never_crash(case):
    suffix, data = case
    _run(data, suffix)
