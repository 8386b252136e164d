"""The interpreter: an OpenSCAD 2021.01 program evaluated to a CSG tree.

A scope's statements are run as OpenSCAD runs them: its function and module
definitions first (visible in the whole scope), then its assignments in the
order written, where a name assigned twice keeps its first place and its last
value ("x was assigned on line 1 but was overwritten"), then its module
instantiations, each making at most one :class:`~reeb_scad.csg.tree.Node`.
Bare ``{ }`` blocks and ``include <...>`` add their statements to the scope
they are in; ``use <...>`` adds a file's functions and modules, searched after
the file's own.  ``for``, ``if``, ``let``, ``echo``, ``assert`` and
``children`` are handled here; the built-in geometry and transforms are in
:mod:`reeb_scad.scad.builtin_modules`, the built-in functions in
:mod:`reeb_scad.scad.builtin_functions`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

from reeb_scad import values as v
from reeb_scad.csg.tree import Node
from reeb_scad.errors import Diagnostic, ScadRuntimeError, SourcePos
from reeb_scad.scad import ast
from reeb_scad.scad.builtin_functions import FUNCTIONS
from reeb_scad.scad.builtin_modules import MODULES, literal_translated_cube
from reeb_scad.scad.expressions import MAX_MODULE_DEPTH, Expressions
from reeb_scad.scad.libraries import Libraries
from reeb_scad.scad.scope import CHILDREN, Scope

#: The special variables every program starts with, as OpenSCAD 2021.01 sets them
#: when it exports (``$preview`` is false) with its default view.
SPECIAL_VARIABLES = {
    "$fn": 0,
    "$fa": 12,
    "$fs": 2,
    "$t": 0,
    "$preview": False,
    "$vpr": (0, 0, 0),
    "$vpt": (0, 0, 0),
    "$vpd": 500,
    "$vpf": 22.5,
    "$children": 0,
    "$parent_modules": 0,
}


@dataclass(frozen=True, slots=True)
class Plan:
    """A scope's statements sorted the way OpenSCAD runs them."""

    functions: tuple[ast.FunctionDef, ...]
    modules: tuple[ast.ModuleDef, ...]
    uses: tuple[ast.Use, ...]
    assignments: tuple[ast.Assignment, ...]
    instantiations: tuple[ast.Statement, ...]


