"""Python's cyclic garbage collector paused while large acyclic results are built.

The sweeps and the graph build make millions of small objects and no
reference cycles; the collector's full passes over them would only make the
work superlinear.

>>> import gc
>>> with paused_gc():
...     gc.isenabled()
False
"""

from __future__ import annotations

import gc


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
