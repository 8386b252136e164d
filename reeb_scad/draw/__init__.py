"""Pictures: Reeb graphs at their true heights, models and meshes in 3D, cross-sections.

matplotlib is an optional dependency (``pip install reeb-scad[draw]``); it is
imported here, not by the rest of the package, and always with the Agg
backend so that drawing works without a display.
"""

from __future__ import annotations

from reeb_scad.errors import ReebScadError


def pyplot():
    """matplotlib.pyplot on the Agg backend, or a clear error if matplotlib is missing."""
    try:
        import matplotlib
    except ImportError:
        # Not about the input: name the program, as command-line tools do.
        raise ReebScadError(
            "drawing needs matplotlib: pip install 'reeb-scad[draw]'", file="reeb-scad"
        ) from None
    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt
