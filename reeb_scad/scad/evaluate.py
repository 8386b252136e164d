"""Evaluate a program: to a CSG tree with OpenSCAD 2021.01's semantics, then to boxes.

:func:`evaluate_tree` runs the interpreter (:mod:`reeb_scad.scad.interpreter`)
and returns the CSG tree with what evaluation said; :func:`evaluate` goes on
to the :class:`~reeb_scad.model.Model` the sweeps read, whose boxes are the
tree's cubes (:mod:`reeb_scad.csg.boxes`).  Arithmetic is exact: literals
are rationals, so ``translate([0.1, 0, 0]) cube(0.2)`` ends exactly where a
cube at ``0.3`` starts.

The interpreter recurses as the program does, so it runs on a thread with a
large stack; OpenSCAD's own limit on nested calls gives a positioned error
long before that stack is used up.
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from reeb_scad.csg.tree import Node
from reeb_scad.errors import Diagnostic, ScadRuntimeError, ScadSyntaxError, UnsupportedError
from reeb_scad.gcpause import survivors_frozen
from reeb_scad.scad import ast
from reeb_scad.scad.interpreter import Interpreter
from reeb_scad.scad.libraries import Libraries
from reeb_scad.scad.parse_cache import parse_file_text
from reeb_scad.scad.parser import parse_program

if TYPE_CHECKING:
    from reeb_scad.model import Model

_STACK_BYTES = 512 * 2**20
_RECURSION_LIMIT = 200_000


@dataclass(frozen=True)
class Evaluation:
    """A program's CSG tree, its warnings and its ``ECHO:`` lines."""

    tree: Node
    warnings: tuple[Diagnostic, ...]
    echoes: tuple[str, ...]


def evaluate_tree(
    program: ast.Program,
    defines: Iterable[str] = (),
    *,
    libraries: Libraries | None = None,
    on_echo: Callable[[str], None] | None = None,
) -> Evaluation:
    """Run a program as OpenSCAD 2021.01 does.

    ``defines`` are ``-D`` assignments (``"size=3"``): each replaces the
    program's own top-level assignment of that name, or adds one.
    """
    overrides = tuple(_define(text) for text in defines)
    interpreter = Interpreter(libraries, on_echo)
    with survivors_frozen():  # the tree's nodes, looked at by one collection each
        tree = _deep(lambda: interpreter.run(program, overrides), program.file)
    return Evaluation(tree, tuple(interpreter.warnings), tuple(interpreter.echo_lines))


def evaluate_source(
    text: str,
    file: str | None = None,
    defines: Iterable[str] = (),
    *,
    on_echo: Callable[[str], None] | None = None,
    cache: bool = False,
) -> Evaluation:
    """Parse and run source text; ``cache``: it is the file ``file``'s text, whose syntax
    tree the parse cache (:mod:`~reeb_scad.scad.parse_cache`) may hold."""
    program = parse_file_text(text, file) if cache and file else parse_program(text, file)
    return evaluate_tree(program, defines, on_echo=on_echo)


def evaluate(program: ast.Program, defines: Iterable[str] = (), **options) -> Model:
    """Evaluate a program to the :class:`~reeb_scad.model.Model` of its boxes."""
    return model_of(evaluate_tree(program, defines, **options), program.file)


def model_of(evaluation: Evaluation, file: str | None) -> Model:
    """The :class:`~reeb_scad.model.Model` of an evaluated program's boxes.

    Apart from :func:`evaluate` so that a caller done with the syntax tree
    can let it go first (for 10^6 statements, a gigabyte).
    """
    # Here, not at the top: the tree alone (``--csg``) needs neither numpy nor boxes.
    import numpy as np

    from reeb_scad.csg.boxes import tree_boxes
    from reeb_scad.model import Model

    try:
        found = _deep(lambda: tree_boxes(evaluation.tree), file)
    except UnsupportedError as exc:  # not boxes: the mesh route reads the tree
        exc.file = exc.file or file
        empty = np.zeros((0, 2, 3))
        return Model(
            empty, (), evaluation.warnings, file, evaluation.tree, evaluation.echoes, curved=exc
        )
    boxes, sources = found.array(file)
    warnings = evaluation.warnings + tuple(found.warnings)
    return Model(boxes, sources, warnings, file, tree=evaluation.tree, echoes=evaluation.echoes)


def _define(text: str) -> ast.Assignment:
    program = parse_program(text + ";", "-D")
    if len(program.body) != 1 or type(program.body[0]) is not ast.Assignment:
        raise ScadSyntaxError(f"-D {text}: not an assignment name=value", file="-D")
    return program.body[0]


def _deep(run: Callable, file: str | None):
    """``run()`` on a thread with a large stack, its exception re-raised here."""
    outcome: dict = {}

    def target() -> None:
        try:
            outcome["value"] = run()
        except RecursionError:
            outcome["error"] = ScadRuntimeError(
                "the program nests too deeply to evaluate (recursion or nesting without end)",
                file=file,
            )
        except BaseException as exc:  # re-raised on the caller's thread
            outcome["error"] = exc

    limit = sys.getrecursionlimit()
    previous = threading.stack_size()
    try:
        threading.stack_size(_STACK_BYTES)
        sys.setrecursionlimit(max(limit, _RECURSION_LIMIT))
        thread = threading.Thread(target=target, name="reeb-scad-evaluate")
        thread.start()
    finally:
        threading.stack_size(previous)
    thread.join()
    sys.setrecursionlimit(limit)
    if "error" in outcome:
        raise outcome["error"]
    return outcome["value"]
