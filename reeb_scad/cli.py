"""The ``reeb-scad`` command."""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence

from reeb_scad import api
from reeb_scad.errors import ReebScadError
from reeb_scad.mesh.files import is_mesh_file
from reeb_scad.readwrite import to_dot, to_graphml, to_json, write_outputs
from reeb_scad.text import summary

EXAMPLES = """\
examples:
  reeb-scad model.scad                     print the graph's nodes and totals
  reeb-scad model.scad --dot out.dot       write Graphviz DOT
  reeb-scad model.scad --dot - | dot -Tsvg > graph.svg
  reeb-scad models/torus.scad --axis y     height along y, as in the paper
  reeb-scad model.scad --json g.json --graphml g.graphml
  reeb-scad model.scad --method naive      the paper's Algorithm 1, for comparison
  reeb-scad models/cup.scad --domain surface
                                           the boundary surface's graph, from the boxes
  reeb-scad model.scad --method mesh       mesh with manifold3d, then ascending paths
  reeb-scad models/lattice.scad --axis y --method mesh --raw
                                           the tie-broken mesh graph (extra saddles)
  reeb-scad model.scad --compare           every method side by side, and which agree
  reeb-scad model.scad --png model.png     the model beside its Reeb graph
  reeb-scad models/torus.scad --axis y --trace
                                           the sweep step by step (the paper's Figure 8)
  reeb-scad model.off                      a mesh file (.off .stl .obj .ply): mesh method
  cat model.scad | reeb-scad -             read the model from standard input

The model is a union of cubes: cube, translate and union (and blocks) of
OpenSCAD, with literal arguments.  Boxes are connected through a shared face
or volume, never through an edge or corner alone.  The solid graph follows
the cross-sections; the surface graph follows their boundary curves, which
is what mesh methods compute (the two differ where a cross-section has a
hole).  A sweep running longer than two seconds reports its progress on
standard error.  Exit status: 0 done, 1 bad input or output (or, with
--compare, methods that disagree for no known reason), 2 bad usage.
"""

MAX_WARNINGS = 20
PROGRESS_AFTER = 2.0  # seconds: a sweep that runs this long reports its progress on stderr
PROGRESS_PERIOD = 2.0  # seconds between reports


