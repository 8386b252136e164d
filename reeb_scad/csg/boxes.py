"""The boxes of a CSG tree of cubes: transforms that keep boxes boxes, and exact booleans.

The sweep reads boxes.  A tree gives them when every node on the way to a
cube is one of:

* a union (``group``, ``union``, ``color``, ``render``);
* ``difference`` or ``intersection`` (also what ``intersection_for`` makes),
  regularised as OpenSCAD's: faces that only touch remove or add nothing;
* a ``multmatrix`` whose 3x3 part is a signed permutation times a positive
  diagonal (``translate``, ``rotate`` by quarter turns, ``mirror`` along an
  axis, ``scale`` with no zero factor) and whose last row is ``0, 0, 0, 1``;
  a zero factor flattens the object to nothing, with a warning;
* ``resize`` (its scale computed from the bounding box of what it holds, as
  OpenSCAD computes it, ``auto`` included);
* ``hull`` of boxes whose hull is a box (every corner of their bounding box
  lies in one of them).

Everything is exact.  Transforms are composed on the way down and applied
to each cube's corners in rationals, summed for all cubes at once
(:mod:`reeb_scad.csg.corners`).  When a tree has a difference, an
intersection or a hull, every distinct coordinate is ranked per axis and
the booleans run on those integer ranks (:mod:`reeb_scad.csg.boolean`),
which keep every comparison of the rationals; the pieces are mapped back
and each coordinate is rounded to float64 once, at the end.  Every piece
keeps the position of the cube it was cut from (a hull's box, of the hull).

Any other node is a positioned :class:`~reeb_scad.errors.UnsupportedError`
naming the statement that made it.  ``%`` (background) subtrees are not part
of the model, as in OpenSCAD's export.

>>> from reeb_scad.csg.tree import Node, translation
>>> def cube(size, at=(0, 0, 0)):
...     box = Node("cube", (("size", size), ("center", False)))
...     return Node("multmatrix", (("m", translation(at)),), (box,))
>>> top = Node("difference", (), (cube((10, 10, 10)), cube((10, 10, 5))))
>>> tree_boxes(top).array(None)[0].tolist()
[[[0.0, 0.0, 5.0], [10.0, 10.0, 10.0]]]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property

import numpy as np

from reeb_scad.csg import boolean
from reeb_scad.csg.boolean import BoxSet
from reeb_scad.csg.corners import Column, box_columns
from reeb_scad.csg.tree import UNIONS, Node
from reeb_scad.errors import BadValueError, Diagnostic, SourcePos, UnsupportedError
from reeb_scad.gcpause import paused_gc
from reeb_scad.values import divide, is_number, normalized, show, subtract

REACH = "the exact sweep reads cubes under booleans, box hulls and transforms that keep boxes boxes"

#: Nodes whose children are cut, not united: the tree needs exact booleans.
BOOLEANS = frozenset({"difference", "intersection", "hull"})


@dataclass
class Boxes:
    """The boxes found as float64 corners (n, 6), their sources, and what was said about them.

    ``corners`` holds the exact corners too, where :func:`tree_boxes` was asked for them.
    """

    rounded: np.ndarray = field(default_factory=lambda: np.empty((0, 6), np.float64))
    sources: list[SourcePos | None] = field(default_factory=list)
    warnings: list[Diagnostic] = field(default_factory=list)
    corners: list[tuple] | None = None

    def array(self, file: str | None) -> tuple[np.ndarray, tuple]:
        """The boxes as float64 (n, 2, 3); thin boxes dropped with a warning."""
        boxes = np.ascontiguousarray(self.rounded, np.float64).reshape(-1, 2, 3)
        if not np.isfinite(boxes).all():
            row = int(np.nonzero(~np.isfinite(boxes.reshape(-1, 6)).all(axis=1))[0][0])
            raise BadValueError("cube coordinates overflow a double", self.sources[row])
        sources = self.sources
        thin = (boxes[:, 1] <= boxes[:, 0]).any(axis=1)
        if thin.any():
            for row in np.nonzero(thin)[0]:
                self.warnings.append(
                    Diagnostic(
                        "cube is thinner than float64 resolution here and adds no geometry",
                        sources[row],
                    )
                )
            boxes = boxes[~thin]
            sources = [s for s, t in zip(sources, thin) if not t]
        if not len(boxes):
            dropped = [w for w in self.warnings if w.pos is not None]
            if dropped:  # say which cube went, and why
                raise BadValueError(
                    f"the model has no geometry: {dropped[0].message}", dropped[0].pos, file=file
                )
            raise BadValueError("the model has no geometry", file=file)
        low, high = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
        with np.errstate(over="ignore"):
            span = high - low
        if not np.isfinite(span).all():
            axis = int(np.nonzero(~np.isfinite(span))[0][0])
            row = int(np.argmax(boxes[:, 1, axis]))
            raise BadValueError(
                f"the model spans more than a double can hold along {'xyz'[axis]} "
                f"(from {low[axis]:g} to {high[axis]:g})",
                sources[row],
                file=file,
            )
        return boxes, tuple(sources)


def tree_boxes(root: Node, exact: bool = False) -> Boxes:
    """The boxes of a tree of cubes, rounded once; see the module's docstring for what it takes.

    With ``exact``, the result's ``corners`` are the exact corners as well.
    """
    with paused_gc():  # many small objects, no cycles
        builder = _Builder()
        expression = builder.build(root, AFFINE_IDENTITY)
        found = builder.evaluate(expression, exact)
    found.warnings[:0] = builder.warnings
    return found


# -- transforms that keep boxes boxes ------------------------------------------------------------


@dataclass(frozen=True)
class Affine:
    """``x'[i] = factor[i] * x[axis[i]] + shift[i]``: a signed, scaled permutation and a shift."""

    axis: tuple[int, int, int]
    factor: tuple
    shift: tuple

    def then(self, inner: Affine) -> Affine:
        """``self`` after ``inner``: the transform of a child under this one."""
        return Affine(
            tuple(inner.axis[a] for a in self.axis),
            tuple(_times(f, inner.factor[a]) for f, a in zip(self.factor, self.axis)),
            tuple(
                _plus(_times(f, inner.shift[a]), s)
                for f, a, s in zip(self.factor, self.axis, self.shift)
            ),
        )

    def box(self, corners: tuple) -> tuple:
        """The image of a box ``(x0, y0, z0, x1, y1, z1)``, as such a box."""
        lower, upper = [], []
        for f, a, s in zip(self.factor, self.axis, self.shift):
            one, two = _plus(_times(f, corners[a]), s), _plus(_times(f, corners[a + 3]), s)
            lower.append(one if f > 0 else two)
            upper.append(two if f > 0 else one)
        return (*lower, *upper)

    @cached_property
    def unit(self) -> bool:
        """Is this a translation (no turn, flip or scale)?"""
        return self.axis == (0, 1, 2) and all(f == 1 and type(f) is int for f in self.factor)

    @staticmethod
    def translation(shift: tuple) -> Affine:
        """The translation by ``shift``, known to be one."""
        moved = Affine((0, 1, 2), (1, 1, 1), shift)
        moved.__dict__["unit"] = True  # what the cached property would find
        return moved

    def cube(self, lower: tuple, size: tuple) -> tuple:
        """The image of the box at ``lower`` with ``size``, as a :func:`box_columns` entry.

        Its terms: on each axis the near corner is ``shift + f * lower`` and the
        far one that plus ``f * size`` (so that a translated cube's corners are
        summed as OpenSCAD sums them), added up later for all cubes at once.
        """
        if self.unit:
            return _shifted_cube(self.shift, lower, size)
        factor, axis = self.factor, self.axis
        return (
            self.shift,
            tuple(_times(f, lower[a]) for f, a in zip(factor, axis)),
            tuple(_times(f, size[a]) for f, a in zip(factor, axis)),
        )


