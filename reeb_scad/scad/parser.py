"""OpenSCAD source text to the :mod:`reeb_scad.scad.ast` tree, with Lark (LALR).

The Transformer runs inline with the LALR parser, so no parse tree is built:
large generated files (10^5 statements) parse in one pass.
"""

from __future__ import annotations

import bisect
import math
import re
import threading
from fractions import Fraction
from functools import cache
from importlib import resources
from pathlib import Path

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from reeb_scad.errors import InputFileError, ScadSyntaxError, SourcePos
from reeb_scad.gcpause import paused_gc
from reeb_scad.scad import ast
from reeb_scad.scad.literal_calls import decode_statements

# Decimal exponents beyond this are settled without building huge integers:
# larger literals overflow a double, smaller ones are zero.
_MAX_EXPONENT = 10_000
_TENS = [10**k for k in range(300)]


def grammar_text() -> str:
    """The grammar: packaged with the wheel, or read from the source tree."""
    packaged = resources.files("reeb_scad").joinpath("grammar/openscad.lark")
    if packaged.is_file():
        return packaged.read_text(encoding="utf-8")
    source_tree = Path(__file__).resolve().parents[2] / "grammar" / "openscad.lark"
    return source_tree.read_text(encoding="utf-8")


def parse_number(text: str) -> int | Fraction | None:
    """The exact value of an OpenSCAD number literal; ``None`` if it overflows a double.

    Literals of more significant digits than a double could ever tell apart
    (over 800) are read as the double nearest them, as OpenSCAD reads every
    literal; exponents too large or small for a double give ``None`` or 0.

    >>> parse_number("12"), parse_number("0.25"), parse_number("1e400"), parse_number("1e-20000")
    (12, Fraction(1, 4), None, 0)
    """
    if len(text) < 300:  # the common cases, at once: 12 and 12.375 (far within range)
        if text.isdigit():
            return int(text)
        whole, point, decimals = text.partition(".")
        digits = whole + decimals
        if point and digits.isdigit() and digits.isascii():
            return Fraction(int(digits), _TENS[len(decimals)]) if decimals else int(digits)
    mantissa, _, exponent_text = text.lower().partition("e")
    whole, _, decimals = mantissa.partition(".")
    significant = (whole + decimals).lstrip("0")
    if not significant:
        return 0
    exponent_digits = exponent_text.lstrip("+-").lstrip("0")
    if len(exponent_digits) > 6:  # beyond any double, either way
        return 0 if exponent_text.startswith("-") else None
    exponent = int(exponent_text or 0) - len(decimals)
    if len(significant) > 800:
        value = float(text)
        return None if value == math.inf else Fraction(value)
    digits = int(significant)
    if exponent + len(significant) > 400:
        return None
    if exponent < -_MAX_EXPONENT:
        return 0
    if exponent >= 0:
        value = digits * 10**exponent
    else:
        value = Fraction(digits, 10**-exponent)
    if exponent + len(significant) <= 308:  # below 10^308, within a double's range
        return value
    return value if value <= _DOUBLE_MAX else None


_UNREAD = object()
_LEADING_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_CLOSED_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.DOTALL)
_BLANKS = " \t\r\n"
_DOUBLE_MAX = Fraction(1.7976931348623157e308)


_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", '"': '"', "\\": "\\"}
_HEX_ESCAPE = re.compile(r"x[0-7][0-9a-fA-F]|u[0-9a-fA-F]{4}|U[0-9a-fA-F]{6}")


def _unescape(body: str) -> str:
    """A string literal's text as OpenSCAD reads it: ``\\n \\t \\r \\" \\\\``,
    ``\\xHH`` (00 to 7F), ``\\uHHHH`` and ``\\UHHHHHH``; any other escaped
    character stands for itself.  A line break written inside the quotes is
    dropped, as OpenSCAD 2021.01's lexer drops it."""
    if "\n" in body or "\r" in body:
        body = body.replace("\r", "").replace("\n", "")
    if "\\" not in body:
        return body
    out: list[str] = []
    at = 0
    while True:
        slash = body.find("\\", at)
        if slash < 0:
            out.append(body[at:])
            return "".join(out)
        out.append(body[at:slash])
        code = _HEX_ESCAPE.match(body, slash + 1)
        if code is not None:
            value = int(code.group()[1:], 16)
            out.append(chr(value) if value <= 0x10FFFF else "\ufffd")
            at = code.end()
        else:
            nxt = body[slash + 1 : slash + 2]
            out.append(_ESCAPES.get(nxt, nxt))
            at = slash + 2


