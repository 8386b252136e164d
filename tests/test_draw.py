"""Drawings: what they draw is checked (nodes, arcs, heights, panels), not only that they run."""

import re
import struct
import subprocess
import sys

import numpy as np
import pytest
from conftest import MODELS
from conftest import run_cli as run

pytest.importorskip("matplotlib")

import reeb_scad  # noqa: E402
from reeb_scad.draw import figures, pyplot  # noqa: E402
from reeb_scad.draw.graph import draw_reeb_graph  # noqa: E402
from reeb_scad.mesh.meshing import mesh_boxes  # noqa: E402
from reeb_scad.trace import trace_steps  # noqa: E402

Y = 1


def load(name):
    return reeb_scad.load(MODELS / f"{name}.scad")


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def png_pixels(data: bytes) -> np.ndarray:
    import io

    from matplotlib.image import imread

    return imread(io.BytesIO(data), format="png")


def svg_ids(svg: str, pattern: str) -> list[str]:
    """Element ids matching a pattern; asserts that ids are unique, as SVG requires."""
    ids = re.findall(rf'id="([^"]*{pattern}[^"]*)"', svg)
    assert len(ids) == len(set(ids))
    return ids


def test_graph_drawing_puts_every_node_at_its_height():
    graph = reeb_scad.reeb_graph(load("lattice"), "y")
    plt = pyplot()
    fig, ax = plt.subplots()
    drawn = draw_reeb_graph(graph, ax)
    assert (drawn.nodes, drawn.arcs) == (10, 10)
    by_gid = {c.get_gid(): c for c in ax.collections if (c.get_gid() or "").startswith("reeb-node")}
    assert len(by_gid) == 10
    for node, data in graph.nodes(data=True):
        assert by_gid[f"reeb-node-{node}"].get_offsets()[0][1] == data["height"]
    svg = figures.render(fig, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == graph.number_of_nodes()
    assert len(svg_ids(svg, "-arc-")) == graph.number_of_edges()
    plt.close(fig)


def test_parallel_arcs_are_drawn_apart():
    graph = reeb_scad.reeb_graph(load("4_torus"), "y")
    plt = pyplot()
    fig, ax = plt.subplots()
    draw_reeb_graph(graph, ax)
    arcs = [p for p in ax.patches if (p.get_gid() or "").startswith("reeb-arc-1-2-")]
    assert len(arcs) == 4
    # The midpoint of a quadratic Bezier curve: (start + 2 control + end) / 4.
    middles = sorted(
        round(float((p.get_path().vertices[[0, 1, 1, 2]][:, 0]).mean()), 6) for p in arcs
    )
    assert len(set(middles)) == 4  # four distinct bows
    left, right = ax.get_xlim()
    assert left < min(middles) and max(middles) < right  # and none is clipped
    plt.close(fig)


def test_graph_of_hundreds_of_nodes():
    boxes = np.array(
        [[[3 * i, 0, i % 7], [3 * i + 1, 1, i % 7 + 1 + i % 3]] for i in range(200)], float
    )
    graph = reeb_scad.reeb_graph(boxes)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(12, 6))
    drawn = draw_reeb_graph(graph, ax)
    assert drawn.nodes == 400 and drawn.arcs == 200
    assert len(svg_ids(figures.render(fig, "svg").decode(), "-node-")) == 400
    plt.close(fig)


def test_figure1_shows_both_routes():
    model = load("torus")
    result = figures.figure1(model, Y)
    p = result.panels
    assert p["csg_graph"].nodes == p["mesh_graph"].nodes == 4
    assert p["mesh"] == len(mesh_boxes(model.boxes).mesh.triangles)
    assert p["model0"] == p["model1"] == 4
    data = figures.render(result.figure, "png")
    width, height = png_size(data)
    assert width > 800 and height > 500
    assert png_pixels(data).std() > 0.05  # not a blank page
    svg = figures.render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 8  # two graphs of four nodes


def test_figures_are_the_same_bytes_every_time():
    """Regenerated figures differ only where the drawing does: no date, no random ids."""
    model = load("torus")
    first, second = (figures.render(figures.figure1(model, Y).figure, "svg") for _ in range(2))
    assert first == second
    assert b"<dc:date>" not in first
    assert figures.render(figures.figure1(model, Y).figure, "png") == figures.render(
        figures.figure1(model, Y).figure, "png"
    )