def _shifted_cube(shift: tuple, lower: tuple, size: tuple) -> tuple:
    """The box at ``lower`` with ``size`` moved by ``shift``: corners if whole, else terms."""
    sx, sy, sz = shift
    a, b, c = size
    whole = type(sx) is int and type(sy) is int and type(sz) is int
    if whole and lower is _ORIGIN and type(a) is int and type(b) is int and type(c) is int:
        return (sx, sy, sz, sx + a, sy + b, sz + c)
    return (shift, lower, size)


def _at_most_zero(x) -> bool:
    """``x <= 0``, without Fraction's slow comparison (its denominator is positive)."""
    return x.numerator <= 0 if type(x) is Fraction else x <= 0


def _finite(*numbers) -> bool:
    return all(type(x) is not float or math.isfinite(x) for x in numbers)


def _times(f, x):
    """``f * x`` for numbers, exact where both are; a factor of 1 costs nothing."""
    if f == 1 and type(f) is int:
        return x
    return normalized(f * x)


def _plus(a, b):
    if type(b) is int and b == 0:
        return a
    return normalized(a + b)


AFFINE_IDENTITY = Affine((0, 1, 2), (1, 1, 1), (0, 0, 0))
_ORIGIN = (0, 0, 0)  # the near corner of a cube that is not centred


