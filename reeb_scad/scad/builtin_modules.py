"""The built-in modules of OpenSCAD 2021.01, each making one CSG node.

Arguments are bound to each module's parameters as OpenSCAD binds them
(positional ones in order, then by name; ``$`` arguments go to a scope of the
call, seen by its children), and each node gets its parameters resolved as
OpenSCAD's ``.csg`` export writes them: ``cylinder(d=4)`` becomes
``cylinder($fn = 0, $fa = 12, $fs = 2, h = 1, r1 = 2, r2 = 2, center =
false)``.  Transforms become ``multmatrix`` with the exact matrix:
``rotate`` uses sines and cosines that are exact at multiples of 90 degrees,
``mirror`` and ``scale`` are rational wherever their arguments are.
"""

from __future__ import annotations

import math
import unicodedata
from fractions import Fraction
from pathlib import Path

from reeb_scad import values as v
from reeb_scad.csg.tree import IDENTITY, Node, translation
from reeb_scad.scad import ast
from reeb_scad.scad.builtin_functions import cos_degrees, exact_sqrt, sin_degrees
from reeb_scad.scad.closures import build_closure, seen_before
from reeb_scad.scad.scope import Scope

_FRAGMENTS = ("$fn", "$fa", "$fs")


def bind(interpreter, call: ast.ModuleCall, scope: Scope, names: tuple[str, ...]):
    """``(arguments by parameter name, the call's scope)`` for a built-in module.

    The call's scope holds its ``$`` arguments, for the module and its children.
    """
    # Built-ins without parameters (union, hull, ...) take anything without a word.
    bound, dollars = interpreter.match_arguments(names, call.arguments, scope, quiet=not names)
    bound = {name: value for name, value in bound.items() if value is not None}  # as not given
    inner = Scope(scope)
    inner.values.update(dollars)
    return bound, inner


def _fragments(scope: Scope) -> tuple[tuple[str, object], ...]:
    return tuple((name, scope.lookup(name)) for name in _FRAGMENTS)


def _node(call, name, params, children=(), **extra) -> Node:
    return Node(name, tuple(params), tuple(children), call.pos, call.name, **extra)


def _children(interpreter, call, inner: Scope) -> list[Node]:
    return interpreter.body(call.children, inner)


def _no_children(interpreter, call) -> None:
    if call.children:
        interpreter.warn(f"module {call.name}() does not support child modules", call.pos)


def _number(value, default):
    return value if v.is_number(value) else default


def _convexity(value, default: int) -> int:
    """Convexity as OpenSCAD keeps it: a whole number, the fraction cut off."""
    if v.is_number(value) and math.isfinite(v.to_float(value)):
        return int(value)
    return default


def _radius(bound: dict, r: str, d: str, default):
    """A radius as OpenSCAD resolves it: the diameter ``d`` wins over ``r``, which
    wins over ``default``; arguments that are not numbers are as not given."""
    if v.is_number(bound.get(d)):
        return v.divide(bound[d], 2)
    if v.is_number(bound.get(r)):
        return bound[r]
    return default


def _bool(value) -> bool:
    return value is True


# -- 3D and 2D primitives ----------------------------------------------------------------------


#: Calls whose arguments bind plainly skip the general binding (:func:`plain_arguments`).
PLAIN_ARGUMENTS = True


def plain_arguments(interpreter, call, scope: Scope, names: tuple[str, ...]) -> dict | None:
    """A call's arguments by parameter name, when they bind plainly; else ``None``.

    Plainly: positional arguments first, no more of them than parameters,
    then named ones, each a parameter not yet given, and no ``$`` argument,
    so that binding cannot warn and makes no scope.  Machine-written models
    are 10^5 calls such as ``translate([1, 2, 3]) cube([1, 1, 1])``; this
    is :func:`bind` without its general loop.  Undef values count as not
    given, as there.
    """
    if not PLAIN_ARGUMENTS:
        return None
    plans = interpreter.plain_bindings
    plan = plans.get(call)
    if plan is None:
        plan = _plain_binding(interpreter, call, names)
        if seen_before(interpreter, call):  # kept from the call's second run on, as closures are
            plans[call] = plan
    if plan is False:
        return None
    bound = {}
    for name, run in plan:
        value = run(scope)
        if value is not None:
            bound[name] = value
    return bound


