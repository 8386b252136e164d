"""Real files from public repositories: every one evaluates to OpenSCAD 2021.01's tree.

``tests/corpus`` holds the files of 15 repositories (sources, commits and
licenses in ``tests/corpus/README.md``); ``inputs.txt`` lists the ones run
here, each through ``openscad -o out.csg`` and through us, compared as in
crosschecks/test_openscad_programs.  The libraries they include are found
the way their users find them: through ``OPENSCADPATH``.
"""

import json
import os
from pathlib import Path

import pytest
from differential import compare as differences

import reeb_scad
from reeb_scad.api import load_tree
from reeb_scad.compare import compare, format_comparison
from reeb_scad.errors import ReebScadError

CORPUS = Path(__file__).resolve().parent.parent / "corpus"
INPUTS = (CORPUS / "inputs.txt").read_text().split("\n")[:-1]
REPOSITORIES = json.loads((CORPUS / "repositories.json").read_text())
LIBRARY_PATH = (CORPUS / "libraries", CORPUS / "JustinSDK+dotSCAD" / "src")


@pytest.fixture(autouse=True)
def library_path(monkeypatch):
    monkeypatch.setenv("OPENSCADPATH", os.pathsep.join(map(str, LIBRARY_PATH)))


@pytest.mark.parametrize("name", INPUTS)
def test_real_file_evaluates_as_openscad(name, tmp_path):
    assert differences(CORPUS / name, tmp_path) == []


def test_the_corpus_is_wide():
    folders = {name.split("/")[0] for name in INPUTS}
    assert len(INPUTS) >= 150 and len(folders) >= 15
    assert folders <= set(REPOSITORIES)
    for folder, source in REPOSITORIES.items():
        if source["license_file"]:
            assert (CORPUS / folder / source["license_file"]).is_file()


#: The files of the corpus that OpenSCAD evaluates to cubes only (booleans and
#: quarter turns included): the exact sweep reads every one.
BOX_FILES = [
    "cfinke+LEGO.scad/scripts/LEGO-Angle-Plate.scad",
    "openscad+MCAD/bitmap/alphabet_block.scad",
    "openscad+MCAD/bitmap/height_map.scad",
    "openscad+MCAD/bitmap/test_name_tag.scad",
    "openscad+examples/Old/example003.scad",
    "robotfreak+badge-creator/qrcode.scad",
    "robotfreak+badge-creator/tutorial/examples/translate-rotate.scad",
    "rusben+examples-openscad/asix-m5/ghosty/ghosty.scad",
]


def _cubes_only(node) -> bool:
    if node.name == "cube":
        return True
    if node.name in ("multmatrix",):
        linear = [[float(e) for e in row[:3]] for row in node.param("m")[:3]]
        if sum(e != 0 for row in linear for e in row) != 3:
            return False
    elif node.name not in ("group", "union", "difference", "intersection", "color", "render"):
        return False
    return all(_cubes_only(child) for child in node.children)


def test_the_box_files_are_every_file_of_cubes():
    """BOX_FILES is exactly the corpus files whose tree holds cubes only."""
    found = []
    for name in INPUTS:
        try:
            tree = load_tree(CORPUS / name, on_echo=lambda line: None).tree
        except ReebScadError:  # as OpenSCAD, these stop with an error
            continue
        if _cubes_only(tree) and tree_has_cube(tree):
            found.append(name)
    assert sorted(found) == sorted(BOX_FILES)


def tree_has_cube(node) -> bool:
    return node.name == "cube" or any(tree_has_cube(child) for child in node.children)


@pytest.mark.parametrize("name", BOX_FILES)
@pytest.mark.parametrize("axis", "xyz")
def test_box_files_get_a_graph_equal_across_methods(name, axis):
    model = reeb_scad.load(CORPUS / name, on_echo=lambda line: None)
    result = compare(model, axis)
    assert result.ok, format_comparison(result)
    assert {run.label for run in result.runs} >= {"sweep", "surface sweep", "mesh", "naive"}
