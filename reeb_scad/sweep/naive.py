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

import numpy as np

from reeb_scad.graph import RawGraph


def naive_reeb(boxes: np.ndarray, axis: int = 2) -> RawGraph:
    """Algorithm 1 of the paper on ``boxes`` (shape (n, 2, 3)) along ``axis``."""
    plane_axes = [a for a in range(3) if a != axis]
    lo = boxes[:, 0, :].tolist()
    hi = boxes[:, 1, :].tolist()
    n = len(lo)
    heights = sorted({c[axis] for c in lo} | {c[axis] for c in hi})
    gaps = [b - a for a, b in zip(heights, heights[1:])]
    eps = min(gaps) / 2 if gaps else 0.5

    raw = RawGraph()

    def vertex(component: list[int], y: float) -> int:
        box = component[0]
        point = [(lo[box][a] + hi[box][a]) / 2 for a in range(3)]
        point[axis] = y
        return raw.add_node(y, tuple(point))

    def components(plane: float) -> list[list[int]]:
        """Components of the boxes cut by the plane, testing every pair."""
        cut = [i for i in range(n) if lo[i][axis] < plane < hi[i][axis]]
        parent = {i: i for i in cut}

        def find(i: int) -> int:
            while parent[i] != i:
                parent[i] = parent[parent[i]]
                i = parent[i]
            return i

        for k, i in enumerate(cut):
            for j in cut[k + 1 :]:
                if _collide(lo[i], hi[i], lo[j], hi[j], plane_axes):
                    parent[find(i)] = find(j)
        grouped: dict[int, list[int]] = {}
        for i in cut:
            grouped.setdefault(find(i), []).append(i)
        return list(grouped.values())

    previous: dict[int, int] = {}  # the frontier: box -> vertex
    for y in heights:
        frontier: dict[int, int] = {}
        above, below = components(y + eps), components(y - eps)
        below_of = {m: k for k, c in enumerate(below) for m in c}
        above_of = {m: k for k, c in enumerate(above) for m in c}
        for component in above:
            sources = sorted({below_of[m] for m in component if m in below_of})
            if not sources:
                v = vertex(component, y)
            elif len(sources) == 1:
                v = previous[below[sources[0]][0]]
            else:
                v = vertex(component, y)
                raw.arcs.extend((previous[below[s][0]], v) for s in sources)
            for m in component:
                frontier[m] = v
        for component in below:
            targets = sorted({above_of[m] for m in component if m in above_of})
            if not targets:
                v = vertex(component, y)
                raw.arcs.append((previous[component[0]], v))
            elif len(targets) > 1:
                v = vertex(component, y)
                raw.arcs.append((previous[component[0]], v))
                for t in targets:
                    for m in above[t]:
                        frontier[m] = v
        previous = frontier
    return raw


def _collide(lo_a, hi_a, lo_b, hi_b, plane_axes) -> bool:
    """Rectangles in the plane meet along a segment or an area (not only a corner)."""
    u, v = plane_axes
    du = min(hi_a[u], hi_b[u]) - max(lo_a[u], lo_b[u])
    dv = min(hi_a[v], hi_b[v]) - max(lo_a[v], lo_b[v])
    return du >= 0 and dv >= 0 and (du > 0 or dv > 0)
