"""2D SVG drawings, read as OpenSCAD 2021.01 reads them (``import("drawing.svg")``).

OpenSCAD's reader (its ``libsvg``) is not a renderer: it knows ``svg``, ``g``,
``path``, ``rect``, ``circle``, ``ellipse``, ``line``, ``polyline`` and
``polygon``, skips everything inside ``defs`` and every other element
(``use``, ``text``'s glyphs, clip paths), and ignores fills and CSS.  This
module reads a drawing the same way, so that the outline is OpenSCAD's:

- every shape is a list of point paths in its own coordinates: curves cut
  into 20 straight pieces, arcs into ``|sweep| / 18 + 4`` (W3C's endpoint
  parametrisation, in degrees), circles and ellipses into 40, rounded
  rectangles drawn as paths of arcs (their numbers printed to 6 digits);
- an open subpath, a ``line`` and a ``polyline`` are stroked as Clipper 6
  strokes them for OpenSCAD (:func:`stroke`), by their own ``stroke-width``
  (1 below 0.01), ``stroke-linecap`` and ``stroke-linejoin``, from the
  attribute or else the ``style``; a path that has a ``z`` anywhere strokes
  only its open subpaths that a later ``M`` starts after;
- the points go through the shape's ``transform`` and its groups' (``matrix``,
  ``translate``, ``scale``, ``rotate`` about a point, ``skewX``, ``skewY``),
  then the page's: ``width`` and ``height`` in mm (a number without a unit is
  ``25.4 / dpi`` mm), the ``viewBox`` fitted into them as
  ``preserveAspectRatio`` says, and y flipped so that the page's bottom edge
  is ``y = 0`` (``center=true`` centres the drawing's box instead);
- each shape's paths make its area by the even-odd rule, in OpenSCAD's fixed
  point (2^-16), and the shapes' areas are united, by pyclipper's Clipper
  6.4.2 as by OpenSCAD's own copy of it, outlines cleaned as it cleans them.

A drawing with no ``viewBox`` has user units of 1 mm, whatever its ``width``
and ``height`` say, as in OpenSCAD.

Numbers are read as OpenSCAD reads them, which is not as a browser does: a
number with anything after it (``10px`` as a shape's attribute, ``5%``) is
0, and in a path ``1.5.5`` is ``1.5 .5``.
"""

from __future__ import annotations

import math
import re
import xml.sax
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from reeb_scad.errors import BadValueError, SourcePos
from reeb_scad.scad.builtin_functions import atan2_degrees, cos_degrees, sin_degrees, tan_degrees

INCH_MM = 25.4

#: The shape elements OpenSCAD reads, and the containers among them.
SHAPES = ("circle", "ellipse", "line", "text", "tspan", "polygon", "polyline", "rect", "svg",
          "path", "g")  # fmt: skip
CONTAINERS = ("svg", "g", "text", "tspan")

#: A number as Boost Spirit's ``double_`` reads it, taken whole (atomic), as it is there.
_NUMBER = r"(?>[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:nan|inf(?:inity)?)))"
_LENGTH = re.compile(r"\s*(?P<number>" + _NUMBER + r")\s*(?P<unit>em|ex|px|in|cm|mm|pt|pc|%)?\s*")
_VIEWBOX = re.compile(r"\s*" + r"\s*,?\s*".join(["(" + _NUMBER + ")"] * 4) + r"\s*")


def parse_double(text: str) -> float:
    """A number as OpenSCAD's ``libsvg`` reads it: the whole text or nothing (0).

    >>> parse_double("1.5e3"), parse_double("10px"), parse_double(""), parse_double(".5")
    (1500.0, 0, 0, 0.5)
    """
    return float(text) if re.fullmatch(_NUMBER, text) else 0


