"""The boundary loops of the swept cross-section, kept from one height to the next.

Each loop is a cyclic sequence of oriented segments (covered side on the
left) in a :mod:`~reeb_scad.sweep.surface.sequences` tree, whose root carries the
loop's number; every segment is also filed by the line it lies on, so the
segment through a point is found by bisection.

At a height the cross-section changes only inside windows
(:mod:`reeb_scad.sweep.surface.window`).  A loop with a chain below t in a level
component that has a face is *touched*: it is cut where those chains cross
the windows' edges, they are dropped, and the parts between (which do not
change, chains without a face included) are joined again with the chains
above t that have a face, in the order the crossings give.  Faces meet the
same crossings below and above: a chain through a crossing is the same on
both sides unless a face meets it.  No other loop is looked at, so a height
costs the size of its windows and a logarithm per crossing, however long
the loops are.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from dataclasses import dataclass, field

from reeb_scad.connectivity import UnionFind
from reeb_scad.sweep.surface.sequences import (
    Node,
    at,
    build,
    cut,
    insert_after,
    items,
    join,
    position,
    root_of,
)
from reeb_scad.sweep.surface.window import Chain, WindowLevel

Point = tuple[float, float]


def _line(x0: float, y0: float, x1: float, y1: float) -> tuple[tuple[int, float], float, float]:
    """The line a segment lies on, and its extent along it (low, high)."""
    if y0 == y1:
        return (0, y0), min(x0, x1), max(x0, x1)
    return (1, x0), min(y0, y1), max(y0, y1)


class Boundary:
    """The loops of the cross-section between two heights of the sweep."""

    def __init__(self) -> None:
        self.lines: dict[tuple[int, float], tuple[list[float], list[Node]]] = {}
        self.loops = 0  # loop numbers handed out

    # The segments filed by line: their low ends sorted, and their nodes.
    def _file(self, node: Node) -> None:
        key, low, _ = _line(*node.item)
        node.filed = (key, low)
        starts, nodes = self.lines.setdefault(key, ([], []))
        at = bisect_right(starts, low)
        starts.insert(at, low)
        nodes.insert(at, node)

    def _unfile(self, node: Node) -> None:
        key, low = node.filed
        starts, nodes = self.lines[key]
        at = bisect_left(starts, low)
        while nodes[at] is not node:
            at += 1
        del starts[at], nodes[at]
        if not starts:
            del self.lines[key]

    def _along(self, a: Point, b: Point) -> Node:
        """The segment holding the stretch of the boundary from ``a`` towards ``b``."""
        key, _, _ = _line(*a, *b)
        coordinate = a[0] if key[0] == 0 else a[1]
        forward = (b[0] if key[0] == 0 else b[1]) > coordinate
        starts, nodes = self.lines[key]
        at = (bisect_right if forward else bisect_left)(starts, coordinate) - 1
        node = nodes[at]
        _, low, high = _line(*node.item)
        if not (low <= coordinate < high if forward else low < coordinate <= high):
            raise AssertionError(f"no boundary segment from {a} towards {b}")
        return node

    def _split(self, node: Node, p: Point) -> tuple[Node, Node]:
        """The segments ending and starting at ``p``, cutting ``node`` there if needed."""
        x0, y0, x1, y1 = node.item
        if (x1, y1) == p:
            return node, _next(node)
        if (x0, y0) == p:
            return _previous(node), node
        self._unfile(node)
        node.item = (x0, y0, *p)
        after = Node((*p, x1, y1))
        self._file(node)
        self._file(after)
        insert_after(node, after)
        return node, after

    def _crossing(self, p: Point, inward: Point) -> tuple[Node, Node]:
        """The segments ending and starting at the crossing ``p`` of a window's edge,
        whose chain runs from ``p`` towards ``inward`` (or arrives from it)."""
        return self._split(self._along(p, inward), p)

    def root_of(self, chain: Chain) -> Node:
        """The root of the sequence of the loop a chain below t lies on."""
        return root_of(self._along(chain.points[0], chain.points[1]))

    def _new_loop(self, parts: list[Node]) -> int:
        """A new loop of the sequences ``parts`` one after another; its number."""
        root = None
        for part in parts:
            root = join(root, part)
        root.loop = self.loops
        self.loops += 1
        return root.loop

    def _chain_tree(self, chain: Chain) -> Node:
        """A chain's segments as a sequence, filed by line."""
        pts = chain.points
        nodes = [Node((*pts[k], *pts[k + 1])) for k in range(len(pts) - 1)]
        for node in nodes:
            self._file(node)
        return build(nodes)

    def _drop(self, root: Node | None) -> None:
        """Unfile the segments of a sequence no longer on the boundary."""
        for node in items(root):
            self._unfile(node)

    def add_rectangle(self, x0: float, y0: float, x1: float, y1: float) -> int:
        """A new loop round a rectangle that touches nothing; its number."""
        corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]
        return self._new_loop([self._chain_tree(Chain(1, corners, None, None, -1))])

    def remove_rectangle(self, x0: float, y0: float, x1: float, y1: float) -> int:
        """Drop the loop round a rectangle that touches nothing; its number."""
        root = root_of(self._along((x0, y0), (x1, y0)))
        self._drop(root)
        return root.loop

    def change(self, levels: list[WindowLevel]) -> list[tuple[list[int], list[int], Point]]:
        """Apply the change at one height, seen in ``levels`` (disjoint windows whose
        level components are numbered apart).

        Returns, per level component that changes, the loops that end there
        (numbers from before), the loops that begin there, and a point of it.
        """
        seen = _Seen.of(levels)
        joined = UnionFind()  # level components joined through a loop
        touched, roots = self._touched(seen)
        leaving = self._cut_touched(touched, roots, joined)
        new_loops = self._new_loops(seen, leaving)
        # A loop joins the level components of all its chains.
        for _, cycle in new_loops:
            joined.union(*(chain.component for chain in cycle))
        changes: dict[int, _Change] = {}
        for loop, chains in touched.items():
            first = chains[0]
            change = changes.setdefault(joined.find(first.component), _Change())
            change.ended.append(loop)
            change.points.append(first.points[0])
        for loop, cycle in new_loops:
            change = changes.setdefault(joined.find(cycle[0].component), _Change())
            change.begun.append(loop)
            change.points.append(cycle[0].points[0])
        for comp, p in seen.points.items():  # a face is a better point than a wall
            change = changes.get(joined.find(comp))
            if change is not None:
                change.points[0] = p
        return [(c.ended, c.begun, c.points[0]) for c in changes.values()]

    def _touched(self, seen: _Seen) -> tuple[dict[int, list[Chain]], dict[int, Node]]:
        """The loops with a chain below t in a faced level component: those chains,
        and the root of each loop's sequence.

        A chain with no face is the same below and above: it stays in its
        loop, as part of what lies outside the cuts.
        """
        chains_of: dict[int, list[Chain]] = {}
        roots: dict[int, Node] = {}
        for chain in seen.below:
            if chain.component in seen.faced:
                root = self.root_of(chain)
                roots[root.loop] = root
                chains_of.setdefault(root.loop, []).append(chain)
        return chains_of, roots

    def _cut_touched(self, touched: dict[int, list[Chain]], roots, joined: UnionFind) -> dict:
        """Cut the touched loops' chains out; the parts left outside, by the
        crossing they leave from: (part, the crossing they come back in at)."""
        leaving: dict[Point, tuple[Node, Point]] = {}
        for loop, chains in touched.items():
            joined.union(*(chain.component for chain in chains))
            if chains[0].start is None:  # a closed loop inside a window
                if len(chains) != 1:
                    raise AssertionError("a closed chain is not the whole loop")
                self._drop(roots[loop])  # no cut has changed its tree
                continue
            cuts = []
            for chain in chains:
                _, entering = self._crossing(chain.start, chain.points[1])
                cuts.append(_Cut(chain, entering))
            for cut_ in cuts:
                cut_.last, _ = self._crossing(cut_.chain.end, cut_.chain.points[-2])
            self._cut_out(cuts, leaving)
        return leaving

    def _new_loops(self, seen: _Seen, leaving: dict) -> list[tuple[int, list[Chain]]]:
        """The chains above t that begin where a touched loop was cut, and the
        closed ones with a face, made into new loops: (number, chains) each."""
        cut_at = {back_in for _, back_in in leaving.values()}
        starting: dict[Point, Chain] = {}
        new_loops: list[tuple[int, list[Chain]]] = []
        for chain in seen.above:
            if chain.start is None:
                if chain.component in seen.faced:
                    new_loops.append((self._new_loop([self._chain_tree(chain)]), [chain]))
            elif chain.start in cut_at:
                starting[chain.start] = chain
            elif chain.component in seen.faced:
                raise AssertionError("a chain with a face above t crosses no touched loop")
        while starting:
            first_start, chain = starting.popitem()
            cycle, parts = [chain], [self._chain_tree(chain)]
            while True:
                outside, back_in = leaving.pop(chain.end)
                parts.append(outside)
                if back_in == first_start:
                    break
                chain = starting.pop(back_in)
                cycle.append(chain)
                parts.append(self._chain_tree(chain))
            new_loops.append((self._new_loop(parts), cycle))
        if leaving:
            raise AssertionError("a part of a loop outside the windows was left over")
        return new_loops

    def _cut_out(self, cuts: list[_Cut], leaving: dict) -> None:
        """Cut one loop's chains below t out of it, filing the parts left outside."""
        root = root_of(cuts[0].entering)
        size = root.size
        marked = sorted(
            ((position(c.entering), position(c.last), c.chain) for c in cuts),
            key=lambda mark: mark[0],
        )
        shift = marked[0][0]
        head, tail = cut(root, shift)
        rest = join(tail, head)
        spans = [((s - shift) % size, (e - shift) % size, chain) for s, e, chain in marked]
        at = 0
        for k, (s, e, chain) in enumerate(spans):
            if s != at or e < s:
                raise AssertionError("the chains of a loop do not follow one another")
            inside, rest = cut(rest, e - s + 1)
            self._drop(inside)
            following = spans[k + 1][0] if k + 1 < len(spans) else size
            if following <= e + 1:
                raise AssertionError("two crossings of a loop with nothing between them")
            outside, rest = cut(rest, following - e - 1)
            nxt = spans[(k + 1) % len(spans)][2]
            leaving[chain.end] = (outside, nxt.start)
            at = following


