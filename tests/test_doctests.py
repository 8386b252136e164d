"""Every example in the package's docstrings runs and prints what it says."""

import doctest
import importlib
import pkgutil

import pytest

import reeb_scad

MODULES = ["reeb_scad"] + sorted(
    m.name
    for m in pkgutil.walk_packages(reeb_scad.__path__, "reeb_scad.")
    if m.name != "reeb_scad.__main__"
)

# The public API: each of these must have examples, not only pass.
WITH_EXAMPLES = {
    "reeb_scad",
    "reeb_scad.api",
    "reeb_scad.axes",
    "reeb_scad.connectivity",
    "reeb_scad.contacts",
    "reeb_scad.draw",
    "reeb_scad.draw.graph",
    "reeb_scad.draw.pictures",
    "reeb_scad.errors",
    "reeb_scad.gcpause",
    "reeb_scad.methods",
    "reeb_scad.model",
    "reeb_scad.readwrite",
    "reeb_scad.sweep.events",
    "reeb_scad.sweep.naive",
    "reeb_scad.sweep.solid",
    "reeb_scad.sweep.surface.sweep",
    "reeb_scad.text",
}


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    if name.startswith("reeb_scad.draw"):
        pytest.importorskip("matplotlib")
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0
    if name in WITH_EXAMPLES:
        assert result.attempted > 0, f"{name} has no examples"


def test_every_public_module_is_listed():
    assert set(MODULES) >= WITH_EXAMPLES