class Interpreter(Expressions):
    """Evaluate programs; collects warnings and ``echo`` lines as it goes.

    ``on_echo`` is called with each ``ECHO:`` line as it is made (the CLI
    prints them to standard error at once, as OpenSCAD does).
    """

    def __init__(self, libraries: Libraries | None = None, on_echo=None) -> None:
        super().__init__()
        self.libraries = libraries or Libraries()
        self.on_echo = on_echo
        self.warnings: list[Diagnostic] = []
        self.root: Node | None = None  # the first `!` statement, which replaces the model
        self.module_stack: list[str] = []
        self._plans: dict[int, tuple[tuple, Plan]] = {}
        self._special: dict[str, Callable] = {
            "for": self._for,
            "intersection_for": self._intersection_for,
            "echo": self._echo_module,
            "assert": self._assert_module,
            "let": self._let_module,
            "assign": self._assign_module,
            "children": self._children,
        }

    def warn(self, message: str, pos: SourcePos | None) -> None:
        self.warnings.append(Diagnostic(message, pos))

    def echo(self, line: str) -> None:
        self.echo_lines.append(line)
        if self.on_echo is not None:
            self.on_echo(line)

    def builtin_function(self, name: str):
        return FUNCTIONS.get(name)

    # -- programs and scopes -------------------------------------------------------------

    def run(self, program: ast.Program, overrides: tuple[ast.Assignment, ...] = ()) -> Node:
        """The tree of a whole program; ``overrides`` are ``-D`` assignments."""
        top = Scope(None)
        top.values.update(SPECIAL_VARIABLES)
        nodes = self.body(program.body, top, overrides)
        if self.root is not None:
            return Node("group", children=(self.root,))
        return Node("group", children=tuple(nodes))

    def child_body(self, statements, scope: Scope) -> list[Node]:
        """Run statements in a scope of their own, made only where they need one."""
        if ast.only_calls(statements):  # nothing to define or assign
            return self.instantiate_all(statements, scope)
        return self.body(statements, Scope(scope))

    def body(self, statements, scope: Scope, overrides=()) -> list[Node]:
        """Run a scope's statements in ``scope``; the nodes its instantiations made."""
        if not overrides and ast.only_calls(statements):  # nothing to define or assign first
            return self.instantiate_all(statements, scope)
        plan = self.prepare(statements, scope, overrides)
        return self.instantiate_all(plan.instantiations, scope)

    def prepare(self, statements, scope: Scope, overrides=()) -> Plan:
        """Define a scope's functions and modules and run its assignments."""
        plan = self.plan(statements, overrides)
        for definition in plan.functions:
            scope.functions[definition.name] = (definition, scope)
        for definition in plan.modules:
            scope.modules[definition.name] = (definition, scope)
        if plan.uses:
            scope.libraries = tuple(
                library
                for use in plan.uses
                if (library := self.libraries.used(use, self)) is not None
            )
        values = scope.values
        for assignment in plan.assignments:
            values[assignment.name] = self.eval(assignment.value, scope)
        return plan

    def instantiate_all(self, statements, scope: Scope) -> list[Node]:
        nodes = []
        for statement in statements:
            if (
                type(statement) is not ast.ModuleCall
                or statement.name != "translate"
                or (node := literal_translated_cube(statement, scope)) is None
            ):
                node = self.instantiate(statement, scope)
            if node is not None:
                nodes.append(node)
        return nodes

    def plan(self, statements, overrides=()) -> Plan:
        if not overrides and ast.only_calls(statements):
            return Plan((), (), (), (), tuple(statements))
        key = id(statements)
        cached = self._plans.get(key)
        if cached is not None and cached[0] is statements and not overrides:
            return cached[1]
        functions, modules, uses, instantiations = [], [], [], []
        assignments: dict[str, ast.Assignment] = {}
        first_lines: dict[str, ast.Assignment] = {}
        for statement in self._flatten(statements, depth=0):
            kind = type(statement)
            if kind is ast.Assignment:
                first = first_lines.setdefault(statement.name, statement)
                if first is not statement:
                    self.warn(
                        f"{statement.name} was assigned on line {first.pos.line}"
                        f"{_of_file(first.pos, statement.pos)} but was overwritten",
                        statement.pos,
                    )
                assignments[statement.name] = statement
            elif kind is ast.FunctionDef:
                functions.append(statement)
            elif kind is ast.ModuleDef:
                modules.append(statement)
            elif kind is ast.Use:
                uses.append(statement)
            else:
                instantiations.append(statement)
        for override in overrides:
            assignments[override.name] = override
        plan = Plan(
            tuple(functions),
            tuple(modules),
            tuple(uses),
            tuple(assignments.values()),
            tuple(instantiations),
        )
        if not overrides:
            self._plans[key] = (statements, plan)
        return plan

    def _flatten(self, statements, depth: int):
        """Statements with bare blocks opened and included files put in place."""
        for statement in statements:
            kind = type(statement)
            if kind is ast.Block:
                yield from self._flatten(statement.body, depth)
            elif kind is ast.Include:
                program = self.libraries.included(statement, self, depth)
                if program is not None:
                    yield from self._flatten(program.body, depth + 1)
            else:
                yield statement

    # -- statements ---------------------------------------------------------------------

    def instantiate(self, statement, scope: Scope) -> Node | None:
        kind = type(statement)
        if kind is ast.ModuleCall:
            return self.call_module(statement, scope)
        if kind is ast.IfElse:
            return self._if(statement, scope)
        if kind is ast.Modifier:
            return self._modifier(statement, scope)
        raise AssertionError(f"not an instantiation: {statement!r}")

    def _modifier(self, statement: ast.Modifier, scope: Scope) -> Node | None:
        if statement.kind == "*":
            return None
        node = self.instantiate(statement.statement, scope)
        if node is None:
            return None
        if statement.kind == "!":
            if self.root is None:
                self.root = node
            return node
        return dataclasses.replace(node, modifier=statement.kind)

    def _if(self, statement: ast.IfElse, scope: Scope) -> Node | None:
        if v.truthy(self.eval(statement.condition, scope)):
            branch = statement.then
        elif statement.otherwise is None:
            return None
        else:
            branch = statement.otherwise
        children = self.child_body(branch, scope)
        return Node("group", children=tuple(children), pos=statement.pos, call="if")

    def call_module(self, call: ast.ModuleCall, scope: Scope) -> Node | None:
        special = self._special.get(call.name)
        if special is not None:
            return special(call, scope)
        found = scope.module(call.name)
        if found is not None:
            return self._call_user_module(call, found, scope)
        builtin = MODULES.get(call.name)
        if builtin is not None:
            return builtin(self, call, scope)
        self.warn(f"Ignoring unknown module '{call.name}'", call.pos)
        return None

    def _call_user_module(self, call: ast.ModuleCall, found, scope: Scope) -> Node:
        definition, home = found
        frame = self.bind(definition.parameters, call.arguments, scope, home, call.pos)
        frame.values[CHILDREN] = (call.children, scope)
        frame.values["$children"] = len(self.plan(call.children).instantiations)
        self.module_stack.append(call.name)
        frame.values["$parent_modules"] = len(self.module_stack)
        self.module_depth += 1
        try:
            if self.module_depth > MAX_MODULE_DEPTH:
                raise ScadRuntimeError(f"Recursion detected calling module '{call.name}'", call.pos)
            children = self.body(definition.body, frame)
        finally:
            self.module_depth -= 1
            self.module_stack.pop()
        return Node("group", children=tuple(children), pos=call.pos, call=call.name)

    def child_scope(self, call: ast.ModuleCall, scope: Scope) -> tuple[Scope, dict]:
        """The scope a built-in module's children run in, with the call's ``$`` arguments.

        Returns it and the call's other arguments by name (positional ones
        under their index).
        """
        inner = Scope(scope)
        named: dict = {}
        for position, argument in enumerate(call.arguments):
            value = self.eval(argument.value, scope)
            if argument.name is None:
                named[position] = value
            elif argument.name[:1] == "$":
                inner.values[argument.name] = value
            else:
                named[argument.name] = value
        return inner, named

    def group(self, call: ast.ModuleCall, children, name: str = "group") -> Node:
        return Node(name, children=tuple(children), pos=call.pos, call=call.name)

    # -- for, let, echo, assert, children ------------------------------------------------

    def _loop(self, call: ast.ModuleCall, scope: Scope, name: str) -> Node:
        children: list[Node] = []
        for iteration in self.bindings(call.arguments, scope, call.pos):
            nodes = self.body(call.children, iteration)
            if name == "intersection" and len(nodes) != 1:
                children.append(Node("group", children=tuple(nodes), pos=call.pos, call="for"))
            else:
                children.extend(nodes)
        return self.group(call, children, name)

    def _for(self, call: ast.ModuleCall, scope: Scope) -> Node:
        return self._loop(call, scope, "group")

    def _intersection_for(self, call: ast.ModuleCall, scope: Scope) -> Node:
        return self._loop(call, scope, "intersection")

    def _let_module(self, call: ast.ModuleCall, scope: Scope) -> Node:
        inner = self.assign_sequentially(call.arguments, scope)
        return self.group(call, self.body(call.children, inner))

    def _assign_module(self, call: ast.ModuleCall, scope: Scope) -> Node:
        self.warn(
            "DEPRECATED: The assign() module will be removed in future releases. "
            "Use a regular assignment instead.",
            call.pos,
        )
        inner = Scope(scope)
        for argument in call.arguments:  # each sees the scope outside, not the others
            if argument.name is not None:
                inner.values[argument.name] = self.eval(argument.value, scope)
        return self.group(call, self.body(call.children, inner))

    def _echo_module(self, call: ast.ModuleCall, scope: Scope) -> Node | None:
        self.echo_arguments(call.arguments, scope)
        children = self.body(call.children, Scope(scope))
        return self.group(call, children) if children else None

    def _assert_module(self, call: ast.ModuleCall, scope: Scope) -> Node | None:
        self.check_assertion(call.arguments, scope, call.pos)
        children = self.body(call.children, Scope(scope))
        return self.group(call, children) if children else None

    def _children(self, call: ast.ModuleCall, scope: Scope) -> Node | None:
        found = scope.lookup(CHILDREN)
        if found is None:
            return None
        statements, site = found
        inner = Scope(site, dynamic=scope)
        plan = self.prepare(statements, inner)
        count = len(plan.instantiations)
        arguments = [self.eval(a.value, scope) for a in call.arguments if a.name in (None, "index")]
        if not arguments:
            return self.group(call, self.instantiate_all(plan.instantiations, inner))
        selector = arguments[0]
        if v.is_number(selector):
            chosen = self._child_index(selector, count, call.pos)
            if chosen is None:
                return None
            return self.instantiate(plan.instantiations[chosen], inner)
        if type(selector) in (tuple, v.Range):
            picked = []
            for item in selector:
                chosen = self._child_index(item, count, call.pos)
                if chosen is not None:
                    picked.append(plan.instantiations[chosen])
            return self.group(call, self.instantiate_all(picked, inner))
        self.warn(
            f"Bad parameter type ({v.show(selector)}) for children, only accept: empty, "
            "number, vector, range.",
            call.pos,
        )
        return None

    def _child_index(self, index, count: int, pos: SourcePos) -> int | None:
        if v.is_number(index) and index == index and 0 <= index < count:
            return int(index)
        shown = v.format_number(index) if v.is_number(index) else v.show(index)
        self.warn(f"Children index ({shown}) out of bounds ({count} children)", pos)
        return None


def _of_file(first: SourcePos, later: SourcePos) -> str:
    """`` of "lib.scad"`` when an overwritten assignment came from another file."""
    return "" if first.file == later.file else f' of "{first.file}"'