def test_figure8_has_a_row_per_critical_height():
    model = load("torus")
    steps = trace_steps(model, Y)
    result, table = figures.figure8(model, Y)
    assert result.panels["rows"] == len(steps) == 8
    assert result.panels["components"] == [(s.below, s.above) for s in steps]
    assert result.panels["components"][3] == (1, 2)  # the split at y=4
    rows = table.splitlines()[2:]
    assert [r.split()[1] for r in rows] == ["0", "2", "3", "4", "5", "6", "7", "9"]
    assert "new split (1 below, 2 above)" in rows[3] and "none (regular)" in rows[1]
    width, height = png_size(figures.render(result.figure, "png", dpi=50))
    assert height > 6 * width / 4  # a tall figure: eight rows


def test_figure9_gallery_shows_the_lattice_saddles():
    models = {name: load(name) for name in ("torus", "lattice")}
    result = figures.figure9(models, Y)
    raw, csg = result.panels["lattice"]
    assert (raw.nodes, csg.nodes) == (16, 10)  # the tri-mesh result has extra saddles
    assert result.panels["torus"][1].nodes == 4
    svg = figures.render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 8 + 4 + 16 + 10


def test_solid_vs_surface_figure():
    models = {name: load(name) for name in figures.SOLID_VS_SURFACE}
    result = figures.solid_vs_surface(models, 2)
    solid, surface = result.panels["frame_flat"]
    assert (solid.nodes, solid.arcs, surface.nodes, surface.arcs) == (2, 1, 2, 2)
    solid, surface = result.panels["cup"]
    assert (solid.nodes, surface.nodes) == (4, 4)
    svg = figures.render(result.figure, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == 2 + 2 + 4 + 4


def test_figures_command_writes_every_file(tmp_path):
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "reeb_scad.draw.figures",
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


def test_cli_pictures(tmp_path):
    png, svg = tmp_path / "m.png", tmp_path / "m.svg"
    done = run(MODELS / "crown.scad", "--axis", "y", "--png", png, "--svg", svg)
    assert done.returncode == 0, done.stderr
    assert png_size(png.read_bytes())[0] > 600
    assert len(svg_ids(svg.read_text(), "-node-")) == 6
    assert done.stdout == ""


def test_cli_picture_of_a_mesh_file(tmp_path):
    from reeb_scad.mesh.meshing import mesh_boxes as mesh_of

    mesh = mesh_of(load("torus").boxes).mesh
    off = tmp_path / "torus.off"
    lines = ["OFF", f"{len(mesh.vertices)} {len(mesh.triangles)} 0"]
    lines += [" ".join(map(repr, v)) for v in mesh.vertices.tolist()]
    lines += ["3 " + " ".join(map(str, t)) for t in mesh.triangles.tolist()]
    off.write_text("\n".join(lines) + "\n")
    svg = tmp_path / "t.svg"
    assert run(off, "--axis", "y", "--svg", svg).returncode == 0
    assert len(svg_ids(svg.read_text(), "-node-")) == 4


def test_cli_picture_errors_leave_nothing(tmp_path):
    png = tmp_path / "missing" / "m.png"
    done = run(MODELS / "torus.scad", "--png", png)
    assert done.returncode == 1 and "cannot write the output" in done.stderr
    assert not png.exists()


def test_cli_trace():
    done = run(MODELS / "torus.scad", "--axis", "y", "--trace")
    assert done.returncode == 0
    lines = done.stdout.splitlines()
    assert lines[1].split() == ["step", "y", "below", "above", "event", "graph", "change"]
    assert lines[5].split()[:4] == ["4", "4", "1", "2"] and "new split" in lines[5]
    assert len(lines) == 2 + 8
    assert run(MODELS / "torus.scad", "--trace", "--method", "mesh").returncode == 2


def test_missing_matplotlib_is_a_clean_error(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def no_matplotlib(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError(name)
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    with pytest.raises(reeb_scad.ReebScadError) as caught:
        pyplot()
    assert str(caught.value) == (
        "reeb-scad: error: drawing needs matplotlib: pip install 'reeb-scad[draw]'"
    )