def affine_of(m) -> Affine | None:
    """The :class:`Affine` of a 4x4 matrix, or ``None`` when it does not keep boxes boxes.

    A zero factor gives an ``Affine`` with a zero in ``factor`` (a flat image).

    >>> affine_of(((0, -1, 0, 5), (1, 0, 0, 0), (0, 0, 2, 0), (0, 0, 0, 1)))
    Affine(axis=(1, 0, 2), factor=(-1, 1, 2), shift=(5, 0, 0))
    >>> affine_of(((1, 1, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))) is None
    True
    """
    if tuple(m[3]) != (0, 0, 0, 1):
        return None
    axis, factor = [], []
    for row in m[:3]:
        nonzero = [j for j in range(3) if row[j] != 0]
        if len(nonzero) > 1:
            return None
        axis.append(nonzero[0] if nonzero else -1)
        factor.append(row[nonzero[0]] if nonzero else 0)
    if -1 in axis:  # a zero row: which axis it drops does not matter, the image is flat
        free = [a for a in range(3) if a not in axis]
        axis = [a if a != -1 else free.pop() for a in axis]
    if sorted(axis) != [0, 1, 2]:
        return None  # two rows read one axis: singular, and not a box map
    return Affine(tuple(axis), tuple(factor), tuple(row[3] for row in m[:3]))


# -- the tree as an expression over cubes --------------------------------------------------------

# An expression is ("cube", index), ("union" | "difference" | "intersection", [expressions]),
# ("hull", expression, source index) or ("empty",): present and without volume.
# None is OpenSCAD's absent geometry (an empty group), which booleans skip.


