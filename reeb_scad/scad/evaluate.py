"""Evaluate the syntax tree to boxes, with OpenSCAD 2021.01's semantics.

Arithmetic is exact: literals are Fractions, translations are summed exactly,
and each corner is rounded to float64 once, at the end.  So
``translate([0.1, 0, 0]) cube(0.2)`` ends exactly where a cube at ``0.3``
starts.  Where OpenSCAD falls back on bad arguments (``size`` not a number or a
vec3, ``translate`` not a vec2 or vec3 of numbers), we fall back the same way
and say so in a warning.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from reeb_scad.errors import BadValueError, Diagnostic, SourcePos, UnsupportedError
from reeb_scad.model import Model
from reeb_scad.scad import ast

SUPPORTED = "supported: cube, translate, union"

Value = Fraction | bool | str | None | tuple  # None is OpenSCAD's undef

_ZERO3 = (Fraction(0), Fraction(0), Fraction(0))


def evaluate(program: ast.Program) -> Model:
    """Flatten a program to a :class:`~reeb_scad.model.Model` of boxes."""
    return _Evaluator(program.file).run(program.body)


class _Evaluator:
    def __init__(self, file: str | None) -> None:
        self.file = file
        self.warnings: list[Diagnostic] = []
        self.corners: list[tuple[Fraction, ...]] = []
        self.sources: list[SourcePos] = []

    def warn(self, message: str, pos: SourcePos) -> None:
        self.warnings.append(Diagnostic(message, pos))

    def run(self, body: tuple[ast.Statement, ...]) -> Model:
        # An explicit stack, not recursion: models may nest thousands deep.
        stack: list[tuple[ast.Statement, tuple[Fraction, ...]]] = [
            (statement, _ZERO3) for statement in reversed(body)
        ]
        while stack:
            statement, offset = stack.pop()
            if isinstance(statement, ast.Block):
                stack.extend((child, offset) for child in reversed(statement.body))
            elif not isinstance(statement, ast.ModuleCall):
                raise UnsupportedError(
                    f"{_statement_name(statement)} is not supported ({SUPPORTED})", statement.pos
                )
            elif statement.name == "cube":
                self.cube(statement, offset)
            elif statement.name == "translate":
                shift = self.translation(statement)
                moved = tuple(o + s for o, s in zip(offset, shift))
                stack.extend((child, moved) for child in reversed(statement.children))
            elif statement.name == "union":
                self.bind(statement, ())
                stack.extend((child, offset) for child in reversed(statement.children))
            else:
                raise UnsupportedError(
                    f"{statement.name}() is not supported ({SUPPORTED})", statement.pos
                )
        return self.model()

    # -- arguments -----------------------------------------------------------------

    def bind(self, call: ast.ModuleCall, parameters: tuple[str, ...]) -> dict[str, Value]:
        """Match arguments to parameters as OpenSCAD 2021.01 does.

        Positional arguments fill parameters in order and silently replace an
        earlier value; a named argument for a parameter already set warns and
        wins; unknown names and surplus positional arguments warn.
        """
        bound: dict[str, Value] = {}
        positional = 0
        for argument in call.arguments:
            value = self.value(argument.value)
            if argument.name is None:
                if positional < len(parameters):
                    bound[parameters[positional]] = value
                elif parameters and positional == len(parameters):
                    self.warn(f"{call.name}(): too many unnamed arguments supplied", argument.pos)
                positional += 1
            elif argument.name in parameters:
                if argument.name in bound:
                    self.warn(
                        f"{call.name}(): argument {argument.name} supplied more than once",
                        argument.pos,
                    )
                bound[argument.name] = value
            elif parameters:
                self.warn(
                    f"{call.name}(): variable {argument.name} not specified as parameter; ignored",
                    argument.pos,
                )
        return bound

    def value(self, expr: ast.Expr) -> Value:
        try:
            return self._value(expr)
        except RecursionError:
            raise UnsupportedError("expression nested too deeply", expr.pos) from None

    def _value(self, expr: ast.Expr) -> Value:
        if isinstance(expr, ast.Number):
            if expr.value is None:
                raise BadValueError(
                    f"number {expr.text} is out of range (larger than a double)", expr.pos
                )
            return expr.value
        if isinstance(expr, ast.Vector):
            return tuple(self._value(item) for item in expr.items)
        if isinstance(expr, (ast.Bool, ast.String)):
            return expr.value
        if isinstance(expr, ast.Undef):
            return None
        if isinstance(expr, ast.Negate):
            return _negate(self._value(expr.operand))
        if isinstance(expr, ast.Plus):
            return self._value(expr.operand)
        raise UnsupportedError(
            f"{_expression_name(expr)} is not supported ({SUPPORTED}, with literal arguments)",
            expr.pos,
        )

    # -- modules ----------------------------------------------------------------------

    def translation(self, call: ast.ModuleCall) -> tuple[Fraction, ...]:
        v = self.bind(call, ("v",)).get("v")
        if isinstance(v, tuple) and len(v) == 2:
            if all(_is_number(c) for c in v):
                return (v[0], v[1], Fraction(0))
            # OpenSCAD 2021.01 accepts such a vec2 and translates by zero.
            self.warn(
                f"translate({echo(v)}): not a vec2 of numbers; "
                "no translation (OpenSCAD 2021.01 ignores it without a warning)",
                call.pos,
            )
            return _ZERO3
        if isinstance(v, tuple) and len(v) == 3 and all(_is_number(c) for c in v):
            return v
        self.warn(
            f"translate({echo(v)}): unable to convert the parameter to a vec3 or vec2 "
            "of numbers; no translation (as OpenSCAD)",
            call.pos,
        )
        return _ZERO3

    def cube(self, call: ast.ModuleCall, offset: tuple[Fraction, ...]) -> None:
        bound = self.bind(call, ("size", "center"))
        if call.children:
            self.warn("module cube() does not support child modules; they are ignored", call.pos)
        size = [Fraction(1)] * 3
        raw = bound.get("size")
        if raw is not None:
            if _is_number(raw):
                size = [raw] * 3
            else:
                # OpenSCAD reads a vec3 element by element and keeps what it
                # read before the first non-number: [2, "a", 3] gives [2, 1, 1].
                complete = isinstance(raw, tuple) and len(raw) == 3
                if complete:
                    for axis, item in enumerate(raw):
                        if not _is_number(item):
                            complete = False
                            break
                        size[axis] = item
                if not complete:
                    self.warn(
                        f"cube(size={echo(raw)}): unable to convert size to a number or a vec3 "
                        f"of numbers; using size {echo(tuple(size))} (as OpenSCAD)",
                        call.pos,
                    )
        if any(s <= 0 for s in size):
            self.warn(
                f"cube(size={echo(tuple(size))}) has no volume and adds no geometry", call.pos
            )
            return
        centered = bound.get("center") is True
        lower = tuple(o - s / 2 if centered else o for o, s in zip(offset, size))
        upper = tuple(lo + s for lo, s in zip(lower, size))
        self.corners.append(lower + upper)
        self.sources.append(call.pos)

    # -- result -----------------------------------------------------------------------

    def model(self) -> Model:
        if not self.corners:
            raise BadValueError("the model has no geometry", file=self.file)
        boxes = np.empty((len(self.corners), 2, 3), dtype=np.float64)
        flat = boxes.reshape(-1, 6)
        for row, corners in enumerate(self.corners):
            try:
                flat[row] = [float(c) for c in corners]  # the one rounding
            except OverflowError:
                raise BadValueError(
                    "cube coordinates overflow a double", self.sources[row]
                ) from None
        if not np.isfinite(boxes).all():
            row = int(np.nonzero(~np.isfinite(flat).all(axis=1))[0][0])
            raise BadValueError("cube coordinates overflow a double", self.sources[row])
        sources = self.sources
        thin = (boxes[:, 1] <= boxes[:, 0]).any(axis=1)
        if thin.any():
            for row in np.nonzero(thin)[0]:
                self.warn(
                    "cube is thinner than float64 resolution here and adds no geometry",
                    sources[row],
                )
            boxes = boxes[~thin]
            sources = [s for s, t in zip(sources, thin) if not t]
            if not len(boxes):
                raise BadValueError("the model has no geometry", file=self.file)
        return Model(boxes, tuple(sources), tuple(self.warnings), self.file)


def _statement_name(statement: ast.Statement) -> str:
    """A statement the subset does not evaluate, as a noun phrase for messages."""
    if isinstance(statement, ast.Assignment):
        return f"an assignment to '{statement.name}'"
    if isinstance(statement, ast.Modifier):
        return f"the '{statement.kind}' modifier"
    return _STATEMENTS[type(statement)]


_STATEMENTS = {
    ast.ModuleDef: "a module definition",
    ast.FunctionDef: "a function definition",
    ast.IfElse: "an if statement",
    ast.Include: "include/use",
    ast.Use: "include/use",
}


def _expression_name(expr) -> str:
    """An expression the subset does not evaluate, as a noun phrase for messages."""
    if isinstance(expr, ast.Variable):
        return f"a variable ('{expr.name}')"
    if isinstance(expr, ast.Binary):
        return f"the '{expr.op}' operator"
    return _EXPRESSIONS[type(expr)]


_EXPRESSIONS = {
    ast.Ternary: "the '?:' operator",
    ast.Not: "the '!' operator",
    ast.FunctionCall: "a function call",
    ast.Index: "indexing",
    ast.Member: "member access",
    ast.Range: "a range",
    ast.Let: "a let expression",
    ast.Assert: "an assert expression",
    ast.Echo: "an echo expression",
    ast.FunctionLiteral: "a function literal",
    ast.ForElement: "a list comprehension",
    ast.ForCElement: "a list comprehension",
    ast.IfElement: "a list comprehension",
    ast.EachElement: "a list comprehension",
    ast.LetElement: "a list comprehension",
}


def _is_number(value: Value) -> bool:
    return isinstance(value, Fraction)


def _negate(value: Value) -> Value:
    if isinstance(value, Fraction):
        return -value
    if isinstance(value, tuple):
        return tuple(_negate(item) for item in value)
    return None


def echo(value: Value) -> str:
    """A value written the way OpenSCAD's echo writes it."""
    if value is None:
        return "undef"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Fraction):
        number = float(value)
        return str(int(number)) if number.is_integer() and abs(number) < 1e16 else repr(number)
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return "[" + ", ".join(echo(item) for item in value) + "]"
