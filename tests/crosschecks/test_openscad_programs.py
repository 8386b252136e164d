# ruff: noqa: E501  (a table of programs, one per line)
"""Programs evaluated by us and by OpenSCAD 2021.01: the same tree, echoes and warnings.

Each program is run through ``openscad -o out.csg`` and through our
interpreter; :mod:`differential` flattens both trees and compares them (see
there for how).  The programs cover each construct of the language: scoping,
``$`` variables through modules, recursion, list comprehensions, every
built-in function and module.
"""

import tempfile
from pathlib import Path

import pytest
from crosschecks.test_openscad_syntax import SNIPPETS, we_parse
from differential import compare
from hypothesis import given, settings
from programs import programs

PROGRAMS = [
    # assignments and scopes
    "x = 1; echo(x); x = 2; y = x + 1; echo(y);",
    "a = b; b = 1; echo(a, b);",
    "x = 1; module m() { echo(x); x = 2; echo(x); } m(); echo(x);",
    "x = 1; { x = 5; } echo(x);",
    "x = 1; if (true) { x = 2; echo(x); } echo(x);",
    "x = 1; translate([0, 0, 0]) { x = 3; echo(x); } echo(x);",
    "function f() = y; y = 3; echo(f());",
    "module m(a = 1, b = a) echo(a, b); m(); m(2); m(b = 3); m(1, 2, 3);",
    "module m(a) echo(a); m(2, a = 3); m(c = 1);",
    # $ variables are dynamic
    "$fn = 3; module m() cylinder(1); m(); m($fn = 8); translate([1, 0, 0]) { $fn = 5; m(); }",
    "module inner() echo($x); module outer() { $x = 2; inner(); } $x = 1; outer(); inner();",
    "module m() { $x = 2; children(); } m() echo($x); $x = 7; m() echo($x);",
    "module m() { echo($children); children(0); children([1, 2]); } m() { cube(1); sphere(1); cylinder(1); }",
    "module m() children([0:1]); m() { cube(1); cube(2); cube(3); } module n() children(5); n() cube();",
    "module m() { children(); } m() { x = 2; cube(x); }",
    "module p() echo(parent_module(0), parent_module(1), $parent_modules); module q() p(); q();",
    "$vpr = [1, 2, 3]; echo($vpr, $vpt, $vpd, $t, $fa, $fs, $fn);",
    "echo($vpr, $vpt, $vpd, $vpf, $preview); if ($preview) cube(); else sphere();",
    "assign(a = 1, b = a) echo(a, b); rotate_extrude(360) circle(1);",
    # functions and recursion
    "function fact(n) = n <= 1 ? 1 : n * fact(n - 1); echo(fact(10), fact(20));",
    "function count(n, acc = 0) = n == 0 ? acc : count(n - 1, acc + 1); echo(count(50000));",
    "function f(x) = x + 1; g = function (x) x * 2; echo(f(1), g(2), (function (y) y - 1)(5));",
    'echo([1, 2.5, true, "a", [1, 2], undef] * 2, 3 * [1, true], [1, 2] * 0.5, [1, -2] * -3);',
    "echo([1e300, 2] * 10, [1, 2] * 1e308, [0.1, 0.2] * 10, [2, 4] * (1 / 3));",
    "f = function (x) x + 1; function f(x) = x * 10; echo(f(1));",
    "adder = function (a) function (b) a + b; echo(adder(2)(3));",
    "function apply(f, x) = f(x); echo(apply(function (v) v * v, 7));",
    "function f(n) = n == 0 ? 0 : 1 + f(n - 1); echo(f(5000)); module m(n) { if (n > 0) m(n - 1); else echo(\"deep\"); } m(2000);",
    "function f(n) = n == 0 ? 0 : 1 + f(n - 1); echo(f(50000));",
    "module m(n) { if (n > 0) m(n - 1); } m(20000);",
    "module tree(n) { cube(1); if (n > 0) translate([0, 0, 1]) tree(n - 1); } tree(5);",
    "module sq(n) { if (n > 0) for (i = [0:1]) translate([i * 3 ^ (n - 1), 0, 0]) sq(n - 1); "
    "else cube(1); } sq(3);",
    # operators and values
    "echo(1 + 2 * 3, 7 / 2, 7 % 3, -7 % 3, 2 ^ 10, -2 ^ 2, 2 ^ 0.5, 5 % 0, 1 / 0, -1 / 0, 0 / 0);",
    "echo(0.1 + 0.2, 1 / 3, 2 / 3, 100000, 1000000, 123456789, 0.00001, 0.000001, 1e20, 1.5e-7);",
    "echo([1, 2] + [3, 4], [1, 2, 3] - [1], [1, 2] * 3, 2 * [1, 2], [1, 2] * [3, 4], [6, 8] / 2);",
    "echo([[1, 2], [3, 4]] * [5, 6], [5, 6] * [[1, 2], [3, 4]], [[1, 2], [3, 4]] * [[5, 6], [7, 8]]);",
    'echo(true + 1, "a" + 1, [1] + 1, undef + 1, -"a", -[1, "a"], !0, ![], ![0], !"");',
    'echo(1 < 2, "a" < "b", [1, 2] < [1, 3], 1 < "a", undef == undef, [1, [2]] == [1, [2]]);',
    'echo(1 == 1.0, "1" == 1, true == 1, [] == [], 1 != 2, true && 1, 0 || "");',
    "echo([each [0:0.5:1/0]], [each [0:2], each \"ab\"]);",
    "for (i = [0:0.5:1/0]) echo(i); for (i = [0:0/0:1]) echo(i); echo(len([for (i = [0:1/0:1]) i]), [for (i = [1/0:1:2]) i]);",
    "echo([0:3], [0:0.5:2], [3:1], [0:-1:-3], [for (i = [0:0.1:0.5]) i]);",
    'v = [10, 20, 30]; echo(v[0], v[2], v[3], v[-1], v[1.7], v.x, v.y, v.z, "abc"[1], v["a"]);',
    'echo(true ? 1 : 2, 0 ? 1 : 2, [] ? 1 : 2, "" ? 1 : 2, "0" ? 1 : 2);',
    "echo(let (a = 1, b = a + 1, a = 5) [a, b]);",
    'x = assert(1 < 2, "fine") 3; echo(x); y = echo("side") 4; echo(y);',
    'echo(str(1, "a", [1, 2], undef, true, 1 / 3), str(), str([0:2]));',
    'echo("a\\tb\\nc", "q\\"q", "\\u00e9", "\\x41");',
    # list comprehensions
    "echo([for (i = [0:4]) if (i % 2 == 0) i * i]);",
    'echo([for (i = [0:2], j = [0:1]) [i, j]], [for (c = "abc") c]);',
    "echo([for (a = 0, b = 1; a < 6; a = a + 1, b = b * 2) b]);",
    "echo([for (i = 0, v = 1, w = 0; i < 4; i = i + 1, v = v + i, w = v * 10) [i, v, w]]);",
    "echo([each undef, 0], [each true], [each [[1], 2]]);",
    'echo([each [1, 2], each "ab", each [0:2], each 5], [for (i = [0:3]) each [i, -i]]);',
    "echo([for (i = [0:5]) let (j = i * i) if (j > 4) j else -j]);",
    "echo([for (i = [0:2]) for (j = [0:i]) [i, j]]);",
    "echo([if (false) 1], [if (true) each [1, 2]], [1, if (true) 2 else 3, 4]);",
    # statements
    "for (i = [0:2], j = [0:1]) translate([i * 2, j * 2, 0]) cube(1);",
    "for (i = [[1, 0, 0], [0, 1, 0]]) translate(i * 3) cube(1); for (i = 3) cube(i); for (i = undef) cube();",
    "intersection_for (i = [0:2]) translate([i / 4, 0, 0]) cube(1);",
    "if (1 > 2) cube(1); else if (2 > 1) cube(2); else cube(3);",
    "if (false) cube(); if (true) {} if (false) {} else {}",
    'let (a = 2, b = a * 2) cube([a, b, 1]); echo("x") cube(1); assert(true) cube(2);',
    "*cube(1); %cube(2); #cube(3); translate([5, 0, 0]) %sphere(1);",
    "cube(1); !translate([2, 0, 0]) cube(2); cube(3);",
    "module m() { } m(); module n() echo(1); n(); union() { } group() cube();",
    "foo(); bar = baz(); cube(1);",
    # built-in functions
    "echo(abs(-2), abs(2.5), sign(-3), sign(0), sign(0.5), min(3, 1, 2), max([4, 9, 2]), min([]));",
    # a vector's max and min: the first item, then each later one that compares past it
    'echo(max([true, 0]), max([0, true]), max(["a", 1, 5]), max([1, "a", 5]), max(["a", "b"]));',
    "echo(max([[1], [2]]), max([[1, 2], [1, 3], 0]), max([undef, 3]), max([1, undef, 3]));",
    'echo(min([true, 0]), min([0, true, -1]), min(["b", "a"]), min([[2], [1]]), max([1, [2]]));',
    "echo(max([1/0, 2]), max([0/0, 2]), max([2, 0/0]), max([[1], [1, 0]]), max([false, 0, true]));",
    "echo(max(concat(true, 0)), true > false, false >= true, true < true, 0 > true, [1] > [0]);",
    "echo(sin(30), cos(60), sin(90), cos(90), sin(180), tan(45), sin(45), cos(30), tan(30));",
    "echo(asin(1), acos(0), atan(1), atan2(1, 1), atan2(-1, -1), asin(2));",
    "echo(floor(2.7), floor(-2.7), ceil(2.1), ceil(-2.1), round(2.5), round(-2.5), round(0.49));",
    "echo(pow(2, 8), pow(2, -1), sqrt(16), sqrt(2), sqrt(-1), exp(1), ln(exp(2)), log(1000), log(2, 8));",
    'echo(len([1, 2, 3]), len("abcd"), len([]), len(5), len(undef));',
    'echo(concat([1, 2], [3], 4, [[5]]), concat(), concat("a", ["b"]));',
    "echo(lookup(1.5, [[1, 10], [2, 20]]), lookup(0, [[1, 10], [2, 20]]), lookup(5, [[1, 10], [2, 20]]));",
    'echo(chr(65), chr(72, 105), chr([65, 66]), chr([65:67]), ord("A"), ord("é"), ord("ab"));',
    'echo(search("a", "abcabc"), search("a", "abcabc", 0), search(3, [1, 3, 5, 3]), '
    "search(3, [1, 3, 5, 3], 0));",
    'echo(search(["b", "c"], [["a", 1], ["b", 2], ["c", 3]]), '
    'search("bc", [["a", 1], ["b", 2], ["c", 3]]), search("z", "abc"));',
    'L = [[1,0,0],[0,1,0],[0,0,1]]; echo(search([[0,0,1]], L, num_returns_per_match=1)); echo(search([[0,0,1]], L, num_returns_per_match=1, index_col_num=undef)); echo(search([[0,0,1]], L, 0)); echo(search([[0,0,1]], L)); echo(search([1], L), search([1], L, 0, 1), search(1, L), search([[0,1,0]], L, 1, undef)); echo(search(["b"], ["a","b","c","b"], 0), search("b", ["a","b","c"]), search(["x"], ["a"]), search("ab", "abcab", 0)); echo(search([3, 9], [1,3,5]), search([[3]], [[1],[3]]), search(5, 7)); echo(search("a", [["a",1],["b",2]]), search(["a", "b"], [["a",1],["b",2]], 1, 0), search("abc", [["a",1],["b",2]])); ',
    "echo(abs(true)); echo(sign(\"a\")); echo(sin(\"a\")); echo(floor(undef)); echo(ceil([1])); echo(round(true)); echo(sqrt(\"x\")); echo(min(\"a\", 1)); echo(max([])); echo(max()); echo(min([1, \"a\"])); echo(norm(\"a\")); echo(norm([1, \"a\"])); echo(str()); echo(pow(\"a\", 2)); echo(exp(true)); echo(ln(\"a\"), log(\"a\")); echo(atan2(\"a\", 1)); echo(concat(1, \"a\")); echo(lookup(\"a\", [[1, 2]])); echo(chr(\"a\")); echo(rands(\"a\", 1, 1)); echo(abs(-0.5), abs()); echo(sign(), sin(), cross()); ",
    "echo([0:2][0], [0:2][1], [0:2][2], [1:0.5:3][1], [1:0.5:3][2], [0:2][3], len([0:3]), [0:2].x);",
    "echo(norm([3, 4]), norm([1, 1]), cross([1, 0, 0], [0, 1, 0]), cross([1, 2], [3, 4]));",
    "echo(version(), version_num(), is_undef(undef), is_undef(1), is_num(1), is_num(0 / 0));",
    'echo(is_list([]), is_list("a"), is_string("a"), is_bool(true), is_bool(1), '
    "is_function(function (x) x), is_function(1));",
    "echo(rands(0, 10, 3, 42), rands(5, 6, 2, 1), len(rands(0, 1, 4)));",
    "echo(rands(5, 1, 2, 4), rands(0, 1, 2, -3), rands(0, 1, 2, 1e10), rands(0, 1, 1, 2147483648), rands(0, 1, 0.5, 4), rands(0, 1, 2.9, 4));",
    # built-in modules and their resolved parameters
    'cube(); cube(2); cube([1, 2, 3], center = true); cube(size = [1, 2, "a"]); cube("a");',
    "sphere(); sphere(2); sphere(d = 3); sphere(r = 1, $fn = 6); sphere(1, $fa = 5, $fs = 0.5);",
    "cylinder(); cylinder(2, 1); cylinder(h = 2, r = 3); cylinder(h = 1, d = 4, center = true);",
    "cylinder(h = 2, r1 = 1, r2 = 0); cylinder(h = 2, d1 = 2, d2 = 4); cylinder(5, 1, 2, true);",
    "square(); square(2); square([1, 2], center = true); circle(); circle(3); circle(d = 4);",
    "polygon([[0, 0], [1, 0], [0, 1]]); polygon(points = [[0, 0], [2, 0], [0, 2], [1, 1]], "
    "paths = [[0, 1, 2]]);",
    "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], "
    "faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);",
    "translate([1, 2, 3]) cube(); translate([1, 2]) cube(); translate(5) cube();",
    "rotate([90, 0, 0]) cube(); rotate(90) cube(); rotate(a = 180) cube(); rotate(90, [1, 0, 0]) cube();",
    "rotate(1/0) cube(); rotate(a=0/0) cube(); rotate(1/0, [1, 0, 0]) cube(); echo(sin(1/0), cos(-1/0));",
    "rotate([30, 45, 60]) cube(); rotate(45, [1, 1, 0]) cube(); rotate(270, [0, 1, 0]) cube();",
    "scale(2) cube(); scale([1, 2, 3]) cube(); scale([2, 3]) cube(); scale(-1) cube();",
    "mirror([1, 0, 0]) cube(); mirror([0, 1]) cube(); mirror([1, 1, 0]) cube(); mirror([1, 2, 2]) cube();",
    "multmatrix([[1, 0, 0, 2], [0, 1, 0, 3], [0, 0, 1, 4], [0, 0, 0, 1]]) cube(); "
    "multmatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]) cube();",
    "resize([2, 3, 4]) cube(); resize([2, 0, 0], auto = true) sphere(1);",
    'resize([undef, 0, 0], auto = true) cube([1, 2, 3]); resize([true, "a", 2]) cube();',
    'color("red") cube(); color([0, 1, 0]) cube(); color("blue", 0.5) cube(); '
    'color([1, 0, 0, 0.3]) cube(); color("#ff8000") cube();',
    "union() { cube(); sphere(); } difference() { cube(2); cube(1); } intersection() { cube(); }",
    "hull() { cube(); translate([2, 0, 0]) cube(); } minkowski() { cube(); sphere(0.1); }",
    "render() cube(); render(convexity = 3) cube();",
    "linear_extrude(2) square(); linear_extrude(height = 3, center = true, twist = 90, slices = 4) "
    "circle(1); linear_extrude(height = 1, scale = 2) square();",
    "rotate_extrude() translate([2, 0]) circle(1); rotate_extrude(angle = 90, $fn = 12) square();",
    "offset(r = 1) square(); offset(delta = 1) square(); offset(delta = 1, chamfer = true) square();",
    "projection() cube(); projection(cut = true) sphere();",
    'text("hi"); text("hi", size = 5, halign = "center", valign = "top");',
    # numbers through transforms stay exact
    "for (i = [0:9]) translate([i * 0.1, 0, 0]) cube(0.1);",
    "translate([0.1, 0, 0]) translate([0.2, 0, 0]) cube(0.3);",
]


