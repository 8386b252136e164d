"""2D DXF drawings, read as OpenSCAD 2021.01 reads them (``import``, and ``file=``
of the extrusions).

ezdxf reads the file; what becomes of its entities follows OpenSCAD's own
reader:

- every entity of the chosen ``layer`` (all layers when none is given),
  blocks placed by ``INSERT`` included, becomes line segments: ``LINE`` and
  ``LWPOLYLINE`` as they are (bulges are not arcs there), ``CIRCLE`` and
  ``ARC`` cut into OpenSCAD's fragments of their scaled radius
  (:func:`~reeb_scad.mesh.tessellation.fragments` of ``$fn``, ``$fs``, ``$fa``),
  arcs into that share of them, rounded up; the rest (``POLYLINE``,
  ``SPLINE``, ``ELLIPSE``, ...) is skipped with OpenSCAD's warning;
- each point is moved by ``-origin`` and multiplied by ``scale``, then put on
  OpenSCAD's grid of 2^-10 (or on a point already seen in a cell next to
  it), so that ends drawn a rounding apart meet;
- segments are joined into paths end to end, and a path that does not come
  back to its start is closed by a straight side, as OpenSCAD closes it;
- the paths make a shape by the even-odd rule, as OpenSCAD's Clipper
  sanitising makes it.

One difference is known: OpenSCAD twists a drawing under ``linear_extrude``
as its paths are, unsanitised (each path reversed, every one taken as an
outer outline), so a twisted extrusion of a DXF drawing may split its side
quads along the other diagonal than ours: the same vertices, a slightly
different surface between them.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from reeb_scad.errors import BadValueError, SourcePos
from reeb_scad.mesh.tessellation import fragments

#: The grid OpenSCAD 2021.01 puts a DXF drawing's points on: 2^-10, as its exports
#: show (a point at y = 3.4641016 comes out at 3547/1024 = 3.46387).
GRID_COARSE = 2.0**-10


class _SnapGrid:
    """OpenSCAD's ``Grid2d``: a point goes to the nearest multiple of :data:`GRID_COARSE`,
    or to the nearest cell next to it that holds a point already."""

    def __init__(self) -> None:
        self.points: list[tuple[float, float]] = []
        self._cells: dict[tuple[int, int], int] = {}

    def index(self, x: float, y: float) -> int:
        ix, iy = _round_half_away(x / GRID_COARSE), _round_half_away(y / GRID_COARSE)
        if (ix, iy) not in self._cells:
            best, dist = (ix, iy), 10
            for jx in (ix - 1, ix, ix + 1):
                for jy in (iy - 1, iy, iy + 1):
                    d = abs(ix - jx) + abs(iy - jy)
                    if (jx, jy) in self._cells and d < dist:
                        best, dist = (jx, jy), d
            ix, iy = best
        cell = (ix, iy)
        if cell not in self._cells:
            self._cells[cell] = len(self.points)
            self.points.append((ix * GRID_COARSE, iy * GRID_COARSE))
        return self._cells[cell]


def _round_half_away(x: float) -> int:
    """C's ``round``: halves go away from zero."""
    return int(math.floor(x + 0.5)) if x >= 0 else -int(math.floor(-x + 0.5))


def dxf_loops(
    path: Path,
    layer: str | None,
    origin: tuple[float, float],
    scale: float,
    resolution: tuple[float, float, float],
    pos: SourcePos | None,
    warn,
) -> list[np.ndarray]:
    """The closed paths of the drawing, each an (n, 2) array (see the module docstring).

    ``resolution`` is ``($fn, $fs, $fa)``; ``warn(message, pos)`` is told of
    entities OpenSCAD does not read either.
    """
    import ezdxf

    try:
        document = ezdxf.readfile(str(path))
    except (OSError, ezdxf.DXFError) as exc:
        raise BadValueError(f"import(): cannot read the DXF file {path}: {exc}", pos) from None
    grid = _SnapGrid()
    segments: list[tuple[int, int]] = []

    def add(points, closed: bool = False) -> None:
        ids = [grid.index((x - origin[0]) * scale, (y - origin[1]) * scale) for x, y in points]
        if closed:
            ids.append(ids[0])
        segments.extend((a, b) for a, b in zip(ids, ids[1:]) if a != b)

    unsupported: dict[str, int] = {}
    entities = list(document.modelspace())
    while entities:
        entity = entities.pop(0)
        kind = entity.dxftype()
        if kind == "INSERT":  # a block placed: its entities, moved into place
            entities[:0] = list(entity.virtual_entities())
            continue
        if layer is not None and entity.dxf.get("layer", "0") != layer:
            continue
        if kind == "LINE":
            add([_xy(entity.dxf.start), _xy(entity.dxf.end)])
        elif kind == "LWPOLYLINE":
            add([_xy(p) for p in entity.vertices_in_wcs()], entity.closed)
        elif kind in ("CIRCLE", "ARC"):
            add(_round(entity, kind, resolution, scale))
        elif kind not in _IGNORED:
            unsupported[kind] = unsupported.get(kind, 0) + 1
            if kind == "POLYLINE":  # OpenSCAD reads its parts as entities of their own
                for part in ("VERTEX", "SEQEND"):
                    count = len(entity.vertices) if part == "VERTEX" else 1
                    unsupported[part] = unsupported.get(part, 0) + count
    for kind, count in sorted(unsupported.items()):
        warn(f"Unsupported DXF Entity '{kind}' ({count}) in \"{path}\".", pos)
    return _paths(np.asarray(grid.points, float).reshape(-1, 2), segments)


