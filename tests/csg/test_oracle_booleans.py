"""Both sweeps on random CSG programs of cubes against the brute-force cell oracle.

Programs (:func:`strategies.csg_programs`) nest unions, differences and
intersections of cubes on a half grid (touching, stacked, coincident and tied
faces are common) under quarter turns, mirrors and scales.  The oracle
(:mod:`csg_oracle`) evaluates the tree on every grid cell; the solid and
surface graphs of its inside cells come from the box oracles.  1800 solid and
600 surface models, on random axes; 300 of the solid ones with every boolean
by numpy, the way large operands go.
"""

import pytest
from csg_oracle import solid_cells
from hypothesis import given, settings
from hypothesis import strategies as st
from oracle import oracle_graph, same_graph, signature
from paths import numpy_booleans
from strategies import csg_programs
from surface_oracle import surface_oracle_graph

import reeb_scad
from reeb_scad.api import parse_tree
from reeb_scad.errors import BadValueError
from reeb_scad.graph import loop_count

AXIS = st.integers(0, 2)


def _model_and_cells(source: str):
    cells = solid_cells(parse_tree(source).tree)
    try:
        model = reeb_scad.parse(source)
    except BadValueError as error:  # nothing is left: the oracle must agree
        assert "no geometry" in str(error)
        assert len(cells) == 0, source
        return None, cells
    return model, cells


def _solid_agrees(source: str, axis: int) -> None:
    model, cells = _model_and_cells(source)
    if model is None:
        return
    fast, slow = reeb_scad.reeb_graph(model, axis=axis), oracle_graph(cells, axis)
    assert same_graph(fast, slow), (source, signature(fast), signature(slow))


@settings(max_examples=1000)
@given(csg_programs(), AXIS)
def test_solid_sweep_matches_the_cell_oracle(source, axis):
    _solid_agrees(source, axis)


@settings(max_examples=500)
@given(csg_programs(max_cubes=9, transforms=False), AXIS)
def test_solid_sweep_on_untransformed_programs(source, axis):
    _solid_agrees(source, axis)


@settings(max_examples=300)
@given(csg_programs(), AXIS)
def test_solid_sweep_with_every_boolean_by_numpy(source, axis):
    """Small booleans are Python's; here the numpy path evaluates every one."""
    with numpy_booleans():
        _solid_agrees(source, axis)


@settings(max_examples=600)
@given(csg_programs(), AXIS)
def test_surface_sweep_matches_the_cell_oracle(source, axis):
    model, cells = _model_and_cells(source)
    if model is None:
        return
    fast = reeb_scad.reeb_graph(model, axis=axis, domain="surface")
    slow = surface_oracle_graph(cells, axis)
    assert same_graph(fast, slow), (source, signature(fast), signature(slow))


@pytest.mark.parametrize(
    "source, loops",
    [
        ("difference() { cube([3, 3, 1]); translate([1, 1, 0]) cube(1); }", 1),  # exactly through
        ("difference() { cube([3, 3, 1]); translate([1, 1, -1]) cube([1, 1, 3]); }", 1),
        ("difference() { cube([3, 3, 1]); translate([1, 1, 0.5]) cube(1); }", 0),  # a pit
        ("difference() { cube([3, 3, 1]); translate([1, 1, 1]) cube(1); }", 0),  # only touches
        ("difference() { cube([3, 3, 1]); translate([3, 0, 0]) cube(3); }", 0),
    ],
)
def test_holes_through_plates(source, loops):
    model, cells = _model_and_cells(source)
    graph = reeb_scad.reeb_graph(model, axis="y")
    assert same_graph(graph, oracle_graph(cells, 1))
    assert loop_count(graph) == loops