@pytest.mark.parametrize("source", PROGRAMS)
def test_programs_evaluate_as_openscad(source, tmp_path):
    model = tmp_path / "model.scad"
    model.write_text(source)
    assert compare(model, tmp_path) == []


@pytest.mark.parametrize("source", [s for s in SNIPPETS if we_parse(s)])
def test_syntax_snippets_echo_as_openscad(source, tmp_path):
    model = tmp_path / "model.scad"
    model.write_text(source)
    assert compare(model, tmp_path) == []


def test_defines_override_as_openscad(tmp_path):
    model = tmp_path / "model.scad"
    model.write_text("size = 1; echo(size, extra); cube(size);")
    assert compare(model, tmp_path, defines=("size=3", 'extra="x"')) == []


@settings(max_examples=30, deadline=None)
@given(source=programs())
def test_random_programs_evaluate_as_openscad(source):
    with tempfile.TemporaryDirectory() as folder:
        model = Path(folder) / "model.scad"
        model.write_text(source)
        assert compare(model, Path(folder)) == []


def test_used_files_and_their_dollar_variables_as_openscad(tmp_path):
    # OpenSCAD 2021.01 puts a used file's own $ assignments in front of the
    # caller's whenever the file's functions and modules run; and use is not
    # transitive.
    (tmp_path / "lib.scad").write_text(
        '$v = "lib";\nuse <deeper.scad>\nfunction get() = $v;\n'
        "module show() echo(in_module = $v, via = get(), deep = deep());\n"
    )
    (tmp_path / "deeper.scad").write_text('function deep() = "deep";\nmodule hidden() cube();\n')
    model = tmp_path / "model.scad"
    model.write_text(
        'use <lib.scad>\n$v = "main";\nmodule outer() { $v = "outer"; echo(get()); show(); }\n'
        "outer();\necho(get());\nhidden();\necho(deep());\n"
    )
    assert compare(model, tmp_path) == []
