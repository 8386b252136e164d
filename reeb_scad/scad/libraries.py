"""``include <...>`` and ``use <...>``: finding files as OpenSCAD does, and reading them once.

A name is looked for relative to the file that names it, then in each folder
of ``OPENSCADPATH`` (separated by ``:``), then in the user library folder
(``~/.local/share/OpenSCAD/libraries``) and the installed one
(``/usr/share/openscad/libraries``).  A file not found is a positioned
warning, as in OpenSCAD, and the statement adds nothing.  Each file is read
and parsed once per run (its syntax tree kept between runs by
:mod:`reeb_scad.scad.parse_cache`); a ``use``d file is evaluated once, in a
scope of its own, and only its functions and modules are seen by the file
that uses it.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from reeb_scad.errors import InputFileError
from reeb_scad.scad import ast
from reeb_scad.scad.parse_cache import parse_file_text
from reeb_scad.scad.parser import read_source
from reeb_scad.scad.scope import Scope

if TYPE_CHECKING:
    from reeb_scad.scad.interpreter import Interpreter

#: Includes nested deeper than this are a cycle (OpenSCAD would recurse forever).
MAX_INCLUDE_DEPTH = 100


def search_path(environ=os.environ) -> tuple[Path, ...]:
    """The library folders, in the order OpenSCAD searches them."""
    folders = [Path(p) for p in environ.get("OPENSCADPATH", "").split(os.pathsep) if p]
    home = environ.get("HOME")
    if home:
        folders.append(Path(home) / ".local" / "share" / "OpenSCAD" / "libraries")
    folders.append(Path("/usr/share/openscad/libraries"))
    return tuple(folders)


class Libraries:
    """Finds, reads and caches the files a program includes and uses."""

    def __init__(self, folders: tuple[Path, ...] | None = None) -> None:
        self.folders = search_path() if folders is None else folders
        self._programs: dict[Path, ast.Program] = {}
        self._used: dict[Path, Scope] = {}

    def find(self, name: str, including: str | None) -> Path | None:
        here = Path(including).parent if including else Path.cwd()
        for folder in (here, *self.folders):
            candidate = folder / name
            if candidate.is_file():
                return candidate
        return None

    def read(self, path: Path) -> ast.Program:
        key = path.resolve()
        program = self._programs.get(key)
        if program is None:
            program = parse_file_text(read_source(path), str(path))
            self._programs[key] = program
        return program

    def included(self, statement: ast.Include, interpreter: Interpreter, depth: int):
        """The program an ``include`` puts in place, or ``None`` (with a warning)."""
        path = self.find(statement.path, statement.pos.file)
        if path is None:
            interpreter.warn(f"Can't open include file '{statement.path}'.", statement.pos)
            return None
        if depth >= MAX_INCLUDE_DEPTH:
            raise InputFileError(
                f"include <{statement.path}> is nested more than {MAX_INCLUDE_DEPTH} deep "
                "(a file that includes itself?)",
                statement.pos,
            )
        return self.read(path)

    def used(self, statement: ast.Use, interpreter: Interpreter) -> Scope | None:
        """The scope of a ``use``d file, evaluated once; ``None`` (with a warning) if missing."""
        path = self.find(statement.path, statement.pos.file)
        if path is None:
            interpreter.warn(f"Can't open library '{statement.path}'.", statement.pos)
            return None
        key = path.resolve()
        scope = self._used.get(key)
        if scope is None:
            from reeb_scad.scad.interpreter import SPECIAL_VARIABLES

            scope = Scope(None)
            scope.values.update(SPECIAL_VARIABLES)
            self._used[key] = scope  # before running it: a file may use itself
            plan = interpreter.prepare(self.read(path).body, scope)
            own = [a.name for a in plan.assignments if a.name[:1] == "$"]
            scope.dollars = {name: scope.values[name] for name in own} or None
        return scope
