"""reeb-scad: exact Reeb graphs of OpenSCAD models, computed from the CSG.

>>> import reeb_scad
>>> model = reeb_scad.parse("cube(2); translate([0, 0, 2]) cube(2);")
>>> graph = reeb_scad.reeb_graph(model, axis="z")
>>> [graph.nodes[v]["kind"] for v in graph]
['min', 'max']
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from reeb_scad.api import load, parse, reeb_graph
    from reeb_scad.errors import Diagnostic, ReebScadError, SourcePos
    from reeb_scad.model import Model

__all__ = ["Diagnostic", "Model", "ReebScadError", "SourcePos", "load", "parse", "reeb_graph"]
__version__ = "0.1.0"

# Where each public name lives.  They are imported on first use, so that
# ``reeb_scad.command`` can set up the process before numpy is loaded.
_HOMES = {
    "load": "reeb_scad.api",
    "parse": "reeb_scad.api",
    "reeb_graph": "reeb_scad.api",
    "Diagnostic": "reeb_scad.errors",
    "ReebScadError": "reeb_scad.errors",
    "SourcePos": "reeb_scad.errors",
    "Model": "reeb_scad.model",
}


def __getattr__(name: str):
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'reeb_scad' has no attribute {name!r}")
    value = getattr(importlib.import_module(home), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_HOMES])