class _Builder:
    """Walks a tree once, composing transforms, and collects its cubes as exact boxes."""

    def __init__(self) -> None:
        self.entries: list[tuple] = []  # each cube's corners or terms (see box_columns), exact
        self.of_cube: list[int] = []  # each cube's index in sources
        self.sources: list[SourcePos | None] = []  # of cubes and hulls
        self.warnings: list[Diagnostic] = []
        self.cuts = False  # does the expression need the boolean evaluation?

    def build(self, node: Node, affine: Affine):
        if node.modifier == "%":
            return None
        name = node.name
        if name in UNIONS:
            return self._many("union", node, affine)
        if name in ("difference", "intersection"):
            self.cuts = True
            return self._many(name, node, affine)
        if name == "multmatrix":
            return self._transform(node, affine)
        if name == "cube":
            return self._cube(node, affine)
        if name == "hull":
            self.cuts = True
            inner = self._many("union", node, affine)
            if inner is None:
                return None
            self.sources.append(node.pos)
            return ("hull", inner, len(self.sources) - 1, node)
        if name == "resize":
            return self._resize(node, affine)
        raise UnsupportedError(f"{node.call or name}() is not a box; {REACH}", node.pos)

    def _many(self, name: str, node: Node, affine: Affine):
        parts = [self.build(child, affine) for child in node.children]
        parts = [part for part in parts if part is not None]
        if not parts:
            return None
        if name == "union" and len(parts) == 1:
            return parts[0]
        return (name, parts)

    def _transform(self, node: Node, affine: Affine):
        m = node.param("m")
        (a0, a1, a2, x), (b0, b1, b2, y), (c0, c1, c2, z), last = m
        if (
            a0 == b1 == c2 == 1
            and a1 == a2 == b0 == b2 == c0 == c1 == 0
            and last == (0, 0, 0, 1)
            and (type(x) is not float or math.isfinite(x))
            and (type(y) is not float or math.isfinite(y))
            and (type(z) is not float or math.isfinite(z))
        ):  # a translation, the common case
            children = node.children
            lone_cube = (
                len(children) == 1 and children[0].name == "cube" and not children[0].modifier
            )  # translate(...) cube(...): no union
            if affine.unit:
                sx, sy, sz = affine.shift
                shift = (_plus(x, sx), _plus(y, sy), _plus(z, sz))
                if lone_cube:
                    return self._cube(children[0], shift=shift)
                moved = Affine.translation(shift)
            else:
                shift = tuple(
                    _plus(_times(f, m[a][3]), s)
                    for f, a, s in zip(affine.factor, affine.axis, affine.shift)
                )
                moved = Affine(affine.axis, affine.factor, shift)
            if lone_cube:
                return self._cube(children[0], moved)
            return self._many("union", node, moved)
        if not all(_finite(*row) for row in m):
            self.warnings.append(
                Diagnostic(
                    "Transformation matrix contains Not-a-Number and/or Infinity - "
                    "removing object.",
                    node.pos,
                )
            )
            return None
        local = affine_of(m)
        if local is None:
            raise UnsupportedError(
                f"{node.call or 'multmatrix'}() {_not_box_map(node.call)}; {REACH}", node.pos
            )
        if any(f == 0 for f in local.factor):
            if node.children:
                self.warnings.append(
                    Diagnostic(
                        f"{node.call or 'multmatrix'}() flattens what it holds to no volume; "
                        "it adds no geometry",
                        node.pos,
                    )
                )
            return None
        return self._many("union", node, affine.then(local))

    def _cube(self, node: Node, affine: Affine | None = None, shift: tuple | None = None):
        """A cube's box under ``affine``, or moved by ``shift`` (a translation's, known)."""
        params = node.params
        if len(params) == 2 and params[0][0] == "size" and params[1][0] == "center":
            size, center = params[0][1], params[1][1]  # as the interpreter makes them
        else:
            size, center = node.param("size"), node.param("center")
        if not (is_number(size[0]) and is_number(size[1]) and is_number(size[2])):
            raise BadValueError(f"cube(size = {show(size)}) is not a size", node.pos)
        if _at_most_zero(size[0]) or _at_most_zero(size[1]) or _at_most_zero(size[2]):
            self.warnings.append(
                Diagnostic(
                    f"cube(size={show(tuple(size))}) has no volume and adds no geometry", node.pos
                )
            )
            return ("empty",)
        lower = tuple(divide(-s, 2) for s in size) if center else _ORIGIN
        if shift is None:
            return self._add(affine.cube(lower, size), node.pos)
        return self._add(_shifted_cube(shift, lower, size), node.pos)

    def _add(self, entry: tuple, source: SourcePos | None):
        self.entries.append(entry)
        self.of_cube.append(len(self.sources))
        self.sources.append(source)
        return ("cube", len(self.entries) - 1)

    def _resize(self, node: Node, affine: Affine):
        inner = _Builder()
        expression = inner._many("union", node, AFFINE_IDENTITY)
        self.warnings.extend(inner.warnings)
        if expression is None:
            return None
        found = inner.evaluate(expression, exact=True)
        self.warnings.extend(found.warnings)
        if not found.corners:
            return ("empty",)
        low = [min(c[a] for c in found.corners) for a in range(3)]
        high = [max(c[a + 3] for c in found.corners) for a in range(3)]
        factors = _resize_factors(node.param("newsize"), node.param("auto"), low, high)
        outer = affine.then(Affine((0, 1, 2), factors, (0, 0, 0)))
        parts = [self._add(outer.box(c), s) for c, s in zip(found.corners, found.sources)]
        return ("union", parts)

    # -- evaluation --------------------------------------------------------------------------

    def evaluate(self, expression, exact: bool = False) -> Boxes:
        """The boxes of an expression (the cubes themselves when nothing is cut), rounded.

        With ``exact``, their exact corners as well.
        """
        found = Boxes()
        if expression is None or expression == ("empty",):
            if exact:
                found.corners = []
            return found
        columns = box_columns(self.entries)
        if not self.cuts:
            order = _cubes_in_order(expression)
            if order != list(range(len(self.entries))):
                columns = [(lo.take(order), hi.take(order)) for lo, hi in columns]
            found.rounded = _rounded(columns)
            found.sources = [self.sources[self.of_cube[i]] for i in order]
            if exact:
                found.corners = _exact(columns)
            return found
        ranked = _Ranks(columns)
        result = _Evaluation(self, ranked).run(expression)
        pieces = ranked.pieces(result)
        found.rounded = _rounded(pieces)
        found.sources = [self.sources[i] for i in result.source.tolist()]
        if exact:
            found.corners = _exact(pieces)
        return found


def _cubes_in_order(expression) -> list[int]:
    order, stack = [], [expression]
    while stack:
        item = stack.pop()
        if item[0] == "cube":
            order.append(item[1])
        elif item[0] == "union":
            stack.extend(reversed(item[1]))
    return order


def _rounded(columns: list[tuple[Column, Column]]) -> np.ndarray:
    """Boxes' corners (k, 6) as float64, from their columns per axis."""
    out = np.empty((len(columns[0][0]), 6), np.float64)
    for axis, (lower, upper) in enumerate(columns):
        out[:, axis], out[:, axis + 3] = lower.rounded(), upper.rounded()
    return out


