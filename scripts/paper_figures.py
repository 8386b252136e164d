"""The seed paper's figures, regenerated from its models with the library.

    make figures      (or: python scripts/paper_figures.py --models models --out figures)

writes figure1, figure8 and figure9 as PNG and SVG (and figure8's step table
as text), and solid_vs_surface (a flat frame and a cup, height axis z).  The
paper's models use the height axis y.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from reeb_scad import api
from reeb_scad.axes import AXES, axis_index
from reeb_scad.draw import new_figure, render
from reeb_scad.draw.graph import draw_reeb_graph
from reeb_scad.draw.model import draw_boxes, draw_mesh, draw_plane
from reeb_scad.draw.pictures import Drawing
from reeb_scad.draw.sections import draw_section, plane_bounds
from reeb_scad.model import Model
from reeb_scad.readwrite import write_outputs
from reeb_scad.text import number
from reeb_scad.trace import describe_change, format_trace, trace_steps

GALLERY = [
    "torus",
    "vert_line",
    "fork_join",
    "fork",
    "join",
    "crown",
    "4_torus",
    "flat_line",
    "kissing_torus",
    "lattice",
]


def figure1(model: Model, axis: int) -> Drawing:
    """CSG to Reeb graph, beside CSG to mesh to Reeb graph."""
    from reeb_scad.mesh.meshing import mesh_boxes

    fig = new_figure(figsize=(11, 7))
    grid = fig.add_gridspec(2, 3, width_ratios=[1, 1, 1.1])
    csg = api.reeb_graph(model, axis)
    meshed = mesh_boxes(model.boxes)
    mesh_graph = api.mesh_reeb_graph(meshed.mesh, axis)
    panels = {}
    for row in range(2):
        ax = fig.add_subplot(grid[row, 0], projection="3d")
        panels[f"model{row}"] = draw_boxes(model.boxes, axis, ax)
        ax.set_title("CSG model", fontsize=10)
    text = fig.add_subplot(grid[0, 1])
    text.axis("off")
    text.annotate(
        "",
        xy=(0.95, 0.5),
        xytext=(0.05, 0.5),
        arrowprops={"arrowstyle": "-|>", "lw": 2, "color": "#2ca02c"},
    )
    text.text(0.5, 0.6, "sweep directly\nfrom the CSG", ha="center", fontsize=10)
    ax = fig.add_subplot(grid[1, 1], projection="3d")
    panels["mesh"] = draw_mesh(meshed.mesh.vertices, meshed.mesh.triangles, axis, ax)
    ax.set_title(f"mesh ({len(meshed.mesh.triangles)} triangles)", fontsize=10)
    panels["csg_graph"] = draw_reeb_graph(
        csg, fig.add_subplot(grid[0, 2]), title="Reeb graph from the CSG", name="csg"
    )
    panels["mesh_graph"] = draw_reeb_graph(
        mesh_graph, fig.add_subplot(grid[1, 2]), title="Reeb graph from the mesh", name="mesh"
    )
    fig.suptitle("Figure 1: the Reeb graph computed directly from CSG, and through a mesh")
    return Drawing(fig, panels)


def figure8(model: Model, axis: int) -> tuple[Drawing, str]:
    """The sweep's walk: per critical height the plane, the sections below and above, the graph."""
    steps = trace_steps(model, axis, labels=True)
    graph = api.reeb_graph(model, axis)
    fig = new_figure(figsize=(12, 2.6 * len(steps)))
    grid = fig.add_gridspec(len(steps), 4, width_ratios=[1, 0.8, 0.8, 1.2], top=_top(fig))
    bounds = plane_bounds(model.boxes, axis)
    panels = {"rows": len(steps), "components": []}
    for row, step in enumerate(steps):
        ax = fig.add_subplot(grid[row, 0], projection="3d")
        present = (model.boxes[:, 0, axis] <= step.height) & (
            model.boxes[:, 1, axis] >= step.height
        )
        colours = ["#8fb3d9" if p else "#e0e0e0" for p in present]
        draw_boxes(model.boxes, axis, ax, colours=colours, alpha=0.85)
        draw_plane(step.height, model.boxes, axis, ax)
        ax.set_title(f"step {row + 1}: {AXES[axis]} = {number(step.height)}", fontsize=9)
        for column, labels, count, where in (
            (1, step.labels_below, step.below, "below"),
            (2, step.labels_above, step.above, "above"),
        ):
            title = f"just {where}: {count} component(s)"
            ax = fig.add_subplot(grid[row, column])
            draw_section(model.boxes, labels, axis, bounds, title, ax)
        panels["components"].append(
            (len(set(step.labels_below.values())), len(set(step.labels_above.values())))
        )
        built = [v for v, d in graph.nodes(data=True) if d["height"] <= step.height]
        new = [v for v in built if graph.nodes[v]["height"] == step.height]
        arcs = list(graph.edges(keys=True))
        draw_reeb_graph(
            graph,
            fig.add_subplot(grid[row, 3]),
            legend=row == 0,
            title=describe_change(step),
            highlight_nodes=new,
            highlight_arcs=[(u, v, k) for u, v, k in arcs if v in new],
            faded_nodes=[v for v in graph if v not in built],
            faded_arcs=[(u, v, k) for u, v, k in arcs if graph.nodes[v]["height"] > step.height],
            name=f"step{row + 1}",
        )
    fig.suptitle("Figure 8: the sweep through the model, one row per critical height", y=1.0)
    table = format_trace(steps, axis, "Figure 8: steps of the sweep")
    return Drawing(fig, panels), table


