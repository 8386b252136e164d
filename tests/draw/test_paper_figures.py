"""The seed paper's figures, drawn by scripts/paper_figures.py with the library."""

import subprocess
import sys
from pathlib import Path

import paper_figures
import pytest
from conftest import MODELS
from pictures import png_pixels, png_size, svg_ids

pytest.importorskip("matplotlib")

import reeb_scad  # noqa: E402
from reeb_scad.draw import render  # noqa: E402
from reeb_scad.draw.graph import drawn_counts  # noqa: E402
from reeb_scad.mesh.meshing import mesh_boxes  # noqa: E402
from reeb_scad.trace import trace_steps  # noqa: E402

SCRIPTS = Path(__file__).resolve().parents[2] / "scripts"

Y = 1


def load(name):
    return reeb_scad.load(MODELS / f"{name}.scad")


def test_figure1_shows_both_routes():
    model = load("torus")
    result = paper_figures.figure1(model, Y)
    p = result.panels
    assert drawn_counts(p["csg_graph"])[0] == drawn_counts(p["mesh_graph"])[0] == 4
    triangles = len(mesh_boxes(model.boxes).mesh.triangles)
    assert len(p["mesh"].collections[0].get_facecolors()) == triangles
    assert all(len(p[f"model{row}"].collections[0].get_facecolors()) == 6 * 4 for row in (0, 1))
    data = render(result.figure, "png")
    width, height = png_size(data)
    assert width > 800 and height > 500
    assert png_pixels(data).std() > 0.05  # not a blank page
    svg = render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 8  # two graphs of four nodes


def test_figures_are_the_same_bytes_every_time():
    """Regenerated figures differ only where the drawing does: no date, no random ids."""
    model = load("torus")
    first, second = (render(paper_figures.figure1(model, Y).figure, "svg") for _ in range(2))
    assert first == second
    assert b"<dc:date>" not in first
    assert render(paper_figures.figure1(model, Y).figure, "png") == render(
        paper_figures.figure1(model, Y).figure, "png"
    )


def test_figure8_has_a_row_per_critical_height():
    model = load("torus")
    steps = trace_steps(model, Y)
    result, table = paper_figures.figure8(model, Y)
    assert result.panels["rows"] == len(steps) == 8
    assert result.panels["components"] == [(s.below, s.above) for s in steps]
    assert result.panels["components"][3] == (1, 2)  # the split at y=4
    rows = table.splitlines()[2:]
    assert [r.split()[1] for r in rows] == ["0", "2", "3", "4", "5", "6", "7", "9"]
    assert "new split (1 below, 2 above)" in rows[3] and "none (regular)" in rows[1]
    width, height = png_size(render(result.figure, "png", dpi=50))
    assert height > 6 * width / 4  # a tall figure: eight rows


def test_figure9_gallery_shows_the_lattice_saddles():
    models = {name: load(name) for name in ("torus", "lattice")}
    result = paper_figures.figure9(models, Y)
    raw, csg = (drawn_counts(ax)[0] for ax in result.panels["lattice"])
    assert (raw, csg) == (16, 10)  # the tri-mesh result has extra saddles
    assert drawn_counts(result.panels["torus"][1])[0] == 4
    svg = render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 8 + 4 + 16 + 10


def test_solid_vs_surface_figure():
    models = {name: load(name) for name in paper_figures.SOLID_VS_SURFACE}
    result = paper_figures.solid_vs_surface(models, 2)
    solid, surface = (drawn_counts(ax) for ax in result.panels["frame_flat"])
    assert (solid, surface) == ((2, 1), (2, 2))
    solid, surface = (drawn_counts(ax) for ax in result.panels["cup"])
    assert (solid[0], surface[0]) == (4, 4)
    svg = render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 2 + 2 + 4 + 4


def test_figures_command_writes_every_file(tmp_path):
    done = subprocess.run(
        [
            sys.executable,
            str(SCRIPTS / "paper_figures.py"),
            "--models",
            str(MODELS),
            "--out",
            str(tmp_path),
            "--only",
            "8",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["figure8.png", "figure8.svg", "figure8_steps.txt"]
    assert png_size((tmp_path / "figure8.png").read_bytes())[1] > 1000