def _plain_binding(interpreter, call, names: tuple[str, ...]):
    """``(parameter name, argument's closure)`` pairs of a call whose arguments bind
    plainly (see :func:`plain_arguments`), else ``False``; the same for every run of
    the call, so it is worked out once."""
    arguments = call.arguments
    if len(arguments) > len(names):
        return False
    given: list[str] = []
    named = False
    for k, argument in enumerate(arguments):
        name = argument.name
        if name is None:
            if named:
                return False  # a positional argument after a named one
            given.append(names[k])
        elif name in given or name not in names:
            return False
        else:
            named = True
            given.append(name)
    return tuple(
        (name, build_closure(interpreter, argument.value))
        for name, argument in zip(given, arguments)
    )


def cube(interpreter, call, scope):
    bound = plain_arguments(interpreter, call, scope, ("size", "center"))
    if bound is None:
        bound, _ = bind(interpreter, call, scope, ("size", "center"))
    _no_children(interpreter, call)
    size = [1, 1, 1]
    raw = bound.get("size")
    if raw is not None:
        if v.is_number(raw):
            size = [raw] * 3
        else:
            # OpenSCAD reads a vec3 element by element and keeps what it read
            # before the first non-number: [2, "a", 3] gives [2, 1, 1].
            complete = type(raw) is tuple and len(raw) == 3
            if complete:
                for axis, item in enumerate(raw):
                    if not v.is_number(item):
                        complete = False
                        break
                    size[axis] = item
            if not complete:
                interpreter.warn(
                    f"cube(size={v.show(raw)}): unable to convert size to a number or a vec3 "
                    f"of numbers; using size {v.show(tuple(size))} (as OpenSCAD)",
                    call.pos,
                )
    return _node(call, "cube", [("size", tuple(size)), ("center", _bool(bound.get("center")))])


def sphere(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("r", "d"))
    _no_children(interpreter, call)
    return _node(call, "sphere", [*_fragments(inner), ("r", _radius(bound, "r", "d", 1))])


def cylinder(interpreter, call, scope):
    names = ("h", "r1", "r2", "center", "r", "d", "d1", "d2")
    bound, inner = bind(interpreter, call, scope, names)
    _no_children(interpreter, call)
    h = _number(bound.get("h"), 1)
    r = _radius(bound, "r", "d", 1)
    r1, r2 = _radius(bound, "r1", "d1", r), _radius(bound, "r2", "d2", r)
    params = [*_fragments(inner), ("h", h), ("r1", r1), ("r2", r2)]
    return _node(call, "cylinder", params + [("center", _bool(bound.get("center")))])


def polyhedron(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("points", "faces", "convexity", "triangles"))
    _no_children(interpreter, call)
    faces = bound.get("faces", bound.get("triangles"))
    params = [
        ("points", bound.get("points")),
        ("faces", faces),
        ("convexity", _convexity(bound.get("convexity"), 1)),
    ]
    return _node(call, "polyhedron", params)


def square(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("size", "center"))
    _no_children(interpreter, call)
    raw = bound.get("size")
    size = (1, 1)
    if v.is_number(raw):
        size = (raw, raw)
    elif type(raw) is tuple and len(raw) == 2 and all(v.is_number(x) for x in raw):
        size = raw
    return _node(call, "square", [("size", size), ("center", _bool(bound.get("center")))])


def circle(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("r", "d"))
    _no_children(interpreter, call)
    return _node(call, "circle", [*_fragments(inner), ("r", _radius(bound, "r", "d", 1))])


def polygon(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("points", "paths", "convexity"))
    _no_children(interpreter, call)
    params = [
        ("points", bound.get("points")),
        ("paths", bound.get("paths")),
        ("convexity", _convexity(bound.get("convexity"), 1)),
    ]
    return _node(call, "polygon", params)


_TEXT = (
    ("text", ""),
    ("size", 10),
    ("spacing", 1),
    ("font", ""),
    ("direction", "ltr"),
    ("language", "en"),
    ("script", "latin"),
    ("halign", "left"),
    ("valign", "baseline"),
)


def text(interpreter, call, scope):
    names = (
        "text",
        "size",
        "font",
        "direction",
        "language",
        "script",
        "halign",
        "valign",
        "spacing",
    )
    bound, inner = bind(interpreter, call, scope, names)
    _no_children(interpreter, call)
    params = []
    for name, default in _TEXT:
        value = bound.get(name, default)
        if name == "script" and name not in bound:
            guessed = _script_of(v.text(bound.get("text", "")))
            if guessed:
                params.append((name, guessed))
            continue
        if name == "text":
            value = v.text(value) if value is not None else ""
        elif name == "script":  # OpenSCAD keeps a four-letter ISO 15924 tag
            value = v.text(value)[:4].capitalize()
        params.append((name, value))
    return _node(call, "text", [*params, *_fragments(inner)])


