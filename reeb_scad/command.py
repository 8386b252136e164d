"""The ``reeb-scad`` command and ``python -m reeb_scad``: the process's settings, then the CLI.

Kept apart from :mod:`reeb_scad.cli` so that the settings come before numpy
is imported, and so that importing the library changes nothing in a
caller's process.
"""

from __future__ import annotations

import gc
import os
import sys


def run() -> None:
    """Run the command line on ``sys.argv`` and exit with its status."""
    # The command does no large linear algebra, and OpenBLAS starts a thread per
    # core when numpy is imported: one thread is a fifth of the start-up faster.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    from reeb_scad.cli import main

    try:
        status = main()
    finally:
        # At exit Python collects every object the run made, and then the process
        # frees them all anyway: frozen, they are skipped (0.33 -> 0.25 s on a cube).
        gc.freeze()
    sys.exit(status)
