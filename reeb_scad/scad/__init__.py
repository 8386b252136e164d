"""The OpenSCAD front end: grammar, syntax tree, parser and evaluator."""

from reeb_scad.scad.evaluate import evaluate
from reeb_scad.scad.parser import decode_source, parse_program

__all__ = ["decode_source", "evaluate", "parse_program"]