_SCRIPTS = {
    "LATIN": "Latn",
    "GREEK": "Grek",
    "CYRILLIC": "Cyrl",
    "ARABIC": "Arab",
    "HEBREW": "Hebr",
    "CJK": "Hani",
    "HIRAGANA": "Hira",
    "KATAKANA": "Kana",
    "HANGUL": "Hang",
    "THAI": "Thai",
    "DEVANAGARI": "Deva",
}


_LATIN = ((0x41, 0x5A), (0x61, 0x7A), (0xAA, 0xAA), (0xBA, 0xBA), (0xC0, 0xD6), (0xD8, 0xF6),
          (0xF8, 0x24F), (0x1E00, 0x1EFF), (0x2C60, 0x2C7F), (0xA720, 0xA7FF), (0xFF21, 0xFF3A),
          (0xFF41, 0xFF5A))


def _is_latin(code: int) -> bool:
    """In Unicode's Latin script (which Python's unicodedata does not name)."""
    return any(low <= code <= high for low, high in _LATIN)


def _script_of(text: str) -> str:
    """The script HarfBuzz finds for a text (its first letter's), as OpenSCAD writes it.

    Digits, punctuation and symbols belong to no script; a text of only
    those gets none, and OpenSCAD's ``.csg`` then leaves ``script`` out.
    """
    for character in text:
        if _is_latin(ord(character)):
            return "Latn"
        if unicodedata.category(character)[0] in "LM":
            word = unicodedata.name(character, "").split(" ")[0]
            return _SCRIPTS.get(word, "Zyyy")
    return ""


# -- transforms ---------------------------------------------------------------------------------


def _transform(call, matrix, children) -> Node:
    return _node(call, "multmatrix", [("m", matrix)], children)


def translate(interpreter, call, scope):
    bound = plain_arguments(interpreter, call, scope, ("v",))
    if bound is not None:  # no $ argument: the children's scope would hold nothing of ours
        children = interpreter.child_body(call.children, scope)
    else:
        bound, inner = bind(interpreter, call, scope, ("v",))
        children = _children(interpreter, call, inner)
    return _transform(call, translation(_translation(interpreter, call, bound.get("v"))), children)


def literal_translated_cube(call, scope: Scope) -> Node | None:
    """``translate([x, y, z]) cube([a, b, c]);`` of number literals, built directly.

    The statement machine-written models repeat 10^6 times; its nodes are
    what :func:`translate` and :func:`cube` make of it (neither can warn on
    such literals).  ``None`` for any other statement, or where a user
    module named ``translate`` or ``cube`` is in scope.
    """
    if not PLAIN_ARGUMENTS or len(call.arguments) != 1 or len(call.children) != 1:
        return None
    child = call.children[0]
    shift = call.arguments[0]
    if (
        type(child) is not ast.ModuleCall
        or child.name != "cube"
        or child.children
        or len(child.arguments) != 1
        or shift.name is not None
        or type(shift.value) is not ast.NumberVector
        or len(shift.value.values) not in (2, 3)
    ):
        return None
    size = child.arguments[0]
    if (
        size.name is not None
        or type(size.value) is not ast.NumberVector
        or len(size.value.values) != 3
        or scope.module("translate") is not None
        or scope.module("cube") is not None
    ):
        return None
    moved = shift.value.values
    if len(moved) == 2:
        moved = (moved[0], moved[1], 0)
    box = Node("cube", (("size", size.value.values), ("center", False)), (), child.pos, "cube")
    return Node("multmatrix", (("m", translation(moved)),), (box,), call.pos, "translate")


def _translation(interpreter, call, value):
    if type(value) is tuple and len(value) == 2:
        if all(v.is_number(c) for c in value):
            return (value[0], value[1], 0)
        interpreter.warn(
            f"translate({v.show(value)}): not a vec2 of numbers; "
            "no translation (OpenSCAD 2021.01 ignores it without a warning)",
            call.pos,
        )
        return (0, 0, 0)
    if type(value) is tuple and len(value) == 3 and all(v.is_number(c) for c in value):
        return value
    interpreter.warn(
        f"translate({v.show(value)}): unable to convert the parameter to a vec3 or vec2 "
        "of numbers; no translation (as OpenSCAD)",
        call.pos,
    )
    return (0, 0, 0)