class _Progress:
    """Reports a sweep's progress on stderr, from PROGRESS_AFTER seconds into it on.

    The sweeps call it every few heights; most runs end before it says anything.
    """

    def __init__(self) -> None:
        self.next = time.monotonic() + PROGRESS_AFTER

    def __call__(self, done: int, total: int) -> None:
        now = time.monotonic()
        if done and now >= self.next:
            self.next = now + PROGRESS_PERIOD
            print(
                f"reeb-scad: sweep {100 * done // total}% ({done} of {total} heights)",
                file=sys.stderr,
                flush=True,
            )


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="reeb-scad",
        description="Exact Reeb graph of an OpenSCAD model of cubes, computed from the CSG.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "model", help="the .scad file, a mesh file (.off .stl .obj .ply), or - for standard input"
    )
    parser.add_argument(
        "--axis", choices=("x", "y", "z"), default="z", help="height axis (default: z)"
    )
    parser.add_argument(
        "--method",
        choices=api.METHODS,
        help="sweep: the exact sweep (default for .scad); naive: the paper's Algorithm 1, "
        "which misses cubes that touch only face to face; mesh: mesh the union with "
        "manifold3d and run ascending paths (default for mesh files; implies --domain surface)",
    )
    parser.add_argument(
        "--domain",
        choices=api.DOMAINS,
        help="solid: level sets are cross-sections of the solid (default for sweep and "
        "naive); surface: level sets are their boundary curves, as mesh methods compute "
        "(sweep and mesh)",
    )
    parser.add_argument(
        "--raw",
        action="store_true",
        help="with --method mesh: the tie-broken graph as ascending paths finds it, "
        "with extra saddle pairs at tied heights (the paper's 'Tri Mesh Result')",
    )
    parser.add_argument(
        "--compare",
        action="store_true",
        help="run every method that applies, print a table and say which agree",
    )
    out = parser.add_argument_group("output (each FILE may be - for standard output)")
    out.add_argument("--dot", metavar="FILE", help="Graphviz DOT")
    out.add_argument("--json", metavar="FILE", help="JSON, networkx node-link data")
    out.add_argument("--graphml", metavar="FILE", help="GraphML")
    out.add_argument("--png", metavar="FILE", help="a picture: the model beside its Reeb graph")
    out.add_argument("--svg", metavar="FILE", help="the same picture as SVG")
    parser.add_argument(
        "--trace",
        action="store_true",
        help="print the sweep's steps: height, components below and above, event, graph change",
    )
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _check_usage(parser, args)
    try:
        return _run(args)
    except ReebScadError as exc:
        print(exc, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    except (RecursionError, MemoryError) as exc:
        print(
            f"{args.model}: error: the model is too large or too deeply nested "
            f"({type(exc).__name__})",
            file=sys.stderr,
        )
        return 1


def _check_usage(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    mesh_input = is_mesh_file(args.model)
    if args.method is None:
        args.method = "mesh" if mesh_input else "sweep"
    if args.domain is None:
        args.domain = api.DEFAULT_DOMAIN[args.method]
    if mesh_input and args.method != "mesh":
        parser.error(f"{args.model} is a mesh: only --method mesh applies to it")
    if (args.method, args.domain) not in api.SUPPORTED:
        parser.error(
            f"--method {args.method} computes the {api.DEFAULT_DOMAIN[args.method]} graph, "
            f"not --domain {args.domain}"
        )
    if args.raw and args.method != "mesh":
        parser.error("--raw applies to --method mesh only")
    outputs = args.dot or args.json or args.graphml or args.png or args.svg
    if args.compare and (outputs or mesh_input or args.raw or args.trace):
        parser.error("--compare prints a table: it takes a .scad model and no outputs")
    if args.trace and (args.method != "sweep" or args.domain != "solid"):
        parser.error("--trace follows the solid sweep (--method sweep)")


def _run(args: argparse.Namespace) -> int:
    if is_mesh_file(args.model):
        from reeb_scad.mesh.files import load_mesh

        mesh = load_mesh(args.model)
        graph = api.mesh_reeb_graph(mesh, args.axis, raw=args.raw)
        size = f"{len(mesh.triangles)} triangles"
        return _write(args, graph, size, lambda: _picture(args, graph, mesh=mesh))
    if args.model == "-":
        from reeb_scad.scad import decode_source

        model = api.parse(decode_source(sys.stdin.buffer.read(), "<stdin>"), "<stdin>")
    else:
        model = api.load(args.model)
    if not _report(model.warnings, args.strict):
        return 1
    if args.compare:
        from reeb_scad.compare import compare, format_comparison

        result = compare(model, args.axis)
        title = f"{args.model}: {len(model)} boxes; Reeb graphs of {args.axis}"
        sys.stdout.write(format_comparison(result, title))
        return 0 if result.ok else 1
    graph = api.reeb_graph(
        model,
        axis=args.axis,
        domain=args.domain,
        method=args.method,
        raw=args.raw,
        progress=_Progress(),
    )
    if not _report(graph.graph["warnings"], args.strict):
        return 1
    if args.trace:
        from reeb_scad.trace import format_trace, trace_steps

        axis = "xyz".index(args.axis)
        sys.stdout.write(format_trace(trace_steps(model, axis), axis, f"{args.model}: sweep"))
    return _write(args, graph, f"{len(model)} boxes", lambda: _picture(args, graph, model=model))


def _picture(args: argparse.Namespace, graph, model=None, mesh=None):
    from reeb_scad.draw import figures

    axis = "xyz".index(args.axis)
    if model is not None:
        return figures.model_and_graph(model, graph, axis, args.model).figure
    return figures.mesh_and_graph(mesh, graph, axis, args.model).figure


def _write(args: argparse.Namespace, graph, size: str, picture) -> int:
    outputs = []
    if args.dot:
        outputs.append((args.dot, to_dot(graph).encode()))
    if args.json:
        outputs.append((args.json, to_json(graph).encode()))
    if args.graphml:
        outputs.append((args.graphml, to_graphml(graph)))
    if args.png or args.svg:
        from reeb_scad.draw.figures import render

        figure = picture()
        for path, fmt in ((args.png, "png"), (args.svg, "svg")):
            if path:
                outputs.append((path, render(figure, fmt)))
    if outputs:
        write_outputs(outputs)
    elif not args.trace:
        method = args.method + (" --raw" if args.raw else "")
        title = f"{args.model}: {size}; Reeb graph of {args.axis} ({args.domain}, method {method})"
        sys.stdout.write(summary(graph, title))
    return 0


def _report(warnings, strict: bool) -> bool:
    """Print warnings (as errors with --strict); False when they stop the run."""
    shown = [str(w) for w in warnings]
    if strict:
        shown = [w.replace(": warning: ", ": error: ", 1) + " [--strict]" for w in shown]
    for line in shown[:MAX_WARNINGS]:
        print(line, file=sys.stderr)
    if len(shown) > MAX_WARNINGS:
        print(f"reeb-scad: ... and {len(shown) - MAX_WARNINGS} more", file=sys.stderr)
    return not (strict and shown)


def _version() -> str:
    from reeb_scad import __version__

    return __version__


if __name__ == "__main__":
    sys.exit(main())
