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
from differential import compare

CORPUS = Path(__file__).resolve().parent.parent / "corpus"
INPUTS = (CORPUS / "inputs.txt").read_text().split("\n")[:-1]
REPOSITORIES = json.loads((CORPUS / "repositories.json").read_text())
LIBRARY_PATH = (CORPUS / "libraries", CORPUS / "JustinSDK+dotSCAD" / "src")


@pytest.fixture(autouse=True)
def library_path(monkeypatch):
    monkeypatch.setenv("OPENSCADPATH", os.pathsep.join(map(str, LIBRARY_PATH)))


@pytest.mark.parametrize("name", INPUTS)
def test_real_file_evaluates_as_openscad(name, tmp_path):
    assert compare(CORPUS / name, tmp_path) == []


def test_the_corpus_is_wide():
    folders = {name.split("/")[0] for name in INPUTS}
    assert len(INPUTS) >= 150 and len(folders) >= 15
    assert folders <= set(REPOSITORIES)
    for folder, source in REPOSITORIES.items():
        if source["license_file"]:
            assert (CORPUS / folder / source["license_file"]).is_file()