@dataclass
class _Seen:
    """The chains below and above t in all of a height's windows, the level
    components with a face, and a face's centre for each of those."""

    below: list[Chain] = field(default_factory=list)
    above: list[Chain] = field(default_factory=list)
    faced: set[int] = field(default_factory=set)
    points: dict[int, Point] = field(default_factory=dict)

    @classmethod
    def of(cls, levels: list[WindowLevel]) -> _Seen:
        seen = cls()
        for level in levels:
            for chain in level.chains:
                (seen.above if chain.side else seen.below).append(chain)
            seen.faced.update(level.faced)
            seen.points.update(level.points)
        return seen


@dataclass
class _Cut:
    """Where a chain below t leaves its loop: the segment starting at its first
    crossing, and the one ending at its last."""

    chain: Chain
    entering: Node
    last: Node | None = None


@dataclass
class _Change:
    """A level component that changes: loops ending and beginning, points of it."""

    ended: list[int] = field(default_factory=list)
    begun: list[int] = field(default_factory=list)
    points: list[Point] = field(default_factory=list)


def _next(node: Node) -> Node:
    """The node after ``node`` in its cyclic sequence."""
    root = root_of(node)
    return at(root, (position(node) + 1) % root.size)


def _previous(node: Node) -> Node:
    """The node before ``node`` in its cyclic sequence."""
    root = root_of(node)
    return at(root, (position(node) - 1) % root.size)
