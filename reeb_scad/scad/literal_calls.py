"""The nodes of literal call statements, which the grammar reads as one token each.

Machine-written models (voxel exports, pixel art, lattices) are 10^5 lines of
``translate([1, 2, 3]) cube([1, 1, 1]);``.  The grammar lexes such a chain of
calls with literal arguments as one ``CALL_CHAIN`` token, and a run of them as
one ``CALL_RUN`` (see ``grammar/openscad.lark``), so the LALR parser sees one
token where it would see a dozen per line.  This module builds from the text
of such a token the very nodes the general rules build, positions included.
The token's syntax was checked by its regular expression, so decoding only
splits it.
"""

from __future__ import annotations

import re
from typing import Protocol

from lark import Token

from reeb_scad.errors import SourcePos
from reeb_scad.scad import ast

_BLANKS = "[ \t\r\n]*"
_NUMBER = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
# The pieces of a checked token, in order: a call's name and "(", an argument and
# the "," after it, a ")", a ";".  The last group that matches names the piece.
_PIECES = re.compile(
    rf"(?P<head>[A-Za-z_][A-Za-z0-9_]*){_BLANKS}\({_BLANKS}"
    rf"|(?:(?P<name>\$?[A-Za-z_][A-Za-z0-9_]*){_BLANKS}={_BLANKS})?"
    rf"(?:(?P<minus>-){_BLANKS})?"
    rf"(?:(?P<number>{_NUMBER})"
    rf"|(?P<vector>\[[^\]]*\])"
    r'|(?P<string>"[^"]*")'
    rf"|(?P<keyword>true|false|undef)){_BLANKS},?{_BLANKS}"
    rf"|(?P<close>\)){_BLANKS}"
    rf"|(?P<end>;){_BLANKS}"
)
# The statement machine-written models repeat 10^5 times, ``translate([1, 2, 3])
# cube([1, 1, 1]);``, read in one match (any other statement, piece by piece).
_NAME = "[A-Za-z_][A-Za-z0-9_]*"
_TWO_CALLS = re.compile(
    rf"(?P<outer>{_NAME}){_BLANKS}\({_BLANKS}(?P<first>\[[^\]]*\]){_BLANKS}\){_BLANKS}"
    rf"(?P<inner>{_NAME}){_BLANKS}\({_BLANKS}(?P<second>\[[^\]]*\]){_BLANKS}\){_BLANKS};{_BLANKS}"
)


class Reader(Protocol):
    """What reads the literals: the parser's builder."""

    def literal_number(self, text: str, pos: SourcePos) -> ast.Number: ...

    def literal_vector(self, text: str, pos: SourcePos) -> ast.Vector: ...

    def literal_string(self, text: str, pos: SourcePos) -> ast.String: ...


def decode_statements(token: Token, file: str | None, reader: Reader) -> list[ast.ModuleCall]:
    """The statements of a ``CALL_CHAIN`` or ``CALL_RUN`` token, in order."""
    text = str(token)
    breaks = [m.start() for m in re.finditer("\n", text)]
    breaks.append(len(text))  # a sentinel: no line break is past the end
    line, line_start, next_break, k = token.line, 1 - token.column, breaks[0], 0

    def where(offset: int) -> SourcePos:  # offsets come in increasing order
        nonlocal line, line_start, next_break, k
        while next_break < offset:
            line, line_start = line + 1, next_break + 1
            k += 1
            next_break = breaks[k]
        return SourcePos(file, line, offset - line_start + 1)

    statements: list[ast.ModuleCall] = []
    module_call, argument_node, position = ast.ModuleCall, ast.Argument, SourcePos
    vector, two_calls, end = reader.literal_vector, _TWO_CALLS.match, len(text)
    at = 0
    while at < end:
        found = two_calls(text, at)
        if found is None:
            at = _one_statement(text, at, where, reader, statements)
            continue
        outer_pos = where(found.start("outer"))
        first_at, inner_at = found.start("first"), found.start("inner")
        second_at = found.start("second")
        if second_at < next_break:  # the statement is on one line: its columns are offsets
            column = 1 - line_start
            first_pos = position(file, line, first_at + column)
            inner_pos = position(file, line, inner_at + column)
            second_pos = position(file, line, second_at + column)
        else:
            first_pos, inner_pos, second_pos = where(first_at), where(inner_at), where(second_at)
        first = vector(found.group("first"), first_pos)
        second = vector(found.group("second"), second_pos)
        inner = module_call(
            found.group("inner"), (argument_node(None, second, second.pos),), (), inner_pos
        )
        statements.append(
            module_call(
                found.group("outer"), (argument_node(None, first, first.pos),), (inner,), outer_pos
            )
        )
        at = found.end()
    return statements


def _one_statement(text: str, at: int, where, reader: Reader, statements: list) -> int:
    """Decode the statement at offset ``at`` piece by piece; the offset after it."""
    calls: list[tuple[str, list, SourcePos]] = []
    module_call, argument_node = ast.ModuleCall, ast.Argument
    for piece in _PIECES.finditer(text, at):
        kind = piece.lastgroup
        if kind == "head":
            calls.append((piece.group("head"), [], where(piece.start())))
        elif kind == "close":
            continue
        elif kind == "end":
            statement = None
            for name, arguments, pos in reversed(calls):
                children = () if statement is None else (statement,)
                statement = module_call(name, tuple(arguments), children, pos)
            statements.append(statement)
            return piece.end()
        else:
            name = piece.group("name")
            name_pos = where(piece.start()) if name is not None else None
            minus_pos = where(piece.start("minus")) if piece.group("minus") else None
            literal, pos = piece.group(kind), where(piece.start(kind))
            if kind == "number":
                value = reader.literal_number(literal, pos)
            elif kind == "vector":
                value = reader.literal_vector(literal, pos)
            elif kind == "string":
                value = reader.literal_string(literal, pos)
            elif literal == "undef":
                value = ast.Undef(pos)
            else:
                value = ast.Bool(literal == "true", pos)
            if minus_pos is not None:
                value = ast.Negate(value, minus_pos)
            if name is None:
                calls[-1][1].append(argument_node(None, value, value.pos))
            else:
                calls[-1][1].append(argument_node(name, value, name_pos))
    return len(text)
