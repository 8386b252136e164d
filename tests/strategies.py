"""Hypothesis strategies for random box models with many exact contacts.

Coordinates are exact multiples of a step (1, 1/2 or 1/1000).  Each new
coordinate is either fresh or snapped to one already used on that axis, so
faces touch, cubes stack, edges and corners meet and heights tie often.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import strategies as st

from reeb_scad.contacts import touching_pairs

STEPS = {"integer": Fraction(1), "half": Fraction(1, 2), "millesimal": Fraction(1, 1000)}


@st.composite
def exact_boxes(draw, step: Fraction = Fraction(1), max_boxes: int = 8, extent: int = 5):
    """A list of boxes, each ((lo_x, lo_y, lo_z), (hi_x, hi_y, hi_z)) of Fractions."""
    units = int(extent / step)
    n = draw(st.integers(1, max_boxes))
    pool: list[list[Fraction]] = [[], [], []]
    boxes = []
    for _ in range(n):
        lo, hi = [], []
        for axis in range(3):
            used = pool[axis]
            if used and draw(st.booleans()):
                a = draw(st.sampled_from(used))
            else:
                a = step * draw(st.integers(0, units))
            if draw(st.booleans()) and [c for c in used if c > a]:
                b = draw(st.sampled_from([c for c in used if c > a]))
            else:
                b = a + step * draw(st.integers(1, max(1, units // 2)))
            used.extend([a, b])
            lo.append(a)
            hi.append(b)
        boxes.append((tuple(lo), tuple(hi)))
    return boxes


def no_thin_contacts(boxes: np.ndarray) -> bool:
    """No two boxes touch only along an edge or at a corner.

    There the manifold3d mesh decides the topology its own way, so mesh
    routes are compared with ours on such models only.
    """
    _, dims = touching_pairs(boxes)
    return not (dims < 2).any()


def to_array(boxes) -> np.ndarray:
    return np.array([[[float(c) for c in lo], [float(c) for c in hi]] for lo, hi in boxes])


def models(kind: str, max_boxes: int = 8):
    return exact_boxes(step=STEPS[kind], max_boxes=max_boxes).map(to_array)


def to_scad(boxes) -> str:
    """The boxes as OpenSCAD statements, in several equivalent spellings."""
    lines = []
    for k, (lo, hi) in enumerate(boxes):
        size = [b - a for a, b in zip(lo, hi)]
        if k % 3 == 0:
            lines.append(
                f"translate([{_dec(lo[0])}, {_dec(lo[1])}, {_dec(lo[2])}]) "
                f"cube([{_dec(size[0])}, {_dec(size[1])}, {_dec(size[2])}]);"
            )
        elif k % 3 == 1:
            centre = [(a + b) / 2 for a, b in zip(lo, hi)]
            lines.append(
                f"translate(v = [{', '.join(map(_dec, centre))}]) "
                f"{{ cube(size = [{', '.join(map(_dec, size))}], center = true); }}"
            )
        else:
            lines.append(
                f"union() translate([{_dec(lo[0])}, {_dec(lo[1])}]) "
                f"translate([0, 0, {_dec(lo[2])}]) cube([{', '.join(map(_dec, size))}]);"
            )
    return "\n".join(lines) + "\n"


def _dec(value: Fraction) -> str:
    """An exact decimal literal for a Fraction whose denominator divides a power of 10."""
    sign = "-" if value < 0 else ""
    value = abs(value)
    scale = 1
    while (value * scale).denominator != 1:
        scale *= 10
    digits = str(int(value * scale))
    places = len(str(scale)) - 1
    if places == 0:
        return sign + digits
    digits = digits.rjust(places + 1, "0")
    return f"{sign}{digits[:-places]}.{digits[-places:]}"


@st.composite
def framed_boxes(draw, max_frames: int = 4, max_cubes: int = 8, across: int = 1):
    """Square frames (four bars round a hole) of random sizes and heights, with cubes among them.

    Holes in cross-sections are rare in :func:`exact_boxes`; here most
    cross-sections have some, large and small, opened, closed and split as
    frames and cubes start and end.  Frames and cubes sit at multiples of
    ``1 / across`` across the plane and of 1 up, so contacts are exact; with
    ``across`` above 1 they less often meet at a corner.
    """
    boxes = []
    for _ in range(draw(st.integers(1, max_frames))):
        x, y = (draw(st.integers(0, 6 * across)) / across for _ in range(2))
        z = draw(st.integers(0, 6))
        w, h, t = draw(st.integers(3, 7)), draw(st.integers(3, 7)), draw(st.integers(1, 2))
        bottom, top = z, z + t
        boxes += [
            ((x, y, bottom), (x + w, y + 1, top)),
            ((x, y + h - 1, bottom), (x + w, y + h, top)),
            ((x, y, bottom), (x + 1, y + h, top)),
            ((x + w - 1, y, bottom), (x + w, y + h, top)),
        ]
    for _ in range(draw(st.integers(0, max_cubes))):
        x, y = (draw(st.integers(0, 10 * across)) / across for _ in range(2))
        z = draw(st.integers(0, 7))
        boxes.append(((x, y, z), (x + draw(st.integers(1, 2)), y + draw(st.integers(1, 2)), z + 1)))
    return np.array(boxes, float)
