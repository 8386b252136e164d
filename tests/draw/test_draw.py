"""Drawings: what they draw is checked (nodes, arcs, heights, panels), not only that they run."""

import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import MODELS
from conftest import run_cli as run
from pictures import png_size, svg_ids

pytest.importorskip("matplotlib")

import reeb_scad  # noqa: E402
from reeb_scad.draw import new_figure, render  # noqa: E402
from reeb_scad.draw.graph import draw_reeb_graph, drawn_counts  # noqa: E402

Y = 1


def load(name):
    return reeb_scad.load(MODELS / f"{name}.scad")


def test_graph_drawing_puts_every_node_at_its_height():
    graph = reeb_scad.reeb_graph(load("lattice"), "y")
    fig = new_figure()
    ax = fig.add_subplot()
    assert draw_reeb_graph(graph, ax) is ax
    assert drawn_counts(ax) == (10, 10)
    by_gid = {c.get_gid(): c for c in ax.collections if (c.get_gid() or "").startswith("reeb-node")}
    assert len(by_gid) == 10
    for node, data in graph.nodes(data=True):
        assert by_gid[f"reeb-node-{node}"].get_offsets()[0][1] == data["height"]
    svg = render(fig, "svg").decode()
    assert len(svg_ids(svg, "-node-")) == graph.number_of_nodes()
    assert len(svg_ids(svg, "-arc-")) == graph.number_of_edges()


def test_parallel_arcs_are_drawn_apart():
    graph = reeb_scad.reeb_graph(load("4_torus"), "y")
    ax = draw_reeb_graph(graph, new_figure().add_subplot())
    arcs = [p for p in ax.patches if (p.get_gid() or "").startswith("reeb-arc-1-2-")]
    assert len(arcs) == 4
    # The midpoint of a quadratic Bezier curve: (start + 2 control + end) / 4.
    middles = sorted(
        round(float((p.get_path().vertices[[0, 1, 1, 2]][:, 0]).mean()), 6) for p in arcs
    )
    assert len(set(middles)) == 4  # four distinct bows
    left, right = ax.get_xlim()
    assert left < min(middles) and max(middles) < right  # and none is clipped


def test_graph_of_hundreds_of_nodes():
    boxes = np.array(
        [[[3 * i, 0, i % 7], [3 * i + 1, 1, i % 7 + 1 + i % 3]] for i in range(200)], float
    )
    graph = reeb_scad.reeb_graph(boxes)
    fig = new_figure(figsize=(12, 6))
    ax = draw_reeb_graph(graph, fig.add_subplot())
    assert drawn_counts(ax) == (400, 200)
    assert len(svg_ids(render(fig, "svg").decode(), "-node-")) == 400


def test_graphs_of_thousands_of_arcs_are_a_few_collections():
    """A 5000-piece checkerboard: one collection of arcs, one of nodes per kind (it was
    one artist per arc, and a 20,000-piece board did not draw in 400 s)."""
    boxes = np.array([[[i, j, 0], [i + 1, j + 1, 1]] for i in range(100) for j in range(100)
                      if (i + j) % 2 == 0], float)  # fmt: skip
    graph = reeb_scad.reeb_graph(boxes)
    fig = new_figure()
    ax = draw_reeb_graph(graph, fig.add_subplot())
    assert drawn_counts(ax) == (10_000, 5000)
    assert len(ax.collections) <= 1 + 2 * 5 and not ax.patches  # arcs; nodes and legend by kind
    assert png_size(render(fig, "png"))[0] > 0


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
        new_figure()
    assert str(caught.value) == (
        "reeb-scad: error: drawing needs matplotlib: pip install 'reeb-scad[draw]'"
    )


def test_pictures_leave_the_backend_alone():
    """Writing a picture neither imports pyplot nor chooses a backend."""
    code = (
        "import sys, matplotlib; before = matplotlib.rcParams._get('backend'); "
        "import reeb_scad; from reeb_scad.draw import pictures, render; "
        "m = reeb_scad.parse('cube(1);'); "
        "render(pictures.model_and_graph(m, reeb_scad.reeb_graph(m), 2).figure, 'png'); "
        "print('matplotlib.pyplot' in sys.modules, matplotlib.rcParams._get('backend') == before)"
    )
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["False", "True"]


def test_drawing_functions_make_axes_only_when_none_are_given():
    import matplotlib.pyplot as plt

    from reeb_scad.draw.model import draw_boxes
    from reeb_scad.draw.sections import draw_section, plane_bounds

    model = load("torus")
    graph = reeb_scad.reeb_graph(model, "y")
    ax = draw_reeb_graph(graph)
    assert drawn_counts(ax) == (4, 4)
    ax3d = draw_boxes(model.boxes, Y)
    assert ax3d.name == "3d" and ax3d.figure is not ax.figure
    given = new_figure().add_subplot()
    labels = dict.fromkeys(range(len(model.boxes)), 0)
    assert draw_section(model.boxes, labels, Y, plane_bounds(model.boxes, Y), ax=given) is given
    plt.close("all")
