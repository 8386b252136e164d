"""Our evaluation of a program against OpenSCAD 2021.01's, as flattened trees.

Both sides give a CSG tree: ours from the program, OpenSCAD's from its own
``-o out.csg`` export (read back by our parser, which only needs the literal
subset OpenSCAD writes there).  Each tree is flattened to what it means: every
primitive with its parameters and its world matrix (the product of the
``multmatrix`` nodes above it), inside the boolean and extrusion nodes that
hold it; ``group``, ``union``, ``color`` and ``render`` are unions, spliced
into their parent.  Numbers compare within OpenSCAD's printing (6
significant digits); ``ECHO:`` lines compare as text.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from openscad import openscad

from reeb_scad import api
from reeb_scad.csg.tree import Node
from reeb_scad.scad import ast
from reeb_scad.scad.parser import parse_program, read_source
from reeb_scad.values import is_number, to_float

#: Nodes that unite their children.
_UNIONS = {"group", "union", "color", "render"}

_WARNING_LINE = re.compile(
    r"^(WARNING|DEPRECATED): .*?(?: in file (?P<file>.*), line (?P<line>\d+))?$"
)


_PREFIX = re.compile(r"^(ECHO|WARNING|ERROR|TRACE|DEPRECATED|Compiling|Parsing)\b")


@dataclass
class Run:
    """What one side made of a program: its flattened tree, echo lines, warnings."""

    tree: list | None
    echoes: list[str]
    warning_lines: list[int]
    error: str | None = None


def flatten(node: Node, matrix: np.ndarray | None = None) -> list:
    """A node's meaning: a list of primitives and operations under world matrices."""
    matrix = np.eye(4) if matrix is None else matrix
    if node.modifier == "%":
        return [("%", flatten_children(node, matrix))]
    if node.name in _UNIONS:
        return flatten_children(node, matrix)
    if node.name == "multmatrix":
        m = np.array([[to_float(x) for x in row] for row in node.param("m")], float)
        return flatten_children(node, matrix @ m)
    params = tuple((name, _plain(value)) for name, value in node.params)
    if node.children:
        return [(node.name, params, _rounded(matrix), flatten_children(node, matrix))]
    return [(node.name, params, _rounded(matrix))]


def flatten_children(node: Node, matrix: np.ndarray) -> list:
    items: list = []
    for child in node.children:
        items.extend(flatten(child, matrix))
    return items


class WorldMatrix(tuple):
    """A product of printed matrices: compared within the rounding of its factors."""


def _rounded(matrix: np.ndarray) -> tuple:
    return WorldMatrix(tuple(float(x) for x in row) for row in matrix)


def _plain(value):
    if is_number(value):
        return to_float(value)
    if type(value) is tuple:
        return tuple(_plain(x) for x in value)
    return value


def same(a, b, path: str = "") -> str | None:
    """``None`` when two flattened trees agree, else where they first differ."""
    if isinstance(a, WorldMatrix) and isinstance(b, WorldMatrix):
        # Each printed factor is off by up to 5e-7 of its entries; the product,
        # by that much of the largest entry for each factor on the way.
        scale = 1 + max(abs(x) for row in (*a, *b) for x in row)
        worst = max(abs(x - y) for r, s in zip(a, b) for x, y in zip(r, s))
        return None if worst <= 2e-5 * scale else f"{path}: {a!r} against {b!r}"
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        if len(a) != len(b):
            return f"{path}: {len(a)} items against {len(b)}: {_short(a)} / {_short(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            found = same(x, y, f"{path}[{i}]")
            if found:
                return found
        return None
    if isinstance(a, float) and isinstance(b, float):
        if math.isnan(a) and math.isnan(b):
            return None
        if math.isclose(a, b, rel_tol=2e-5, abs_tol=2e-6 * max(1.0, abs(a))):
            return None
        return f"{path}: {a!r} against {b!r}"
    if isinstance(a, bool) != isinstance(b, bool) or a != b:
        return f"{path}: {a!r} against {b!r}"
    return None


def _short(value) -> str:
    text = repr(value)
    return text if len(text) < 300 else text[:300] + "..."


