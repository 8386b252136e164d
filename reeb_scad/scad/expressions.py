"""Evaluating expressions: operators, calls, ``let``, list comprehensions.

:class:`Expressions` is the half of the interpreter that turns an expression
into a value (see :mod:`reeb_scad.scad.values`); the statement half,
:class:`~reeb_scad.scad.interpreter.Interpreter`, builds on it.  Calls to user
functions bind arguments as OpenSCAD 2021.01 does (defaults are evaluated in
the scope of the definition), and a function whose body ends in a call to
itself from a ``?:`` branch runs as a loop, as OpenSCAD's tail-call
elimination does, so deep recursion of that kind never grows the stack.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from reeb_scad import values as v
from reeb_scad.errors import ScadRuntimeError, SourcePos
from reeb_scad.scad import ast
from reeb_scad.scad.closures import COMPREHENSIONS, build_closure, compiled, seen_before
from reeb_scad.scad.scope import Scope

#: OpenSCAD 2021.01 stops a recursion when its stack runs low: measured, at about
#: 9968 nested calls of a one-line function and 3984 of a module that recurses
#: through an ``if``.  We stop at these depths.
MAX_FUNCTION_DEPTH = 10_000
MAX_MODULE_DEPTH = 4_000

#: Iterations of a tail-recursive function before OpenSCAD calls it runaway.
MAX_TAIL_CALLS = 1_000_000


class Expressions:
    """The expression evaluator; subclasses add statements."""

    def __init__(self) -> None:
        self.depth = 0  # nested function calls
        self.module_depth = 0
        self.echo_lines: list[str] = []
        #: What syntax nodes compile to, kept from a node's second run on (:mod:`.closures`).
        self.closures: dict = {}
        #: Built-in module calls whose arguments bind plainly, worked out once a call
        #: (:func:`~reeb_scad.scad.builtin_modules.plain_arguments`).
        self.plain_bindings: dict = {}
        #: How user functions and modules bind a call's arguments (:meth:`bind`).
        self.binding_plans: dict = {}
        self.seen: set = set()  # nodes asked for once: the second time, kept
        #: The kinds :mod:`.closures` leaves to methods here (and the rare forms of two
        #: it compiles: vectors with list comprehensions, calls of an expression).
        self.dispatch: dict[type, Callable] = {
            ast.Vector: self._vector,
            ast.Range: self._range,
            ast.FunctionCall: self._call,
            ast.Member: self._member,
            ast.Let: self._let,
            ast.Assert: self._assert,
            ast.Echo: self._echo,
            ast.FunctionLiteral: lambda e, s: v.Function(e.parameters, e.body, s),
        }

    # -- to be provided by the interpreter -----------------------------------------------

    def warn(self, message: str, pos: SourcePos | None) -> None:
        raise NotImplementedError

    def echo(self, line: str) -> None:
        raise NotImplementedError

    def builtin_function(self, name: str):
        raise NotImplementedError

    # -- expressions ----------------------------------------------------------------------

    def eval(self, expr, scope: Scope):
        run = self.closures.get(expr)
        if run is None:
            run = compiled(self, expr)
        return run(scope)

    def _member(self, expr: ast.Member, scope: Scope):
        target = self.eval(expr.target, scope)
        axis = "xyz".find(expr.name)
        if type(target) is tuple and axis >= 0 and len(expr.name) == 1:
            return target[axis] if axis < len(target) else None
        return None

    def _range(self, expr: ast.Range, scope: Scope):
        start = self.eval(expr.start, scope)
        end = self.eval(expr.end, scope)
        if expr.step is None:
            if v.is_number(start) and v.is_number(end) and end < start:
                self.warn(
                    "DEPRECATED: Using ranges of the form [begin:end] with begin value "
                    "greater than the end value is deprecated",
                    expr.pos,
                )
                start, end = end, start
            return v.Range(start, 1, end)
        return v.Range(start, self.eval(expr.step, scope), end)

    # -- let, assert, echo ---------------------------------------------------------------

    def assign_sequentially(self, arguments, scope: Scope) -> Scope:
        """A scope holding ``let``'s assignments, each seeing the ones before it."""
        inner = Scope(scope)
        for argument in arguments:
            if argument.name is None:
                continue
            if argument.name in inner.values:
                self.warn(
                    f"Ignoring duplicate variable assignment {argument.name} = "
                    f"{v.show(self.eval(argument.value, inner))}",
                    argument.pos,
                )
                continue
            inner.values[argument.name] = self.eval(argument.value, inner)
        return inner

    def _let(self, expr: ast.Let, scope: Scope):
        return self.eval(expr.body, self.assign_sequentially(expr.arguments, scope))

    def check_assertion(self, arguments, scope: Scope, pos: SourcePos) -> None:
        condition = next((a for a in arguments if a.name in (None, "condition")), None)
        if condition is None:
            raise ScadRuntimeError("Assertion failed: no condition given (assert needs one)", pos)
        if v.truthy(self.eval(condition.value, scope)):
            return
        message = next((a for a in arguments[1:] if a.name in (None, "message")), None)
        text = f"Assertion '{unparse(condition.value)}' failed"
        if message is not None:
            text += ": " + v.show(self.eval(message.value, scope))
        raise ScadRuntimeError(text, pos)

    def _assert(self, expr: ast.Assert, scope: Scope):
        self.check_assertion(expr.arguments, scope, expr.pos)
        return None if expr.body is None else self.eval(expr.body, scope)

    def echo_arguments(self, arguments, scope: Scope) -> None:
        parts = []
        for argument in arguments:
            shown = v.show(self.eval(argument.value, scope))
            parts.append(shown if argument.name is None else f"{argument.name} = {shown}")
        self.echo("ECHO: " + ", ".join(parts))

    def _echo(self, expr: ast.Echo, scope: Scope):
        self.echo_arguments(expr.arguments, scope)
        return None if expr.body is None else self.eval(expr.body, scope)

    # -- vectors and list comprehensions -------------------------------------------------

    def _vector(self, expr: ast.Vector, scope: Scope):
        items = []
        for item in expr.items:
            kind = type(item)
            if kind in COMPREHENSIONS:
                items.extend(self._generate(item, scope))
            else:
                items.append(self.eval(item, scope))
        return tuple(items)

    def _generate(self, element, scope: Scope) -> Iterator:
        """The values a list-comprehension element puts into its vector."""
        kind = type(element)
        if kind not in COMPREHENSIONS:
            yield self.eval(element, scope)
        elif kind is ast.ForElement:
            for inner in self.bindings(element.arguments, scope, element.pos):
                yield from self._generate(element.body, inner)
        elif kind is ast.IfElement:
            if v.truthy(self.eval(element.condition, scope)):
                yield from self._generate(element.then, scope)
            elif element.otherwise is not None:
                yield from self._generate(element.otherwise, scope)
        elif kind is ast.EachElement:
            value = (
                self.eval(element.body, scope)
                if type(element.body) not in COMPREHENSIONS
                else tuple(self._generate(element.body, scope))
            )
            if type(value) in (tuple, str, v.Range):
                yield from self.iteration(value, element.pos)  # a range too long warns
            elif value is not None:  # `each undef` adds nothing
                yield value
        elif kind is ast.LetElement:
            yield from self._generate(
                element.body, self.assign_sequentially(element.arguments, scope)
            )
        else:
            yield from self._for_c(element, scope)

    def _for_c(self, element: ast.ForCElement, scope: Scope) -> Iterator:
        state = self.assign_sequentially(element.init, scope)
        count = 0
        while v.truthy(self.eval(element.condition, state)):
            yield from self._generate(element.body, state)
            # Updates run in order, each seeing the ones before it (BOSL2 relies on it).
            following = Scope(scope)
            following.values.update(state.values)
            for argument in element.update:
                if argument.name is not None:
                    following.values[argument.name] = self.eval(argument.value, following)
            state = following
            count += 1
            if count > MAX_TAIL_CALLS:
                raise ScadRuntimeError("for loop in a list comprehension runs away", element.pos)

    def bindings(self, arguments, scope: Scope, pos: SourcePos) -> Iterator[Scope]:
        """One scope per combination of ``for``'s variables, the first varying slowest."""
        named = [a for a in arguments if a.name is not None]
        if not named:
            return
        yield from self._nest(named, 0, scope, pos)

    def _nest(self, arguments, level: int, scope: Scope, pos: SourcePos) -> Iterator[Scope]:
        argument = arguments[level]
        sequence = self.eval(argument.value, scope)
        for item in self.iteration(sequence, pos):
            inner = Scope(scope)
            inner.values[argument.name] = item
            if level + 1 == len(arguments):
                yield inner
            else:
                yield from self._nest(arguments, level + 1, inner, pos)

    def iteration(self, sequence, pos: SourcePos) -> Iterator:
        """What ``for`` runs over: a range, a vector, a string's characters, one value."""
        if sequence is None:
            return iter(())
        if type(sequence) is v.Range:
            size = sequence.size()
            if size > 10_000_000:
                self.warn(f"Bad range parameter in for statement: too many elements ({size})", pos)
                return iter(())
            return iter(sequence)
        if type(sequence) in (tuple, str):
            return iter(sequence)
        return iter((sequence,))

    # -- calls ----------------------------------------------------------------------------

    def _call(self, expr: ast.FunctionCall, scope: Scope):
        callee = expr.callee
        if type(callee) is ast.Variable:
            name = callee.name
            value = scope.lookup(name, _MISSING)
            if type(value) is v.Function:
                return self.call_function(value, name, expr, scope)
            found = scope.function(name)
            if found is not None:
                return self.call_function(found, name, expr, scope)
            builtin = self.builtin_function(name)
            if builtin is not None:
                arguments = [(a.name, self.eval(a.value, scope)) for a in expr.arguments]
                return builtin(self, arguments, expr, scope)
            self.warn(f"Ignoring unknown function '{name}'", expr.pos)
            return None
        value = self.eval(callee, scope)
        if type(value) is v.Function:
            return self.call_function(value, "function", expr, scope)
        self.warn(f"Can't call {v.type_name(value)} as a function", expr.pos)
        return None

    def call_function(self, function, name: str, call: ast.FunctionCall, scope: Scope):
        """Call a user function or function literal, looping on tail calls."""
        parameters, body, home = _definition(function)
        frame = self.bind(parameters, call.arguments, scope, home, call.pos)
        self.depth += 1
        try:
            if self.depth > MAX_FUNCTION_DEPTH:
                raise ScadRuntimeError(f"Recursion detected calling function '{name}'", call.pos)
            for _ in range(MAX_TAIL_CALLS):
                expr = body
                while type(expr) is ast.Ternary:
                    condition = v.truthy(self.eval(expr.condition, frame))
                    expr = expr.then if condition else expr.otherwise
                if not (
                    type(expr) is ast.FunctionCall and self._is_self_call(expr, function, frame)
                ):
                    return self.eval(expr, frame)
                frame = self.bind(parameters, expr.arguments, frame, home, expr.pos)
            raise ScadRuntimeError(f"Recursion detected calling function '{name}'", call.pos)
        finally:
            self.depth -= 1

    def _is_self_call(self, expr: ast.FunctionCall, function, frame: Scope) -> bool:
        if type(expr.callee) is not ast.Variable:
            return False
        name = expr.callee.name
        value = frame.lookup(name, _MISSING)
        if value is not _MISSING:
            return value is function
        return frame.function(name) is function

    def bind(self, parameters, arguments, caller: Scope, home: Scope, pos: SourcePos) -> Scope:
        """A frame for a call: parameters bound as OpenSCAD 2021.01 binds them.

        Defaults are evaluated in the scope of the definition, where the other
        parameters are not seen (``module m(a, b = a)`` gives ``b`` undef).
        """
        dynamic = caller
        if home.dollars:  # a used file's `$` variables shadow the caller's, as in 2021.01
            dynamic = Scope(None, dynamic=caller)
            dynamic.values = home.dollars
        frame = Scope(home, dynamic=dynamic)
        plan = self._binding_plan(parameters, arguments)
        if plan is not None:  # no argument can warn: each value goes where the plan says
            dollars, given = {}, {}
            for is_dollar, name, run in plan[0]:
                (dollars if is_dollar else given)[name] = run(caller)
            values = frame.values
            values.update(dollars)
            values.update(given)
            for name, default in plan[1]:
                values[name] = None if default is None else self.eval(default, home)
            return frame
        given, dollars = self.match_arguments(tuple(p.name for p in parameters), arguments, caller)
        frame.values.update(dollars)
        frame.values.update(given)
        for parameter in parameters:
            if parameter.name not in given:
                frame.values[parameter.name] = (
                    None if parameter.default is None else self.eval(parameter.default, home)
                )
        return frame

    def _binding_plan(self, parameters, arguments):
        """How :meth:`bind` binds ``arguments`` to ``parameters`` when none of them can
        warn: ``((is $, name, closure) per argument, (name, default) per parameter not
        given)``, worked out once a call site and definition; ``None`` otherwise."""
        key = (id(parameters), id(arguments))
        kept = self.binding_plans.get(key)
        if kept is not None and kept[0] is parameters and kept[1] is arguments:
            return kept[2]
        names = tuple(p.name for p in parameters)
        steps, given, positional = [], set(), 0
        plan = None
        for argument in arguments:
            name = argument.name
            if name is None:
                if positional >= len(names):
                    break  # too many: match_arguments warns
                name, positional = names[positional], positional + 1
                steps.append((False, name, build_closure(self, argument.value)))
                given.add(name)
            elif name[:1] == "$":
                steps.append((True, name, build_closure(self, argument.value)))
            elif name in names and name not in given:
                steps.append((False, name, build_closure(self, argument.value)))
                given.add(name)
            else:
                break  # given twice, or not a parameter: match_arguments warns
        else:
            defaults = tuple((p.name, p.default) for p in parameters if p.name not in given)
            plan = (tuple(steps), defaults)
        if seen_before(self, arguments):
            self.binding_plans[key] = (parameters, arguments, plan)
        return plan

    def match_arguments(self, names: tuple[str, ...], arguments, scope: Scope, quiet=False):
        """``(values by parameter name, $ arguments)`` of a call, evaluated in ``scope``.

        Positional arguments fill the parameters in order; a named one for a
        parameter already given warns and wins; unknown names and surplus
        positional arguments warn, with OpenSCAD's words (``quiet``: never,
        as for OpenSCAD's built-in modules that take no parameters).
        """
        given: dict = {}
        dollars: dict = {}
        positional = 0
        for argument in arguments:
            name = argument.name
            if name is None:
                if positional < len(names):
                    given[names[positional]] = self.eval(argument.value, scope)
                elif positional == len(names) and not quiet:
                    self.warn("Too many unnamed arguments supplied", argument.pos)
                positional += 1
            elif name[:1] == "$":
                dollars[name] = self.eval(argument.value, scope)
            elif name in names:
                if name in given:
                    self.warn(f"argument {name} supplied more than once", argument.pos)
                given[name] = self.eval(argument.value, scope)
            elif not quiet:
                self.warn(f"variable {name} not specified as parameter", argument.pos)
        return given, dollars


