"""The grammar and parser: every construct of the subset, positions, and syntax errors."""

from fractions import Fraction

import pytest

from reeb_scad.errors import ReebScadError
from reeb_scad.scad import ast, decode_source, parse_program
from reeb_scad.scad.parser import parse_number


def only(text):
    (statement,) = parse_program(text, "m.scad").body
    return statement


@pytest.mark.parametrize(
    "text, value",
    [
        ("1", 1),
        ("0", 0),
        ("1.5", Fraction(3, 2)),
        (".5", Fraction(1, 2)),
        ("1.", 1),
        ("2e3", 2000),
        ("2E+3", 2000),
        ("1e-3", Fraction(1, 1000)),
        ("0.1", Fraction(1, 10)),
        ("12.50e1", 125),
        ("007", 7),
        ("1e-20000", 0),
    ],
)
def test_numbers_are_exact(text, value):
    assert parse_number(text) == value


@pytest.mark.parametrize("text", ["1e400", "2e308", "1e99999999999"])
def test_numbers_beyond_a_double_are_marked(text):
    assert parse_number(text) is None


def test_cube_forms():
    call = only("cube([1, 2, 3], center = true);")
    assert isinstance(call, ast.Call) and call.name == "cube"
    size, center = call.arguments
    assert size.name is None and [i.value for i in size.value.items] == [1, 2, 3]
    assert center.name == "center" and center.value.value is True
    assert only("cube();").arguments == ()
    assert only("cube(size=2);").arguments[0].name == "size"


def test_negative_numbers_are_negations():
    value = only("cube(-2);").arguments[0].value
    assert isinstance(value, ast.Negate) and value.operand.value == 2


def test_translate_applies_to_a_statement_or_a_block():
    call = only("translate([1, 2]) cube();")
    assert [c.name for c in call.children] == ["cube"]
    call = only("translate(v=[1,2,3]) { cube(); cube(2); ; }")
    assert [c.name for c in call.children] == ["cube", "cube"]
    assert only("translate([1,2,3]);").children == ()


def test_union_blocks_empty_statements_and_comments():
    program = parse_program(
        "// a comment\n; ; union() { /* block\n comment */ cube(); }\n{ cube(); {} }\n"
    )
    assert [type(s).__name__ for s in program.body] == ["Call", "Block"]
    assert program.body[0].name == "union"


def test_trailing_comma_in_vectors():
    assert len(only("cube([1, 2, 3,]);").arguments[0].value.items) == 3


def test_positions_are_kept():
    program = parse_program("\n  translate([1, 0, 0])\n    cube(2);", "m.scad")
    call = program.body[0]
    assert (call.pos.file, call.pos.line, call.pos.column) == ("m.scad", 2, 3)
    assert (call.children[0].pos.line, call.children[0].pos.column) == (3, 5)
    number = call.arguments[0].value.items[0]
    assert (number.pos.line, number.pos.column) == (2, 14)


@pytest.mark.parametrize(
    "text, what",
    [
        ("x = 3;", "an assignment to 'x'"),
        ("module m() cube();", "a module definition"),
        ("function f(x) = x;", "a function definition"),
        ("if (true) cube();", "an if statement"),
        ("if (true) cube(); else cube(2);", "an if statement"),
        ("#cube();", "the '#' modifier"),
        ("!cube();", "the '!' modifier"),
        ("include <a.scad>", "include/use"),
        ("use <lib/b.scad>", "include/use"),
    ],
)
def test_unsupported_statements_parse_to_unsupported(text, what):
    node = only(text)
    assert isinstance(node, ast.Unsupported) and node.what == what


@pytest.mark.parametrize(
    "arg, what",
    [
        ("1 + 2", "the '+' operator"),
        ("2 * 3", "the '*' operator"),
        ("a", "a variable ('a')"),
        ("[0:3]", "a range"),
        ("f(1)", "a function call"),
        ("true ? 1 : 2", "the '?:' operator"),
        ("[1,2][0]", "indexing"),
        ("!true", "the '!' operator"),
        ("a == 1", "the '==' operator"),
    ],
)
def test_unsupported_expressions_parse_to_unsupported(arg, what):
    value = only(f"cube({arg});").arguments[0].value
    assert isinstance(value, ast.Unsupported) and value.what == what


