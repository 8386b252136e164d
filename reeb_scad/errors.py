"""Positions in a source file, diagnostics, and the errors of bad input or output.

Every error the package raises on purpose is a :class:`ReebScadError`, so a
caller can catch them all; its subclasses say what kind of thing went wrong,
so a caller can also tell "not supported yet" from "wrong input":

- :class:`ScadSyntaxError`: the source text does not parse;
- :class:`UnsupportedError`: valid OpenSCAD that reeb-scad does not evaluate;
- :class:`BadValueError`: a value that cannot make a model (a coordinate that
  overflows a double, a model with no geometry);
- :class:`ScadRuntimeError`: an error OpenSCAD reports while evaluating (a
  failed ``assert``, a recursion without end);
- :class:`InputFileError`: an input that cannot be read (a missing file, a
  bad byte, a mesh that is not a closed 2-manifold);
- :class:`OutputFileError`: an output that cannot be written.

Each formats itself as compilers do: ``file:line:col: error: message``.

>>> pos = SourcePos("model.scad", 3, 7)
>>> print(UnsupportedError("sphere() is not supported", pos))
model.scad:3:7: error: sphere() is not supported
>>> isinstance(UnsupportedError("x"), ReebScadError)
True
>>> print(Diagnostic("cube has no volume", pos))
model.scad:3:7: warning: cube has no volume
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(slots=True, unsafe_hash=True)
class SourcePos:
    """A 1-based line and column in a named file (``file`` may be ``None``).

    Equal and hashed by value, and never changed once made; not a frozen
    dataclass only because those cost three times as much to build, and a
    parse of a large model builds millions.
    """

    file: str | None
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file or '<input>'}:{self.line}:{self.column}"


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """A warning about the input, with its position where one exists.

    Diagnostics stay objects until they are shown: ``str()`` gives the
    warning line, :meth:`as_error` the line ``--strict`` prints instead.
    """

    message: str
    pos: SourcePos | None = None
    file: str | None = None

    def __str__(self) -> str:
        return _format(self.pos, self.file, "warning", self.message)

    def as_error(self) -> str:
        """The diagnostic as an error line, as ``--strict`` reports it."""
        return _format(self.pos, self.file, "error", self.message) + " [--strict]"


class ReebScadError(Exception):
    """Bad input or output: formatted as ``file:line:col: error: message``.

    ``warnings`` are the diagnostics of the work the error stopped, which
    explain it (a file that could not be opened, before "the model is
    empty"); the command line prints them first.
    """

    def __init__(self, message: str, pos: SourcePos | None = None, file: str | None = None):
        super().__init__(message)
        self.message = message
        self.pos = pos
        self.file = file if file is not None else (pos.file if pos else None)
        self.warnings: tuple[Diagnostic, ...] = ()

    def __str__(self) -> str:
        return _format(self.pos, self.file, "error", self.message)


class ScadSyntaxError(ReebScadError):
    """The source text is not OpenSCAD."""


class UnsupportedError(ReebScadError):
    """Valid OpenSCAD that reeb-scad does not evaluate (yet)."""


class BadValueError(ReebScadError):
    """A value that cannot make a model: overflow, no geometry."""


class ScadRuntimeError(ReebScadError):
    """An error OpenSCAD itself reports while evaluating: a failed assert, a runaway recursion."""


class InputFileError(ReebScadError):
    """An input that cannot be read, or a mesh that is not a closed 2-manifold."""


class OutputFileError(ReebScadError):
    """An output that cannot be written."""


#: A message longer than this is shortened in the middle: a 1 MB value is not a message.
MAX_MESSAGE = 400


def warning_lines(diagnostics) -> list[str]:
    """``str()`` of each diagnostic, for millions at once: each position's text is made once.

    >>> at = SourcePos("m.scad", 3, 7)
    >>> warning_lines([Diagnostic("one", at), Diagnostic("two", at), Diagnostic("three")])
    ['m.scad:3:7: warning: one', 'm.scad:3:7: warning: two', '<input>: warning: three']
    """
    wheres: dict[int, str] = {}  # by the position object's id: warnings share positions
    lines = []
    for diagnostic in diagnostics:
        pos, message = diagnostic.pos, diagnostic.message
        if pos is None or len(message) > MAX_MESSAGE:
            lines.append(str(diagnostic))
            continue
        where = wheres.get(id(pos))
        if where is None:
            where = wheres[id(pos)] = _where(pos, None)
        lines.append(f"{where}: warning: {message}")
    return lines


def _where(pos: SourcePos | None, file: str | None) -> str:
    where = str(pos) if pos is not None else (file or "<input>")
    if len(where) > MAX_MESSAGE:
        where = where[: MAX_MESSAGE // 2] + " ... " + where[-MAX_MESSAGE // 4 :]
    return where


def _format(pos: SourcePos | None, file: str | None, severity: str, message: str) -> str:
    where = _where(pos, file)
    if len(message) > MAX_MESSAGE:
        head, tail = message[: MAX_MESSAGE // 2], message[-MAX_MESSAGE // 2 :]
        message = f"{head} ... ({len(message) - MAX_MESSAGE} characters) ... {tail}"
    return f"{where}: {severity}: {message}"
