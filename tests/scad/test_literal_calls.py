"""Literal call statements read as one token build the very tree the general rules build.

The reference is the same grammar with the ``CALL_CHAIN`` and ``CALL_RUN``
shortcuts taken out: every program, valid or not, must give the same nodes
with the same positions, or the same error.
"""

from __future__ import annotations

import dataclasses
from functools import cache

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lark import Lark
from lark.exceptions import UnexpectedInput

from reeb_scad.errors import ReebScadError, SourcePos
from reeb_scad.scad import ast, parse_program
from reeb_scad.scad import parser as scad_parser


@cache
def _general() -> tuple[Lark, scad_parser._Builder]:
    """The grammar without the one-token shortcuts for literal call statements."""
    text = scad_parser.grammar_text()
    cuts = [
        ("_statement: _one_statement | call_run", "_statement: _one_statement"),
        ("              | call_chain\n", ""),
        ("(_child | assignment | call_run)*", "(_child | assignment)*"),
    ]
    for old, new in cuts:
        assert text.count(old) == 1, old
        text = text.replace(old, new)
    builder = scad_parser._Builder()
    return Lark(text, parser="lalr", transformer=builder, maybe_placeholders=True), builder


def general_parse(text: str, file: str = "m.scad"):
    lark, builder = _general()
    builder.begin(file)
    try:
        return lark.parse(text)
    except UnexpectedInput as exc:
        raise scad_parser._syntax_error(exc, text, file) from None


def dump(node):
    """A node as nested tuples of its class and fields; a number vector as any vector."""
    if isinstance(node, tuple):
        return tuple(dump(n) for n in node)
    if isinstance(node, SourcePos):
        return (node.line, node.column)
    if isinstance(node, ast.NumberVector):
        return ("Vector", dump(node.items), dump(node.pos))
    if dataclasses.is_dataclass(node):
        return (type(node).__name__,) + tuple(
            dump(getattr(node, f.name)) for f in dataclasses.fields(node) if f.name != "file"
        )
    return node


def outcome(parse, text: str):
    try:
        return dump(parse(text, "m.scad"))
    except ReebScadError as exc:
        return str(exc)


def assert_same(text: str) -> None:
    fast = outcome(parse_program, text)
    assert fast == outcome(general_parse, text), text


# -- pieces of programs: literal calls and what must not be taken for one --------------------

_blank = st.sampled_from(["", " ", "  ", "\n", "\t", " \n  ", "\r\n"])
_numbers = st.sampled_from(
    ["1", "0", "007", "1.", ".5", "2.25", "1e5", "1E-3", "2e+2", "1e400"]
    + ["1e", "1.5.", "3x", "1e5x", "\u0663"]
)
_keywords = st.sampled_from(["true", "false", "undef", "truex", "if", "for", "let", "use"])
_strings = st.sampled_from(['"a"', '""', '"a\\"b"', '"a\\nb"', '"x\ny"', '"é"'])


@st.composite
def _literal(draw):
    kind = draw(st.sampled_from(["number", "negative", "vector", "string", "keyword", "other"]))
    if kind == "number":
        return draw(_numbers)
    if kind == "negative":
        return "-" + draw(_blank) + draw(_numbers)
    if kind == "vector":
        items = draw(st.lists(st.tuples(st.booleans(), _numbers), min_size=1, max_size=4))
        parts = [("-" if neg else "") + draw(_blank) + number for neg, number in items]
        return "[" + draw(_blank) + ("," + draw(_blank)).join(parts) + draw(_blank) + "]"
    if kind == "string":
        return draw(_strings)
    if kind == "keyword":
        return draw(_keywords)
    return draw(st.sampled_from(["a", "1 + 2", "[1, [2]]", "[0:3]", "/* c */ 1", "- - 1", "+1"]))


@st.composite
def _argument(draw):
    value = draw(_literal())
    name = draw(st.sampled_from([None, None, "center", "$fn", "r", "if", "a1", "$"]))
    if name is None:
        return value
    return name + draw(_blank) + draw(st.sampled_from(["=", "==", "="])) + draw(_blank) + value