class _Builder(Transformer):
    """Builds AST nodes as the parser reduces rules (inline Transformer).

    Syntax only: each callback makes the node of what was written.
    """

    def __init__(self) -> None:
        super().__init__()
        self.file: str | None = None
        self._vector_values: dict[str, tuple] = {}
        self._number_values: dict[str, object] = {}

    def begin(self, file: str | None) -> None:
        """Start a parse of ``file``: positions name it, and nothing read before is kept."""
        self.file = file
        self._vector_values = {}
        self._number_values = {}

    def _pos(self, token: Token) -> SourcePos:
        return SourcePos(self.file, token.line, token.column)

    @staticmethod
    def _statements(items) -> tuple[ast.Statement, ...]:
        statements = []
        for item in items:
            if type(item) is _Run:
                statements.extend(item)
            elif item is not None and not isinstance(item, Token):
                statements.append(item)
        return tuple(statements)

    # -- statements ------------------------------------------------------------------

    def start(self, items):
        return ast.Program(self._statements(items), self.file)

    def empty(self, items):
        return None

    def block(self, items):
        return ast.Block(self._statements(items[1:]), self._pos(items[0]))

    child_block = block

    def include(self, items):
        return ast.Include(_path_of(items[0]), self._pos(items[0]))

    def use(self, items):
        return ast.Use(_path_of(items[0]), self._pos(items[0]))

    def assignment(self, items):
        name, value = items
        return ast.Assignment(str(name), value, self._pos(name))

    def module_def(self, items):
        keyword, name, *parameters, body = items
        return ast.ModuleDef(str(name), tuple(parameters), _body(body), self._pos(keyword))

    def function_def(self, items):
        keyword, name, *parameters, body = items
        return ast.FunctionDef(str(name), tuple(parameters), body, self._pos(keyword))

    def modifier(self, items):
        kind, statement = items
        return ast.Modifier(str(kind), statement, self._pos(kind))

    def call(self, items):
        name, *arguments, child = items
        return ast.ModuleCall(str(name), tuple(arguments), _body(child), self._pos(name))

    def if_stmt(self, items):
        keyword, condition, then = items
        return ast.IfElse(condition, _body(then), None, self._pos(keyword))

    def if_else(self, items):
        keyword, condition, then, _, otherwise = items
        return ast.IfElse(condition, _body(then), _body(otherwise), self._pos(keyword))

    def parameter(self, items):
        name, default = items
        return ast.Parameter(str(name), default, self._pos(name))

    def positional(self, items):
        return ast.Argument(None, items[0], items[0].pos)

    def named(self, items):
        return ast.Argument(str(items[0]), items[1], self._pos(items[0]))

    # -- expressions -----------------------------------------------------------------

    def function_literal(self, items):
        keyword, *parameters, body = items
        return ast.FunctionLiteral(tuple(parameters), body, self._pos(keyword))

    def ternary(self, items):
        condition, mark, then, otherwise = items
        return ast.Ternary(condition, then, otherwise, self._pos(mark))

    def let_expr(self, items):
        keyword, *arguments, body = items
        return ast.Let(tuple(arguments), body, self._pos(keyword))

    def assert_expr(self, items):
        keyword, *arguments, body = items
        return ast.Assert(tuple(arguments), body, self._pos(keyword))

    def echo_expr(self, items):
        keyword, *arguments, body = items
        return ast.Echo(tuple(arguments), body, self._pos(keyword))

    def binary(self, items):
        left, op, right = items
        return ast.Binary(str(op), left, right, self._pos(op))

    def negate(self, items):
        return ast.Negate(items[1], self._pos(items[0]))

    def plus(self, items):
        return ast.Plus(items[1], self._pos(items[0]))

    def logical_not(self, items):
        return ast.Not(items[1], self._pos(items[0]))

    def function_call(self, items):
        callee, paren, *arguments = items
        return ast.FunctionCall(callee, tuple(arguments), self._pos(paren))

    def index(self, items):
        target, bracket, index = items
        return ast.Index(target, index, self._pos(bracket))

    def member(self, items):
        target, dot, name = items
        return ast.Member(target, str(name), self._pos(dot))

    def number(self, items):
        token = items[0]
        return self.literal_number(str(token), self._pos(token))

    def literal_number(self, text: str, pos: SourcePos) -> ast.Number:
        return ast.Number(parse_number(text), text, pos)

    def string(self, items):
        return self.literal_string(str(items[0]), self._pos(items[0]))

    def literal_string(self, text: str, pos: SourcePos) -> ast.String:
        return ast.String(_unescape(text[1:-1]), pos)

    def true(self, items):
        return ast.Bool(True, self._pos(items[0]))

    def false(self, items):
        return ast.Bool(False, self._pos(items[0]))

    def undef(self, items):
        return ast.Undef(self._pos(items[0]))

    def variable(self, items):
        return ast.Variable(str(items[0]), self._pos(items[0]))

    def number_vector(self, items):
        token = items[0]
        return self.literal_vector(str(token), self._pos(token))

    def literal_vector(self, text: str, pos: SourcePos) -> ast.Vector:
        """A vector of number literals: its values now, its item nodes when asked.

        Each distinct vector text is read once per parse.
        """
        values = self._vector_values.get(text)
        if values is None:
            values = number_vector_values(text, self._number_values)
            self._vector_values[text] = values
        if values is _OUT_OF_RANGE:  # the item that overflows is reported where it is
            return ast.Vector(number_vector_items(text, pos), pos)
        return ast.NumberVector(values, text, pos)

    # -- literal call statements (one token each, or one for a run) --------------------

    def call_chain(self, items):
        (statement,) = decode_statements(items[0], self.file, self)
        return statement

    def call_run(self, items):
        return _Run(decode_statements(items[0], self.file, self))

    def vector(self, items):
        return ast.Vector(tuple(items[1:]), self._pos(items[0]))

    def range(self, items):
        bracket, start, end = items
        return ast.Range(start, None, end, self._pos(bracket))

    def range_step(self, items):
        bracket, start, step, end = items
        return ast.Range(start, step, end, self._pos(bracket))

    # -- list comprehensions ---------------------------------------------------------

    def lc_for(self, items):
        keyword, *arguments, body = items
        return ast.ForElement(tuple(arguments), body, self._pos(keyword))

    def lc_for_c(self, items):
        keyword, *rest, body = items
        split = next(k for k, item in enumerate(rest) if not isinstance(item, ast.Argument))
        init, condition, update = rest[:split], rest[split], rest[split + 1 :]
        return ast.ForCElement(tuple(init), condition, tuple(update), body, self._pos(keyword))

    def lc_if(self, items):
        keyword, condition, then = items
        return ast.IfElement(condition, then, None, self._pos(keyword))

    def lc_if_else(self, items):
        keyword, condition, then, _, otherwise = items
        return ast.IfElement(condition, then, otherwise, self._pos(keyword))

    def lc_each(self, items):
        keyword, body = items
        return ast.EachElement(body, self._pos(keyword))

    def lc_let(self, items):
        keyword, *arguments, body = items
        return ast.LetElement(tuple(arguments), body, self._pos(keyword))


