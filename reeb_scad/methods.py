"""The table of methods: what each computes, from what input, and how it is run.

A method computes the Reeb graph of a height in one or more *domains*
(``"solid"``: level sets are cross-sections; ``"surface"``: they are the
boundary curves).  Every method returns one :class:`MethodResult`: the
:class:`~reeb_scad.graph.RawGraph` and the diagnostics, from which
:meth:`MethodResult.graph` builds the networkx graph users get.  The API,
the command line and ``--compare`` all read :data:`METHODS`; a new method
is one entry.

The command line builds its options from this table before it knows what a
run needs, so the module loads no numpy: the graph, the model and the sweeps
are imported where they are used (``--csg`` alone then starts in half the
time).

>>> list(METHODS)
['sweep', 'naive', 'mesh']
>>> METHODS["naive"].domains, METHODS["mesh"].reads_meshes
(('solid',), True)
>>> import numpy as np
>>> from reeb_scad.model import Model
>>> model = Model(np.array([[[0, 0, 0], [1, 1, 1]]], float))
>>> result = run(model, "z")
>>> result.domain, len(result.raw.heights), result.diagnostics
('solid', 2, [])
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import TYPE_CHECKING

from reeb_scad.axes import AXES, axis_index, plane_axes
from reeb_scad.errors import Diagnostic
from reeb_scad.gcpause import paused_gc
from reeb_scad.text import number, plural

if TYPE_CHECKING:
    import networkx as nx

    from reeb_scad.graph import ArrayGraph, RawGraph
    from reeb_scad.model import Model

DOMAINS = ("solid", "surface")


@dataclass(frozen=True)
class Options:
    """What a caller may ask of a method beyond the axis and the domain.

    ``raw``: keep the tie-broken graph as the method found it (mesh only);
    ``trace``: record the sweep's steps, ``trace_labels`` with each box's
    component (solid sweep only); ``progress(done, total)``: called now and
    then during a long run.
    """

    raw: bool = False
    trace: bool = False
    trace_labels: bool = False
    progress: Callable[[int, int], None] | None = None


@dataclass
class MethodResult:
    """What a method computed: the raw graph and what it has to say about the input.

    ``label`` is what the graph's ``method`` attribute says (``"mesh-raw"``
    for the tie-broken mesh graph); ``steps`` are the sweep's steps when a
    trace was asked for.
    """

    raw: RawGraph
    axis: int
    domain: str
    label: str
    diagnostics: list[Diagnostic] = field(default_factory=list)
    keep_regular: bool = False
    steps: list = field(default_factory=list)
    route: str = ""  # with method "auto": the method it took, and why

    def graph(self) -> nx.MultiDiGraph:
        """The user-facing graph as networkx builds it; see :meth:`arrays`."""
        return self.arrays().to_networkx()

    def arrays(self) -> ArrayGraph:
        """The user-facing graph (:func:`~reeb_scad.graph.build_arrays`), with the
        diagnostics in ``graph.graph["warnings"]``: what the writers read."""
        from reeb_scad.graph import build_arrays

        graph = build_arrays(
            self.raw,
            axis=AXES[self.axis],
            domain=self.domain,
            method=self.label,
            keep_regular=self.keep_regular,
        )
        graph.graph["warnings"] = list(self.diagnostics)
        if self.route:
            graph.graph["route"] = self.route
        return graph


@dataclass(frozen=True)
class Variant:
    """One run that ``--compare`` shows: a method in a domain, with its options."""

    label: str
    method: str
    domain: str
    raw: bool = False
    note: str = ""  # shown under the table; a variant with a note is not compared


@dataclass(frozen=True)
class Method:
    """An entry of the table of methods.

    ``domains`` lists the domains it computes, the default first;
    ``options`` the options it takes and in which domains; ``exact`` says
    that its graph is the reference for its domains, and ``explain(model,
    axis)`` says why another method's graph may differ from the reference
    on a model (an empty string when nothing does).  ``limit`` is the
    largest model ``--compare`` runs it on.
    """

    name: str
    domains: tuple[str, ...]
    summary: str
    compute: Callable[[object, int, str, Options], MethodResult]
    variants: tuple[Variant, ...]
    reads_meshes: bool = False
    options: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    exact: bool = False
    explain: Callable[[Model, int], str] | None = None
    limit: int | None = None

    def allows(self, option: str, domain: str) -> bool:
        """Whether ``option`` applies to this method in ``domain``."""
        return domain in self.options.get(option, ())


def run(
    subject,
    axis: str | int = "z",
    domain: str | None = None,
    method: str = "auto",
    *,
    raw: bool = False,
    trace: bool = False,
    trace_labels: bool = False,
    progress=None,
) -> MethodResult:
    """Run ``method`` on a :class:`~reeb_scad.model.Model` (or, for a method that
    reads meshes, a :class:`~reeb_scad.mesh.surface.TriangleMesh`).

    ``"auto"`` takes the exact sweep for a model of boxes and the mesh method
    otherwise (:func:`choose`), in the solid domain unless told; the result's
    ``route`` says which, and why.

    Raises :class:`ValueError` for an unknown method, axis or domain, or an
    option the method does not take.
    """
    route = ""
    if method == AUTO:
        method, route = choose(subject)
        if trace and method != "sweep":
            raise ValueError(f"trace=True follows the solid sweep; this model is meshed ({route})")
        domain = domain or "solid"
    entry, domain = resolve(method, domain, raw=raw, trace=trace)
    options = Options(raw, trace, trace_labels, progress)
    with paused_gc():  # results are large and acyclic: collections would only slow them
        result = entry.compute(subject, axis_index(axis), domain, options)
    result.route = route
    return result


#: The default method: the exact sweep where the model is boxes, else the mesh route.
AUTO = "auto"


def choose(subject) -> tuple[str, str]:
    """The method ``auto`` takes for a model, and why, as the summary line says it.

    >>> from reeb_scad.api import parse
    >>> choose(parse("cube(1);"))
    ('sweep', 'sweep: boxes only')
    >>> choose(parse("translate([1, 0, 0])\\n  sphere(1);", "ball.scad"))
    ('mesh', 'mesh: sphere() at ball.scad:2:3')
    """
    from reeb_scad.model import Model

    if not isinstance(subject, Model):
        return "mesh", "mesh: a mesh file"
    if subject.curved is None:
        return "sweep", "sweep: boxes only"
    return "mesh", f"mesh: {not_a_box(subject.curved)}"


def not_a_box(error) -> str:
    """``"cylinder() at model.scad:12:3"``: the node an UnsupportedError names, and where."""
    what = error.message.split(" ", 1)[0]
    where = error.pos if error.pos is not None else error.file
    return f"{what} at {where}" if where is not None else what


def resolve(method: str, domain: str | None, *, raw=False, trace=False) -> tuple[Method, str]:
    """The method's entry and the domain it runs in; :class:`ValueError` if they do not fit."""
    if method not in METHODS:
        raise ValueError(f"method must be one of {(AUTO, *METHODS)}, not {method!r}")
    entry = METHODS[method]
    domain = entry.domains[0] if domain is None else domain
    if domain not in DOMAINS:
        raise ValueError(f"domain must be one of {DOMAINS}, not {domain!r}")
    if domain not in entry.domains:
        raise ValueError(f"method {method!r} computes the {entry.domains[0]} domain only")
    for option, asked in (("raw", raw), ("trace", trace)):
        if asked and not entry.allows(option, domain):
            takers = [m.name for m in METHODS.values() if option in m.options]
            raise ValueError(f"{option}=True applies to method={takers[0]!r} only")
    return entry, domain