def _length_mm(text: str, viewbox: float, viewbox_valid: bool, dpi: float) -> float:
    """A page's ``width`` or ``height`` in mm, as OpenSCAD's ``to_mm`` gives it."""
    match = _LENGTH.fullmatch(text)
    if match is None:  # no length: the viewBox's size at the dpi
        return INCH_MM * viewbox / dpi if viewbox_valid else 0.0
    number, unit = float(match["number"]), match["unit"]
    if unit is None:
        return INCH_MM * number / dpi
    if unit in ("px", "pt", "pc"):
        return INCH_MM * number / {"px": 96.0, "pt": 72.0, "pc": 6.0}[unit]
    if unit == "in":
        return INCH_MM * number
    if unit == "cm":
        return 10 * number
    if unit == "mm":
        return number
    return viewbox if viewbox_valid else 0.0  # em, ex, %


def _viewbox(text: str) -> tuple[float, float, float, float] | None:
    """``viewBox`` as (x, y, width, height); ``None`` when it is not four numbers with
    a size of at least 0, as OpenSCAD's ``parse_viewbox`` rejects it."""
    match = _VIEWBOX.fullmatch(text)
    if match is None:
        return None
    x, y, w, h = (float(v) for v in match.groups())
    return (x, y, w, h) if w >= 0.0 and h >= 0.0 else None


def _divide(a: float, b: float) -> float:
    """``a / b`` as a double divides: by zero it is infinite, or nan for 0 / 0."""
    if b != 0:
        return a / b
    return math.copysign(math.inf, a) * math.copysign(1.0, b) if a and a == a else math.nan


_ALIGN = {"Min": "min", "Mid": "mid", "Max": "max"}


def _alignment(text: str) -> tuple[str, str, bool]:
    """``preserveAspectRatio`` as (x, y, meet): each of ``min``, ``mid``, ``max``,
    ``none``; OpenSCAD's default, for a missing or unreadable value, is mid mid meet."""
    match = re.fullmatch(
        r"\s*(defer)?\s*(none|x(Min|Mid|Max)Y(Min|Mid|Max))\s*(meet|slice)?\s*", text or ""
    )
    if not match:
        return ("mid", "mid", True)
    meet = match.group(5) != "slice"
    if match.group(2) == "none":
        return ("none", "none", meet)
    return (_ALIGN[match.group(3)], _ALIGN[match.group(4)], meet)


def _place(alignment: str, page_mm: float, scale: float, viewbox: float) -> float:
    if alignment == "mid":
        return page_mm / 2.0 - scale * viewbox / 2.0
    if alignment == "max":
        return page_mm - scale * viewbox
    return 0.0


# -- transforms -----------------------------------------------------------------------------

Matrix = tuple[tuple[float, float, float], tuple[float, float, float]]


def _translation(tx: float, ty: float) -> Matrix:
    return ((1.0, 0.0, tx), (0.0, 1.0, ty))


def _matrices(transform: str, warn) -> list[Matrix]:
    """The matrices of a ``transform`` attribute, the first one outermost (applied last)."""
    text = transform
    for name, letter in (("matrix", "m"), ("translate", "t"), ("scale", "s"), ("rotate", "r")):
        text = text.replace(name, letter)
    text = text.replace("skewX", "x").replace("skewY", "y")
    operations: list[tuple[str, list[float]]] = []
    for token in re.findall(r"[mtsrxy]|[^ ,()mtsrxy]+", text):
        if token in "mtsrxy":
            operations.append((token, []))
        elif operations:
            operations[-1][1].append(parse_double(token))
    result: list[Matrix] = []
    for op, args in operations:
        matrices = _operation(op, args)
        if matrices is None:
            warn(f"the SVG transform '{transform}' has an operation with the wrong number "
                 "of arguments; it is left out, as OpenSCAD leaves it out")  # fmt: skip
            continue
        result += matrices
    return result


def _operation(op: str, args: list[float]) -> list[Matrix] | None:
    n = len(args)
    if op == "m":
        if n != 6:
            return None
        a, b, c, d, e, f = args
        return [((a, c, e), (b, d, f))]
    if op in "ts":
        if not 1 <= n <= 2:
            return None
        if op == "t":
            return [_translation(args[0], args[1] if n > 1 else 0.0)]
        sx, sy = args[0], args[1] if n > 1 else args[0]
        return [((sx, 0.0, 0.0), (0.0, sy, 0.0))]
    if op == "r":
        if n not in (1, 3):
            return None
        s, c = sin_degrees(args[0]), cos_degrees(args[0])
        rotation = ((c, -s, 0.0), (s, c, 0.0))
        if n == 1:
            return [rotation]
        return [_translation(args[1], args[2]), rotation, _translation(-args[1], -args[2])]
    if n != 1:
        return None
    t = tan_degrees(args[0])
    return [((1.0, t, 0.0), (0.0, 1.0, 0.0))] if op == "x" else [((1.0, 0.0, 0.0), (t, 1.0, 0.0))]


