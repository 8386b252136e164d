"""A brute-force Reeb graph of the boundary surface on the compressed 3D grid.

Independent of the sweep (no tables, no loop keys, no groups): every cell of
the grid of distinct x, y, z values is inside or outside.  The surface is the
set of grid faces between an inside and an outside cell.  At every grid edge
the faces around it are paired (two faces: joined; four: joined around each
inside cell, so boxes meeting only along the edge stay apart), and at every
grid vertex the faces joined through its edges form one point of the surface.

Slab k's components are its walls joined across vertical edges; the level
set at height k is its horizontal faces and every face reaching it, joined
where they share a point of the surface there.  A slab component is an arc
from the level component under it to the one over it; the shared graph model
then removes regular nodes.
"""

from __future__ import annotations

import itertools

import networkx as nx
import numpy as np
from oracle import grid_inside

from reeb_scad.graph import RawGraph, build_graph


class _Sets:
    def __init__(self) -> None:
        self.parent: dict = {}

    def find(self, a):
        self.parent.setdefault(a, a)
        while self.parent[a] != a:
            self.parent[a] = self.parent[self.parent[a]]
            a = self.parent[a]
        return a

    def union(self, a, b) -> None:
        self.parent[self.find(a)] = self.find(b)


def surface_oracle_graph(boxes, axis: int = 2) -> nx.MultiDiGraph:
    boxes = np.asarray(boxes, dtype=np.float64)
    coords, inside, order = grid_inside(boxes, axis)
    padded = np.zeros([s + 2 for s in inside.shape], bool)
    padded[1:-1, 1:-1, 1:-1] = inside

    def cell_in(c) -> bool:
        return bool(padded[c[0] + 1, c[1] + 1, c[2] + 1])

    shape = inside.shape
    # A face normal to axis d at grid point g separates cell g - e_d from g.
    # An edge along d at grid point g runs from g to g + e_d.
    pairs_at_edge = []  # (edge direction, grid point, face, face)
    for d in range(3):
        d1, d2 = [a for a in range(3) if a != d]
        ranges = [range(shape[a] + 1) for a in range(3)]
        ranges[d] = range(shape[d])
        for g in itertools.product(*ranges):
            cells, faces = [], []
            for o1, o2 in ((-1, -1), (0, -1), (0, 0), (-1, 0)):
                c = list(g)
                c[d1] += o1
                c[d2] += o2
                cells.append(tuple(c))
            for i in range(4):
                a, b = cells[i], cells[(i + 1) % 4]
                normal = next(x for x in range(3) if a[x] != b[x])
                faces.append((normal, max(a, b, key=lambda c: c[normal])))
            inn = [cell_in(c) for c in cells]
            present = [i for i in range(4) if inn[i] != inn[(i + 1) % 4]]
            if len(present) == 2:
                pairs_at_edge.append((d, g, faces[present[0]], faces[present[1]]))
            elif len(present) == 4:
                for i in range(4):
                    if inn[i]:
                        pairs_at_edge.append((d, g, faces[(i - 1) % 4], faces[i]))

    # Points of the surface at grid vertices: (vertex, face) joined through edges.
    points = _Sets()
    for d, g, f1, f2 in pairs_at_edge:
        end = list(g)
        end[d] += 1
        for v in (g, tuple(end)):
            points.union((v, f1), (v, f2))

    def face_vertices(face):
        normal, g = face
        others = [a for a in range(3) if a != normal]
        for o1, o2 in itertools.product((0, 1), repeat=2):
            v = list(g)
            v[others[0]] += o1
            v[others[1]] += o2
            yield tuple(v)

    faces = {f for _, _, f1, f2 in pairs_at_edge for f in (f1, f2)}
    # Level sets: faces touching height index k joined through shared points.
    levels = _Sets()
    slabs = _Sets()
    for face in faces:
        for v in face_vertices(face):
            if face[0] == 2 or v[2] in (face[1][2], face[1][2] + 1):
                levels.union(("face", face, v[2]), ("point", points.find((v, face))))
    for d, _g, f1, f2 in pairs_at_edge:
        if d == 2:  # a vertical edge: walls joined inside slab g[2]
            slabs.union(f1, f2)

    raw = RawGraph()
    nodes: dict = {}

    def node(face, k):
        root = levels.find(("face", face, k))
        if root not in nodes:
            p = [0.0, 0.0, 0.0]
            normal, g = face
            for a in range(2):
                p[order[a]] = float(coords[a][min(g[a], shape[a] - 1)])
            p[order[2]] = float(coords[2][k])
            nodes[root] = raw.add_node(float(coords[2][k]), tuple(p))
        return nodes[root]

    for face in sorted(faces):
        if face[0] == 2:
            node(face, face[1][2])
    arcs_seen = set()
    for face in sorted(faces):
        if face[0] == 2:
            continue
        k = face[1][2]
        loop = slabs.find(face)
        if loop in arcs_seen:
            continue
        arcs_seen.add(loop)
        raw.arcs.append((node(face, k), node(face, k + 1)))
    return build_graph(raw, axis="xyz"[axis], domain="surface", method="oracle")