def weak_contacts(model: Model, axis: int) -> list:
    """The edge and corner contacts that leave two boxes apart along ``axis``.

    Kept on the model: the solid sweep files them when it runs, and the
    surface sweep's warnings read them (running the solid sweep only when
    some boxes touch along an edge or at a corner and it has not run).
    """
    key = ("weak contacts", axis)
    if key not in model.derived:
        from reeb_scad.sweep.solid import sweep_solid

        found = []
        if (model.contacts.dims < 2).any():
            found = sweep_solid(model.boxes, axis, contacts=model.contacts).weak_contacts
        model.derived[key] = found
    return model.derived[key]


def contact_warnings(model: Model, axis: int) -> list[Diagnostic]:
    """A warning for each edge or corner contact that leaves two boxes apart along ``axis``.

    A dense model has millions: each box's description and each height's text
    is made once, and each warning from them.
    """
    sources, file, name = model.sources, model.file, AXES[axis]
    other: dict[int, str] = {}
    first: dict[int, str] = {}
    at: dict[float, str] = {}
    warnings = []
    for contact in weak_contacts(model, axis):
        a, b, height = contact.first, contact.second, contact.height
        if (this := first.get(a)) is None:
            this = first[a] = "this cube" if sources[a] is not None else model.describe_box(a)
        if (that := other.get(b)) is None:
            that = other[b] = model.describe_box(b)
        if (level := at.get(height)) is None:
            level = at[height] = f"{name}={height:g}"
        warnings.append(
            Diagnostic(
                f"{this} and {that} touch only at {_WHERE[contact.dimension]}; at {level} "
                "they are not connected (boxes connect through a shared face or volume, "
                "not an edge or corner)",
                sources[a],
                file,
            )
        )
    return warnings