def _round(entity, kind: str, resolution, scale: float) -> list[tuple[float, float]]:
    """A circle's or an arc's points, with OpenSCAD's own angle arithmetic."""
    (cx, cy), r = _xy(entity.dxf.center), float(entity.dxf.radius)
    n = fragments(r * scale, *resolution)  # the radius as drawn, scaled
    if kind == "CIRCLE":
        angles = [(2 * math.pi * i) / n for i in range(n + 1)]
    else:
        start, stop = float(entity.dxf.start_angle), float(entity.dxf.end_angle)
        while start > stop:
            stop += 360.0
        n = math.ceil(n * (stop - start) / 360)
        angles = [(start + ((stop - start) * i) / n) * math.pi / 180.0 for i in range(n + 1)]
    return [(math.cos(a) * r + cx, math.sin(a) * r + cy) for a in angles]


def dxf_shape(node, warn):
    """The cross-section of a node that reads a DXF drawing (``import``, or an
    extrusion's ``file=``), from its ``file``, ``layer``, ``origin`` and ``scale``."""
    from manifold3d import CrossSection

    from reeb_scad.mesh.planar import fixed_point
    from reeb_scad.mesh.shapes import file_of
    from reeb_scad.mesh.tessellation import parameters
    from reeb_scad.values import is_number, to_float

    layer = node.param("layer")
    layer = str(layer) if isinstance(layer, str) and layer else None
    origin = node.param("origin")
    if not (isinstance(origin, tuple) and len(origin) >= 2 and all(map(is_number, origin[:2]))):
        origin = (0, 0)
    scale = node.param("scale")  # linear_extrude's is its own [x, y]: x scales the drawing
    if isinstance(scale, tuple) and scale:
        scale = scale[0]
    scale = to_float(scale) if is_number(scale) else 1.0
    loops = dxf_loops(
        file_of(node),
        layer,
        (to_float(origin[0]), to_float(origin[1])),
        scale,
        parameters(node),
        node.pos,
        warn,
    )
    return fixed_point(CrossSection.even_odd(loops)) if loops else CrossSection()


# Entities that draw nothing OpenSCAD reads as outline: text, dimensions, hatches.
_IGNORED = {"TEXT", "MTEXT", "DIMENSION", "HATCH", "POINT", "VIEWPORT", "ATTDEF", "ATTRIB"}


def _xy(point) -> tuple[float, float]:
    return float(point[0]), float(point[1])


def _paths(points: np.ndarray, segments: list[tuple[int, int]]) -> list[np.ndarray]:
    """The segments joined end to end into paths, each closed, as OpenSCAD joins them.

    Open paths first, each from a point that ends one segment only, then
    loops from what is left; at a point, a path goes on along the first
    segment there not yet taken.  OpenSCAD then closes every open path
    (its two ends joined by a straight side): a profile drawn to the axis
    of a ``rotate_extrude`` without its side on the axis is still a shape.
    """
    at: dict[int, list[int]] = {}
    for k, (a, b) in enumerate(segments):
        at.setdefault(a, []).append(k)
        at.setdefault(b, []).append(k)
    taken = [False] * len(segments)

    def walk(start: int, k: int) -> list[int]:
        path, here = [start], start
        while k is not None:
            taken[k] = True
            a, b = segments[k]
            here = b if a == here else a
            path.append(here)
            k = next((j for j in at[here] if not taken[j]), None)
        return path

    paths = []
    for point, ks in at.items():
        if len(ks) == 1 and not taken[ks[0]]:
            paths.append(walk(point, ks[0]))
    for k, (a, _) in enumerate(segments):
        if not taken[k]:
            paths.append(walk(a, k))
    loops = []
    for path in paths:
        if len(path) > 1 and path[0] == path[-1]:
            path = path[:-1]
        if len(path) >= 3:
            loops.append(points[path])
    return loops
