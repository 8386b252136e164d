"""``text()`` as OpenSCAD 2021.01 draws it: fontconfig finds the font, HarfBuzz places
the glyphs, and fontTools reads their outlines.

Measured against Debian's OpenSCAD 2021.01 with its default font, Liberation
Sans (``fonts-liberation2``):

* the glyphs are drawn at a fixed size, as FreeType would draw them at
  100000/64 points and 100 dpi: 2170 pixels an em (the font asks for whole
  pixels an em), so an outline point is its font units times
  ``2170 * 64 / units_per_em``, rounded to an integer (1/64 of a pixel), and
  ``size / 100000`` model units a step: one em is ``1.3888 * size``;
* advances and offsets are at the unrounded 2170.14 pixels an em, and the
  glyph boxes that align the text are out to whole pixels; both are scaled by
  a further 1000/1024;
* each quadratic (or cubic) segment of an outline is cut into
  ``max(n // 8 + 1, 2)`` pieces at equal steps of its parameter, where ``n``
  is the fragments of a circle of radius ``size`` (``$fn``, ``$fa``, ``$fs``);
* ``halign`` moves the text by its total advance (``center``: half of it);
  ``valign`` by the bounding box of its glyphs (``top``: the highest point
  to 0, ``center``: the box's middle, ``bottom``: the lowest point).
"""

from __future__ import annotations

import contextlib
import functools
import shutil
import subprocess

import numpy as np

from reeb_scad.csg.tree import Node
from reeb_scad.errors import InputFileError
from reeb_scad.mesh import tessellation
from reeb_scad.values import to_float

DEFAULT_FONT = "Liberation Sans"
#: FreeType's 26.6 units an em: 100000 (26.6 points) at 100 dpi is 2170.14 pixels,
#: rounded to whole pixels for fonts that ask (TrueType's head.flags bit 3).
PIXELS = 100000 * 100 / 72 / 64
METRIC_SCALE = 1000 / 1024


