"""``text()`` as OpenSCAD 2021.01 draws it: fontconfig finds the font, HarfBuzz places
the glyphs, and FreeType loads their outlines.

Measured against Debian's OpenSCAD 2021.01, with its default font Liberation
Sans (``fonts-liberation2``) and with DejaVu Sans:

* the glyphs are loaded as OpenSCAD loads them: FreeType at 100000 26.6 units
  (100000/64 points) and 100 dpi, ``FT_LOAD_DEFAULT``, so hinted where the
  font hints at that size (DejaVu's points snap to whole pixels in y; Liberation
  Sans turns its hinting off); one 26.6 unit is ``size / 100000`` model units;
* HarfBuzz places the glyphs as ``hb_ft_font_create`` sets it up over that
  face: at FreeType's unrounded 2170.14 pixels an em, each advance FreeType's
  unhinted one rounded to 26.6 units; the glyph boxes that align the text are
  out to whole pixels; both are scaled by a further 1000/1024;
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
    """A font file: its HarfBuzz face for shaping, its FreeType face for outlines."""

    def __init__(self, path: str) -> None:
        import freetype
        import uharfbuzz as hb

        self.path = path
        self._ft = freetype.Face(path)
        self._ft.set_char_size(0, 100000, 100, 100)  # as OpenSCAD asks: 26.6 units, 100 dpi
        self._hinted = freetype.FT_LOAD_DEFAULT
        self.units_per_em = self._ft.units_per_EM
        # HarfBuzz places the glyphs as hb_ft_font_create sets it up over this face:
        # its scale from FreeType's, and FreeType's unhinted advances rounded to 26.6.
        self._unhinted = freetype.FT_LOAD_DEFAULT | freetype.FT_LOAD_NO_HINTING
        self._vertical = self._unhinted | freetype.FT_LOAD_VERTICAL_LAYOUT
        size = self._ft.size
        self._hb = hb.Font(hb.Font(hb.Face(hb.Blob.from_file_path(path))))
        self._hb.scale = tuple(
            (scale * self.units_per_em + (1 << 15)) >> 16 for scale in (size.x_scale, size.y_scale)
        )
        funcs = hb.FontFuncs()
        funcs.set_glyph_h_advance_func(self._h_advance, None)
        funcs.set_glyph_v_advance_func(self._v_advance, None)
        self._hb.funcs = funcs
        #: Placing (advances and offsets, in 26.6 units) to model units a unit of size.
        self.placing = METRIC_SCALE

    def _h_advance(self, font, glyph: int, data) -> int:
        return (self._ft.get_advance(glyph, self._unhinted) + (1 << 9)) >> 10

    def _v_advance(self, font, glyph: int, data) -> int:
        return (-self._ft.get_advance(glyph, self._vertical) + (1 << 9)) >> 10

    def shape(self, string: str, direction: str, script: str, language: str) -> list:
        """(glyph index, x advance, y advance, x offset, y offset) in 26.6 units."""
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
            (info.codepoint, p.x_advance, p.y_advance, p.x_offset, p.y_offset)
            for info, p in zip(buffer.glyph_infos, buffer.glyph_positions)
        ]

    def _outline(self, glyph: int):
        """The glyph's outline as FreeType loads it for OpenSCAD: hinted, in 26.6 units."""
        self._ft.load_glyph(glyph, self._hinted)
        return self._ft.glyph.outline

    @functools.lru_cache(maxsize=4096)  # noqa: B019 - fonts live as long as the process
    def box(self, glyph: int):
        """The glyph's control box in 26.6 units, out to whole pixels (``None`` for a
        blank), as ``FT_Glyph_Get_CBox`` with ``FT_GLYPH_BBOX_GRIDFIT`` gives it."""
        points = np.array(self._outline(glyph).points, float).reshape(-1, 2)
        if not len(points):
            return None
        return np.floor(points.min(axis=0) / 64) * 64, np.ceil(points.max(axis=0) / 64) * 64

    @functools.lru_cache(maxsize=4096)  # noqa: B019 - fonts live as long as the process
    def contours(self, glyph: int, pieces: int) -> tuple[np.ndarray, ...]:
        """The glyph's closed contours in 26.6 units, as ``FT_Outline_Decompose`` walks
        them (implied on-curve points in its integer arithmetic), each curve cut into
        ``pieces``."""
        steps = np.arange(1, pieces + 1) / pieces
        found: list[np.ndarray] = []
        points: list[np.ndarray] = []

        def close() -> None:
            if len(points) > 1 and np.array_equal(points[0], points[-1]):
                points.pop()
            if points:
                found.append(np.array(points))

        def move_to(to, _):
            close()
            points.clear()
            points.append(np.array([to.x, to.y], float))

        def line_to(to, _):
            points.append(np.array([to.x, to.y], float))

        def conic_to(c, to, _):
            p0, c1, p1 = points[-1], np.array([c.x, c.y], float), np.array([to.x, to.y], float)
            points.extend((1 - t) ** 2 * p0 + 2 * (1 - t) * t * c1 + t * t * p1 for t in steps)

        def cubic_to(c1, c2, to, _):
            p0 = points[-1]
            c1, c2 = np.array([c1.x, c1.y], float), np.array([c2.x, c2.y], float)
            p1 = np.array([to.x, to.y], float)
            points.extend(
                (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * c1 + 3 * (1 - t) * t * t * c2 + t**3 * p1
                for t in steps
            )

        self._outline(glyph).decompose(None, move_to, line_to, conic_to, cubic_to)
        close()
        return tuple(found)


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
