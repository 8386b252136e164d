"""Sequences that can be cut and joined anywhere, with the position of any item.

A treap ordered by position (an implicit treap): each node knows its parent,
so an item's position and its sequence's root are found by climbing, and a
sequence is cut at a position or two are joined end to end, all in expected
logarithmic time.  The surface sweep keeps each boundary loop as one such
sequence of its segments; the root carries the loop's number.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Iterator

_random = random.Random(0x5EB)  # fixed: the same run gives the same trees


class Node:
    """One item of a sequence; ``loop`` is meaningful at the root only, ``filed``
    is the user's (where else the node is kept)."""

    __slots__ = ("left", "right", "parent", "priority", "size", "item", "loop", "filed")

    def __init__(self, item) -> None:
        self.left: Node | None = None
        self.right: Node | None = None
        self.parent: Node | None = None
        self.priority = _random.random()
        self.size = 1
        self.item = item
        self.loop = -1
        self.filed = None


def _size(node: Node | None) -> int:
    return node.size if node is not None else 0


def _fix(node: Node) -> None:
    left, right = node.left, node.right
    node.size = 1 + _size(left) + _size(right)
    if left is not None:
        left.parent = node
    if right is not None:
        right.parent = node


def join(first: Node | None, second: Node | None) -> Node | None:
    """The sequence ``first`` then ``second`` (both roots); returns its root."""
    if first is None:
        return second
    if second is None:
        return first
    if first.priority > second.priority:
        first.right = join(first.right, second)
        _fix(first)
        first.parent = None
        return first
    second.left = join(first, second.left)
    _fix(second)
    second.parent = None
    return second


def cut(root: Node | None, k: int) -> tuple[Node | None, Node | None]:
    """The first ``k`` items of the sequence at ``root`` and the rest, as two roots."""
    if root is None:
        return None, None
    before = _size(root.left)
    if k <= before:
        first, rest = cut(root.left, k)
        root.left = rest
        _fix(root)
        root.parent = None
        if first is not None:
            first.parent = None
        return first, root
    first, rest = cut(root.right, k - before - 1)
    root.right = first
    _fix(root)
    root.parent = None
    if rest is not None:
        rest.parent = None
    return root, rest


def insert_after(node: Node, new: Node) -> None:
    """Put the fresh node ``new`` just after ``node`` in its sequence (the root's
    ``loop`` is kept)."""
    if node.right is None:
        node.right = new
    else:
        node = node.right
        while node.left is not None:
            node = node.left
        node.left = new
    new.parent = node
    while node.parent is not None:
        node.size += 1
        node = node.parent
    node.size += 1
    loop = node.loop
    while new.parent is not None and new.priority > new.parent.priority:
        _rotate_up(new)
    if new.parent is None:
        new.loop = loop


def _rotate_up(node: Node) -> None:
    """Turn the edge above ``node`` so that it takes its parent's place."""
    parent = node.parent
    grand = parent.parent
    if node is parent.left:
        parent.left = node.right
        node.right = parent
    else:
        parent.right = node.left
        node.left = parent
    _fix(parent)
    _fix(node)
    node.parent = grand
    if grand is not None:
        if grand.left is parent:
            grand.left = node
        else:
            grand.right = node


def root_of(node: Node) -> Node:
    while node.parent is not None:
        node = node.parent
    return node


def position(node: Node) -> int:
    """The index of ``node`` in its sequence."""
    at = _size(node.left)
    while node.parent is not None:
        parent = node.parent
        if node is parent.right:
            at += _size(parent.left) + 1
        node = parent
    return at


def at(root: Node, k: int) -> Node:
    """The node at index ``k`` of the sequence at ``root``."""
    node = root
    while True:
        before = _size(node.left)
        if k < before:
            node = node.left
        elif k == before:
            return node
        else:
            k -= before + 1
            node = node.right


def build(nodes: Iterable[Node]) -> Node | None:
    """One sequence of ``nodes`` (fresh, unlinked), in order, in linear time; its root."""
    spine: list[Node] = []  # the right spine of the tree so far, top first
    for node in nodes:
        last = None
        while spine and spine[-1].priority < node.priority:
            last = spine.pop()
            _fix(last)  # its subtree is complete
        node.left = last
        if spine:
            spine[-1].right = node
        spine.append(node)
    for node in reversed(spine):
        _fix(node)
    if not spine:
        return None
    spine[0].parent = None
    return spine[0]


def items(root: Node | None) -> Iterator[Node]:
    """The nodes of the sequence at ``root``, in order."""
    stack: list[Node] = []
    node = root
    while stack or node is not None:
        while node is not None:
            stack.append(node)
            node = node.left
        node = stack.pop()
        yield node
        node = node.right
