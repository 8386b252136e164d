"""The mesh route from the command line: auto's choice, its reasons, and its errors."""

import json

import numpy as np
import pytest
from conftest import ROOT
from conftest import run_cli as run

MUG = ROOT / "models" / "curved" / "mug.scad"


def test_auto_meshes_what_is_not_boxes_and_says_why():
    done = run(MUG)
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    assert first.endswith(f"(solid, method auto, mesh: cylinder() at {MUG}:4:5)")
    assert done.stdout.splitlines()[-1].endswith("4 arcs, 1 loop, 1 component")  # the handle


def test_both_domains_and_the_route_in_the_outputs():
    data = json.loads(run(MUG, "--domain", "surface", "--json", "-").stdout)
    assert data["graph"]["route"] == f"mesh: cylinder() at {MUG}:4:5"
    assert (data["graph"]["method"], data["graph"]["domain"]) == ("mesh", "surface")
    assert [n["kind"] for n in data["nodes"]].count("min") == 2  # the cavity's floor


def test_the_sweep_and_its_trace_refuse_curved_models_by_name():
    done = run(MUG, "--method", "sweep")
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.startswith(f"{MUG}:4:5: error: cylinder() is not a box")
    done = run(MUG, "--trace")
    assert done.returncode == 1 and "--trace follows the solid sweep" in done.stderr


def test_compare_runs_the_mesh_method_in_both_domains_and_explains_the_hole():
    done = run(MUG, "--compare")
    assert done.returncode == 0, done.stdout
    assert "skipped: not boxes (cylinder() at" in done.stdout
    assert "mesh solid != mesh: expected, solid vs surface" in done.stdout


def test_a_picture_of_a_curved_model(tmp_path):
    out = tmp_path / "mug.png"
    assert run(MUG, "--png", out).returncode == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    ("source", "message"),
    [
        ("square(2);", "error: the model is 2D: a Reeb graph needs a 3D object"),
        ("difference() { sphere(1); sphere(2); }", "error: the model is empty"),
        (
            "polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 2], [0, 3, 1]]);",
            ":1:1: error: polyhedron() is not a closed surface",
        ),
        ('linear_extrude(1) import("a.svg");', ":1:19: warning: Can't open SVG file 'a.svg'."),
        ('linear_extrude(1) import("a.dxf");', ":1:19: warning: Can't open DXF file 'a.dxf'."),
    ],
)
def test_what_cannot_be_meshed_is_a_clean_error_and_writes_nothing(tmp_path, source, message):
    model = tmp_path / "m.scad"
    model.write_text(source)
    out = tmp_path / "g.json"
    done = run(model, "--json", out)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert message in done.stderr, done.stderr
    assert not out.exists()


def test_mixed_dimensions_warn_as_openscad_and_strict_refuses(tmp_path):
    model = tmp_path / "m.scad"
    model.write_text("cube(1);\nsquare(4);\n")
    done = run(model)
    assert done.returncode == 0
    assert f"{model}:2:1: warning: Ignoring 2D child object for 3D operation" in done.stderr
    assert run(model, "--strict").returncode == 1


def test_height_maps_from_data_and_images(tmp_path):
    from PIL import Image

    from reeb_scad.api import load_tree
    from reeb_scad.mesh.meshing import mesh_tree

    (tmp_path / "h.dat").write_text("1 2 3\n4 5 6\n")
    Image.fromarray(np.array([[0, 100], [200, 255]], np.uint8)).save(tmp_path / "h.png")
    model = tmp_path / "m.scad"
    model.write_text('surface("h.dat");')
    top = mesh_tree(load_tree(model).tree).mesh.vertices
    assert top[:, 2].min() == 0 and top[:, 2].max() == 6  # a base at min(1 - 1, 0)
    model.write_text('surface("h.png", invert=true);')
    heights = sorted(set(np.round(mesh_tree(load_tree(model).tree).mesh.vertices[:, 2], 4)))
    # Brightness 0..100, the last row at y = 0, inverted: 100 - 100 * v / 255.
    assert heights[0] == -1 and heights[-1] == 100 and round(100 - 100 * 200 / 255, 4) in heights