def _linear(m) -> tuple:
    """A 3x3 matrix as the 4x4 of a linear map."""
    return tuple((*row, 0) for row in m) + ((0, 0, 0, 1),)


def _product3(a, b):
    return tuple(
        tuple(v.normalized(sum(a[i][k] * b[k][j] for k in range(3))) for j in range(3))
        for i in range(3)
    )


def rotate(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("a", "v"))
    children = _children(interpreter, call, inner)
    a, axis = bound.get("a"), bound.get("v")
    if type(a) is tuple:
        angles = [c if v.is_number(c) else 0 for c in (*a, 0, 0, 0)[:3]] if len(a) else [0, 0, 0]
        if not all(math.isfinite(v.to_float(c)) for c in angles):  # OpenSCAD goes on, with nan
            interpreter.warn(f"Problem converting rotate(a={v.show(a)}) parameter", call.pos)
        sx, sy, sz = (sin_degrees(c) for c in angles)
        cx, cy, cz = (cos_degrees(c) for c in angles)
        rx = ((1, 0, 0), (0, cx, -sx), (0, sx, cx))
        ry = ((cy, 0, sy), (0, 1, 0), (-sy, 0, cy))
        rz = ((cz, -sz, 0), (sz, cz, 0), (0, 0, 1))
        return _transform(call, _linear(_product3(rz, _product3(ry, rx))), children)
    if not v.is_number(a):
        return _transform(call, IDENTITY, children)
    if not math.isfinite(v.to_float(a)):
        interpreter.warn(f"Problem converting rotate(a={v.show(a)}) parameter", call.pos)
        return _transform(call, IDENTITY, children)
    x, y, z = 0, 0, 1
    if type(axis) is tuple and len(axis) in (2, 3) and all(v.is_number(c) for c in axis):
        x, y, z = (*axis, 0)[:3]
        squared = x * x + y * y + z * z
        if squared == 0:  # OpenSCAD turns nothing about a zero axis
            return _transform(call, IDENTITY, children)
        exact = exact_sqrt(squared)
        if exact is not None:
            x, y, z = (v.divide(c, exact) for c in (x, y, z))
        else:
            length = math.sqrt(v.to_float(squared))
            x, y, z = (v.to_float(c) / length for c in (x, y, z))
    elif axis is not None:
        interpreter.warn(f"Problem converting rotate(..., v={v.show(axis)}) parameter", call.pos)
    c, s = cos_degrees(a), sin_degrees(a)
    t = 1 - c
    m = (
        (x * x * t + c, x * y * t - z * s, x * z * t + y * s),
        (y * x * t + z * s, y * y * t + c, y * z * t - x * s),
        (z * x * t - y * s, z * y * t + x * s, z * z * t + c),
    )
    return _transform(call, _linear(tuple(tuple(v.normalized(e) for e in r) for r in m)), children)


def scale(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("v",))
    children = _children(interpreter, call, inner)
    factors = bound.get("v")
    if v.is_number(factors):
        factors = (factors,) * 3
    elif type(factors) is tuple and len(factors) == 2 and all(v.is_number(c) for c in factors):
        factors = (*factors, 1)
    elif not (
        type(factors) is tuple and len(factors) == 3 and all(v.is_number(c) for c in factors)
    ):
        factors = (1, 1, 1)
    sx, sy, sz = factors
    matrix = ((sx, 0, 0, 0), (0, sy, 0, 0), (0, 0, sz, 0), (0, 0, 0, 1))
    return _transform(call, matrix, children)


def mirror(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("v",))
    children = _children(interpreter, call, inner)
    normal = bound.get("v")
    if type(normal) is tuple and len(normal) == 2:
        normal = (*normal, 0)
    if not (type(normal) is tuple and len(normal) == 3 and all(v.is_number(c) for c in normal)):
        normal = (1, 0, 0)
    squared = sum(c * c for c in normal)
    if squared == 0:
        return _transform(call, IDENTITY, children)
    exact = all(type(c) is not float for c in normal)
    m = tuple(
        tuple(
            v.normalized(
                (1 if i == j else 0)
                - (Fraction(2) if exact else 2.0) * normal[i] * normal[j] / squared
            )
            for j in range(3)
        )
        for i in range(3)
    )
    return _transform(call, _linear(m), children)


