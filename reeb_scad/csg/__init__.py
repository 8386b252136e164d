"""The CSG tree a program evaluates to: its nodes, its ``.csg`` text, and its boxes."""

from reeb_scad.csg.tree import IDENTITY, Node
from reeb_scad.csg.writer import to_csg

__all__ = ["IDENTITY", "Node", "to_csg"]
