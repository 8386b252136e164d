"""The OpenSCAD front end: grammar, syntax tree, parser and interpreter."""

from reeb_scad.scad.evaluate import evaluate, evaluate_tree
from reeb_scad.scad.parser import decode_source, parse_program

__all__ = ["decode_source", "evaluate", "evaluate_tree", "parse_program"]