_WHERE = {0: "a corner", 1: "an edge"}


def _boxes_only(model: Model, method: str) -> None:
    """A method that reads boxes, on a model that is not only boxes: the error naming
    the first node that is not."""
    if model.curved is not None:
        error = model.curved
        raise type(error)(
            f"{error.message} (--method {method} reads boxes only; the default, --method "
            "auto, meshes this model)",
            error.pos,
            error.file,
        )


def _sweep(model: Model, axis: int, domain: str, options: Options) -> MethodResult:
    _boxes_only(model, "sweep")
    if domain == "solid":
        from reeb_scad.sweep.solid import sweep_solid

        swept = sweep_solid(
            model.boxes,
            axis,
            contacts=model.contacts,
            trace=options.trace,
            trace_labels=options.trace_labels,
            progress=options.progress,
        )
        model.derived[("weak contacts", axis)] = swept.weak_contacts
        raw, steps = swept.graph, swept.steps
    else:
        from reeb_scad.sweep.surface import sweep_surface

        raw = sweep_surface(model.boxes, axis, contacts=model.contacts, progress=options.progress)
        steps = []
    return MethodResult(raw, axis, domain, "sweep", contact_warnings(model, axis), steps=steps)


def _naive(model: Model, axis: int, domain: str, options: Options) -> MethodResult:
    from reeb_scad.sweep.naive import naive_reeb

    _boxes_only(model, "naive")
    return MethodResult(naive_reeb(model.boxes, axis), axis, domain, "naive")


def _mesh(subject, axis: int, domain: str, options: Options) -> MethodResult:
    from reeb_scad.graph import contract_flat_arcs
    from reeb_scad.mesh.ascending import ascending_paths
    from reeb_scad.model import Model

    diagnostics = []
    if isinstance(subject, Model):
        from reeb_scad.mesh.meshing import mesh_model

        meshed = mesh_model(subject)
        subject, diagnostics = meshed.mesh, list(meshed.warnings)
    if domain == "solid":
        from reeb_scad.mesh.slabs import slab_graphs

        _, raw = slab_graphs(subject, axis)
        return MethodResult(raw, axis, domain, "mesh", diagnostics)
    raw, _ = ascending_paths(subject, subject.vertices[:, axis])
    if options.raw:
        return MethodResult(raw, axis, domain, "mesh-raw", diagnostics, keep_regular=True)
    return MethodResult(contract_flat_arcs(raw), axis, domain, "mesh", diagnostics)


