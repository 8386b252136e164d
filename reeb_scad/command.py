"""The ``reeb-scad`` command and ``python -m reeb_scad``: the process's settings, then the CLI.

Kept apart from :mod:`reeb_scad.cli` so that the settings come before numpy
is imported, and so that importing the library changes nothing in a
caller's process.
"""

from __future__ import annotations

import os
import sys


def run() -> None:
    """Run the command line on ``sys.argv`` and exit with its status."""
    # The command does no large linear algebra, and OpenBLAS starts a thread per
    # core when numpy is imported: one thread is a fifth of the start-up faster.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    from reeb_scad.cli import main

    sys.exit(main())