@st.composite
def _call(draw):
    name = draw(st.sampled_from(["cube", "translate", "m_2", "iffy", "use", "for", "echo", "_x"]))
    arguments = draw(st.lists(_argument(), max_size=3))
    comma = "," + draw(_blank)
    return name + draw(_blank) + "(" + draw(_blank) + comma.join(arguments) + draw(_blank) + ")"


@st.composite
def _statement(draw, depth=0):
    kind = draw(st.sampled_from(["chain"] * 5 + ["block", "if", "module", "modifier", "other"]))
    if kind == "chain" or depth > 2:
        calls = draw(st.lists(_call(), min_size=1, max_size=3))
        end = draw(st.sampled_from([";", ";", ";", " ;", "{}", ""]))
        return draw(_blank).join(calls) + end
    inner = draw(st.lists(_statement(depth + 1), min_size=1, max_size=3))
    body = draw(_blank).join(inner)
    if kind == "block":
        return "{" + body + "}"
    if kind == "if":
        branch = inner[0]
        tail = " else " + inner[-1] if draw(st.booleans()) else ""
        return "if (c) " + branch + tail
    if kind == "module":
        return "module m() " + inner[0] + draw(_blank) + body
    if kind == "modifier":
        return draw(st.sampled_from(["#", "!", "%", "*"])) + inner[0]
    return draw(st.sampled_from(["x = 1;", "// note\n", ";", "translate(v) {" + body + "}"]))


_programs = st.lists(_statement(), max_size=8).map(lambda parts: "\n".join(parts))


@settings(max_examples=400, deadline=None)
@given(_programs)
def test_literal_call_tokens_build_what_the_general_rules_build(text):
    assert_same(text)


@pytest.mark.parametrize(
    "text",
    [
        "translate([1, -2.5, 3]) cube([1, 1, 1], center = true);",
        "cube(1); cube(2);\ncube(3);",
        "module m() cube(1); cube(2);",  # the body is the first statement only
        "if (c) cube(1); cube(2);",
        "if (c) cube(1); else cube(2); cube(3);",
        "translate([1,0,0]) { cube(1); cube(2); }",
        "#cube(1); cube(2);",
        "cube(size = -\n 2, $fn = 3);\n  sphere( r=.5 ) ;",
        "cube(1e5x);",
        "cube(1,);",
        "cube(1,,2);",
        'text("a\\"b");',
        "cube(1); cube(a);",
        "cube(1); // done\ncube(2);",
        "use(1); include(2); iffy(3);",
        "cube(1)",
        "cube(1e400);",
        "cube([1, 1e400]);",
    ],
)
def test_literal_call_cases(text):
    assert_same(text)


def test_a_long_run_splits_into_tokens_and_keeps_every_position():
    lines = [f"translate([{k}, 0, -{k}]) cube([1, 1, 1]);" for k in range(10_000)]
    program = parse_program("\n".join(lines), "m.scad")
    assert len(program.body) == 10_000
    last = program.body[-1]
    assert (last.pos.line, last.pos.column) == (10_000, 1)
    vector = last.arguments[0].value
    assert vector.values == (9999, 0, -9999)
    third = vector.items[2]
    assert (third.pos.line, third.pos.column, third.operand.pos.column) == (10_000, 21, 22)
    assert (last.children[0].pos.line, last.children[0].pos.column) == (10_000, 29)


def test_literal_statements_are_one_token_and_a_run_of_them_one_more():
    lark, _ = scad_parser._parser()
    text = "cube(1);\nm() translate([1, 2, 3]) cube(2, center=true); cube(3);\nx = 1; cube(4);"
    kinds = [token.type for token in lark.lex(text)]
    assert kinds[0] == "CALL_RUN" and "CALL_CHAIN" in kinds


# -- the interpreter's route for calls whose arguments bind plainly ---------------------------


def _evaluated(text: str):
    from reeb_scad.csg.writer import to_csg
    from reeb_scad.scad import evaluate_tree

    def positions(node):
        return (node.name, dump(node.pos) if node.pos else None, node.call,
                tuple(positions(c) for c in node.children))  # fmt: skip

    try:
        evaluation = evaluate_tree(parse_program(text, "m.scad"))
    except ReebScadError as exc:
        return str(exc)
    warnings = [str(w) for w in evaluation.warnings]
    return to_csg(evaluation.tree), positions(evaluation.tree), warnings, evaluation.echoes