class _Run(list):
    """The statements of one ``CALL_RUN`` token, spliced into the list they stand in."""

    __slots__ = ()


_OUT_OF_RANGE = ()  # number_vector_values of a vector with a literal beyond a double


def number_vector_values(text: str, known: dict | None = None) -> tuple:
    """The exact values of a number-vector token ``[1, -2.5, 3]``.

    Integers are ints and other values Fractions, as evaluating each literal
    gives; :data:`_OUT_OF_RANGE` when a literal overflows a double.  ``known``
    holds the values of literals read before (a generated model repeats them).
    """
    body = text[1:-1]
    if "." not in body and "e" not in body and "E" not in body:
        try:  # whole numbers, the common case: int() reads " -7 " as the general rule does
            return tuple(int(piece) for piece in body.split(","))
        except ValueError:  # "- 7": a blank after the sign
            pass
    values = []
    known = {} if known is None else known
    for piece in body.split(","):
        literal = piece.strip(_BLANKS)
        value = known.get(literal)
        if value is None:
            value = known[literal] = _vector_item(literal)
            if value is None:
                return _OUT_OF_RANGE
        values.append(value)
    return tuple(values)


def _vector_item(literal: str) -> int | Fraction | None:
    """The value of one item of a number vector, ``-2.5``; ``None`` beyond a double."""
    negative = literal.startswith("-")
    if negative:
        literal = literal[1:].lstrip(_BLANKS)
    value = parse_number(literal)
    if value is None:
        return None
    if type(value) is not int and value.denominator == 1:
        value = value.numerator
    return -value if negative else value