def figure9(models: dict[str, Model], axis: int) -> Drawing:
    """The gallery: each model, its tri-mesh result (tie-broken) and its CSG result."""
    fig, grid = _model_rows(models, axis, width=11, row_height=3.2)
    panels = {}
    for row, (name, model) in enumerate(models.items()):
        raw = api.reeb_graph(model, axis, method="mesh", raw=True)
        csg = api.reeb_graph(model, axis)
        panels[name] = (
            draw_reeb_graph(
                raw,
                fig.add_subplot(grid[row, 1]),
                legend=False,
                title="Tri Mesh Result" if row == 0 else None,
                name=f"{name}-mesh",
            ),
            draw_reeb_graph(
                csg,
                fig.add_subplot(grid[row, 2]),
                legend=row == 0,
                title="CSG Result" if row == 0 else None,
                name=f"{name}-csg",
            ),
        )
    fig.suptitle("Figure 9: the paper's models, the tri-mesh result and the CSG result", y=1.0)
    return Drawing(fig, panels)


SOLID_VS_SURFACE = ["frame_flat", "cup"]


def solid_vs_surface(models: dict[str, Model], axis: int) -> Drawing:
    """Each model beside its solid graph and its surface graph (both by the sweep)."""
    fig, grid = _model_rows(models, axis, width=12, row_height=3.4, wspace=0.45)
    panels = {}
    for row, (name, model) in enumerate(models.items()):
        panels[name] = tuple(
            draw_reeb_graph(
                api.reeb_graph(model, axis, domain),
                fig.add_subplot(grid[row, column]),
                legend=True,
                title=f"{domain}: level sets are {what}",
                name=f"{name}-{domain}",
            )
            for column, domain, what in (
                (1, "solid", "cross-sections"),
                (2, "surface", "boundary curves"),
            )
        )
    fig.suptitle("Solid and surface Reeb graphs: they differ where a cross-section has a hole")
    return Drawing(fig, panels)


def _model_rows(models: dict[str, Model], axis: int, *, width, row_height, **grid_options):
    """A figure with a row per model: the model in 3D, then room for two graphs."""
    fig = new_figure(figsize=(width, row_height * len(models)))
    grid = fig.add_gridspec(
        len(models), 3, width_ratios=[0.9, 1.1, 1.1], top=_top(fig), **grid_options
    )
    for row, (name, model) in enumerate(models.items()):
        ax = fig.add_subplot(grid[row, 0], projection="3d")
        draw_boxes(model.boxes, axis, ax)
        ax.set_title(name, fontsize=10)
    return fig, grid


def _top(fig) -> float:
    """Leave room for the title and no more: about half an inch, however tall the figure."""
    return 1 - 0.6 / fig.get_figheight()


def write(drawing: Drawing, stem: Path) -> list[Path]:
    paths = [stem.with_suffix(".png"), stem.with_suffix(".svg")]
    write_outputs([(str(p), render(drawing.figure, p.suffix[1:])) for p in paths])
    return paths


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Regenerate the seed paper's figures.")
    parser.add_argument("--models", type=Path, default=Path("models"))
    parser.add_argument("--out", type=Path, default=Path("figures"))
    parser.add_argument("--only", choices=("1", "8", "9", "surface"), action="append")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    axis = axis_index("y")
    wanted = args.only or ["1", "8", "9", "surface"]
    written: list[Path] = []
    start = time.perf_counter()
    torus = api.load(args.models / "torus.scad")
    if "1" in wanted:
        written += write(figure1(torus, axis), args.out / "figure1")
    if "8" in wanted:
        fig, table = figure8(torus, axis)
        written += write(fig, args.out / "figure8")
        (args.out / "figure8_steps.txt").write_text(table)
        written.append(args.out / "figure8_steps.txt")
    if "9" in wanted:
        models = {name: api.load(args.models / f"{name}.scad") for name in GALLERY}
        written += write(figure9(models, axis), args.out / "figure9")
    if "surface" in wanted:
        models = {name: api.load(args.models / f"{name}.scad") for name in SOLID_VS_SURFACE}
        written += write(solid_vs_surface(models, axis_index("z")), args.out / "solid_vs_surface")
    for path in written:
        print(path, file=sys.stderr)
    print(f"{len(written)} files in {time.perf_counter() - start:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