@pytest.mark.parametrize(
    "text, line, column, message",
    [
        ("cube(1,);", 1, 8, "syntax error: unexpected ')'"),
        ("cube(1)\n", 2, 1, "syntax error: unexpected end of input"),
        ("cube(1) }", 1, 9, "syntax error: unexpected '}'"),
        ("cube(1.5e0.5);", 1, 12, "syntax error: unexpected '5'"),
        ("/* a /* b */ c */ cube();", 1, 16, "syntax error: unexpected '*'"),
        ("cube(); /* never closed", 1, 9, "syntax error: unterminated /* comment"),
        ('cube("abc);', 1, 6, "syntax error: unterminated string"),
        ("cube(1) @", 1, 9, "syntax error: unexpected '@'"),
        ("cube(\x01);", 1, 6, "syntax error: unexpected character U+0001"),
    ],
)
def test_syntax_errors_have_positions(text, line, column, message):
    with pytest.raises(ReebScadError) as caught:
        parse_program(text, "m.scad")
    assert str(caught.value).startswith(f"m.scad:{line}:{column}: error: {message}")


def test_invalid_utf8_is_an_error_at_its_byte():
    with pytest.raises(ReebScadError) as caught:
        decode_source(b"cube();\n  \xff\xfe", "m.scad")
    assert str(caught.value) == "m.scad:2:3: error: invalid UTF-8 byte 0xff"


def test_byte_order_mark_is_ignored():
    assert decode_source(b"\xef\xbb\xbfcube();") == "cube();"


def test_deep_nesting_parses():
    depth = 5000
    program = parse_program("{" * depth + "cube();" + "}" * depth)
    node = program.body[0]
    for _ in range(depth - 1):
        node = node.body[0]
    assert node.body[0].name == "cube"
    chain = parse_program("translate([1,0,0]) " * depth + "cube();")
    assert chain.body[0].name == "translate"


def test_keywords_are_not_names():
    assert isinstance(only("cube(truex);").arguments[0].value, ast.Unsupported)
    assert only("cube(true);").arguments[0].value.value is True
    assert isinstance(only("cube(undef);").arguments[0].value, ast.Undef)


def _shape(expr):
    """An expression as nested tuples: type, value, and where it starts."""
    where = (expr.pos.line, expr.pos.column)
    if isinstance(expr, ast.Vector):
        return ("vector", *where, tuple(_shape(i) for i in expr.items))
    if isinstance(expr, ast.Negate):
        return ("negate", *where, _shape(expr.operand))
    return (type(expr).__name__, expr.value, expr.text, *where)


@pytest.mark.parametrize(
    "text",
    ["cube([1, -2.5, 3e2]);", "cube([ - 1 ,2]);", "cube([1,\n  -2,\n 3]);", "cube([.5, 1.]);"],
)
def test_number_vectors_parse_as_the_general_rule_does(text):
    """A vector of number literals is one token; a comment inside takes the general rule.

    The comment goes just before the bracket, so every number keeps its column.
    """
    fast = only(text).arguments[0].value
    general = only(text.replace("]", "/**/]")).arguments[0].value
    assert _shape(fast) == _shape(general)


def test_number_vector_positions_point_at_each_number():
    vector = only("cube([1,\n   1e400, -7]);").arguments[0].value
    big, negative = vector.items[1], vector.items[2]
    assert (big.pos.line, big.pos.column, big.value) == (2, 4, None)
    assert (negative.pos.line, negative.pos.column) == (2, 11)
    assert (negative.operand.pos.line, negative.operand.pos.column) == (2, 12)


def test_number_vector_token_leaves_other_brackets_alone():
    # An expression inside, and indexing right after a name, use the general rules.
    assert isinstance(only("cube([1 + 2, 3]);").arguments[0].value, ast.Vector)
    assert isinstance(only("cube(v[0]);").arguments[0].value, ast.Unsupported)
