"""The OpenSCAD syntax tree as plain dataclasses; every node keeps its position.

Statements are :class:`Call` (any module call, ``cube`` or ``sphere`` alike),
:class:`Block`, and :class:`Unsupported` for constructs that parse but are
outside the subset reeb-scad evaluates (assignments, definitions, ``if``,
modifiers, ``include``).  Expressions are literals, :class:`Vector`,
:class:`Negate` / :class:`Plus`, and :class:`Unsupported` for the rest.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from reeb_scad.errors import SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Number:
    value: Fraction | None  # None: the literal is outside the range of a double
    text: str
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class String:
    value: str
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Bool:
    value: bool
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Undef:
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Vector:
    items: tuple[Expr, ...]
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Negate:
    operand: Expr
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Plus:
    operand: Expr
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Unsupported:
    """A construct that parses but that reeb-scad does not evaluate."""

    what: str  # a singular noun phrase: "a variable ('x')", "the '+' operator"
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Argument:
    name: str | None  # None for a positional argument
    value: Expr
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Call:
    """A module call such as ``translate([1, 0, 0]) cube(2);``."""

    name: str
    arguments: tuple[Argument, ...]
    children: tuple[Statement, ...]
    pos: SourcePos


@dataclass(frozen=True, slots=True, eq=False)
class Block:
    body: tuple[Statement, ...]
    pos: SourcePos


Expr = Number | String | Bool | Undef | Vector | Negate | Plus | Unsupported
Statement = Call | Block | Unsupported


@dataclass(frozen=True, slots=True, eq=False)
class Program:
    body: tuple[Statement, ...]
    file: str | None
