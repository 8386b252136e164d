"""The grammar and parser: every construct of OpenSCAD 2021.01, positions, syntax errors."""

from fractions import Fraction

import pytest
from hypothesis import given
from hypothesis import strategies as st

from reeb_scad.errors import ReebScadError
from reeb_scad.scad import ast, decode_source, parse_program
from reeb_scad.scad.parser import number_vector_values, parse_number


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


_DIGITS = st.text("0123456789", max_size=12)


@given(whole=_DIGITS, decimals=_DIGITS, point=st.booleans(), exponent=st.integers(-30, 30))
def test_decimal_literals_are_their_exact_rationals(whole, decimals, point, exponent):
    """The fast reading of ``12.375`` and the general one (with an exponent) agree
    with Python's exact Fraction of the text; a whole value is an int within a vector."""
    text = whole + ("." if point else "") + (decimals if point else "")
    if not text.strip(".") or text == ".":
        return
    for literal in (text, f"{text}e{exponent}"):
        assert parse_number(literal) == Fraction(literal)
    vector = f"[{text}, -{text}, {text}]"
    values = number_vector_values(vector, {})
    assert values == (Fraction(text), -Fraction(text), Fraction(text))
    assert all(type(v) is int for v in values) == (Fraction(text).denominator == 1)


@pytest.mark.parametrize("text", ["1e400", "2e308", "1e99999999999"])
def test_numbers_beyond_a_double_are_marked(text):
    assert parse_number(text) is None


def test_cube_forms():
    call = only("cube([1, 2, 3], center = true);")
    assert isinstance(call, ast.ModuleCall) and call.name == "cube"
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
    assert [type(s).__name__ for s in program.body] == ["ModuleCall", "Block"]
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
    "text, kind",
    [
        ("x = 3;", ast.Assignment),
        ("module m() cube();", ast.ModuleDef),
        ("function f(x) = x;", ast.FunctionDef),
        ("if (true) cube();", ast.IfElse),
        ("if (true) cube(); else cube(2);", ast.IfElse),
        ("#cube();", ast.Modifier),
        ("!cube();", ast.Modifier),
        ("include <a.scad>", ast.Include),
        ("use <lib/b.scad>", ast.Use),
        ("for (i = [0:3]) cube();", ast.ModuleCall),
        ("echo(1);", ast.ModuleCall),
    ],
)
def test_every_statement_parses_to_its_node(text, kind):
    assert isinstance(only(text), kind)


@pytest.mark.parametrize(
    "arg, kind",
    [
        ("1 + 2", ast.Binary),
        ("2 * 3", ast.Binary),
        ("a", ast.Variable),
        ("[0:3]", ast.Range),
        ("[0:2:6]", ast.Range),
        ("f(1)", ast.FunctionCall),
        ("true ? 1 : 2", ast.Ternary),
        ("[1,2][0]", ast.Index),
        ("v.x", ast.Member),
        ("!true", ast.Not),
        ("a == 1", ast.Binary),
        ("let (a = 1) a", ast.Let),
        ("assert(true)", ast.Assert),
        ("echo(1) 2", ast.Echo),
        ("function (x) x", ast.FunctionLiteral),
    ],
)
def test_every_expression_parses_to_its_node(arg, kind):
    assert isinstance(only(f"cube({arg});").arguments[0].value, kind)


def value(text):
    """The expression assigned in ``x = text;``."""
    return only(f"x = {text};").value


def test_precedence_follows_openscad():
    power = value("2 ^ 3 ^ 2")  # right to left
    assert power.op == "^" and power.right.op == "^"
    assert isinstance(value("-2 ^ 2"), ast.Negate)  # -(2 ^ 2)
    assert isinstance(value("2 ^ -1").right, ast.Negate)
    assert value("1 + 2 * 3").op == "+" and value("1 + 2 * 3").right.op == "*"
    assert value("a || b && c").op == "||"
    assert value("a == b < c").op == "=="
    assert isinstance(value("a ? b : c ? d : e").otherwise, ast.Ternary)
    assert isinstance(value("!a == b"), ast.Binary)  # (!a) == b
    body = value("function (x) x + 1").body
    assert isinstance(body, ast.Binary) and body.op == "+"


def test_list_comprehensions():
    items = value("[for (i = [0:2]) if (i > 0) i else -i, each [1, 2], 7]").items
    assert [type(i).__name__ for i in items] == ["ForElement", "EachElement", "Number"]
    assert isinstance(items[0].body, ast.IfElement) and items[0].body.otherwise is not None
    (c_style,) = value("[for (i = 0, j = 1; i < 3; i = i + 1) i]").items
    assert isinstance(c_style, ast.ForCElement)
    assert [a.name for a in c_style.init] == ["i", "j"] and len(c_style.update) == 1
    (lc,) = value("[let (a = 1) for (j = [0:a]) j]").items
    assert isinstance(lc, ast.LetElement) and isinstance(lc.body, ast.ForElement)
    (expression,) = value("[let (a = 1) a]").items  # a let expression, not a comprehension
    assert isinstance(expression, ast.Let)
    assert isinstance(value("[1, (for (i = [0:1]) i)]").items[1], ast.ForElement)


