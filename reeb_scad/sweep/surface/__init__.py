"""The exact Reeb graph of the boundary surface of a union of boxes.

The sweep (:mod:`.sweep`) keeps the boundary loops of the cross-section from
one height to the next (:mod:`.boundary`, as cut-and-join sequences from
:mod:`.sequences`) and looks at a height only inside windows round the boxes
that change there (:mod:`.window`, with the face-pairing tables of
:mod:`.fans`); the rectangles near a window are found in :mod:`.buckets`.
"""

from reeb_scad.sweep.surface.sweep import sweep_surface

__all__ = ["sweep_surface"]
