"""Expressions compiled to closures: a syntax node made a function of a scope.

:meth:`Expressions.eval <reeb_scad.scad.expressions.Expressions.eval>` of a
node would dispatch on its type, read its fields and, for an operator,
compare its name, every time it runs; a loop body runs 10^5 times.  Here a
node is turned into a Python closure that holds what does not change (its
operands' closures, the operator's function, its position's warning
callback), so that running it is one call per node; the closure is kept from
the node's second run on (a node that runs once, as most of a generated
model's do, keeps nothing).  Only the kinds that dominate are compiled
(literals, variables, vectors, operators, ``?:``, indexing, calls by name);
every other kind runs through the evaluator's own method, so it means
exactly what it means there.

>>> from reeb_scad.scad.interpreter import Interpreter
>>> from reeb_scad.scad.parser import parse_program
>>> from reeb_scad.scad.scope import Scope
>>> expr = parse_program("x = [i, 2 * i, i / 3];").body[0].value
>>> scope = Scope(None); scope.values["i"] = 6
>>> compiled(Interpreter(), expr)(scope)
(6, 12, 2)
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable

from reeb_scad import values as v
from reeb_scad.errors import BadValueError
from reeb_scad.scad import ast
from reeb_scad.scad.scope import Scope

Closure = Callable[[Scope], object]

_MISSING = object()


def compiled(evaluator, expr) -> Closure:
    """The closure of ``expr``, kept by ``evaluator`` from its second use on.

    Most nodes of a machine-written model run once (10^6 statements at the
    top level): kept, their closures would only cost memory.
    """
    table = evaluator.closures
    run = table.get(expr)
    if run is None:
        run = build_closure(evaluator, expr)
        if seen_before(evaluator, expr):
            table[expr] = run  # the table holds the node: its identity is not reused
    return run


def build_closure(evaluator, expr) -> Closure:
    """A new closure of ``expr``; its operands' closures are held by it, not kept apart."""
    build = _BUILDERS.get(type(expr))
    if build is not None:
        return build(evaluator, expr)
    return _by_method(evaluator, expr)


def _by_method(evaluator, expr) -> Closure:
    """``expr`` run by the evaluator's own method for its kind (not compiled here)."""
    method = evaluator.dispatch[type(expr)]
    return lambda scope: method(expr, scope)


def seen_before(evaluator, node) -> bool:
    """Has ``node`` been asked for before (by :func:`compiled` or another cache)?"""
    seen = evaluator.seen
    if node in seen:
        return True
    seen.add(node)
    return False


def _constant(value) -> Closure:
    return lambda scope: value


def _number(evaluator, expr: ast.Number) -> Closure:
    value = expr.value
    if value is None:

        def run(scope):
            # OpenSCAD's lexer drops such a literal without a word; we stop instead.
            raise BadValueError(
                f"number {expr.text} is out of range (larger than a double)", expr.pos
            )

        return run
    return _constant(value.numerator if value.denominator == 1 else value)


def _variable(evaluator, expr: ast.Variable) -> Closure:
    """:meth:`Scope.lookup <reeb_scad.scad.scope.Scope.lookup>` written out for one
    name, whose kind (lexical, or ``$`` and dynamic) is known here once."""
    name = expr.name
    warn = evaluator.warn

    def missing():
        if name == "PI":
            return math.pi
        warn(f"Ignoring unknown variable '{name}'", expr.pos)
        return None

    if name[:1] != "$":

        def run(scope):
            while scope is not None:
                value = scope.values.get(name, _MISSING)
                if value is not _MISSING:
                    return value
                scope = scope.parent
            return missing()

    else:

        def run(scope):
            while scope is not None:
                value = scope.values.get(name, _MISSING)
                if value is not _MISSING:
                    return value
                scope = scope.dynamic
            return missing()

    return run


def _vector(evaluator, expr: ast.Vector) -> Closure:
    if any(type(item) in COMPREHENSIONS for item in expr.items):
        return _by_method(evaluator, expr)
    items = [build_closure(evaluator, item) for item in expr.items]
    if len(items) == 2:
        a, b = items
        return lambda scope: (a(scope), b(scope))
    if len(items) == 3:
        a, b, c = items
        return lambda scope: (a(scope), b(scope), c(scope))
    return lambda scope: tuple([item(scope) for item in items])


def _warner(evaluator, pos) -> Callable[[str], None]:
    warn = evaluator.warn
    return lambda message: warn(message, pos)


