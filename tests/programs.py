"""Hypothesis strategies for random OpenSCAD programs, to run through us and OpenSCAD.

The programs exercise scoping (reassignment, nested scopes, names used
before they are assigned), ``$`` variables through modules and
``children()``, recursion, ``let``, ``?:``, list comprehensions (``for``,
``if``/``else``, ``each``, ``let``), user functions with defaults and named
arguments, and built-in functions, and ``echo`` what they compute while they
place cubes.  Numbers are dyadic (0.5, 2.25, ...) and divisors powers of
two, so that OpenSCAD's doubles are exact too: where the two differ, it is
meaning, not rounding.
"""

from __future__ import annotations

from hypothesis import strategies as st

NAMES = ("a", "b", "c", "$d", "$e")
NUMBERS = st.sampled_from(["0", "1", "2", "3", "-1", "0.5", "2.25", "10", "-0.75", "7"])
ATOMS = st.one_of(
    NUMBERS,
    st.sampled_from(["true", "false", "undef", '"s"', '""', "[]", "[1, 2]", "[0:2]", "[1:0.5:3]"]),
    st.sampled_from(NAMES),
)
UNARY = ["-{}", "!{}", "+{}"]
BINARY = [
    "{} + {}",
    "{} - {}",
    "{} * {}",
    "{} / 2",
    "{} / 4",
    "{} % 3",
    "{} == {}",
    "{} != {}",
    "{} < {}",
    "{} >= {}",
    "{} && {}",
    "{} || {}",
    "{} ^ 2",
]
CALLS = [
    "abs({})",
    "sign({})",
    "len({})",
    "str({}, {})",
    "concat({}, {})",
    "min({}, {})",
    "max({})",
    "floor({})",
    "ceil({})",
    "is_num({})",
    "is_list({})",
    "is_undef({})",
    "f({})",
    "f(x = {})",
    "g({}, {})",
    "{}[0]",
    "{}[1]",
    "{}.x",
    "norm([{}, 1])",
]
FORMS = [
    "({} ? {} : {})",
    "(let (a = {}) a + {})",
    "[for (i = [0:2]) {} + i]",
    "[for (i = {}) i]",
    "[for (i = [0:3]) if (i % 2 == 0) {} else i]",
    "[each {}, {}]",
    "[for (i = [0:1], j = [0:1]) let (k = i + j) k * {}]",
    "[{}, {}, if ({}) 9]",
]


def expressions(depth: int = 3):
    """An expression over the program's names, of at most ``depth`` levels."""
    if depth == 0:
        return ATOMS

    def form(templates, arity):
        return st.tuples(
            st.sampled_from(templates),
            st.lists(expressions(depth - 1), min_size=arity, max_size=arity),
        ).map(lambda pair: pair[0].format(*pair[1], *pair[1], *pair[1]))

    return st.one_of(
        ATOMS,
        form(UNARY, 1),
        form(BINARY, 2),
        form(CALLS, 2),
        form(FORMS, 3),
    )


@st.composite
def programs(draw) -> str:
    """A whole program: functions, a module with ``$`` variables and children, cubes."""
    lines = [
        "function f(x = 1) = x * 2;",
        "function g(p, q = 3) = [p, q];",
        "function down(n) = n <= 0 ? 0 : 1 + down(n - 1);",
        "module place(k) { $e = k; translate([k * 2, 0, 0]) children(); }",
        "module show() { echo($d, $e, $children); children(); }",
    ]
    for _ in range(draw(st.integers(1, 5))):
        name = draw(st.sampled_from(NAMES))
        lines.append(f"{name} = {draw(expressions())};")
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.integers(0, 5))
        expr = draw(expressions())
        if kind == 0:
            lines.append(f"echo({expr});")
        elif kind == 1:
            lines.append(f"echo(v = {expr}, n = down(3));")
        elif kind == 2:
            lines.append(f"place(len([{expr}])) show() cube(1);")
        elif kind == 3:
            lines.append(f'if ({expr}) {{ a = 5; echo(a, b); cube(2); }} else echo("no");')
        elif kind == 4:
            lines.append(f"for (i = [0:1]) let (x = {expr}) echo(i, x);")
        else:
            lines.append(f"$d = {expr}; show() {{ b = $d; echo(b); }}")
    return "\n".join(draw(st.permutations(lines)))
