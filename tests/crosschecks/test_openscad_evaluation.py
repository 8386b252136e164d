"""Our evaluator against OpenSCAD 2021.01: the flattened .csg tree gives the same boxes."""

from fractions import Fraction

import numpy as np
import pytest
from conftest import MODELS
from fallbacks import FALLBACKS
from hypothesis import HealthCheck, given, settings
from openscad import csg_boxes, export, openscad, same_boxes
from strategies import exact_boxes, to_array, to_scad

import reeb_scad

MODEL_FILES = sorted(p.name for p in MODELS.glob("*.scad"))


@pytest.fixture(scope="module", autouse=True)
def _binary():
    openscad()


@pytest.mark.parametrize("name", MODEL_FILES)
def test_model_files_evaluate_as_openscad(name, models_dir, tmp_path):
    source = (models_dir / name).read_text()
    done, out = export(source, tmp_path)
    assert done.returncode == 0, done.stderr
    assert same_boxes(csg_boxes(out.read_text()), reeb_scad.parse(source).boxes)


@pytest.mark.parametrize("source", sorted(FALLBACKS))
def test_fallbacks_evaluate_as_openscad(source, tmp_path):
    done, out = export(source, tmp_path)
    assert done.returncode == 0, done.stderr
    assert same_boxes(csg_boxes(out.read_text()), reeb_scad.parse(source).boxes)
    ours_warn = bool(reeb_scad.parse(source).warnings)
    if "WARNING" in done.stderr:
        assert ours_warn  # we warn wherever OpenSCAD does (and sometimes more)


@settings(max_examples=100, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(exact=exact_boxes(step=Fraction(1, 8), max_boxes=6))
def test_random_models_evaluate_as_openscad(exact, tmp_path):
    source = to_scad(exact)
    done, out = export(source, tmp_path)
    assert done.returncode == 0, done.stderr
    ours = reeb_scad.parse(source).boxes
    assert np.array_equal(ours, to_array(exact))
    assert same_boxes(csg_boxes(out.read_text()), ours)


def test_empty_model_is_an_error_in_both(tmp_path):
    done, out = export("union();", tmp_path, ".off")
    assert done.returncode == 1 and "Current top level object is empty." in done.stderr
    with pytest.raises(reeb_scad.ReebScadError, match="no geometry"):
        reeb_scad.parse("union();")


def test_syntax_error_is_an_error_in_both(tmp_path):
    done, _ = export("cube(1,);", tmp_path)
    assert "Parser error: syntax error" in done.stderr
    with pytest.raises(reeb_scad.ReebScadError, match="1:8: error: syntax error"):
        reeb_scad.parse("cube(1,);")
