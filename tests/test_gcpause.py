"""The collector's settings around large results: cycles are still collected inside
``survivors_frozen``, and everything is as it was after it."""

import gc
import threading
import weakref

from reeb_scad.gcpause import paused_gc, survivors_frozen


class Node:
    """An object that can be in a cycle and be watched through a weak reference."""

    def __init__(self) -> None:
        self.other = self


def test_cycles_dropped_inside_the_block_are_collected_before_it_ends():
    kept, dead = [], []
    with survivors_frozen(young=1000):
        for number in range(50_000):
            node = Node()  # a cycle, dropped at once
            weakref.finalize(node, dead.append, number)
            if number % 1000 == 0:
                kept.append(Node())  # survivors: frozen once a collection has seen them
        del node
        during = len(dead)
    gc.collect()
    assert during > 40_000  # collected along the way, not left for the end
    assert len(dead) == 50_000 and all(node.other is node for node in kept)


def test_the_block_leaves_the_collector_as_it_found_it():
    before = gc.get_threshold()
    with survivors_frozen():
        with survivors_frozen(young=5):  # nested: the outer block's settings hold
            assert gc.get_threshold()[0] == 20_000
            Node()
            gc.collect()
            assert gc.get_freeze_count() > 0
        assert gc.get_threshold()[0] == 20_000
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0
    assert not any(getattr(c, "__name__", "") == "_freeze_after" for c in gc.callbacks)


def test_a_caller_that_froze_objects_or_paused_the_collector_keeps_its_choice():
    before = gc.get_threshold()
    with paused_gc(), survivors_frozen():
        assert not gc.isenabled() and gc.get_threshold() == before
    mine = Node()
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        with survivors_frozen():
            assert gc.get_threshold() == before
        assert gc.get_freeze_count() == frozen  # the caller's frozen objects stay frozen
    finally:
        gc.unfreeze()
    assert mine.other is mine


def test_blocks_on_two_threads_restore_once_both_end():
    before = gc.get_threshold()
    inside, release = threading.Event(), threading.Event()

    def other() -> None:
        with survivors_frozen():
            inside.set()
            release.wait(10)

    thread = threading.Thread(target=other)
    with survivors_frozen():
        thread.start()
        inside.wait(10)
    assert gc.get_threshold()[0] == 20_000  # the other thread's block still runs
    release.set()
    thread.join(10)
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0
