"""Scopes: where names are looked up, with OpenSCAD 2021.01's rules.

Plain names are lexical: a lookup walks :attr:`Scope.parent`, from a module's
body to the scope the module was defined in.  ``$`` names are dynamic: a
lookup walks :attr:`Scope.dynamic`, from a module's body to the scope that
called it, so ``$fn`` set at a call reaches every module the call reaches.
Functions and modules live in their own namespaces, hoisted: a definition is
visible in its whole scope, wherever it is written.

>>> root = Scope(None)
>>> root.values["$fn"] = 0
>>> caller = Scope(root); caller.values["$fn"] = 8; caller.values["x"] = 1
>>> body = Scope(root, dynamic=caller)          # a module defined at the root
>>> body.lookup("$fn"), body.lookup("x", "missing")
(8, 'missing')
"""

from __future__ import annotations

#: The key a module's frame keeps its call's children under (no name can be it).
CHILDREN = " children"

_MISSING = object()


class Scope:
    """Variables, functions and modules defined in one scope."""

    __slots__ = ("values", "functions", "modules", "parent", "dynamic", "libraries", "dollars")

    def __init__(self, parent: Scope | None, dynamic: Scope | None = None) -> None:
        self.values: dict[str, object] = {}
        self.functions: dict = {}
        self.modules: dict = {}
        self.parent = parent
        self.dynamic = parent if dynamic is None else dynamic
        self.libraries: tuple[Scope, ...] = ()  # files brought in by `use`, searched last
        # A used file's own top-level `$` assignments: OpenSCAD 2021.01 puts them
        # in front of the caller's for every call of the file's functions and modules.
        self.dollars: dict | None = None

    def lookup(self, name: str, default=None):
        """The value of variable ``name``, or ``default`` where it is not defined."""
        scope = self
        if name[:1] == "$":
            while scope is not None:
                value = scope.values.get(name, _MISSING)
                if value is not _MISSING:
                    return value
                scope = scope.dynamic
            return default
        while scope is not None:
            value = scope.values.get(name, _MISSING)
            if value is not _MISSING:
                return value
            scope = scope.parent
        return default

    def function(self, name: str):
        """The user function ``name`` (a definition and its scope), or ``None``."""
        return self._find("functions", name)

    def module(self, name: str):
        """The user module ``name`` (a definition and its scope), or ``None``."""
        scope = self
        while scope is not None:  # every call looks up its module: the loop is written out
            modules = scope.modules
            if modules and name in modules:
                return modules[name]
            if scope.libraries:
                return self._find("modules", name)  # the general walk, from the start
            scope = scope.parent
        return None

    def _find(self, namespace: str, name: str):
        scope = self
        while scope is not None:
            found = getattr(scope, namespace).get(name)
            if found is not None:
                return found
            for library in scope.libraries:  # its own definitions: `use` is not transitive
                found = getattr(library, namespace).get(name)
                if found is not None:
                    return found
            scope = scope.parent
        return None
