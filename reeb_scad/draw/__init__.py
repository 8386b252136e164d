"""Pictures: Reeb graphs at their true heights, models and meshes in 3D, cross-sections.

matplotlib is an optional dependency (``pip install reeb-scad[draw]``),
imported here and not by the rest of the package.  Nothing here chooses a
backend: drawing functions take ``ax=None`` and make axes with pyplot only
when none are given (in the user's backend), and return the axes; pictures
written to files are drawn on a :class:`matplotlib.figure.Figure` of their
own, which needs no display and no pyplot.
"""

from __future__ import annotations

import io

from reeb_scad.errors import OutputFileError

__all__ = ["axes", "new_figure", "render"]


def _matplotlib():
    try:
        import matplotlib
    except ImportError:
        # Not about the input: name the program, as command-line tools do.
        raise OutputFileError(
            "drawing needs matplotlib: pip install 'reeb-scad[draw]'", file="reeb-scad"
        ) from None
    return matplotlib


def new_figure(**options):
    """A matplotlib Figure outside pyplot (no backend, no display), for files.

    >>> fig = new_figure(figsize=(4, 3))
    >>> render(fig, "png")[:4]
    b'\\x89PNG'
    """
    _matplotlib()
    from matplotlib.figure import Figure

    return Figure(**options)


def axes(ax=None, projection: str | None = None):
    """``ax``, or new axes on a new pyplot figure (the user's backend) when it is None."""
    if ax is not None:
        return ax
    _matplotlib()
    import matplotlib.pyplot as plt

    return plt.figure().add_subplot(projection=projection)


def render(fig, fmt: str, dpi: int = 110) -> bytes:
    """The figure as ``fmt`` bytes, the same bytes every time for the same drawing.

    No creation date, and SVG ids made from a fixed salt instead of a random
    one, so that regenerated figures differ only where the drawing does.
    """
    matplotlib = _matplotlib()
    buffer = io.BytesIO()
    metadata = {"Date": None} if fmt in ("svg", "pdf") else None
    with matplotlib.rc_context({"svg.hashsalt": "reeb-scad"}):
        fig.savefig(buffer, format=fmt, dpi=dpi, bbox_inches="tight", metadata=metadata)
    return buffer.getvalue()