def _apply(matrices: list[Matrix], path: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The points through the matrices, the last one first, each a 3x3 product as Eigen's."""
    out = []
    for x, y in path:
        for m in reversed(matrices):
            (a, b, c), (d, e, f) = m
            x, y = a * x + b * y + c * 1.0, d * x + e * y + f * 1.0
        out.append((x, y))
    return out


# -- strokes --------------------------------------------------------------------------------

#: OpenSCAD's SVG reader hands lines to Clipper in units of 1/10000.
STROKE_SCALE = 10000.0


def stroke(points, width: float, cap: str = "square", join: str = "miter") -> list[np.ndarray]:
    """The closed outlines that a line through ``points`` drawn ``width`` wide covers,
    as OpenSCAD 2021.01 draws it: Clipper 6.4.2's offset of the open path (pyclipper
    wraps the same code), miter limit 2 and arc tolerance 0.25, on a grid of 1/10000
    (points cut toward zero).  ``cap`` is butt, round or square; ``join`` miter,
    round or bevel.

    >>> outline = stroke([(0.0, 0.0), (10.0, 0.0)], 2.0, "butt", "miter")
    >>> sorted(map(tuple, outline[0].tolist()))
    [(0.0, -1.0), (0.0, 1.0), (10.0, -1.0), (10.0, 1.0)]
    """
    import pyclipper

    caps = {"butt": pyclipper.ET_OPENBUTT, "round": pyclipper.ET_OPENROUND}
    joins = {"bevel": pyclipper.JT_SQUARE, "round": pyclipper.JT_ROUND}
    line = [(int(x * STROKE_SCALE), int(y * STROKE_SCALE)) for x, y in points]
    if not line:
        return []
    offset = pyclipper.PyclipperOffset()
    end = caps.get(cap, pyclipper.ET_OPENSQUARE)
    offset.AddPath(line, joins.get(join, pyclipper.JT_MITER), end)
    return [np.array(p, float) / STROKE_SCALE for p in offset.Execute(width * (STROKE_SCALE / 2))]


# -- shapes ---------------------------------------------------------------------------------


@dataclass
class Shape:
    """One element OpenSCAD reads: its attributes, its parent, and its point paths
    (in the page's units, after every transform)."""

    name: str
    attrs: dict[str, str]
    parent: Shape | None = None
    paths: list[list[tuple[float, float]]] = field(default_factory=list)

    def attr(self, name: str) -> str:
        return self.attrs.get(name, "")

    def style(self, name: str) -> str:
        for item in self.attr("style").split(";"):
            parts = item.split(":")
            if len(parts) == 2 and parts[0] == name:
                return parts[1]
        return ""

    def own(self, name: str) -> str:
        """An attribute, or else the same property in the ``style``."""
        return self.attr(name) or self.style(name)

    def stroke(self, path: list[tuple[float, float]]) -> None:
        width = parse_double(self.own("stroke-width"))
        cap = self.own("stroke-linecap")
        join = {"bevel": "bevel", "round": "round"}.get(self.own("stroke-linejoin"), "miter")
        outlines = stroke(
            path,
            1.0 if width < 0.01 else width,
            cap if cap in ("butt", "round") else "square",
            join,
        )
        for outline in outlines:
            points = [tuple(p) for p in outline.tolist()]
            self.paths.append(points + points[:1])


def _ellipse(cx: float, cy: float, rx: float, ry: float) -> list[tuple[float, float]]:
    return [
        (rx * sin_degrees(a) + cx, ry * cos_degrees(a) + cy)
        for a in (idx * 360.0 / 40 for idx in range(1, 41))
    ]


def _numbers(text: str) -> list[tuple[float, float]]:
    values = [parse_double(t) for t in re.split(r"[ ,]+", text) if t]
    return list(zip(values[0::2], values[1::2]))


def _g(x: float) -> str:
    """A number as Boost's ``%1%`` prints it: six significant digits."""
    return f"{x:g}"


def read_attributes(shape: Shape, warn) -> None:
    """The shape's paths from its attributes, as each element's ``set_attrs`` makes them."""
    name, number = shape.name, lambda key: parse_double(shape.attr(key))
    if name in ("circle", "ellipse"):
        rx = number("r") if name == "circle" else number("rx")
        ry = number("r") if name == "circle" else number("ry")
        shape.paths.append(_ellipse(number("cx"), number("cy"), rx, ry))
    elif name == "line":
        shape.stroke([(number("x1"), number("y1")), (number("x2"), number("y2"))])
    elif name == "polyline":
        shape.stroke(_numbers(shape.attr("points")))
    elif name == "polygon":
        points = _numbers(shape.attr("points"))
        shape.paths.append(points + points[:1])
    elif name == "rect":
        _rect(shape, warn)
    elif name == "path":
        _path(shape, shape.attr("d"), warn)


def _rect(shape: Shape, warn) -> None:
    keys = ("x", "y", "width", "height", "rx", "ry")
    x, y, w, h, rx, ry = (parse_double(shape.attr(k)) for k in keys)
    has_rx, has_ry = not abs(rx) < 1e-8, not abs(ry) < 1e-8
    if not (has_rx or has_ry):
        shape.paths.append([(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)])
        return
    if not has_rx:
        rx = ry
    elif not has_ry:
        ry = rx
    if rx > w / 2:
        rx = w / 2
    if ry > h / 2:
        ry = h / 2
    g = _g
    arc = f"A {g(rx)},{g(ry)} 0 0,1 "
    d = (
        f"M {g(x + rx)},{g(y)} H {g(x + w - rx)} {arc}{g(x + w)},{g(y + ry)} "
        f"V {g(y + h - ry)} {arc}{g(x + w - rx)},{g(y + h)} H {g(x + rx)} "
        f"{arc}{g(x)},{g(y + h - ry)} V {g(y + ry)} {arc}{g(x + rx)},{g(y)} z"
    )
    _path(shape, d, warn)


# -- path data ------------------------------------------------------------------------------

_COMMANDS = "-zmlcqahvstZMLCQAHVST"
_PATH_TOKEN = re.compile(r"[-zmlcqahvstZMLCQAHVST]|[^ ,\-zmlcqahvstZMLCQAHVST]+")


def _split_dots(token: str) -> list[str]:
    """``1.2.3`` is ``1.2`` and ``.3``, as OpenSCAD splits it (a trailing dot is lost)."""
    if token.count(".") < 2:
        return [token]
    result, text, dot_seen = [], "", False
    for part in re.findall(r"\.|[^.]+", token):
        text += part
        if part == ".":
            dot_seen = True
        elif dot_seen:
            result.append(text)
            text = ""
    return result


def _cubic(path, x, y, cx1, cy1, cx2, cy2, x2, y2) -> None:
    for idx in range(1, 21):
        a = idx * (1.0 / 20.0)
        b = 1.0 - a
        path.append((
            x * b**3 + cx1 * 3 * b**2 * a + cx2 * 3 * b**1 * a * a + x2 * a * a * a,
            y * b**3 + cy1 * 3 * b**2 * a + cy2 * 3 * b**1 * a * a + y2 * a * a * a,
        ))  # fmt: skip


def _quadratic(path, x, y, cx1, cy1, x2, y2) -> None:
    for idx in range(1, 21):
        a = idx * (1.0 / 20.0)
        b = 1.0 - a
        path.append((
            x * b**2 + cx1 * 2 * b**1 * a + x2 * a * a,
            y * b**2 + cy1 * 2 * b**1 * a + y2 * a * a,
        ))  # fmt: skip


def _vector_angle(ux: float, uy: float, vx: float, vy: float) -> float:
    angle = atan2_degrees(vy, vx) - atan2_degrees(uy, ux)
    return angle + 360 if angle < 0 else angle


def _arc(path, x1, y1, rx, ry, x2, y2, angle, large, sweep) -> None:
    """W3C's endpoint arc (implementation notes F.6.5), in degrees, as OpenSCAD draws it."""
    cos_r, sin_r = cos_degrees(angle), sin_degrees(angle)
    dx, dy = (x1 - x2) / 2, (y1 - y2) / 2
    x1_ = cos_r * dx + sin_r * dy
    y1_ = -sin_r * dx + cos_r * dy
    d = (x1_ * x1_) / (rx * rx) + (y1_ * y1_) / (ry * ry)
    if d > 1:
        rx = abs(math.sqrt(d) * rx)
        ry = abs(math.sqrt(d) * ry)
    t1 = rx * rx * ry * ry - rx * rx * y1_ * y1_ - ry * ry * x1_ * x1_
    t2 = rx * rx * y1_ * y1_ + ry * ry * x1_ * x1_
    t1 = max(t1, 0.0)
    t3 = math.sqrt(t1 / t2) if t2 else (math.nan if t1 == 0 else math.inf)
    if large == sweep:
        t3 = -t3
    cx_ = t3 * rx * y1_ / ry
    cy_ = t3 * -ry * x1_ / rx
    cx = cos_r * cx_ - sin_r * cy_ + (x1 + x2) / 2.0
    cy = sin_r * cx_ + cos_r * cy_ + (y1 + y2) / 2.0
    ux, uy = (x1_ - cx_) / rx, (y1_ - cy_) / ry
    vx, vy = (-x1_ - cx_) / rx, (-y1_ - cy_) / ry
    theta = _vector_angle(1, 0, ux, uy)
    delta = _vector_angle(ux, uy, vx, vy)
    if not sweep:
        delta -= 360
    steps = abs(delta) * 10.0 / 180 + 4
    if not steps < 2.0**31:  # nan or too many: C's int of it is INT_MIN, and no point is drawn
        return
    steps = int(steps)
    for a in range(steps + 1):
        phi = theta + delta * a / steps
        xx = cos_r * cos_degrees(phi) * rx - sin_r * sin_degrees(phi) * ry
        yy = sin_r * cos_degrees(phi) * rx + cos_r * sin_degrees(phi) * ry
        path.append((xx + cx, yy + cy))


def _is_open(path) -> bool:
    (x1, y1), (x2, y2) = path[0], path[-1]
    return ((x1 - x2) ** 2 + (y1 - y2) ** 2 + 0.0) ** 0.5 > 0.1


def _path(shape: Shape, data: str, warn) -> None:
    """The paths of a ``d`` attribute, token by token as OpenSCAD's ``path::set_attrs``."""
    reader = _PathReader(shape)
    reader.read(data)
    paths = reader.paths
    while paths and not paths[-1]:
        paths.pop()
    if reader.flat_arcs:
        warn(f"{reader.flat_arcs} SVG arc(s) with a radius of 0 drawn as straight lines, as "
             "SVG draws them (OpenSCAD 2021.01 computes no points for them)")  # fmt: skip
    last = paths.pop() if not reader.closed and paths and _is_open(paths[-1]) else None
    shape.paths += paths
    if last is not None:  # an open path at the end is stroked, after the closed ones
        shape.stroke(last)


class _PathReader:
    """OpenSCAD's path parser: one state machine over the tokens of ``d``.

    A command letter sets the command and its parameter count (``point``)
    back; each number fills the command's next slot (:data:`_SLOTS`), and the
    last slot draws the segment from the current point (``x``, ``y``) to
    (``xx``, ``yy``).  A ``-`` token negates the next number; a number ending
    in ``e`` waits for its exponent in the next tokens (see
    :func:`_split_dots`).  An open subpath ended by the next ``M`` is stroked
    then, into ``shape``.
    """

    def __init__(self, shape: Shape) -> None:
        self.shape = shape
        self.paths: list[list[tuple[float, float]]] = [[]]
        self.x = self.y = self.xx = self.yy = self.rx = self.ry = 0.0
        self.cx1 = self.cy1 = self.cx2 = self.cy2 = self.angle = 0.0
        self.large = self.sweep = self.last_cubic = self.last_quadratic = False
        self.closed = False
        self.cmd, self.point = " ", 0
        self.flat_arcs = 0

    def read(self, data: str) -> None:
        negate, exp = False, ""
        for v in (part for token in _PATH_TOKEN.findall(data) for part in _split_dots(token)):
            p = 0.0
            if len(v) == 1 and v in _COMMANDS:
                if v == "-":
                    negate = True
                    continue
                self.point, self.cmd = -1, v
            else:
                if v.endswith("e"):
                    exp = "-" + v if negate else v
                    negate = False
                    continue
                if not exp:
                    p = parse_double(v)
                    p = -p if negate else p
                else:
                    p = parse_double(exp + ("-" if negate else "") + v)
                    exp = ""
                negate = False
            self._step(p)
            self.point += 1

    def _step(self, p: float) -> None:
        """The number ``p`` as the current command's next parameter (``z``: any token)."""
        c, relative = self.cmd.lower(), self.cmd.islower()
        if c == "z":
            self._close()
            return
        slots = _SLOTS.get(c, ())
        if not 0 <= self.point < len(slots):
            return
        x, y = self.x, self.y
        if self.point == 0 and c == "s":  # the first control point mirrors the last one
            self.cx1, self.cy1 = (
                (x + (x - self.cx2), y + (y - self.cy2)) if self.last_cubic else (x, y)
            )
        elif self.point == 0 and c == "t":
            self.cx1, self.cy1 = (
                (x + (x - self.cx1), y + (y - self.cy1)) if self.last_quadratic else (x, y)
            )
        name = slots[self.point]
        if name in ("rx", "ry"):
            p = abs(p)
        elif name in ("large", "sweep"):
            p = p > 0.5
        elif relative and name == "xx":  # control points are moved when drawn, as OpenSCAD
            p = x + p
        elif relative and name == "yy":
            p = y + p
        setattr(self, name, p)
        if self.point == len(slots) - 1:
            self._draw(c, relative)

    def _draw(self, c: str, relative: bool) -> None:
        """The segment of command ``c``, its parameters all read."""
        x, y, xx, yy, path = self.x, self.y, self.xx, self.yy, self.paths[-1]
        cubic = quadratic = False
        if c == "h":  # a line along x: y stays
            yy = y
        elif c == "v":
            xx = x
        if c == "m":
            self.cmd = "l" if relative else "L"  # further pairs are lines
            if path:
                if _is_open(path):
                    self.shape.stroke(self.paths.pop())
                self.paths.append([])
            self.paths[-1].append((xx, yy))
        elif c in "lhv":
            path.append((xx, yy))
        elif c in "cs":
            if relative and c == "c":
                self.cx1, self.cy1 = x + self.cx1, y + self.cy1
            if relative:
                self.cx2, self.cy2 = x + self.cx2, y + self.cy2
            _cubic(path, x, y, self.cx1, self.cy1, self.cx2, self.cy2, xx, yy)
            cubic = True
        elif c in "qt":
            if relative and c == "q":
                self.cx1, self.cy1 = x + self.cx1, y + self.cy1
            _quadratic(path, x, y, self.cx1, self.cy1, xx, yy)
            quadratic = True
        elif self.rx == 0 or self.ry == 0:  # an arc; OpenSCAD computes no number, SVG a line
            self.flat_arcs += 1
            path.append((xx, yy))
        else:
            _arc(path, x, y, self.rx, self.ry, xx, yy, self.angle, self.large, self.sweep)
        self.x, self.y, self.point = xx, yy, -1
        self.last_cubic, self.last_quadratic = cubic, quadratic

    def _close(self) -> None:
        paths = self.paths
        if paths[-1]:
            first = paths[-1][0]
            paths[-1].append(first)
            self.x, self.y = first
        paths.append([])
        self.closed = True
        self.last_cubic = self.last_quadratic = False


#: Each path command's parameters, in order: control points, the end point
#: (xx, yy), an arc's radii, rotation and flags.  The last one draws.
_SLOTS = {
    "m": ("xx", "yy"),
    "l": ("xx", "yy"),
    "h": ("xx",),
    "v": ("yy",),
    "c": ("cx1", "cy1", "cx2", "cy2", "xx", "yy"),
    "s": ("cx2", "cy2", "xx", "yy"),
    "q": ("cx1", "cy1", "xx", "yy"),
    "t": ("xx", "yy"),
    "a": ("rx", "ry", "angle", "large", "sweep", "xx", "yy"),
}


# -- the document ---------------------------------------------------------------------------


class _Reader(xml.sax.ContentHandler):
    """The elements in document order, as OpenSCAD's walk over libxml2's reader finds
    them: names as written (a prefixed ``svg:path`` is not a path), nothing inside
    ``defs``, and an ``svg`` element never closed (the shapes after a nested page
    stay its children, as they do there)."""

    def __init__(self, warn) -> None:
        super().__init__()
        self.warn = warn
        self.shapes: list[Shape] = []
        self.stack: list[Shape] = []
        self.in_defs = False

    def startElement(self, name, attrs) -> None:  # noqa: N802 -- SAX's name
        if name == "defs":
            self.in_defs = True
        if self.in_defs or name not in SHAPES:
            return
        shape = Shape(name, {k: attrs[k] for k in attrs.getNames()})
        shape.parent = self.stack[-1] if self.stack else None
        self.shapes.append(shape)
        if name in CONTAINERS:
            self.stack.append(shape)
        if name != "svg":  # a page's own transform is not read
            read_attributes(shape, self.warn)
        chain: list[Matrix] = []
        s = shape
        while s.parent is not None:
            if s.name != "svg":
                chain[:0] = _matrices(s.attr("transform"), self.warn)
            s = s.parent
        if chain:
            shape.paths = [_apply(chain, p) for p in shape.paths]

    def endElement(self, name) -> None:  # noqa: N802 -- SAX's name
        if name == "defs":
            self.in_defs = False
        if self.in_defs:
            return
        if name in ("g", "tspan", "text") and self.stack:
            self.stack.pop()


def read_svg(path: Path, pos: SourcePos | None, warn) -> list[Shape]:
    """The shapes of an SVG file, each with its transformed paths (page units)."""
    said: set[str] = set()

    def once(message: str) -> None:
        if message not in said:
            said.add(message)
            warn(message, pos)

    reader = _Reader(once)
    parser = xml.sax.make_parser()
    parser.setContentHandler(reader)
    parser.setFeature(xml.sax.handler.feature_external_ges, False)
    try:
        parser.parse(str(path))
    except (OSError, xml.sax.SAXException) as exc:
        raise BadValueError(f"import(): cannot read the SVG file {path}: {exc}", pos) from None
    return reader.shapes


def svg_loops(shapes: list[Shape], dpi: float, center: bool) -> list[list[np.ndarray]]:
    """Each shape's paths in mm on the plane, as OpenSCAD's ``import_svg`` places them."""
    width_mm = height_mm = 0.0
    scale, align, origin = (1.0, 1.0), (0.0, 0.0), (0.0, 0.0)
    low, high = [math.inf, math.inf], [-math.inf, -math.inf]
    for shape in shapes:
        if shape.name == "svg":
            box = _viewbox(shape.attr("viewBox"))
            valid = box is not None
            width_mm = _length_mm(shape.attr("width"), box[2] if valid else 0.0, valid, dpi)
            height_mm = _length_mm(shape.attr("height"), box[3] if valid else 0.0, valid, dpi)
            if box is not None:
                origin = (box[0], box[1])
                scale = (_divide(width_mm, box[2]), _divide(height_mm, box[3]))
                ax, ay, meet = _alignment(shape.attr("preserveAspectRatio"))
                if ax != "none":
                    if meet:  # fit the page: the smaller scale (as C's ?: picks it)
                        s = scale[0] if scale[0] < scale[1] else scale[1]
                    else:
                        s = scale[0] if scale[0] > scale[1] else scale[1]
                    scale = (s, s)
                    align = (_place(ax, width_mm, s, box[2]), _place(ay, height_mm, s, box[3]))
        for path in shape.paths:
            for vx, vy in path:
                px, py = scale[0] * vx, scale[1] * vy
                low = [min(low[0], px), min(low[1], py)]
                high = [max(high[0], px), max(high[1], py)]
    if center:
        cx = (low[0] + high[0]) / 2 if low[0] <= high[0] else 0.0
        cy = (low[1] + high[1]) / 2 if low[1] <= high[1] else 0.0
    else:
        cx, cy = -align[0], height_mm - align[1]
    loops = []
    for shape in shapes:
        outlines = []
        for path in shape.paths:
            if len(path) >= 3:
                points = np.array(path, float)
                with np.errstate(invalid="ignore", over="ignore"):  # such paths are left
                    x = scale[0] * (-origin[0] + points[:, 0]) - cx  # out with a warning
                    y = scale[1] * (-origin[1] - points[:, 1]) + cy
                outlines.append(np.column_stack([x, y]))
        loops.append(outlines)
    return loops


def svg_shape(node, warn):
    """The cross-section of ``import("drawing.svg", center, dpi)`` (see the module
    docstring); a missing file warns and is empty, as OpenSCAD's error leaves it."""
    from manifold3d import CrossSection

    from reeb_scad.mesh.shapes import file_of
    from reeb_scad.values import is_number, to_float

    path = file_of(node)
    if not path.is_file():
        warn(f"Can't open SVG file '{node.param('file')}'.", node.pos)
        return CrossSection()
    dpi = node.param("dpi")
    dpi = to_float(dpi) if is_number(dpi) else 72.0
    if not dpi >= 0.001:
        warn("Invalid dpi value giving, using default of 72 dpi. Value must be positive and "
             ">= 0.001", node.pos)  # fmt: skip
        dpi = 72.0
    shapes = read_svg(path, node.pos, warn)
    return CrossSection(_united(svg_loops(shapes, dpi, bool(node.param("center"))), warn, node.pos))


def _united(shapes: list[list[np.ndarray]], warn, pos) -> list[np.ndarray]:
    """The outlines of the union of the shapes, each by the even-odd rule, as OpenSCAD's
    Clipper makes it (pyclipper is the same Clipper 6.4.2): points cut toward zero to
    2^-16, each shape sanitised alone, the first shape the subject and the rest the
    clip of a nonzero union, and every outline cleaned."""
    import pyclipper

    from reeb_scad.mesh.planar import CLIPPER_SCALE, clean_polygon

    union, first, skipped = pyclipper.Pyclipper(), True, 0
    for outlines in shapes:
        paths = []
        for outline in outlines:
            grid = np.trunc(outline * CLIPPER_SCALE)
            if np.isfinite(grid).all() and np.abs(grid).max() < 2.0**62:
                paths.append(grid.astype(np.int64).tolist())
            else:
                skipped += 1
        sanitiser = pyclipper.Pyclipper()
        try:
            sanitiser.AddPaths(paths, pyclipper.PT_SUBJECT, True)
            paths = pyclipper.PolyTreeToPaths(
                sanitiser.Execute2(pyclipper.CT_UNION, pyclipper.PFT_EVENODD)
            )
            union.AddPaths(paths, pyclipper.PT_SUBJECT if first else pyclipper.PT_CLIP, True)
        except pyclipper.ClipperException:  # no path with an area
            pass
        first = False
    if skipped:
        warn(f"{skipped} SVG path(s) with points that are not numbers or out of range; "
             "left out, as OpenSCAD leaves them out", pos)  # fmt: skip
    try:
        tree = union.Execute2(pyclipper.CT_UNION, pyclipper.PFT_NONZERO, pyclipper.PFT_NONZERO)
    except pyclipper.ClipperException:
        return []
    result = []
    for contour in pyclipper.PolyTreeToPaths(tree):
        cleaned = clean_polygon(np.array(contour, float))
        if len(cleaned) >= 3:
            result.append(cleaned / CLIPPER_SCALE)
    return result
