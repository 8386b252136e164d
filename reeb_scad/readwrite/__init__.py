"""Writers: each format renders a graph to text or bytes; :mod:`.files` writes them safely."""

from reeb_scad.readwrite.dot import to_dot
from reeb_scad.readwrite.files import write_outputs
from reeb_scad.readwrite.graphml import to_graphml
from reeb_scad.readwrite.json import to_json

__all__ = ["to_dot", "to_graphml", "to_json", "write_outputs"]