def test_empty_elements_and_trailing_commas_where_openscad_allows_them():
    assert len(value("[1, , 2, , ]").items) == 2
    assert value("[,]").items == () and value("[]").items == ()
    assert [p.name for p in only("module m(a, , b = 2, ) cube();").parameters] == ["a", "b"]
    assert len(only("echo(1, , 2);").arguments) == 2
    for bad in ("cube(1,);", "x = [, 1];", "x = [(for (i = [0:1]) i)];"):
        with pytest.raises(ReebScadError, match="syntax error"):
            parse_program(bad)


def test_names_may_start_with_digits_as_openscad_lexes_them():
    assert only("8bit_char = 3;").name == "8bit_char"
    assert value("1e5x").name == "1e5x" and value("1e").name == "1e"
    assert value("1e5").value == 100000 and value("1e+5").value == 100000
    assert value("12x3").name == "12x3" and value("$fn").name == "$fn"
    assert isinstance(value("1.5e2"), ast.Number)
    with pytest.raises(ReebScadError):
        parse_program("x = 12.5abc;")  # a number, then a name


def test_modules_named_by_keywords_and_children():
    call = only("for (i = [0:1], j = [0:1]) translate([i, j]) { x = 1; cube(x); { sphere(); } }")
    assert call.name == "for" and [a.name for a in call.arguments] == ["i", "j"]
    inner = call.children[0]
    assert [type(c).__name__ for c in inner.children] == ["Assignment", "ModuleCall", "Block"]
    assert [only(f"{k}(1) cube();").name for k in ("let", "echo", "assert", "each")] == [
        "let",
        "echo",
        "assert",
        "each",
    ]


def test_else_goes_with_the_nearest_if():
    outer = only("if (a) if (b) cube(); else sphere();")
    assert outer.otherwise is None and outer.then[0].otherwise[0].name == "sphere"
    chain = only("if (a) cube(); else if (b) sphere(); else { x = 1; cylinder(); }")
    assert isinstance(chain.otherwise[0], ast.IfElse)


def test_modifiers_nest():
    root = only("!#%*cube();")
    kinds = []
    while isinstance(root, ast.Modifier):
        kinds.append(root.kind)
        root = root.statement
    assert kinds == ["!", "#", "%", "*"] and root.name == "cube"


def test_include_and_use_keep_their_paths():
    assert only("include <sub dir/a b.scad>").path == "sub dir/a b.scad"
    assert only("use <MCAD/boxes.scad>").path == "MCAD/boxes.scad"
    assert only("include_dir = 2;").name == "include_dir"


def test_string_escapes():
    assert value(r'"a\x41\u00e9\U01F600\n\t\"\\\q"').value == 'aA\u00e9\U0001F600\n\t"\\q'


def test_optional_bodies_of_assert_and_echo():
    assert value("assert(true)").body is None
    assert value("echo(1) echo(2) 3").body.body.value == 3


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
    assert isinstance(only("cube(truex);").arguments[0].value, ast.Variable)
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
    assert isinstance(only("cube(v[0]);").arguments[0].value, ast.Index)


# -- what the hostile-input survey found (each failed before it was fixed) ---------------------


@pytest.mark.parametrize(
    "text, value",
    [
        ("1" + "0" * 5000, None),  # beyond a double: marked, not a ValueError
        ("0." + "0" * 5000 + "1", Fraction(1, 10**5001)),  # exact still
        ("0." + "0" * 20000 + "1", 0),  # below the smallest exponent kept: zero
        ("1e" + "9" * 5000, None),
        ("1e-" + "9" * 5000, 0),
        ("7" * 900 + ".5", None),
        ("0." + "3" * 900, Fraction(float("0." + "3" * 900))),  # read as OpenSCAD, a double
    ],
)
def test_huge_number_literals_are_values_not_tracebacks(text, value):
    assert parse_number(text) == value


def test_a_closed_string_where_a_statement_belongs_is_not_unterminated():
    with pytest.raises(ReebScadError, match="m.scad:1:1: error: syntax error: unexpected string"):
        parse_program('"abc";', "m.scad")
    with pytest.raises(ReebScadError, match="syntax error: unterminated string"):
        parse_program('"abc\n;', "m.scad")


def test_long_number_vectors_keep_every_position():
    items = [f"{'-' if k % 3 == 0 else ''}{k}" for k in range(3001)]
    text = "x = [" + ",\n  ".join(items) + "];"
    (assignment,) = parse_program(text, "m.scad").body
    last = assignment.value.items[-1]
    assert (last.pos.line, last.pos.column) == (3001, 3)  # "  -3000": the minus sign
    assert (last.operand.pos.line, last.operand.pos.column) == (3001, 4)
    assert assignment.value.items[1].pos.line == 2


def test_inputs_are_read_in_bounds(tmp_path, monkeypatch):
    from reeb_scad.scad import parser

    zeros = tmp_path / "zeros.scad"
    zeros.write_bytes(b"cube(1);" + bytes(4 * 2**20))
    with pytest.raises(ReebScadError, match=r"zeros.scad:1:9: error: not a text file \(a NUL"):
        parser.read_source(zeros)
    big = tmp_path / "big.scad"
    big.write_bytes(b" " * (3 * 2**20) + b"cube(1);")
    with pytest.raises(ReebScadError, match="the input is larger than 2 MB; --max-input"):
        parser.read_source(big, limit=2 * 2**20)
    assert parser.read_source(big).endswith("cube(1);")
