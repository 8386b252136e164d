"""The table of methods: one entry per method, read by the API, the CLI and --compare;
derived data (contacts, the solid sweep's edge contacts) computed once per model."""

import numpy as np
import pytest
from conftest import MODELS

import reeb_scad
from reeb_scad import cli, contacts, methods
from reeb_scad.errors import Diagnostic
from reeb_scad.methods import DOMAINS, METHODS, resolve
from reeb_scad.sweep import solid

# A flat frame (its cross-section has a hole), a tower of two cubes meeting face
# to face (the paper's blind spot) and a cube touching the frame along an edge:
# every explanation --compare gives is needed on it.
FRAME = [[[0, 0, 0], [3, 1, 1]], [[0, 2, 0], [3, 3, 1]], [[0, 0, 0], [1, 3, 1]]]
MIXED = FRAME + [[[2, 0, 0], [3, 3, 1]], [[5, 0, 0], [6, 1, 1]], [[5, 0, 1], [6, 1, 2]]]
MIXED += [[[3, 3, 0], [4, 4, 1]]]


def test_the_table_is_consistent():
    for name, method in METHODS.items():
        assert method.name == name
        assert method.domains and set(method.domains) <= set(DOMAINS)
        for variant in method.variants:
            assert variant.method == name and variant.domain in method.domains
        for option, domains in method.options.items():
            assert set(domains) <= set(method.domains), (name, option)
    for domain in DOMAINS:  # each domain has a reference for --compare
        assert any(m.exact and domain in m.domains for m in METHODS.values())


@pytest.mark.parametrize(
    "method, domain, options, message",
    [
        (
            "magic",
            None,
            {},
            "method must be one of ('auto', 'sweep', 'naive', 'mesh'), not 'magic'",
        ),
        ("sweep", "volume", {}, "domain must be one of"),
        ("naive", "surface", {}, "method 'naive' computes the solid domain only"),
        ("sweep", None, {"raw": True}, "raw=True applies to method='mesh' only"),
        ("mesh", None, {"trace": True}, "trace=True applies to method='sweep' only"),
        ("sweep", "surface", {"trace": True}, "trace=True applies to method='sweep' only"),
    ],
)
def test_resolve_refuses_what_does_not_fit(method, domain, options, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        resolve(method, domain, **options)


def test_every_method_returns_one_result_type():
    model = reeb_scad.Model(np.array(MIXED, float))
    for variant in (v for m in METHODS.values() for v in m.variants):
        result = methods.run(model, "z", variant.domain, variant.method, raw=variant.raw)
        assert isinstance(result, methods.MethodResult)
        assert all(isinstance(d, Diagnostic) for d in result.diagnostics)
        graph = result.graph()
        assert graph.graph["warnings"] == result.diagnostics
        assert graph.graph["domain"] == variant.domain


def _count_contact_searches(monkeypatch) -> list[int]:
    calls = [0]
    real = contacts.touching_pairs

    def counted(boxes):
        calls[0] += 1
        return real(boxes)

    # Every module that can compute contacts of a model.
    from reeb_scad import model
    from reeb_scad.sweep.surface import sweep as surface

    for module in (contacts, model, solid, surface):
        monkeypatch.setattr(module, "touching_pairs", counted)
    return calls


def test_compare_computes_contacts_once(monkeypatch, tmp_path, capsys):
    scad = tmp_path / "mixed.scad"
    scad.write_text(
        "\n".join(
            f"translate([{lo[0]}, {lo[1]}, {lo[2]}]) "
            f"cube([{hi[0] - lo[0]}, {hi[1] - lo[1]}, {hi[2] - lo[2]}]);"
            for lo, hi in MIXED
        )
    )
    calls = _count_contact_searches(monkeypatch)
    assert cli.main([str(scad), "--compare"]) == 0
    out = capsys.readouterr().out
    # Every explanation was asked for, so every user of contacts ran.
    assert "expected, solid vs surface" in out and "meet face to face" in out
    assert "touch only at an edge or corner" in out or "surface sweep = mesh: agree" in out
    assert calls[0] == 1


def _count_solid_sweeps(monkeypatch) -> list[int]:
    calls = [0]
    real = solid.sweep_solid

    def counted(*args, **kwargs):
        calls[0] += 1
        return real(*args, **kwargs)

    monkeypatch.setattr(solid, "sweep_solid", counted)
    return calls


def test_surface_warnings_reuse_the_solid_sweep(monkeypatch):
    model = reeb_scad.Model(np.array(MIXED, float))
    sweeps = _count_solid_sweeps(monkeypatch)
    first = reeb_scad.reeb_graph(model, "z")
    second = reeb_scad.reeb_graph(model, "z", "surface")
    assert sweeps[0] == 1
    assert [str(d) for d in first.graph["warnings"]] == [str(d) for d in second.graph["warnings"]]
    assert len(first.graph["warnings"]) == 2  # the cube on the frame's corner, two edges


def test_trace_sweeps_once(monkeypatch, capsys):
    sweeps = _count_solid_sweeps(monkeypatch)
    assert cli.main([str(MODELS / "torus.scad"), "--axis", "y", "--trace"]) == 0
    assert sweeps[0] == 1
    assert "new split (1 below, 2 above)" in capsys.readouterr().out


def test_traced_and_plain_sweeps_give_the_same_graph():
    for name in ("torus", "lattice", "edge_contact", "kissing_torus", "stair_ring"):
        model = reeb_scad.load(MODELS / f"{name}.scad")
        for axis in range(3):
            traced = methods.run(model, axis, trace=True)
            plain = methods.run(reeb_scad.load(MODELS / f"{name}.scad"), axis)
            assert _same(traced.graph(), plain.graph())
            assert [str(d) for d in traced.diagnostics] == [str(d) for d in plain.diagnostics]


def _same(a, b) -> bool:
    return list(a.nodes(data=True)) == list(b.nodes(data=True)) and list(a.edges()) == list(
        b.edges()
    )
