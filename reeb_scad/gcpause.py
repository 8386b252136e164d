"""Python's cyclic garbage collector, kept from walking large results again and again.

The sweeps and the graph build make millions of small objects and no
reference cycles; the collector's full passes over them would only make the
work superlinear, so :class:`paused_gc` turns it off.  The interpreter may
make cycles (a module defined inside a module refers to the scope that holds
it), so :class:`survivors_frozen` keeps the collector on but has it look at
each object once: what survives a collection is frozen, out of its sight.

>>> import gc
>>> with paused_gc():
...     gc.isenabled()
False
>>> with survivors_frozen():
...     gc.isenabled(), gc.get_threshold()[0]
(True, 20000)
>>> gc.get_freeze_count()
0
"""

from __future__ import annotations

import gc
import threading


class paused_gc:  # noqa: N801 - used like the function-style context managers it replaces
    """Disable the collector inside a ``with`` block; restore what was there after.

    Pauses nest: an inner pause leaves the collector as the outer one wants it.
    A class rather than a ``contextlib`` generator: the collection that the
    objects made while paused are due comes after the block, not inside the
    context manager's own exit code.
    """

    __slots__ = ("enabled",)

    def __enter__(self) -> None:
        self.enabled = gc.isenabled()
        gc.disable()

    def __exit__(self, *exc) -> bool:
        if self.enabled:
            gc.enable()
        return False


class survivors_frozen:  # noqa: N801 - used like a function, as paused_gc is
    """Collect every ``young`` new objects, and freeze what survives, inside a block.

    Each object is then looked at by one collection, not by one per
    generation it passes through: a program of 10^5 module calls evaluates
    in 0.9 s instead of 1.6 s.  Cycles made and dropped within a stretch of
    ``young`` objects are collected as usual; a frozen object in a cycle
    dropped later waits for the end of the block, when everything frozen is
    unfrozen.  Nothing changes where the collector is off, or where the
    caller's process has frozen objects of its own (those stay frozen).
    Blocks nest, on any thread: the outermost one sets up and restores.
    """

    _lock = threading.Lock()
    _depth = 0
    _restore: tuple | None = None

    def __init__(self, young: int = 20_000) -> None:
        self.young = young

    def __enter__(self) -> None:
        cls = type(self)
        with cls._lock:
            cls._depth += 1
            if cls._depth == 1 and gc.isenabled() and gc.get_freeze_count() == 0:
                cls._restore = gc.get_threshold()
                gc.set_threshold(self.young, 1000, 1000)
                gc.callbacks.append(_freeze_after)

    def __exit__(self, *exc) -> bool:
        cls = type(self)
        with cls._lock:
            cls._depth -= 1
            if cls._depth == 0 and cls._restore is not None:
                gc.callbacks.remove(_freeze_after)
                gc.set_threshold(*cls._restore)
                cls._restore = None
                gc.unfreeze()
        return False


def _freeze_after(phase: str, info: dict) -> None:
    if phase == "stop":
        gc.freeze()