def assert_same_evaluation(text: str) -> None:
    from reeb_scad.scad import builtin_modules

    fast = _evaluated(text)
    builtin_modules.PLAIN_ARGUMENTS = False
    try:
        general = _evaluated(text)
    finally:
        builtin_modules.PLAIN_ARGUMENTS = True
    assert fast == general, text


@settings(max_examples=300, deadline=None)
@given(_programs)
def test_plainly_bound_calls_evaluate_as_the_general_route_does(text):
    assert_same_evaluation(text)


@pytest.mark.parametrize(
    "text",
    [
        "translate([1, 2, 3]) cube([1, 2, 3]);",
        "translate([1, 2, 3]) cube(2, true); cube(size = [1, 2, 3], center = false);",
        "cube(true); cube([1, 2]); cube([1, 2, 3, 4]); cube(1, 2, 3); cube(size = 1, size = 2);",
        "cube(-1); cube([0, 1, 1]); cube(1e400); cube(center = true); cube();",
        "translate([1, 2]) cube(); translate(true) cube(); translate() cube();",
        "translate([1, 2, 3]) { x = 1; cube(x); } translate([1, 2, 3], 4) cube();",
        "translate([0.5, 0, 0]) translate([0, 1, 0]) for (i = [0:1]) cube(i + 1);",
        "module cube(s) { echo(s); } translate([1, 2, 3]) cube([4, 5, 6]);",
        "module translate(v) { echo(v); children(); } translate([1, 2, 3]) cube([1, 1, 1]);",
        "module m() { translate([1, 0, 0]) children(); } m() translate([0, 1, 0]) cube(1);",
        "translate([1, 2, 3]) cube(1) cube(2);",
        "translate([1, 2, 3], $fn = 3) cube(1, $fs = 2); translate(v = [1, 2, 3]) cube(1);",
        "cube(size = 1, 2); cube(center = true, 2); cube(1, size = 2); cube(undef, true);",
        "v = [1, 2, 3]; for (i = [0:2]) translate(v * i) cube(v[i], center = i == 1);",
        "translate([1, 2, 3]) cube(1, undef_name = 2); translate(echo(\"x\") [1, 2, 3]) cube();",
        # the literal statement built directly, and its near misses
        "translate([1, 2]) cube([1, 2, 3]); translate([1, 2, 3, 4]) cube([1, 1, 1]);",
        "translate([1, 2, 3]) cube([1, 2]); translate([1, 2, 3]) cube([0, -1, 2.5]);",
        "translate([1e400, 0, 0]) cube([1, 1, 1]); translate([1, 2, 3]) cube([1, 1, 1e400]);",
        "translate([1, 2, 3]) cube([1, 1, 1]) cube(1); translate([1, 2, 3]) #cube([1, 1, 1]);",
        "module m() translate([1, 2, 3]) cube([1, 1, 1]); module cube(s) echo(s); m();",
        "module m() { module translate(v) echo(v); translate([1, 2, 3]) cube([1, 1, 1]); } m();",
        "translate(v = [1, 2, 3]) cube([1, 1, 1]); translate([1, 2, 3]) cube(size = [1, 1, 1]);",
        "translate([-0.1, .5, 1e-3]) cube([0.2, 1E2, 3]); %translate([1, 2, 3]) cube([1, 1, 1]);",
    ],
)
def test_plainly_bound_call_cases(text):
    assert_same_evaluation(text)


@st.composite
def _two_vector_calls(draw):
    """The statement generated models repeat, read in one match: two calls of one
    vector each, with any blanks, some vectors empty, signed or nested in text."""
    vector = draw(_literal().filter(lambda v: v.startswith("[")))
    other = draw(_literal().filter(lambda v: v.startswith("[")))
    b = [draw(_blank) for _ in range(9)]
    return (
        f"translate{b[0]}({b[1]}{vector}{b[2]}){b[3]}cube{b[4]}({b[5]}{other}{b[6]}){b[7]};{b[8]}"
    )


@settings(max_examples=150, deadline=None)
@given(st.lists(st.one_of(_two_vector_calls(), _statement()), min_size=1, max_size=12))
def test_two_vector_calls_build_what_the_general_rules_build(parts):
    assert_same("\n".join(parts))
