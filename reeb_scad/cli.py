"""The ``reeb-scad`` command."""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import os
import sys
import threading
import time
from collections.abc import Sequence
from functools import cache
from typing import TYPE_CHECKING

from reeb_scad import methods
from reeb_scad.axes import axis_index
from reeb_scad.csg.writer import to_csg
from reeb_scad.errors import Diagnostic, ReebScadError, UnsupportedError
from reeb_scad.gcpause import paused_gc
from reeb_scad.mesh.suffixes import is_mesh_file
from reeb_scad.methods import DOMAINS, METHODS
from reeb_scad.readwrite import WRITERS, write_outputs
from reeb_scad.scad import parser as parser_module
from reeb_scad.scad.evaluate import evaluate_source, model_of
from reeb_scad.scad.parser import decode_source, read_limited, read_source
from reeb_scad.text import summary

if TYPE_CHECKING:
    from reeb_scad.model import Model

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
  reeb-scad model.off                      a mesh file (.stl .obj .ply .3mf .amf too): mesh method
  cat model.scad | reeb-scad -             read the model from standard input
  reeb-scad model.scad --csg out.csg       the evaluated CSG tree, as OpenSCAD's .csg
  reeb-scad model.scad -D size=3           override an assignment, as OpenSCAD's -D

The model is an OpenSCAD 2021.01 program, evaluated as OpenSCAD does (modules,
functions, loops, include and use through OPENSCADPATH, echo on standard
error); the sweep reads the boxes of its CSG tree: cubes under unions,
differences, intersections and quarter turns, exactly.  Boxes are connected
through a shared face or volume, never through an edge or corner alone.  The
solid graph follows the cross-sections; the surface graph follows their
boundary curves, which is what mesh methods compute (the two differ where a
cross-section has a hole).  A sweep running longer than two seconds reports
its progress on standard error.  Parsed files are kept in ~/.cache/reeb-scad
(REEB_SCAD_CACHE=off keeps none).  Exit status: 0 done, 1 bad input or output
(or, with --compare, methods that disagree for no known reason), 2 bad usage.
"""

MAX_WARNINGS = 20
PROGRESS_AFTER = 2.0  # seconds: a sweep that runs this long reports its progress on stderr
PROGRESS_PERIOD = 2.0  # seconds between reports
HEARTBEAT_POLL = 0.25  # seconds between the stage reporter's looks at the clock
NAIVE_WARN = 500  # boxes: beyond, --method naive warns of its cost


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


class _Heartbeat:
    """Says on stderr which stage runs, once it has run PROGRESS_AFTER seconds, and again
    every PROGRESS_PERIOD seconds: reading, evaluating, meshing, the paper's algorithm,
    drawing and writing report so, as the sweep reports its percentage."""

    def __init__(self) -> None:
        self.stage: str | None = None
        self.start = self.next = 0.0
        self.thread = threading.Thread(target=self._beat, name="reeb-scad-progress", daemon=True)

    @contextlib.contextmanager
    def __call__(self, stage: str):
        self.start = time.monotonic()
        self.next = self.start + PROGRESS_AFTER
        self.stage = stage
        if not self.thread.is_alive():
            self.thread.start()
        try:
            yield
        finally:
            self.stage = None

    def _beat(self) -> None:
        while True:
            time.sleep(HEARTBEAT_POLL)
            stage, now = self.stage, time.monotonic()
            if stage is not None and now >= self.next:
                self.next = now + PROGRESS_PERIOD
                print(f"reeb-scad: {stage} ({now - self.start:.0f} s)", file=sys.stderr, flush=True)


_stage = _Heartbeat()


class _Once(argparse.Action):
    """An option that may be given once: a second ``--json`` is an error, not the last wins."""

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        if option_string in getattr(namespace, "_given", set()):
            parser.error(f"{option_string} is given twice")
        namespace._given = getattr(namespace, "_given", set()) | {option_string}
        setattr(namespace, self.dest, values)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="reeb-scad",
        description="Exact Reeb graph of an OpenSCAD model, computed from the CSG.",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        allow_abbrev=False,  # --ax is no option: a typo should not pass for one
    )
    parser.add_argument(
        "model",
        help="the .scad file, a mesh file (.off .stl .obj .ply .3mf .amf), or - for standard input",
    )
    _add_graph_options(parser)
    _add_output_options(parser)
    _add_run_options(parser)
    return parser


def _add_graph_options(parser: argparse.ArgumentParser) -> None:
    """Which graph: the height, the method and domain, the program's variables."""
    parser.add_argument(
        "--axis",
        choices=("x", "y", "z"),
        default="z",
        action=_Once,
        help="height axis (default: z)",
    )
    parser.add_argument(
        "--method",
        choices=(methods.AUTO, *METHODS),
        action=_Once,
        help="auto (default for .scad): the exact sweep when the model is boxes, else the "
        "mesh route, saying which on the summary line; "
        + "; ".join(f"{m.name}: {m.summary}" for m in METHODS.values()),
    )
    parser.add_argument(
        "--domain",
        choices=DOMAINS,
        action=_Once,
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
    parser.add_argument(
        "-D",
        dest="defines",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="set a variable, overriding the model's own assignment (as OpenSCAD's -D)",
    )


def _add_output_options(parser: argparse.ArgumentParser) -> None:
    """One flag per writer, and ``--csg``."""
    out = parser.add_argument_group("output (each FILE may be - for standard output)")
    out.add_argument(
        "--csg",
        metavar="FILE",
        action=_Once,
        help="the evaluated CSG tree in OpenSCAD's .csg format (alone: no Reeb graph is computed)",
    )
    for writer in WRITERS.values():
        out.add_argument(f"--{writer.name}", metavar="FILE", action=_Once, help=writer.help)


def _add_run_options(parser: argparse.ArgumentParser) -> None:
    """How the run goes: the trace, warnings as errors, the input limit, the version."""
    parser.add_argument(
        "--trace",
        action="store_true",
        help="print the sweep's steps: height, components below and above, event, graph change",
    )
    parser.add_argument("--strict", action="store_true", help="treat warnings as errors")
    parser.add_argument(
        "--max-input",
        type=int,
        default=parser_module.MAX_INPUT // 2**20,
        metavar="MB",
        help="read models of at most MB megabytes (default: %(default)s)",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _check_usage(parser, args)
    try:
        with paused_gc():  # a run makes millions of acyclic objects; collections only slow it
            status = _run(args)
            sys.stdout.flush()  # here, where a full disk or a closed pipe can still be told
            return status
    except ReebScadError as exc:
        if exc.pos is None and exc.file is None:  # about the whole model: name it
            exc.file = "<stdin>" if args.model == "-" else args.model
        for warning in exc.warnings[:MAX_WARNINGS]:
            print(warning, file=sys.stderr)
        print(exc, file=sys.stderr)
        return 1
    except BrokenPipeError:  # the reader went away (| head): stop quietly, as Unix tools do
        _silence_stdout()
        return 1
    except OSError as exc:
        if exc.filename is not None:
            raise
        print(
            f"<stdout>: error: cannot write to standard output: {exc.strerror or exc}",
            file=sys.stderr,
        )
        _silence_stdout()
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


def _silence_stdout() -> None:
    """Point standard output at the null device, so that Python's exit flushes nothing."""
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, sys.stdout.fileno())
    os.close(null)


def _check_usage(parser: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    mesh_input = is_mesh_file(args.model)
    readers = [m.name for m in METHODS.values() if m.reads_meshes]
    if args.method is None:
        args.method = readers[0] if mesh_input else methods.AUTO
    # auto is checked as the sweep it takes for boxes; --trace on a meshed model, when run
    method = METHODS["sweep" if args.method == methods.AUTO else args.method]
    if args.domain is None:
        args.domain = method.domains[0]
    if mesh_input and not method.reads_meshes:
        parser.error(f"{args.model} is a mesh: only --method {readers[0]} applies to it")
    if args.domain not in method.domains:
        parser.error(
            f"--method {args.method} computes the {method.domains[0]} graph, "
            f"not --domain {args.domain}"
        )
    if args.raw and not method.allows("raw", args.domain):
        takers = [m.name for m in METHODS.values() if "raw" in m.options]
        parser.error(f"--raw applies to --method {takers[0]} only")
    outputs = any(getattr(args, name) is not None for name in WRITERS)
    if mesh_input and (args.csg is not None or args.defines):
        parser.error(f"{args.model} is a mesh: --csg and -D apply to OpenSCAD programs")
    if args.compare and (outputs or args.csg is not None or mesh_input or args.raw or args.trace):
        parser.error("--compare prints a table: it takes a .scad model and no outputs")
    if args.trace and not method.allows("trace", args.domain):
        parser.error("--trace follows the solid sweep (--method sweep)")


def _run(args: argparse.Namespace) -> int:
    if is_mesh_file(args.model):
        return _run_mesh_file(args)
    parser_module.MAX_INPUT = args.max_input * 2**20  # for included files too
    with _stage("reading the model"):
        text, name = _source(args.model, parser_module.MAX_INPUT)
    options = {"defines": args.defines, "on_echo": _echo, "cache": args.model != "-"}
    if args.csg is not None and not any(getattr(args, name) is not None for name in WRITERS):
        return _write_csg_only(args, text, name, options)
    with _stage("evaluating the program"):  # numpy is loaded once the tree is made
        model = model_of(evaluate_source(text, name, **options), name)
    del text
    meshed = args.method == "mesh" or (args.method == methods.AUTO and model.curved is not None)
    if args.csg is None and not meshed and not args.compare:
        model = dataclasses.replace(model, tree=None)  # only --csg and meshing read the tree
    if not _report(model.warnings, args.strict):
        return 1
    if args.compare:
        return _run_compare(args, model)
    return _run_model(args, model, meshed)


def _run_mesh_file(args: argparse.Namespace) -> int:
    """A mesh file (.off .stl .obj .ply .3mf .amf): read, checked, and its graph written."""
    from reeb_scad.mesh.files import load_mesh

    read_warnings: list[Diagnostic] = []
    with _stage("reading the mesh"):
        mesh = load_mesh(args.model, read_warnings)
    if not _report(read_warnings + _mesh_warnings(mesh, args.model), args.strict):
        return 1
    with _stage("computing the Reeb graph of the mesh"):
        result = methods.run(mesh, axis_index(args.axis), args.domain, args.method, raw=args.raw)
    graph = result.arrays()
    size = f"{len(mesh.triangles)} triangles"
    return _write(args, graph, size, lambda: _picture(args, graph, mesh=mesh))


def _write_csg_only(args: argparse.Namespace, text: str, name: str, options: dict) -> int:
    """``--csg`` alone: the evaluated tree is written and no graph is computed."""
    with _stage("evaluating the program"):
        evaluation = evaluate_source(text, name, **options)
    if not _report(evaluation.warnings, args.strict):
        return 1
    write_outputs([(args.csg, to_csg(evaluation.tree).encode())], sys.stdout.buffer, inputs=(name,))
    return 0


def _run_compare(args: argparse.Namespace, model: Model) -> int:
    """``--compare``: every method that applies, as a table; status 1 when they disagree."""
    from reeb_scad.compare import compare, format_comparison

    axis = axis_index(args.axis)
    with _stage("running every method"):
        comparison = compare(model, axis)
    if not _report(methods.contact_warnings(model, axis), args.strict):
        return 1
    if model.curved is not None:
        from reeb_scad.mesh.meshing import mesh_model

        size = f"{len(mesh_model(model).mesh.triangles)} triangles (not boxes)"
    else:
        size = f"{len(model)} boxes"
    title = f"{args.model}: {size}; Reeb graphs of {args.axis}"
    sys.stdout.write(format_comparison(comparison, title))
    return 0 if comparison.ok else 1


def _run_model(args: argparse.Namespace, model: Model, meshed: bool) -> int:
    """One method on an evaluated program, its graph written (and its trace printed)."""
    axis = axis_index(args.axis)
    if args.method == "naive" and len(model) > NAIVE_WARN:
        print(
            f"{args.model}: note: --method naive is the paper's Algorithm 1, O(n^3): "
            f"{len(model)} boxes may take minutes (the sweep takes seconds)",
            file=sys.stderr,
        )
    if args.trace and meshed:
        route = methods.choose(model)[1]
        raise UnsupportedError(f"--trace follows the solid sweep; this model is meshed ({route})")
    stage = "meshing and computing the Reeb graph" if meshed else f"running --method {args.method}"
    with _stage(stage) if meshed or args.method == "naive" else contextlib.nullcontext():
        result = methods.run(
            model,
            axis,
            args.domain,
            args.method,
            raw=args.raw,
            trace=args.trace,
            progress=_Progress(),
        )
    if not _report(result.diagnostics, args.strict):
        return 1
    graph = result.arrays()
    if args.trace:
        from reeb_scad.trace import format_trace

        sys.stdout.write(format_trace(result.steps, axis, f"{args.model}: sweep"))
    csg = [(args.csg, to_csg(model.tree).encode())] if args.csg is not None else []
    if meshed:
        from reeb_scad.mesh.meshing import mesh_model

        mesh = mesh_model(model).mesh
        size = f"{len(mesh.triangles)} triangles"
        picture = lambda: _picture(args, graph, mesh=mesh)  # noqa: E731
    else:
        size, picture = f"{len(model)} boxes", lambda: _picture(args, graph, model=model)
    return _write(args, graph, size, picture, csg, route=result.route)


def _mesh_warnings(mesh, name: str) -> list[Diagnostic]:
    """A mesh that encloses no volume is a flat surface: its graph is seldom what was meant."""
    import numpy as np

    extents = np.ptp(mesh.vertices, axis=0) if len(mesh.vertices) else np.zeros(3)
    flat = not extents.all()
    if not flat:  # against its bounding box, divided out: 1e300 ** 3 would overflow
        with np.errstate(all="ignore"):
            ratio = abs(mesh.volume()) / extents[0] / extents[1] / extents[2]
        flat = bool(ratio <= 1e-12)
    if flat:
        return [Diagnostic("the mesh encloses no volume: it is flat (two sides of one sheet)",
                           file=name)]  # fmt: skip
    return []


def _source(model: str, limit: int) -> tuple[str, str]:
    """The program's text and the name messages give it by."""
    if model == "-":
        return decode_source(read_limited(sys.stdin.buffer, "<stdin>", limit), "<stdin>"), "<stdin>"
    return read_source(model, limit), model


def _echo(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _picture(args: argparse.Namespace, graph, model=None, mesh=None):
    from reeb_scad.draw import pictures

    axis = axis_index(args.axis)
    if model is not None:
        return pictures.model_and_graph(model, graph, axis, args.model)
    return pictures.mesh_and_graph(mesh, graph, axis, args.model)


def _write(args: argparse.Namespace, graph, size: str, picture, outputs=(), route="") -> int:
    picture = cache(picture)  # drawn once, for --png and --svg alike
    with _stage("drawing and writing the outputs"):
        outputs = [
            *outputs,
            *[
                (path, writer.export(graph, picture))
                for name, writer in WRITERS.items()
                if (path := getattr(args, name)) is not None
            ],
        ]
        if outputs:
            write_outputs(outputs, sys.stdout.buffer, inputs=(args.model,))
    if not outputs and not args.trace:
        method = f"method {args.method}" + (" --raw" if args.raw else "")
        if route:
            method = f"{method}, {route}"
        title = f"{args.model}: {size}; Reeb graph of {args.axis} ({args.domain}, {method})"
        sys.stdout.write(summary(graph, title))
    return 0


def _report(warnings, strict: bool) -> bool:
    """Print warnings (as errors with --strict); False when they stop the run."""
    warnings = list(warnings)
    for warning in warnings[:MAX_WARNINGS]:  # only what is shown is formatted
        print(warning.as_error() if strict else str(warning), file=sys.stderr)
    if len(warnings) > MAX_WARNINGS:
        print(f"reeb-scad: ... and {len(warnings) - MAX_WARNINGS} more", file=sys.stderr)
    return not (strict and warnings)


def _version() -> str:
    from reeb_scad import __version__

    return __version__