def multmatrix(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("m",))
    children = _children(interpreter, call, inner)
    rows = [list(row) for row in IDENTITY]
    m = bound.get("m")
    if type(m) is tuple:
        for i, row in enumerate(m[:4]):
            if type(row) is tuple:
                for j, value in enumerate(row[:4]):
                    if v.is_number(value):
                        rows[i][j] = value
    return _transform(call, tuple(tuple(row) for row in rows), children)


def resize(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("newsize", "auto", "convexity"))
    children = _children(interpreter, call, inner)
    size = bound.get("newsize")
    if v.is_number(size):
        size = (size,) * 3
    size = tuple((*size, 0, 0, 0)[:3]) if type(size) is tuple else (0, 0, 0)
    size = tuple(x if v.is_number(x) else 0 for x in size)  # OpenSCAD reads others as 0
    auto = bound.get("auto", False)
    auto = (  # 0 or 1 per axis, as OpenSCAD keeps and writes them
        tuple(int(v.truthy(a)) for a in (*auto, False, False, False)[:3])
        if type(auto) is tuple
        else (int(v.truthy(auto)),) * 3
    )
    params = [
        ("newsize", size),
        ("auto", auto),
        ("convexity", _convexity(bound.get("convexity"), 0)),
    ]
    return _node(call, "resize", params, children)


def color(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("c", "alpha"))
    children = _children(interpreter, call, inner)
    rgba = _rgba(interpreter, call, bound.get("c"), bound.get("alpha"))
    return _node(call, "color", [("c", rgba)], children)


def _rgba(interpreter, call, c, alpha):
    alpha = alpha if v.is_number(alpha) else 1
    if type(c) is tuple and 3 <= len(c) <= 4 and all(v.is_number(x) for x in c):
        return tuple(c) if len(c) == 4 else (*c, alpha)
    if type(c) is str:
        from matplotlib.colors import CSS4_COLORS, to_rgba

        name = c.lower()
        try:
            if name.startswith("#"):
                r, g, b, a = to_rgba(name)
                return (r, g, b, a if len(name) in (5, 9) else alpha)
            r, g, b, _ = to_rgba(CSS4_COLORS[name]) if name != "transparent" else (0, 0, 0, 0)
            return (r, g, b, alpha if name != "transparent" else 0)
        except (KeyError, ValueError):
            interpreter.warn(f'Unable to parse color "{c}"', call.pos)
    return (-1, -1, -1, alpha)


# -- operations with children -----------------------------------------------------------------


def _operation(name, parameters=()):
    """A module that keeps its children under one node, with fixed parameters."""

    def module(interpreter, call, scope):
        bound, inner = bind(interpreter, call, scope, tuple(p for p, _ in parameters))
        children = _children(interpreter, call, inner)
        params = [(p, _convexity(bound.get(p), default)) for p, default in parameters]
        return _node(call, name, params, children)

    return module


def offset(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("r", "delta", "chamfer"))
    children = _children(interpreter, call, inner)
    if v.is_number(bound.get("delta")) and not v.is_number(bound.get("r")):
        params = [("delta", bound["delta"]), ("chamfer", _bool(bound.get("chamfer")))]
    else:
        params = [("r", _number(bound.get("r"), 1))]
    return _node(call, "offset", [*params, *_fragments(inner)], children)


def linear_extrude(interpreter, call, scope):
    names = ("height", "center", "convexity", "twist", "slices", "scale", "file", "layer", "origin")
    bound, inner = bind(interpreter, call, scope, names)
    children, drawing = _children(interpreter, call, inner), []
    if "file" in bound:  # then a DXF drawing, read with the first scale factor
        interpreter.warn(
            "DEPRECATED: Support for reading files in linear_extrude will be removed in future "
            "releases. Use a child import() instead.",
            call.pos,
        )
        file = v.text(bound["file"])
        children = []
        drawing = [
            ("file", file),
            ("layer", bound.get("layer", "")),
            ("origin", bound.get("origin", (0, 0))),
            ("timestamp", _timestamp(call, file)),
        ]
    factor = bound.get("scale", 1)
    if v.is_number(factor):
        factor = (factor, factor)
    elif not (type(factor) is tuple and len(factor) == 2):
        factor = (1, 1)
    params = [
        *drawing,
        ("height", _number(bound.get("height"), 100)),
        ("center", _bool(bound.get("center"))),
        ("convexity", _convexity(bound.get("convexity"), 1)),
    ]
    twist = _number(bound.get("twist"), 0)
    if twist != 0:
        params.append(("twist", twist))
    params.append(("scale", factor))
    if v.is_number(bound.get("slices")):  # then the slices, not $fn, say how fine
        params.insert(-1, ("slices", bound["slices"]))
    else:
        params.extend(_fragments(inner))
    return _node(call, "linear_extrude", params, children)


