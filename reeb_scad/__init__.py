"""reeb-scad: exact Reeb graphs of OpenSCAD models, computed from the CSG.

>>> import reeb_scad
>>> model = reeb_scad.parse("cube(2); translate([0, 0, 2]) cube(2);")
>>> graph = reeb_scad.reeb_graph(model, axis="z")
>>> [graph.nodes[v]["kind"] for v in graph]
['min', 'max']
"""

from reeb_scad.api import load, parse, reeb_graph
from reeb_scad.errors import Diagnostic, ReebScadError, SourcePos
from reeb_scad.model import Model

__all__ = ["Diagnostic", "Model", "ReebScadError", "SourcePos", "load", "parse", "reeb_graph"]
__version__ = "0.1.0"
