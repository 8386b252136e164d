"""--compare: every method side by side, agreements, and the explained differences."""

import numpy as np
import pytest
from conftest import MODELS, run_cli
from paper_figures import GALLERY  # the paper's ten models

import reeb_scad
from reeb_scad.compare import compare, format_comparison
from reeb_scad.model import Model


@pytest.mark.parametrize("name", GALLERY)
def test_paper_models_agree_or_are_explained(name):
    result = compare(reeb_scad.load(MODELS / f"{name}.scad"), "y")
    assert result.ok
    verdicts = {(v.first, v.second): v for v in result.verdicts}
    assert verdicts["sweep", "surface sweep"].agree  # no paper model has a slab with a hole
    assert verdicts["surface sweep", "mesh"].agree
    assert verdicts["sweep", "naive"].agree == (name != "kissing_torus")


def test_kissing_torus_names_the_face_to_face_contact():
    result = compare(reeb_scad.load(MODELS / "kissing_torus.scad"), "y")
    (naive,) = [v for v in result.verdicts if v.second == "naive"]
    assert not naive.agree and "meet face to face at y=2" in naive.reason


def test_flat_frame_names_the_slab_with_a_hole():
    result = compare(reeb_scad.load(MODELS / "frame_flat.scad"), "z")
    verdicts = {(v.first, v.second): v for v in result.verdicts}
    solid_surface = verdicts["sweep", "surface sweep"]
    assert not solid_surface.agree and verdicts["surface sweep", "mesh"].agree
    assert "the cross-section at 0 < z < 1 has a hole (around x=1.5, y=1.5)" in (
        solid_surface.reason
    )
    text = format_comparison(result)
    assert "sweep != surface sweep: expected, solid vs surface" in text
    assert "surface sweep = mesh: agree" in text


def test_cup_differs_from_its_solid_graph_by_its_hollow():
    result = compare(reeb_scad.load(MODELS / "cup.scad"), "z")
    verdicts = {(v.first, v.second): v for v in result.verdicts}
    assert "the cross-section at 1 < z < 2 has a hole" in verdicts["sweep", "surface sweep"].reason
    assert verdicts["surface sweep", "mesh"].agree and result.ok


def test_the_mesh_keeps_edge_contacts_apart_as_the_sweeps_do():
    # manifold3d joins the cube to the L it touches along two edges; the mesh route
    # sets them apart again, so every method agrees.
    three = np.array(
        [[[4, 0, 1], [5, 1, 2]], [[4, 1, 0], [6, 2, 1]], [[5, 0, 0], [6, 1, 1]]], float
    )
    result = compare(Model(three), "x")
    verdicts = {(v.first, v.second): v for v in result.verdicts}
    assert verdicts["surface sweep", "mesh"].agree and result.ok
    assert verdicts["sweep", "surface sweep"].agree


def test_table_lists_every_method():
    text = format_comparison(compare(reeb_scad.load(MODELS / "lattice.scad"), "y"), "lattice")
    lines = text.splitlines()
    assert lines[0] == "lattice"
    assert lines[1].split() == [
        "method",
        "domain",
        "nodes",
        "min",
        "max",
        "join",
        "split",
        "saddle",
        "arcs",
        "loops",
        "parts",
        "time",
    ]
    assert lines[2].split()[:10] == ["sweep", "solid", "10", "3", "3", "2", "2", "0", "10", "1"]
    assert lines[4].split()[:4] == ["mesh", "solid", "solid", "10"]
    assert lines[5].split()[:4] == ["surface", "sweep", "surface", "10"]
    assert lines[7].split()[:3] == ["mesh", "--raw", "surface"]
    agreements = ("sweep = naive", "sweep = mesh solid", "sweep = surface sweep")
    for agreement in (*agreements, "surface sweep = mesh"):
        assert f"{agreement}: agree" in text


def test_compare_from_the_command_line():
    done = run_cli(MODELS / "kissing_torus.scad", "--axis", "y", "--compare")
    assert done.returncode == 0, done.stderr
    assert "sweep != naive: expected" in done.stdout
