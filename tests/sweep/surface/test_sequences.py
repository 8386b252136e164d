"""The cut-and-join sequences the surface sweep keeps its loops in, against a list."""

from hypothesis import given, settings
from hypothesis import strategies as st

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

OPERATIONS = st.lists(
    st.tuples(st.sampled_from(["cut", "insert", "rotate"]), st.integers(0, 10**6)),
    max_size=60,
)


def _check(root, expected):
    """The tree holds ``expected`` in order, with sound sizes, parents and priorities."""
    nodes = list(items(root))
    assert [node.item for node in nodes] == expected
    for index, node in enumerate(nodes):
        assert position(node) == index and at(root, index) is node
        assert root_of(node) is root
        for child in (node.left, node.right):
            if child is not None:
                assert child.parent is node and child.priority <= node.priority
        left = node.left.size if node.left else 0
        right = node.right.size if node.right else 0
        assert node.size == 1 + left + right
    assert root is None or root.parent is None


@settings(max_examples=200)
@given(st.integers(0, 40), OPERATIONS)
def test_sequences_match_a_list(length, operations):
    nodes = [Node(i) for i in range(length)]
    root, expected = build(nodes), list(range(length))
    if root is not None:
        root.loop = 7
    _check(root, expected)
    for kind, value in operations:
        if not expected:
            break
        if kind == "cut":  # cut in two, check both, join back
            k = value % (len(expected) + 1)
            first, rest = cut(root, k)
            _check(first, expected[:k])
            _check(rest, expected[k:])
            root = join(first, rest)
            root.loop = 7
        elif kind == "rotate":  # the tail before the head, as a cyclic sequence
            k = value % len(expected)
            first, rest = cut(root, k)
            root = join(rest, first)
            root.loop = 7
            expected = expected[k:] + expected[:k]
        else:  # a node just after a given one, keeping the root's loop number
            k = value % len(expected)
            new = Node(len(nodes))
            insert_after(nodes[expected[k]], new)
            nodes.append(new)
            expected.insert(k + 1, new.item)
            root = root_of(new)
            assert root.loop == 7
        _check(root, expected)


def test_an_empty_sequence():
    assert build([]) is None
    assert cut(None, 0) == (None, None)
    single = Node("a")
    assert join(None, single) is single and join(single, None) is single
