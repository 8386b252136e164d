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


# -- CSG programs of cubes ---------------------------------------------------------------------

#: Transforms that keep boxes boxes, as a program writes them.
QUARTER_TURNS = (
    "rotate([90, 0, 0])",
    "rotate([0, 90, 0])",
    "rotate([0, 0, -90])",
    "rotate([180, 0, 90])",
    "rotate(90, [1, 0, 0])",
    "rotate(a = 180)",
    "rotate(270, v = [0, 1, 0])",
    "mirror([1, 0, 0])",
    "mirror([0, 1, 0])",
    "mirror([0, 0, 1])",
    "mirror([1, 1, 0])",
    "scale([2, 1, 1])",
    "scale([1, -1, 0.5])",
    "scale(-1)",
    "multmatrix([[0, 0, 1, 1], [1, 0, 0, 0], [0, -2, 0, 0.5]])",
)


@st.composite
def csg_programs(draw, max_cubes: int = 6, extent: int = 4, transforms: bool = True):
    """A random OpenSCAD program: unions, differences and intersections of cubes.

    Corners are halves on a small grid (so faces coincide, boxes stack and
    heights tie often); subtrees are turned, mirrored and scaled by maps that
    keep boxes boxes, and moved by halves.  Every value is exact in float64.
    """
    budget = [draw(st.integers(1, max_cubes))]
    pool: list[set] = [set(), set(), set()]  # corners used, per axis: faces meet often

    def coordinate() -> str:
        return _dec(Fraction(draw(st.integers(-extent, 2 * extent)), 2))

    def span(axis: int, big: bool) -> tuple[Fraction, Fraction]:
        used = sorted(pool[axis])
        if big:
            lo, hi = (
                Fraction(draw(st.integers(-1, 1))),
                Fraction(draw(st.integers(extent - 1, extent + 1))),
            )
        elif len(used) > 1 and draw(st.integers(0, 2)):
            lo = draw(st.sampled_from(used[:-1]))
            higher = [u for u in used if u > lo]
            hi = (
                draw(st.sampled_from(higher))
                if draw(st.booleans())
                else lo + Fraction(draw(st.integers(1, 2 * extent)), 2)
            )
        else:
            lo = Fraction(draw(st.integers(-1, 2 * extent)), 2)
            hi = lo + Fraction(draw(st.integers(1, 2 * extent)), 2)
        pool[axis].update((lo, hi))
        return lo, hi

    def cube(big: bool = False) -> str:
        budget[0] -= 1
        lo, hi = zip(*(span(axis, big) for axis in range(3)))
        size = [b - a for a, b in zip(lo, hi)]
        if draw(st.integers(0, 3)) == 0:  # centred
            centre = [(a + b) / 2 for a, b in zip(lo, hi)]
            call = f"cube([{', '.join(map(_dec, size))}], center = true)"
            return f"translate([{', '.join(map(_dec, centre))}]) {call};"
        return f"translate([{', '.join(map(_dec, lo))}]) cube([{', '.join(map(_dec, size))}]);"

    def pierced() -> str:
        """A plate with holes that go exactly through, or beyond, or stop inside it."""
        budget[0] -= 1
        thin = draw(st.integers(0, 2))
        lo = [Fraction(draw(st.integers(-1, 1)), 2) for _ in range(3)]
        hi = [a + Fraction(draw(st.integers(4, 2 * extent)), 2) for a in lo]
        hi[thin] = lo[thin] + Fraction(draw(st.integers(1, 2)), 2)
        holes = []
        for _ in range(draw(st.integers(1, 3))):
            budget[0] -= 1
            a = [draw(st.sampled_from([x + Fraction(1, 2), x + 1])) for x in lo]
            b = [
                draw(st.sampled_from([y - Fraction(1, 2), y - 1, x + Fraction(3, 2)]))
                for x, y in zip(lo, hi)
            ]
            a[thin], b[thin] = draw(
                st.sampled_from(
                    [
                        (lo[thin], hi[thin]),
                        (lo[thin] - 1, hi[thin] + 1),
                        (lo[thin], hi[thin] - Fraction(1, 4)),
                    ]
                )
            )
            if all(x < y for x, y in zip(a, b)):
                size = [y - x for x, y in zip(a, b)]
                holes.append(
                    f"translate([{', '.join(map(_dec, a))}]) cube([{', '.join(map(_dec, size))}]);"
                )
        size = ", ".join(_dec(y - x) for x, y in zip(lo, hi))
        plate = f"translate([{', '.join(map(_dec, lo))}]) cube([{size}]);"
        return f"difference() {{ {plate} {' '.join(holes)} }}"

    def tree(depth: int) -> str:
        if budget[0] <= 1 or depth > 3 or draw(st.integers(0, 2)) == 0:
            text = cube()
        elif draw(st.integers(0, 3)) == 0:
            text = pierced()
        else:
            operation = draw(st.sampled_from(["union", "difference", "difference", "intersection"]))
            parts = [cube(big=True)] if operation == "difference" and draw(st.booleans()) else []
            for _ in range(draw(st.integers(2, 3)) - len(parts)):
                if budget[0] <= 0:
                    break
                parts.append(tree(depth + 1))
            text = f"{operation}() {{ {' '.join(parts)} }}"
        if transforms and draw(st.integers(0, 3)) == 0:
            turn = draw(st.sampled_from(QUARTER_TURNS))
            text = f"translate([{coordinate()}, {coordinate()}, 0]) {turn} {text}"
        return text

    statements = []
    while budget[0] > 0:
        statements.append(tree(0))
    return "\n".join(statements) + "\n"
