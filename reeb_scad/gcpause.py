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
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def paused_gc() -> Iterator[None]:
    """Disable the collector inside the block; restore what was there after.

    Pauses nest: an inner pause leaves the collector as the outer one wants it.
    """
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
