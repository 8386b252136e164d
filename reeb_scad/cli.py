"""The ``reeb-scad`` command."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from reeb_scad import api
from reeb_scad.errors import ReebScadError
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
  cat model.scad | reeb-scad -             read the model from standard input

The model is a union of cubes: cube, translate and union (and blocks) of
OpenSCAD, with literal arguments.  The graph is that of the solid: boxes are
connected through a shared face or volume, never through an edge or corner
alone.  Exit status: 0 done, 1 bad input or output, 2 bad usage.
"""

MAX_WARNINGS = 20


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="reeb-scad",
        description="Exact Reeb graph of an OpenSCAD model of cubes, computed from the CSG.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("model", help="the .scad file, or - for standard input")
    parser.add_argument(
        "--axis", choices=("x", "y", "z"), default="z", help="height axis (default: z)"
    )
    parser.add_argument(
        "--method",
        choices=api.METHODS,
        default="sweep",
        help="sweep: the exact sweep (default); naive: the paper's Algorithm 1, "
        "which misses cubes that touch only face to face",
    )
    parser.add_argument(
        "--domain",
        choices=api.DOMAINS,
        default="solid",
        help="solid: level sets are cross-sections of the solid (default)",
    )
    out = parser.add_argument_group("output (each FILE may be - for standard output)")
    out.add_argument("--dot", metavar="FILE", help="Graphviz DOT")
    out.add_argument("--json", metavar="FILE", help="JSON, networkx node-link data")
    out.add_argument("--graphml", metavar="FILE", help="GraphML")
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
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


def _run(args: argparse.Namespace) -> int:
    if args.model == "-":
        from reeb_scad.scad import decode_source

        model = api.parse(decode_source(sys.stdin.buffer.read(), "<stdin>"), "<stdin>")
    else:
        model = api.load(args.model)
    if not _report(model.warnings, args.strict):
        return 1
    graph = api.reeb_graph(model, axis=args.axis, domain=args.domain, method=args.method)
    if not _report(graph.graph["warnings"], args.strict):
        return 1
    outputs = []
    if args.dot:
        outputs.append((args.dot, to_dot(graph).encode()))
    if args.json:
        outputs.append((args.json, to_json(graph).encode()))
    if args.graphml:
        outputs.append((args.graphml, to_graphml(graph)))
    if outputs:
        write_outputs(outputs)
    else:
        title = (
            f"{args.model}: {len(model)} boxes; Reeb graph of {args.axis} "
            f"({args.domain}, method {args.method})"
        )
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