def theirs(model: Path, workdir: Path, defines=()) -> Run:
    """OpenSCAD's run: its ``.csg`` read back and flattened, its echo and warning lines."""
    out = workdir / "theirs.csg"
    # $preview is false for us, as in OpenSCAD's renders (its .csg export alone says true).
    command = [openscad(), "-o", str(out), "-D", "$preview=false"]
    for define in defines:
        command += ["-D", define]
    done = subprocess.run(
        [*command, str(model)], capture_output=True, text=True, timeout=300, cwd=model.parent
    )
    lines = done.stderr.splitlines()
    echoes = []
    previous = ""
    for line in lines:
        if line.startswith("ECHO:") or (previous == "ECHO:" and not _PREFIX.match(line)):
            echoes.append(line)  # a string with a newline goes on over several lines
            previous = "ECHO:"
        else:
            previous = line[:5]
    warnings = []
    for line in lines:
        match = _WARNING_LINE.match(line)
        if match and match["line"] and Path(match["file"]).name == model.name:
            warnings.append(int(match["line"]))
    errors = [line for line in lines if line.startswith("ERROR:")]
    if errors or not out.exists():
        return Run(None, echoes, warnings, errors[0] if errors else done.stderr[-500:])
    return Run(flatten(read_csg(out)), echoes, warnings)


def read_csg(path: Path) -> Node:
    """OpenSCAD's ``.csg`` as written: every node with the parameters it printed.

    Deliberately not our interpreter, so that what our built-in modules make
    of their arguments is compared with what OpenSCAD made of them.
    """
    program = parse_program(read_source(path), str(path))
    return Node("group", children=tuple(_raw_node(s) for s in program.body))


_POSITIONAL = {"multmatrix": "m", "color": "c"}


def _raw_node(statement) -> Node:
    modifier = ""
    while isinstance(statement, ast.Modifier):
        modifier, statement = statement.kind, statement.statement
    assert isinstance(statement, ast.ModuleCall), statement
    params = tuple(
        (a.name or _POSITIONAL[statement.name], _literal(a.value)) for a in statement.arguments
    )
    children = tuple(_raw_node(c) for c in statement.children)
    return Node(statement.name, params, children, modifier=modifier)


def _literal(expr):
    if isinstance(expr, ast.Number):
        return expr.value
    if isinstance(expr, (ast.String, ast.Bool)):
        return expr.value
    if isinstance(expr, ast.Undef):
        return None
    if isinstance(expr, ast.Negate):
        return -_literal(expr.operand)
    if isinstance(expr, ast.Vector):
        return tuple(_literal(item) for item in expr.items)
    if isinstance(expr, ast.Variable) and expr.name in ("inf", "nan"):
        return float(expr.name)
    raise ValueError(f"not a literal in OpenSCAD's .csg: {expr!r}")


def ours(model: Path, defines=()) -> Run:
    """Our run of the same file."""
    try:
        evaluation = api.load_tree(model, defines=defines)
    except Exception as exc:  # noqa: BLE001 - the error is what is compared
        return Run(None, [], [], str(exc))  # echo lines before an error are not compared
    lines = [w.pos.line for w in evaluation.warnings if w.pos and w.pos.file == str(model)]
    echoes = "\n".join(evaluation.echoes).split("\n") if evaluation.echoes else []
    return Run(flatten(evaluation.tree), echoes, lines)


def compare(model: Path, workdir: Path, defines=()) -> list[str]:
    """What differs between OpenSCAD's evaluation of a file and ours (empty: nothing)."""
    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 100_000))  # trees of recursive modules nest deeply
    try:
        return _compare(model, workdir, defines)
    finally:
        sys.setrecursionlimit(limit)


def _compare(model: Path, workdir: Path, defines) -> list[str]:
    mine, reference = ours(model, defines), theirs(model, workdir, defines)
    problems = []
    if (reference.tree is None) != (mine.tree is None):
        problems.append(f"OpenSCAD: {reference.error or 'ok'}; reeb-scad: {mine.error or 'ok'}")
    elif reference.tree is not None:
        difference = same(mine.tree, reference.tree, "tree")
        if difference:
            problems.append(difference)
    if mine.echoes != reference.echoes[: len(mine.echoes)] or (
        mine.tree is not None and mine.echoes != reference.echoes
    ):
        problems.append(f"echo: {mine.echoes[:20]} against {reference.echoes[:20]}")
    missing = sorted(set(reference.warning_lines) - set(mine.warning_lines))
    if missing and reference.tree is not None:
        problems.append(f"OpenSCAD warns on lines {missing} and reeb-scad does not")
    return problems