def number_vector_items(text: str, pos: SourcePos) -> tuple[ast.Expr, ...]:
    """The item nodes of a number-vector token ``text`` that starts at ``pos``.

    Linear in the token's length: line breaks are found once, and each
    distinct literal is read once.
    """
    breaks = [m.start() for m in re.finditer("\n", text)]
    values, known = [], {}
    add, number_node = values.append, ast.Number  # bound once: fast

    def where(offset: int) -> SourcePos:
        newlines = bisect.bisect_left(breaks, offset)
        if not newlines:
            return SourcePos(pos.file, pos.line, pos.column + offset)
        return SourcePos(pos.file, pos.line + newlines, offset - breaks[newlines - 1])

    at = 1  # each item's first character; the token is "[item, item, ...]"
    for piece in text[1:-1].split(","):
        start = at
        at += len(piece) + 1
        item = piece.lstrip(_BLANKS)
        start += len(piece) - len(item)
        minus = None
        if item.startswith("-"):
            minus = start
            rest = item[1:]
            item = rest.lstrip(_BLANKS)
            start += 1 + len(rest) - len(item)
        literal = item.rstrip(_BLANKS)
        value = known.get(literal, _UNREAD)
        if value is _UNREAD:
            value = known[literal] = parse_number(literal)
        number = number_node(value, literal, where(start))
        if minus is not None:
            number = ast.Negate(number, where(minus))
        add(number)
    return tuple(values)


def _body(child) -> tuple[ast.Statement, ...]:
    """The statements of a child statement: none, a block's, or the one."""
    if child is None:
        return ()
    if isinstance(child, ast.Block):
        return child.body
    return (child,)


def _path_of(token: Token) -> str:
    """The path of an ``include <path>`` or ``use <path>`` token."""
    text = str(token)
    return text[text.index("<") + 1 : -1]



_lock = threading.Lock()


@cache
def _parser() -> tuple[Lark, _Builder]:
    builder = _Builder()
    # cache: Lark keeps the LALR tables in a file in the temp folder (keyed by the
    # grammar and options), which halves the start-up of every later run.
    lark = Lark(
        grammar_text(), parser="lalr", transformer=builder, maybe_placeholders=True, cache=True
    )
    _keep_lexer_patterns(lark)
    return lark, builder


def _keep_lexer_patterns(lark: Lark) -> None:
    """Give the lexers of every parser state the compiled patterns kept between runs
    (:mod:`~reeb_scad.scad.regex_cache`), in the cache folder of the time they compile."""
    from reeb_scad.scad.regex_cache import PatternCache

    lexer = getattr(lark.parser, "lexer", None)
    patterns = PatternCache(_lexer_folder)
    for state_lexer in [*getattr(lexer, "lexers", {}).values(), getattr(lexer, "root_lexer", None)]:
        if state_lexer is not None and getattr(state_lexer, "_scanner", True) is None:
            state_lexer.re = patterns  # a scanner not yet built: it will compile with these


def _lexer_folder():
    from reeb_scad.scad.parse_cache import cache_folder

    folder = cache_folder()
    return None if folder is None else folder / "lexer"