def text_outline(node: Node):
    """The node's text as a CrossSection (empty for an empty string)."""
    from manifold3d import CrossSection

    string = node.param("text") or ""
    size = to_float(node.param("size", 10))
    if not string or not size > 0:
        return CrossSection()
    font = _font(str(node.param("font") or DEFAULT_FONT), node)
    scale = size / 100000  # model units a 26.6 step
    pieces = max(tessellation.fragments(size, *tessellation.parameters(node)) // 8 + 1, 2)
    spacing = to_float(node.param("spacing", 1))
    placed = font.shape(
        string,
        str(node.param("direction") or "ltr"),
        str(node.param("script") or ""),
        str(node.param("language") or ""),
    )
    contours = []
    pen_x = pen_y = 0.0
    low = np.array([np.inf, np.inf])
    high = -low
    for glyph, advance_x, advance_y, offset_x, offset_y in placed:
        origin = np.array([pen_x + offset_x, pen_y + offset_y]) * font.placing * scale
        for contour in font.contours(glyph, pieces):
            contours.append(contour * scale + origin)
        box = font.box(glyph)
        if box is not None:
            low = np.minimum(low, origin + box[0] * METRIC_SCALE * scale)
            high = np.maximum(high, origin + box[1] * METRIC_SCALE * scale)
        pen_x += advance_x * spacing
        pen_y += advance_y * spacing
    if not contours:
        return CrossSection()
    shift = np.zeros(2)
    advance = np.array([pen_x, pen_y]) * font.placing * scale
    halign, valign = node.param("halign", "left"), node.param("valign", "baseline")
    if halign == "center":
        shift[0] = -advance[0] / 2
    elif halign == "right":
        shift[0] = -advance[0]
    if np.isfinite(low).all():
        if valign == "top":
            shift[1] = -high[1]
        elif valign == "center":
            shift[1] = -(low[1] + high[1]) / 2
        elif valign == "bottom":
            shift[1] = -low[1]
    # TrueType fills clockwise contours: reversed, they fill by the positive rule.
    return CrossSection([c[::-1] + shift for c in contours if len(c) >= 3])


class _Font:
    """A font file: its HarfBuzz face for shaping, its fontTools glyph set for outlines."""

    def __init__(self, path: str) -> None:
        import uharfbuzz as hb
        from fontTools.ttLib import TTFont

        self.path = path
        self._tt = TTFont(path, fontNumber=0, lazy=True)
        self.units_per_em = self._tt["head"].unitsPerEm
        self._glyphs = self._tt.getGlyphSet()
        self._order = self._tt.getGlyphOrder()
        self._hb = hb.Font(hb.Face(hb.Blob.from_file_path(path)))
        whole = self._tt["head"].flags & 8  # whole pixels an em
        pixels = round(PIXELS) if whole else PIXELS
        self.step = pixels * 64 / self.units_per_em  # 26.6 steps a font unit
        # Placing (advances, offsets) is at the size asked for, not the rounded one.
        self.placing = PIXELS * 64 / self.units_per_em * METRIC_SCALE

    def steps(self, units) -> np.ndarray:
        """Font units in FreeType's 26.6 steps at the drawing size, rounded as it rounds."""
        scaled = np.asarray(units, float) * self.step
        return np.sign(scaled) * np.floor(np.abs(scaled) + 0.5)

    def shape(self, string: str, direction: str, script: str, language: str) -> list:
        """(glyph name, x advance, y advance, x offset, y offset) in font units."""
        import uharfbuzz as hb

        buffer = hb.Buffer()
        buffer.add_str(string)
        buffer.guess_segment_properties()
        if direction in ("ltr", "rtl", "ttb", "btt"):
            buffer.direction = direction
        if script:
            with contextlib.suppress(ValueError, TypeError):  # a tag HarfBuzz does not know
                buffer.script = script
        if language:
            buffer.language = language
        hb.shape(self._hb, buffer, {})
        return [
            (self._order[info.codepoint], p.x_advance, p.y_advance, p.x_offset, p.y_offset)
            for info, p in zip(buffer.glyph_infos, buffer.glyph_positions)
        ]

    def box(self, name: str):
        """The glyph's box in 26.6 steps, out to whole pixels (``None`` for a blank)."""
        from fontTools.pens.boundsPen import ControlBoundsPen

        pen = ControlBoundsPen(self._glyphs)
        self._glyphs[name].draw(pen)
        if pen.bounds is None:
            return None
        low, high = self.steps(pen.bounds[:2]), self.steps(pen.bounds[2:])
        return np.floor(low / 64) * 64, np.ceil(high / 64) * 64

    @functools.lru_cache(maxsize=4096)  # noqa: B019 - fonts live as long as the process
    def contours(self, name: str, pieces: int) -> tuple[np.ndarray, ...]:
        """The glyph's closed contours in 26.6 steps, curves cut into ``pieces`` each."""
        from fontTools.pens.recordingPen import DecomposingRecordingPen

        pen = DecomposingRecordingPen(self._glyphs)
        self._glyphs[name].draw(pen)
        steps = np.arange(1, pieces + 1) / pieces
        found, points = [], []
        for op, raw in pen.value:
            args = [None if a is None else self.steps(a) for a in raw]
            if op == "moveTo":
                points = [np.array(args[0], float)]
            elif op == "lineTo":
                points.append(np.array(args[0], float))
            elif op == "qCurveTo" and args[-1] is None:  # a contour of off-curve points only
                controls = [np.array(a, float) for a in args[:-1]]
                start = (controls[-1] + controls[0]) / 2
                points = [start, *_quadratics(start, [*controls, start], steps)]
            elif op == "qCurveTo":
                points.extend(_quadratics(points[-1], [np.array(a, float) for a in args], steps))
            elif op == "curveTo":
                p0 = points[-1]
                c1, c2, p1 = (np.array(a, float) for a in args)
                for t in steps:
                    u = 1 - t
                    points.append(u**3 * p0 + 3 * u * u * t * c1 + 3 * u * t * t * c2 + t**3 * p1)
            elif op in ("closePath", "endPath") and points:
                if len(points) > 1 and np.array_equal(points[0], points[-1]):
                    points.pop()
                found.append(np.array(points))
                points = []
        return tuple(found)


def _quadratics(start: np.ndarray, args: list[np.ndarray], steps: np.ndarray) -> list:
    """Points along a TrueType run of quadratic segments (implied on-curve points between
    consecutive off-curve ones)."""
    out = []
    p0 = start
    controls, end = args[:-1], args[-1]
    for i, c in enumerate(controls):
        p1 = end if i == len(controls) - 1 else (c + controls[i + 1]) / 2
        for t in steps:
            u = 1 - t
            out.append(u * u * p0 + 2 * u * t * c + t * t * p1)
        p0 = p1
    return out


@functools.lru_cache(maxsize=64)
def _font_file(pattern: str) -> str | None:
    """The file fontconfig picks for an OpenSCAD font name (``"Liberation Sans:style=Bold"``)."""
    binary = shutil.which("fc-match")
    if binary is None:
        return None
    done = subprocess.run(
        [binary, "-f", "%{file}", pattern], capture_output=True, text=True, timeout=30
    )
    return done.stdout.strip() or None


@functools.lru_cache(maxsize=16)
def _load(path: str) -> _Font:
    return _Font(path)


def _font(pattern: str, node: Node) -> _Font:
    path = _font_file(pattern)
    if path is None:
        raise InputFileError(
            f"text(): no font found for {pattern!r} (fontconfig's fc-match is needed; "
            "Debian: apt install fontconfig fonts-liberation2)",
            node.pos,
        )
    try:
        return _load(path)
    except Exception:
        raise InputFileError(f"text(): cannot read the font file {path}", node.pos) from None
