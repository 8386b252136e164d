"""The paper's Algorithm 1, transcribed faithfully, for comparison and benchmarks.

At each distinct box bottom or top y it intersects every box with the planes
y - eps and y + eps (eps: half the smallest gap between critical heights),
finds the components of each plane's rectangles by testing all pairs, and
links a component above to the components below that share a box with it,
carrying a *frontier* (box -> graph vertex its path started from) upward.

Known blind spot, kept on purpose: when no box spans y, components on either
side share no box, so two cubes stacked face to face come out as two
separate min -> max pieces (and ``kissing_torus`` as four).  The exact
answer is :func:`reeb_scad.sweep.solid.sweep_solid`.  Cost: O(n^3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from reeb_scad.axes import plane_axes
from reeb_scad.connectivity import UnionFind
from reeb_scad.graph import RawGraph


def naive_reeb(boxes: np.ndarray, axis: int = 2) -> RawGraph:
    """Algorithm 1 of the paper on ``boxes`` (shape (n, 2, 3)) along ``axis``.

    Examples
    --------
    Two cubes stacked face to face: the blind spot makes them two pieces.

    >>> boxes = np.array([[[0, 0, 0], [1, 1, 1]], [[0, 0, 1], [1, 1, 2]]], float)
    >>> raw = naive_reeb(boxes)
    >>> raw.heights, len(raw.arcs)
    ([0.0, 1.0, 1.0, 2.0], 2)
    """
    plane = plane_axes(axis)
    lo = boxes[:, 0, :].tolist()
    hi = boxes[:, 1, :].tolist()
    heights = sorted({c[axis] for c in lo} | {c[axis] for c in hi})
    gaps = [b - a for a, b in zip(heights, heights[1:])]
    eps = min(gaps) / 2 if gaps else 0.5
    raw = RawGraph()
    previous: dict[int, int] = {}  # the frontier: box -> vertex
    for y in heights:
        above = _components(lo, hi, axis, plane, y + eps)
        below = _components(lo, hi, axis, plane, y - eps)
        previous = _link(raw, _Cut(lo, hi, axis, y), above, below, previous)
    return raw


def _components(lo, hi, axis: int, plane, height: float) -> list[list[int]]:
    """Components of the boxes cut by the plane at ``height``, testing every pair."""
    cut = [i for i in range(len(lo)) if lo[i][axis] < height < hi[i][axis]]
    sets = UnionFind()
    for i in cut:
        sets.find(i)
    for k, i in enumerate(cut):
        for j in cut[k + 1 :]:
            if _collide(lo[i], hi[i], lo[j], hi[j], plane):
                sets.union(j, i)
    return sets.to_sets()


@dataclass(frozen=True)
class _Cut:
    """The boxes and the height the components were cut at."""

    lo: list
    hi: list
    axis: int
    y: float

    def vertex(self, raw: RawGraph, component: list[int]) -> int:
        """A new graph vertex at this height, at the centre of the component's first box."""
        box = component[0]
        point = [(self.lo[box][a] + self.hi[box][a]) / 2 for a in range(3)]
        point[self.axis] = self.y
        return raw.add_node(self.y, tuple(point))


def _link(raw: RawGraph, at: _Cut, above, below, previous: dict[int, int]) -> dict[int, int]:
    """Vertices and arcs at one height from the components just above and just
    below, linked through the boxes they share; the new frontier."""
    frontier: dict[int, int] = {}
    below_of = {m: k for k, c in enumerate(below) for m in c}
    above_of = {m: k for k, c in enumerate(above) for m in c}
    for component in above:
        sources = sorted({below_of[m] for m in component if m in below_of})
        if not sources:
            v = at.vertex(raw, component)
        elif len(sources) == 1:
            v = previous[below[sources[0]][0]]
        else:
            v = at.vertex(raw, component)
            raw.arcs.extend((previous[below[s][0]], v) for s in sources)
        for m in component:
            frontier[m] = v
    for component in below:
        targets = sorted({above_of[m] for m in component if m in above_of})
        if not targets:
            v = at.vertex(raw, component)
            raw.arcs.append((previous[component[0]], v))
        elif len(targets) > 1:
            v = at.vertex(raw, component)
            raw.arcs.append((previous[component[0]], v))
            for t in targets:
                for m in above[t]:
                    frontier[m] = v
    return frontier


def _collide(lo_a, hi_a, lo_b, hi_b, plane_axes) -> bool:
    """Rectangles in the plane meet along a segment or an area (not only a corner)."""
    u, v = plane_axes
    du = min(hi_a[u], hi_b[u]) - max(lo_a[u], lo_b[u])
    dv = min(hi_a[v], hi_b[v]) - max(lo_a[v], lo_b[v])
    return du >= 0 and dv >= 0 and (du > 0 or dv > 0)
