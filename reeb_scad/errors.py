"""Positions in a source file, diagnostics, and the error type of bad input."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class SourcePos:
    """A 1-based line and column in a named file (``file`` may be ``None``)."""

    file: str | None
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file or '<input>'}:{self.line}:{self.column}"


@dataclass(frozen=True, slots=True)
class Diagnostic:
    """A warning about the input, with its position where one exists."""

    message: str
    pos: SourcePos | None = None
    file: str | None = None

    def __str__(self) -> str:
        return _format(self.pos, self.file, "warning", self.message)


class ReebScadError(Exception):
    """Bad input: formatted as ``file:line:col: error: message``."""

    def __init__(self, message: str, pos: SourcePos | None = None, file: str | None = None):
        super().__init__(message)
        self.message = message
        self.pos = pos
        self.file = file if file is not None else (pos.file if pos else None)

    def __str__(self) -> str:
        return _format(self.pos, self.file, "error", self.message)


def _format(pos: SourcePos | None, file: str | None, severity: str, message: str) -> str:
    where = str(pos) if pos is not None else (file or "<input>")
    return f"{where}: {severity}: {message}"