def _binary(evaluator, expr: ast.Binary) -> Closure:
    op = expr.op
    left, right = build_closure(evaluator, expr.left), build_closure(evaluator, expr.right)
    truthy = v.truthy
    if op == "&&":
        return lambda scope: truthy(left(scope)) and truthy(right(scope))
    if op == "||":
        return lambda scope: truthy(left(scope)) or truthy(right(scope))
    at_once = _INTEGER_OPERATORS.get(op)
    if op in ("==", "!="):
        equal, same = v.equal, op == "=="

        def run(scope):
            a = left(scope)
            b = right(scope)
            if type(a) is int and type(b) is int:
                return at_once(a, b)
            return equal(a, b) is same

        return run
    warn = _warner(evaluator, expr.pos)
    if op in ("<", "<=", ">", ">="):
        less = v.less

        def run(scope):
            a = left(scope)
            b = right(scope)
            if type(a) is int and type(b) is int:
                return at_once(a, b)
            return less(op, a, b, warn)

        return run
    arithmetic = _ARITHMETIC[op]
    if at_once is None:  # / % ^
        return lambda scope: arithmetic(left(scope), right(scope), warn)

    def run(scope):
        a = left(scope)
        b = right(scope)
        if type(a) is int and type(b) is int:  # exact, and what v's functions give, at once
            return at_once(a, b)
        return arithmetic(a, b, warn)

    return run


def _negate(evaluator, expr: ast.Negate) -> Closure:
    operand = build_closure(evaluator, expr.operand)
    negate, warn = v.negate, _warner(evaluator, expr.pos)
    return lambda scope: negate(operand(scope), warn)


def _not(evaluator, expr: ast.Not) -> Closure:
    operand, truthy = build_closure(evaluator, expr.operand), v.truthy
    return lambda scope: not truthy(operand(scope))


def _plus(evaluator, expr: ast.Plus) -> Closure:
    return build_closure(evaluator, expr.operand)


def _ternary(evaluator, expr: ast.Ternary) -> Closure:
    condition = build_closure(evaluator, expr.condition)
    then, otherwise = build_closure(evaluator, expr.then), build_closure(evaluator, expr.otherwise)
    truthy = v.truthy
    return lambda scope: then(scope) if truthy(condition(scope)) else otherwise(scope)


def _index(evaluator, expr: ast.Index) -> Closure:
    target, index = build_closure(evaluator, expr.target), build_closure(evaluator, expr.index)
    at = v.index
    return lambda scope: at(target(scope), index(scope))


def _call(evaluator, expr: ast.FunctionCall) -> Closure:
    """A call by name: a function value in a variable, a user function, a built-in."""
    callee = expr.callee
    if type(callee) is not ast.Variable:
        return _by_method(evaluator, expr)
    name = callee.name
    names = [argument.name for argument in expr.arguments]
    values = [build_closure(evaluator, argument.value) for argument in expr.arguments]
    call_function, builtin_function = evaluator.call_function, evaluator.builtin_function
    function_type = v.Function

    def run(scope):
        value = scope.lookup(name, _MISSING)
        if type(value) is function_type:
            return call_function(value, name, expr, scope)
        found = scope.function(name)
        if found is not None:
            return call_function(found, name, expr, scope)
        builtin = builtin_function(name)
        if builtin is not None:
            arguments = [(n, f(scope)) for n, f in zip(names, values)]
            return builtin(evaluator, arguments, expr, scope)
        evaluator.warn(f"Ignoring unknown function '{name}'", expr.pos)
        return None

    return run


_BUILDERS: dict[type, Callable] = {
    ast.Number: _number,
    ast.String: lambda evaluator, expr: _constant(expr.value),
    ast.Bool: lambda evaluator, expr: _constant(expr.value),
    ast.Undef: lambda evaluator, expr: _constant(None),
    ast.NumberVector: lambda evaluator, expr: _constant(expr.values),
    ast.Variable: _variable,
    ast.Vector: _vector,
    ast.Binary: _binary,
    ast.Negate: _negate,
    ast.Not: _not,
    ast.Plus: _plus,
    ast.Ternary: _ternary,
    ast.Index: _index,
    ast.FunctionCall: _call,
}

COMPREHENSIONS = frozenset(
    {ast.ForElement, ast.ForCElement, ast.IfElement, ast.EachElement, ast.LetElement}
)

_ARITHMETIC = {
    "+": v.add,
    "-": v.subtract,
    "*": v.multiply,
    "/": v.divide,
    "%": v.modulo,
    "^": v.power,
}

#: Operators whose value on two ints is Python's (not %, whose sign is C's, nor / or ^).
_INTEGER_OPERATORS = {
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
}
