"""OpenSCAD 2021.01's .off export against manifold3d's mesh of our boxes.

Volume, bounding box and number of parts must agree; the mesh method on
OpenSCAD's mesh must give the same graph as on ours.  Where boxes touch only
along an edge or at a corner OpenSCAD's output is not a manifold (it warns
so): load_mesh sets the sheets there apart, as contact through area has it,
and ours are set apart so too (manifold3d joins some of them).
"""

from fractions import Fraction

import numpy as np
import pytest
import trimesh
from conftest import MODELS
from hypothesis import HealthCheck, given, settings
from openscad import export, openscad
from oracle import same_graph, signature
from strategies import exact_boxes, to_scad

import reeb_scad
from reeb_scad.api import mesh_reeb_graph
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_boxes

MODEL_FILES = sorted(p.stem for p in MODELS.glob("*.scad"))


@pytest.fixture(scope="module", autouse=True)
def _binary():
    openscad()


def _check(source: str, workdir, axes) -> None:
    boxes = reeb_scad.parse(source).boxes
    done, out = export(source, workdir, ".off")
    assert done.returncode == 0, done.stderr
    theirs = trimesh.load(str(out), force="mesh", process=True)
    ours = mesh_boxes(boxes)
    assert abs(theirs.volume) == pytest.approx(ours.volume, rel=1e-6)
    lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
    assert np.allclose(theirs.bounds, [lo, hi], atol=1e-5)
    their_mesh = load_mesh(out)
    assert their_mesh.components().max() + 1 == ours.parts
    for axis in axes:
        a, b = mesh_reeb_graph(their_mesh, axis), mesh_reeb_graph(ours.mesh, axis)
        assert same_graph(a, b), (axis, signature(a), signature(b))


@pytest.mark.parametrize("name", MODEL_FILES)
def test_model_files_mesh_as_openscad(name, tmp_path):
    _check((MODELS / f"{name}.scad").read_text(), tmp_path, range(3))


@settings(max_examples=60, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(exact=exact_boxes(step=Fraction(1, 2), max_boxes=5))
def test_random_models_mesh_as_openscad(exact, tmp_path):
    _check(to_scad(exact), tmp_path, range(3))