def _definition(function):
    """Parameters, body and defining scope of a function value or definition."""
    if type(function) is v.Function:
        return function.parameters, function.body, function.scope
    definition, home = function
    return definition.parameters, definition.body, home


_MISSING = object()


def unparse(expr) -> str:
    """An expression written back as OpenSCAD writes it in messages: ``(1 == 2)``."""
    kind = type(expr)
    if kind is ast.Number:
        return v.format_number(expr.value if expr.value is not None else v.math.inf)
    if kind is ast.String:
        return v.show(expr.value)
    if kind is ast.Bool:
        return "true" if expr.value else "false"
    if kind is ast.Undef:
        return "undef"
    if kind is ast.Variable:
        return expr.name
    if kind is ast.Binary:
        return f"({unparse(expr.left)} {expr.op} {unparse(expr.right)})"
    if kind is ast.Negate:
        return f"-{unparse(expr.operand)}"
    if kind is ast.Not:
        return f"!{unparse(expr.operand)}"
    if kind is ast.Plus:
        return unparse(expr.operand)
    if kind is ast.Ternary:
        return f"({unparse(expr.condition)} ? {unparse(expr.then)} : {unparse(expr.otherwise)})"
    if kind is ast.FunctionCall:
        arguments = ", ".join(
            unparse(a.value) if a.name is None else f"{a.name} = {unparse(a.value)}"
            for a in expr.arguments
        )
        return f"{unparse(expr.callee)}({arguments})"
    if kind is ast.Index:
        return f"{unparse(expr.target)}[{unparse(expr.index)}]"
    if kind is ast.Member:
        return f"{unparse(expr.target)}.{expr.name}"
    if kind is ast.NumberVector:
        kind = ast.Vector
    if kind is ast.Vector and all(type(i) not in COMPREHENSIONS for i in expr.items):
        return "[" + ", ".join(unparse(i) for i in expr.items) + "]"
    if kind is ast.Range:
        step = "" if expr.step is None else f" : {unparse(expr.step)}"
        return f"[{unparse(expr.start)}{step} : {unparse(expr.end)}]"
    return "..."


__all__ = ["Expressions", "unparse"]