def decode_source(data: bytes, file: str | None = None) -> str:
    """UTF-8 text of a source file; a bad byte is an error at its position."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        column = len(before) - (before.rfind(b"\n") + 1) + 1
        raise InputFileError(
            f"invalid UTF-8 byte 0x{data[exc.start]:02x}", SourcePos(file, line, column)
        ) from None
    return text.removeprefix("\ufeff")


#: The largest source read, in bytes, unless the caller allows more (``--max-input``).
MAX_INPUT = 256 * 2**20
_CHUNK = 2**20


def read_source(path, limit: int | None = None) -> str:
    """The text of a source file; :class:`InputFileError` when it cannot be read.

    Read a chunk at a time and checked as it comes: a NUL byte (no text
    has one) stops the read at once, and so does a file past ``limit``
    bytes (:data:`MAX_INPUT` by default), so ``/dev/zero`` costs nothing.
    """
    name = str(path)
    try:
        with open(path, "rb") as stream:  # noqa: PTH123
            return decode_source(read_limited(stream, name, limit), name)
    except OSError as exc:
        raise InputFileError(f"cannot read the file: {exc.strerror or exc}", file=name) from None


def read_limited(stream, name: str, limit: int | None = None) -> bytes:
    """All the bytes of a binary stream, refusing non-text and more than ``limit`` bytes."""
    limit = MAX_INPUT if limit is None else limit
    chunks, size = [], 0
    while True:
        chunk = stream.read(_CHUNK)
        if not chunk:
            return b"".join(chunks)
        nul = chunk.find(b"\0")
        if nul >= 0:
            before = b"".join(chunks[-1:]) + chunk[:nul]  # a line is not longer than a chunk
            line = sum(c.count(b"\n") for c in chunks) + chunk.count(b"\n", 0, nul) + 1
            column = len(before) - (before.rfind(b"\n") + 1) + 1
            raise InputFileError(
                "not a text file (a NUL byte); an OpenSCAD model is text",
                SourcePos(name, line, column),
            )
        size += len(chunk)
        if size > limit:
            raise InputFileError(
                f"the input is larger than {limit // 2**20} MB; --max-input MB reads more",
                file=name,
            )
        chunks.append(chunk)


def parse_program(text: str, file: str | None = None) -> ast.Program:
    """Parse OpenSCAD source into a :class:`~reeb_scad.scad.ast.Program`."""
    lark, builder = _parser()
    with _lock, paused_gc():  # the syntax tree is acyclic: collections only slow it
        builder.begin(file)
        try:
            return lark.parse(text)
        except UnexpectedInput as exc:
            raise _syntax_error(exc, text, file) from None
        finally:
            builder.begin(None)


_TOKEN_NAMES = {
    "SEMI": "';'",
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "COMMA": "','",
    "EQUAL": "'='",
    "COLON": "':'",
    "NAME": "a name",
    "NUMBER": "a number",
    "STRING": "a string",
}


def _syntax_error(exc: UnexpectedInput, text: str, file: str | None) -> ScadSyntaxError:
    if isinstance(exc, UnexpectedEOF) or (
        isinstance(exc, UnexpectedToken) and exc.token.type == "$END"
    ):
        lines = text.split("\n")
        pos = SourcePos(file, len(lines), len(lines[-1]) + 1)
        return ScadSyntaxError("syntax error: unexpected end of input", pos)
    pos = SourcePos(file, exc.line, exc.column)
    offset = exc.pos_in_stream if isinstance(exc, UnexpectedCharacters) else exc.token.start_pos
    rest = text[offset : offset + 2]
    if rest == "/*":
        return ScadSyntaxError("syntax error: unterminated /* comment", pos)
    if rest[:1] == '"':
        if _CLOSED_STRING.match(text, offset):
            return ScadSyntaxError("syntax error: unexpected string", pos)
        return ScadSyntaxError("syntax error: unterminated string", pos)
    if isinstance(exc, UnexpectedCharacters):
        char = text[exc.pos_in_stream]
        shown = repr(char) if char.isprintable() else f"character U+{ord(char):04X}"
        return ScadSyntaxError(f"syntax error: unexpected {shown}", pos)
    assert isinstance(exc, UnexpectedToken)
    token = exc.token
    shown = str(token)
    if token.type in ("CALL_CHAIN", "CALL_RUN"):  # a statement's first token is its name
        shown = _LEADING_NAME.match(shown).group()
    message = f"syntax error: unexpected '{shown}'"
    expected = sorted(_TOKEN_NAMES.get(t, f"'{t}'") for t in exc.expected if t in _TOKEN_NAMES)
    if expected and len(expected) <= 4:
        message += f" (expected {' or '.join(expected)})"
    return ScadSyntaxError(message, pos)
