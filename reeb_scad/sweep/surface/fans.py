"""How the boundary faces of a union of boxes join at a grid edge or vertex.

The boundary of a union of boxes is made of faces of the grid of distinct
coordinates.  Around a grid edge lie four cells; a face lies between two
cyclically consecutive cells when one is inside and the other outside.  With
two faces the surface passes straight or turns; with four (the cells inside
and outside alternate) two boxes meet only along that edge, and, because boxes
connect only through area, the faces pair up around each inside cell: the
surface is two sheets there, not one.  At a vertex, the faces joined through
the edges at that vertex form *fans*: each fan is one point of the surface.

The sweep needs this at a critical height t, on two layers of cells (just
below and just above t) around each vertex of the plane at t.  The table
below lists, for every arrangement of inside cells, which faces share a fan.
"""

from __future__ import annotations

import numpy as np

from reeb_scad.connectivity import UnionFind


def edge_pairs(inside: tuple[bool, bool, bool, bool]) -> list[tuple[int, int]]:
    """The faces joined at an edge, given its four cells in cyclic order.

    Face ``i`` lies between cells ``i`` and ``i + 1`` (mod 4).
    """
    present = [i for i in range(4) if inside[i] != inside[(i + 1) % 4]]
    if len(present) == 2:
        return [(present[0], present[1])]
    if len(present) == 4:
        # Alternating cells: pair the two faces of each inside cell.
        return [((i - 1) % 4, i) for i in range(4) if inside[i]]
    return []


# Quadrants of the plane around a vertex, and the half-edges leaving it.
SW, SE, NE, NW = range(4)
S, E, N, W = range(4)

# Around the vertical edge at a vertex, cells SW, SE, NE, NW in cyclic order
# have the walls on half-edges S, E, N, W between them.
_WALL_BETWEEN = (S, E, N, W)

# Slots of faces at a vertex of the plane at t: four horizontal faces (one per
# quadrant cell), four walls below and four walls above (one per half-edge).
H_SLOT = (0, 1, 2, 3)
BELOW_SLOT = (4, 5, 6, 7)
ABOVE_SLOT = (8, 9, 10, 11)

# The cells beside each half-edge in the plane (right then left, going out).
_BESIDE = {S: (SW, SE), E: (SE, NE), N: (NE, NW), W: (NW, SW)}


def _fan_table() -> np.ndarray:
    """(256, 12): for each arrangement of the 8 cells at a vertex, each face's fan or -1.

    Bits 0-3 of the code are the quadrants below t, bits 4-7 above.
    """
    table = np.full((256, 12), -1, np.int8)
    for code in range(256):
        below = [bool(code >> c & 1) for c in range(4)]
        above = [bool(code >> (4 + c) & 1) for c in range(4)]
        table[code] = _fans(below, above)
    return table


def _fans(below: list[bool], above: list[bool]) -> list[int]:
    """Each of the 12 face slots' fan at one vertex, -1 where there is no face."""
    fans = UnionFind()

    def join(cells, faces) -> None:
        for i, j in edge_pairs(tuple(cells)):
            fans.union(faces[j], faces[i])

    # The vertical edge below t and the one above.
    join(below, [BELOW_SLOT[w] for w in _WALL_BETWEEN])
    join(above, [ABOVE_SLOT[w] for w in _WALL_BETWEEN])
    # Each half-edge in the plane: cells (right below, left below, left
    # above, right above) have between them the wall below, the left cell's
    # horizontal face, the wall above and the right cell's face.
    for half, (right, left) in _BESIDE.items():
        join(
            [below[right], below[left], above[left], above[right]],
            [BELOW_SLOT[half], H_SLOT[left], ABOVE_SLOT[half], H_SLOT[right]],
        )
    present = [below[c] != above[c] for c in range(4)]
    present += [below[r] != below[lft] for r, lft in (_BESIDE[w] for w in range(4))]
    present += [above[r] != above[lft] for r, lft in (_BESIDE[w] for w in range(4))]
    roots: dict[int, int] = {}
    return [roots.setdefault(fans[s], len(roots)) if present[s] else -1 for s in range(12)]


FAN_TABLE = _fan_table()
