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
_HEAD = re.compile(rf"([A-Za-z_][A-Za-z0-9_]*){_BLANKS}\({_BLANKS}")
_NUMBER = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_ARGUMENT = re.compile(
    rf"(?:(\$?[A-Za-z_][A-Za-z0-9_]*){_BLANKS}={_BLANKS})?"  # 1: the name of a named argument
    rf"(?:(-){_BLANKS})?"  # 2: a minus sign
    rf"(?:({_NUMBER})"  # 3: a number
    rf"|(\[[^\]]*\])"  # 4: a number vector
    r'|("[^"]*")'  # 5: a string
    r"|(true|false|undef))"  # 6: a keyword
    rf"{_BLANKS}([,)]){_BLANKS}"  # 7: what follows
)
_CLOSE = re.compile(rf"\){_BLANKS}")


class Reader(Protocol):
    """What reads the literals: the parser's builder."""

    def literal_number(self, text: str, pos: SourcePos) -> ast.Number: ...

    def literal_vector(self, text: str, pos: SourcePos) -> ast.Vector: ...

    def literal_string(self, text: str, pos: SourcePos) -> ast.String: ...


class Locator:
    """Positions of offsets in a token's text, asked for in increasing order.

    Line breaks are counted once as the offsets advance, so a token of 10^4
    statements is located in one pass.
    """

    __slots__ = ("file", "text", "line", "line_start", "scanned")

    def __init__(self, file: str | None, token: Token) -> None:
        self.file = file
        self.text = str(token)
        self.line = token.line
        self.line_start = 1 - token.column  # column = offset - line_start + 1 ... on line one
        self.scanned = 0

    def __call__(self, offset: int) -> SourcePos:
        if offset > self.scanned:
            breaks = self.text.count("\n", self.scanned, offset)
            if breaks:
                self.line += breaks
                self.line_start = self.text.rindex("\n", self.scanned, offset) + 1
            self.scanned = offset
        return SourcePos(self.file, self.line, offset - self.line_start + 1)


def decode_call_statement(
    text: str, at: int, locate: Locator, reader: Reader
) -> tuple[ast.ModuleCall, int]:
    """The statement of ``text`` that starts at offset ``at``, and the offset after its ``;``."""
    calls = []
    while text[at] != ";":
        head = _HEAD.match(text, at)
        name, name_pos = head.group(1), locate(at)
        at = head.end()
        arguments = []
        if text[at] == ")":
            at = _CLOSE.match(text, at).end()
        else:
            while True:
                argument = _ARGUMENT.match(text, at)
                arguments.append(_argument(argument, locate, reader))
                at = argument.end()
                if argument.group(7) == ")":
                    break
        calls.append((name, tuple(arguments), name_pos))
    statement = None
    for name, arguments, pos in reversed(calls):
        statement = ast.ModuleCall(name, arguments, () if statement is None else (statement,), pos)
    return statement, at + 1


def _argument(match: re.Match, locate: Locator, reader: Reader) -> ast.Argument:
    name = match.group(1)
    name_pos = locate(match.start()) if name is not None else None
    minus_pos = locate(match.start(2)) if match.group(2) is not None else None
    if match.group(3) is not None:
        value = reader.literal_number(match.group(3), locate(match.start(3)))
    elif match.group(4) is not None:
        value = reader.literal_vector(match.group(4), locate(match.start(4)))
    elif match.group(5) is not None:
        value = reader.literal_string(match.group(5), locate(match.start(5)))
    else:
        keyword, pos = match.group(6), locate(match.start(6))
        if keyword == "undef":
            value = ast.Undef(pos)
        else:
            value = ast.Bool(keyword == "true", pos)
    if minus_pos is not None:
        value = ast.Negate(value, minus_pos)
    if name is None:
        return ast.Argument(None, value, value.pos)
    return ast.Argument(name, value, name_pos)