def _exact(columns: list[tuple[Column, Column]]) -> list[tuple]:
    """Boxes' exact corners ``(x0, y0, z0, x1, y1, z1)``, from their columns per axis."""
    (x0, x1), (y0, y1), (z0, z1) = [(lo.exact(), hi.exact()) for lo, hi in columns]
    return list(zip(x0, y0, z0, x1, y1, z1))


class _Ranks:
    """Every distinct coordinate of the cubes, ranked per axis (exact comparisons)."""

    def __init__(self, columns: list[tuple[Column, Column]]) -> None:
        n = len(columns[0][0])
        self.rows = np.empty((n, 6), np.int64)
        self.values: list[Column] = []  # per axis, the distinct coordinates in order
        for axis, (lower, upper) in enumerate(columns):
            values, rank = Column.joined(lower, upper).distinct()
            self.rows[:, axis], self.rows[:, axis + 3] = rank[:n], rank[n:]
            self.values.append(values)

    def pieces(self, boxes: BoxSet) -> list[tuple[Column, Column]]:
        """The columns of boxes on the rank grid: each distinct coordinate rounded once."""
        columns = []
        for axis, values in enumerate(self.values):
            columns.append((values.take(boxes.lo[:, axis]), values.take(boxes.hi[:, axis])))
        return columns


class _Evaluation:
    """An expression's boxes on the rank grid."""

    def __init__(self, builder: _Builder, ranks: _Ranks) -> None:
        self.rows = ranks.rows
        self.of_cube = np.asarray(builder.of_cube, np.int64)
        # Each cube as a row (x0, y0, z0, x1, y1, z1, source), for small sets.
        self.cube_rows = [(*row, s) for row, s in zip(self.rows.tolist(), builder.of_cube)]

    def run(self, expression) -> BoxSet:
        kind = expression[0]
        if kind == "cube":
            return BoxSet.of_rows([self.cube_rows[expression[1]]])
        if kind == "empty":
            return BoxSet.empty()
        if kind == "hull":
            return self._hull(expression)
        parts = expression[1]
        if kind == "union":
            return self.united(parts)
        first = self.run(parts[0])
        if kind == "difference":
            return boolean.difference(first, self.united(parts[1:]))
        for part in parts[1:]:
            if not len(first):
                break
            first = boolean.intersection(first, self.run(part))
        return first

    def united(self, parts: list) -> BoxSet:
        """The union of expressions, each run of plain cubes taken at once."""
        sets, cubes = [], []
        for part in parts:
            if part[0] == "cube":
                cubes.append(part[1])
                continue
            if cubes:
                sets.append(self._cubes(cubes))
                cubes = []
            sets.append(self.run(part))
        if cubes:
            sets.append(self._cubes(cubes))
        return boolean.union(sets)

    def _cubes(self, cubes: list[int]) -> BoxSet:
        if len(cubes) <= boolean.SMALL:
            rows = self.cube_rows
            return BoxSet.of_rows([rows[i] for i in cubes])
        return BoxSet.of(self.rows[cubes], self.of_cube[cubes])

    def _hull(self, expression) -> BoxSet:
        _, inner, source, node = expression
        boxes = self.run(inner)
        if not len(boxes):
            return boxes
        low, high = boxes.lo.min(axis=0), boxes.hi.max(axis=0)
        corners = np.array(
            [[(high if (k >> a) & 1 else low)[a] for a in range(3)] for k in range(8)]
        )
        inside = ((boxes.lo[None] <= corners[:, None]) & (boxes.hi[None] >= corners[:, None])).all(
            axis=2
        )
        if not inside.any(axis=1).all():
            raise UnsupportedError(
                f"{node.call or 'hull'}() of these boxes is not a box (a corner of their "
                f"bounding box lies in none of them); {REACH}",
                node.pos,
            )
        return BoxSet(low[None], high[None], np.array([source]))


def _not_box_map(call: str) -> str:
    if call == "rotate":
        return "is not made of quarter turns about the axes"
    if call == "mirror":
        return "mirrors in a plane that is not perpendicular to an axis"
    return "does not map boxes to boxes (not a signed permutation times a scale)"


def _resize_factors(newsize, auto, low, high) -> tuple:
    """OpenSCAD's scale for ``resize``: new size over old, ``auto`` axes by the largest."""
    size = [subtract(h, lo) for lo, h in zip(low, high)]
    largest = max(range(3), key=lambda a: (newsize[a], -a))
    factors = [
        divide(newsize[a], size[a]) if newsize[a] > 0 and size[a] != 0 else 1 for a in range(3)
    ]
    return tuple(
        factors[a] if not auto[a] or newsize[a] > 0 else factors[largest] for a in range(3)
    )