def rotate_extrude(interpreter, call, scope):
    names = ("file", "layer", "origin", "scale", "angle", "convexity")
    bound, inner = bind(interpreter, call, scope, names)
    angle = ("angle", _number(bound.get("angle"), 360))
    convexity = ("convexity", _convexity(bound.get("convexity"), 2))
    if "file" in bound:  # 2021.01's first parameter: rotate_extrude(360) reads a file "360"
        interpreter.warn(
            "DEPRECATED: Support for reading files in rotate_extrude will be removed in future "
            "releases. Use a child import() instead.",
            call.pos,
        )
        file = v.text(bound["file"])
        params = [
            ("file", file),
            ("layer", bound.get("layer", "")),
            ("origin", bound.get("origin", (0, 0))),
            ("scale", _number(bound.get("scale"), 1)),
            ("timestamp", _timestamp(call, file)),
            angle,
            convexity,
            *_fragments(inner),
        ]
        return _node(call, "rotate_extrude", params)
    children = _children(interpreter, call, inner)
    return _node(call, "rotate_extrude", [angle, convexity, *_fragments(inner)], children)


def projection(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("cut", "convexity"))
    children = _children(interpreter, call, inner)
    params = [
        ("cut", _bool(bound.get("cut"))),
        ("convexity", _convexity(bound.get("convexity"), 0)),
    ]
    return _node(call, "projection", params, children)


def import_(interpreter, call, scope):
    names = (
        "file",
        "layer",
        "convexity",
        "origin",
        "scale",
        "width",
        "height",
        "filename",
        "layername",
        "center",
        "dpi",
        "id",
    )
    bound, inner = bind(interpreter, call, scope, names)
    _no_children(interpreter, call)
    file = bound.get("file", bound.get("filename"))
    params = [
        ("file", file),
        ("layer", bound.get("layer", "")),
        ("origin", bound.get("origin", (0, 0))),
    ]
    if type(file) is str and file.lower().endswith(".svg"):
        params += [("center", _bool(bound.get("center"))), ("dpi", _number(bound.get("dpi"), 72))]
    params += [
        ("scale", _number(bound.get("scale"), 1)),
        ("convexity", _convexity(bound.get("convexity"), 1)),
    ]
    params += [*_fragments(inner), ("timestamp", _timestamp(call, file))]
    return _node(call, "import", params)


def _timestamp(call, file) -> int:
    """The file's modification time as OpenSCAD records it (0 when there is none)."""
    if type(file) is not str:
        return 0
    folder = Path(call.pos.file).parent if call.pos.file else Path.cwd()
    try:
        return int((folder / file).stat().st_mtime)
    except OSError:
        return 0


def surface(interpreter, call, scope):
    bound, inner = bind(interpreter, call, scope, ("file", "center", "convexity", "invert"))
    _no_children(interpreter, call)
    params = [
        ("file", bound.get("file")),
        ("center", _bool(bound.get("center"))),
        ("invert", _bool(bound.get("invert"))),
        ("timestamp", _timestamp(call, bound.get("file"))),
    ]
    return _node(call, "surface", params)


MODULES = {
    "cube": cube,
    "sphere": sphere,
    "cylinder": cylinder,
    "polyhedron": polyhedron,
    "square": square,
    "circle": circle,
    "polygon": polygon,
    "text": text,
    "translate": translate,
    "rotate": rotate,
    "scale": scale,
    "mirror": mirror,
    "multmatrix": multmatrix,
    "resize": resize,
    "color": color,
    "offset": offset,
    "linear_extrude": linear_extrude,
    "rotate_extrude": rotate_extrude,
    "projection": projection,
    "import": import_,
    "surface": surface,
    "group": _operation("group"),
    "union": _operation("union"),
    "difference": _operation("difference"),
    "intersection": _operation("intersection"),
    "hull": _operation("hull"),
    "minkowski": _operation("minkowski", (("convexity", 0),)),
    "render": _operation("render", (("convexity", 1),)),
}