def _naive_reason(model: Model, axis: int) -> str:
    """Two boxes meeting face to face through a plane: the paper's blind spot."""
    import numpy as np

    pairs, dims = model.contacts
    faces = pairs[dims == 2]
    boxes = model.boxes
    overlap = np.minimum(boxes[faces[:, 0], 1, axis], boxes[faces[:, 1], 1, axis]) - np.maximum(
        boxes[faces[:, 0], 0, axis], boxes[faces[:, 1], 0, axis]
    )
    through_plane = faces[overlap == 0]
    if not len(through_plane):
        return ""
    a, b = (int(i) for i in through_plane[0])
    height = max(boxes[a, 0, axis], boxes[b, 0, axis])
    return (
        f"{model.describe_box(a)} and {model.describe_box(b)} meet face to face at "
        f"{AXES[axis]}={number(height)}; the paper's algorithm links components across a "
        "height only through a box that spans it"
    )


def _contact_reason(model: Model, axis: int) -> str:
    """Edge or corner contacts: manifold3d decides their topology its own way."""
    thin = model.contacts.thin
    if not len(thin):
        return ""
    a, b = (int(i) for i in thin[0])
    return (
        f"{model.describe_box(a)} and {model.describe_box(b)} touch only at an edge or corner "
        f"({plural(len(thin), 'such contact')}); manifold3d makes such a "
        "mesh manifold in its own way and may join what contact through area keeps apart"
    )


def hole_reason(model: Model, axis: int) -> str:
    """Why the solid and the surface graph of a model differ: a cross-section's hole."""
    if model.curved is not None:
        from reeb_scad.mesh.meshing import mesh_model
        from reeb_scad.mesh.slabs import find_hole

        found = find_hole(mesh_model(model).mesh, axis)
        if found is None:
            return ""
        low, high, (pu, pv) = found
        where = "at its rim"
    else:
        from reeb_scad.sections import find_hole

        hole = find_hole(model.boxes, axis)
        if hole is None:
            return ""
        low, high, (pu, pv) = hole.low, hole.high, hole.point
        where = "around"
    u, v = (AXES[a] for a in plane_axes(axis))
    return (
        f"solid vs surface: the cross-section at {number(low)} < {AXES[axis]} < "
        f"{number(high)} has a hole ({where} {u}={number(pu)}, {v}={number(pv)}); its rim is "
        "a second boundary loop, so the surface graph has an arc there that the solid graph "
        "has not"
    )


METHODS: Mapping[str, Method] = MappingProxyType(
    {
        m.name: m
        for m in (
            Method(
                "sweep",
                ("solid", "surface"),
                "the exact sweep, for models of boxes (what auto takes for them)",
                _sweep,
                (Variant("sweep", "sweep", "solid"), Variant("surface sweep", "sweep", "surface")),
                options={"trace": ("solid",)},
                exact=True,
            ),
            Method(
                "naive",
                ("solid",),
                "the paper's Algorithm 1, which misses cubes that touch only face to face",
                _naive,
                (Variant("naive", "naive", "solid"),),
                explain=_naive_reason,
                limit=1500,  # the paper's algorithm is O(n^3): beyond this it takes too long
            ),
            Method(
                "mesh",
                ("surface", "solid"),
                "mesh the model with manifold3d as OpenSCAD tessellates it; the surface graph "
                "by ascending paths, the solid graph from cross-sections between critical "
                "heights (default for mesh files, in the surface domain)",
                _mesh,
                (
                    Variant("mesh solid", "mesh", "solid"),
                    Variant("mesh", "mesh", "surface"),
                    Variant(
                        "mesh --raw",
                        "mesh",
                        "surface",
                        raw=True,
                        note="tie-broken: extra saddle pairs at tied heights",
                    ),
                ),
                reads_meshes=True,
                options={"raw": ("surface",)},
                explain=_contact_reason,
            ),
        )
    }
)
