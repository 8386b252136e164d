"""The OpenSCAD syntax tree as plain dataclasses; every node keeps its position.

The tree says what was written, never what it means: the parser makes one
node per construct of the OpenSCAD 2021.01 language, and the evaluator
decides what each does (or that reeb-scad does not evaluate it yet).

Statements are :class:`ModuleCall` (any module instantiation: ``cube``,
``translate``, a user's module, ``for`` and ``echo`` alike), :class:`Modifier`
(``! # % *``), :class:`IfElse`, :class:`Block`, :class:`Assignment`,
:class:`ModuleDef`, :class:`FunctionDef`, :class:`Include` and :class:`Use`.
Expressions are literals, :class:`Variable`, :class:`Vector` (whose items may
be list comprehensions), :class:`Range`, operators, calls, indexing, member
access, ``let``/``assert``/``echo`` expressions and function literals.

Nothing changes a node once the parser has made it.  The classes are not
frozen dataclasses all the same: those cost three times as much to build,
and a large generated model is millions of nodes.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from reeb_scad.errors import SourcePos

# -- expressions -------------------------------------------------------------------


@dataclass(slots=True, eq=False)
class Number:
    value: Fraction | None  # None: the literal is outside the range of a double
    text: str
    pos: SourcePos


@dataclass(slots=True, eq=False)
class String:
    value: str
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Bool:
    value: bool
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Undef:
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Variable:
    name: str
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Vector:
    """``[a, b, ...]``: items are expressions or list-comprehension elements."""

    items: tuple[Expr | Comprehension, ...]
    pos: SourcePos


class NumberVector(Vector):
    """A vector of number literals, ``[1, -2.5, 3]``, read as one token.

    Its ``values`` (exact, each a double's range) are known at once; its
    ``items``, a :class:`Number` (or :class:`Negate` of one) per literal with
    its position, are built from ``text`` only when something asks, such as
    a message.  Big generated models are mostly such vectors.
    """

    __slots__ = ("values", "text", "_items")

    def __init__(self, values: tuple, text: str, pos: SourcePos) -> None:
        self.values = values
        self.text = text
        self.pos = pos
        self._items = None

    @property
    def items(self) -> tuple[Expr, ...]:  # type: ignore[override]
        if self._items is None:
            from reeb_scad.scad.parser import number_vector_items  # the parser reads literals

            self._items = number_vector_items(self.text, self.pos)
        return self._items

    def __reduce__(self):  # pickled as made: its items are built again when asked
        return (NumberVector, (self.values, self.text, self.pos))


@dataclass(slots=True, eq=False)
class Range:
    """``[start : end]`` or ``[start : step : end]``."""

    start: Expr
    step: Expr | None
    end: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Negate:
    operand: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Plus:
    operand: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Not:
    operand: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Binary:
    """``left op right``; ``op`` as written (``+``, ``==``, ``&&``, ``^``, ...)."""

    op: str
    left: Expr
    right: Expr
    pos: SourcePos  # the operator's


@dataclass(slots=True, eq=False)
class Ternary:
    condition: Expr
    then: Expr
    otherwise: Expr
    pos: SourcePos  # the '?'


@dataclass(slots=True, eq=False)
class FunctionCall:
    """``callee(arguments)``: the callee is any expression (usually a name)."""

    callee: Expr
    arguments: tuple[Argument, ...]
    pos: SourcePos  # the '('


@dataclass(slots=True, eq=False)
class Index:
    target: Expr
    index: Expr
    pos: SourcePos  # the '['


@dataclass(slots=True, eq=False)
class Member:
    """``target.name`` (``v.x``, ``v.y``, ``v.z``)."""

    target: Expr
    name: str
    pos: SourcePos  # the '.'


@dataclass(slots=True, eq=False)
class Let:
    """``let (assignments) body``."""

    arguments: tuple[Argument, ...]
    body: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Assert:
    """``assert (arguments) body``; the body may be absent."""

    arguments: tuple[Argument, ...]
    body: Expr | None
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Echo:
    """``echo (arguments) body``; the body may be absent."""

    arguments: tuple[Argument, ...]
    body: Expr | None
    pos: SourcePos


@dataclass(slots=True, eq=False)
class FunctionLiteral:
    """``function (parameters) body``."""

    parameters: tuple[Parameter, ...]
    body: Expr
    pos: SourcePos


# -- list comprehensions (elements of a vector) ----------------------------------------


@dataclass(slots=True, eq=False)
class ForElement:
    """``for (i = ..., j = ...) body``."""

    arguments: tuple[Argument, ...]
    body: Expr | Comprehension
    pos: SourcePos


@dataclass(slots=True, eq=False)
class ForCElement:
    """``for (init; condition; update) body``, the C-style loop."""

    init: tuple[Argument, ...]
    condition: Expr
    update: tuple[Argument, ...]
    body: Expr | Comprehension
    pos: SourcePos


@dataclass(slots=True, eq=False)
class IfElement:
    """``if (condition) then`` or ``if (condition) then else otherwise``."""

    condition: Expr
    then: Expr | Comprehension
    otherwise: Expr | Comprehension | None
    pos: SourcePos


@dataclass(slots=True, eq=False)
class EachElement:
    body: Expr | Comprehension
    pos: SourcePos


@dataclass(slots=True, eq=False)
class LetElement:
    arguments: tuple[Argument, ...]
    body: Comprehension
    pos: SourcePos


# -- arguments and parameters ------------------------------------------------------------


@dataclass(slots=True, eq=False)
class Argument:
    name: str | None  # None for a positional argument
    value: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Parameter:
    name: str
    default: Expr | None
    pos: SourcePos


# -- statements ------------------------------------------------------------------------


@dataclass(slots=True, eq=False)
class ModuleCall:
    """A module instantiation such as ``translate([1, 0, 0]) cube(2);``.

    ``children`` are the statements of its child statement: module
    instantiations, assignments and blocks (none for ``cube(2);``).
    """

    name: str
    arguments: tuple[Argument, ...]
    children: tuple[Statement, ...]
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Modifier:
    """``!`` (root), ``#`` (highlight), ``%`` (background) or ``*`` (disable)."""

    kind: str
    statement: Statement
    pos: SourcePos


@dataclass(slots=True, eq=False)
class IfElse:
    condition: Expr
    then: tuple[Statement, ...]
    otherwise: tuple[Statement, ...] | None  # None: no else
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Block:
    """``{ ... }``: groups statements; it makes no scope of its own."""

    body: tuple[Statement, ...]
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Assignment:
    name: str
    value: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class ModuleDef:
    name: str
    parameters: tuple[Parameter, ...]
    body: tuple[Statement, ...]
    pos: SourcePos


@dataclass(slots=True, eq=False)
class FunctionDef:
    name: str
    parameters: tuple[Parameter, ...]
    body: Expr
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Include:
    """``include <path>``: the file's text stands in place of the statement."""

    path: str
    pos: SourcePos


@dataclass(slots=True, eq=False)
class Use:
    """``use <path>``: the file's modules and functions become visible."""

    path: str
    pos: SourcePos


Expr = (
    Number
    | String
    | Bool
    | Undef
    | Variable
    | Vector
    | NumberVector
    | Range
    | Negate
    | Plus
    | Not
    | Binary
    | Ternary
    | FunctionCall
    | Index
    | Member
    | Let
    | Assert
    | Echo
    | FunctionLiteral
)
Comprehension = ForElement | ForCElement | IfElement | EachElement | LetElement
Statement = (
    ModuleCall | Modifier | IfElse | Block | Assignment | ModuleDef | FunctionDef | Include | Use
)


@dataclass(slots=True, eq=False)
class Program:
    body: tuple[Statement, ...]
    file: str | None


def only_calls(statements) -> bool:
    """Are these statements all module calls, so that running them defines and assigns nothing?

    The children of most calls are one call; they need no scope of their own.
    """
    for statement in statements:  # noqa: SIM110 - a loop: all() of a generator is slower
        if type(statement) is not ModuleCall:
            return False
    return True
