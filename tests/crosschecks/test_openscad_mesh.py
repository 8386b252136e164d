"""OpenSCAD 2021.01's .off export against manifold3d's mesh of our boxes.

Volume, bounding box and number of parts must agree; the mesh method on
OpenSCAD's mesh must give the same graph as on ours.  Models with edge or
corner contacts are left out of the graph and part checks: OpenSCAD's output
is not a manifold there (it warns so), and load_mesh rejects it.
"""

from fractions import Fraction

import numpy as np
import pytest
import trimesh
from conftest import MODELS
from hypothesis import HealthCheck, assume, given, settings
from openscad import export, openscad
from oracle import same_graph, signature
from strategies import exact_boxes, to_array, to_scad

import reeb_scad
from reeb_scad.api import mesh_reeb_graph
from reeb_scad.contacts import touching_pairs
from reeb_scad.errors import ReebScadError
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_boxes

MODEL_FILES = sorted(p.stem for p in MODELS.glob("*.scad"))


@pytest.fixture(scope="module", autouse=True)
def _binary():
    openscad()


def _thin_contacts(boxes) -> bool:
    return bool((touching_pairs(boxes)[1] < 2).any())


def _check(source: str, workdir, axes) -> None:
    boxes = reeb_scad.parse(source).boxes
    done, out = export(source, workdir, ".off")
    assert done.returncode == 0, done.stderr
    theirs = trimesh.load(str(out), force="mesh", process=True)
    ours = mesh_boxes(boxes)
    assert abs(theirs.volume) == pytest.approx(ours.volume, rel=1e-6)
    lo, hi = boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)
    assert np.allclose(theirs.bounds, [lo, hi], atol=1e-5)
    if _thin_contacts(boxes):
        with pytest.raises(ReebScadError, match="not a closed 2-manifold"):
            load_mesh(out)
        return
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
    boxes = to_array(exact)
    assume(not _thin_contacts(boxes))
    _check(to_scad(exact), tmp_path, range(3))
