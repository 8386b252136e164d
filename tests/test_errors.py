"""The error hierarchy: one kind per thing that can go wrong, all ReebScadErrors."""

import pytest

import reeb_scad
from reeb_scad.errors import (
    BadValueError,
    Diagnostic,
    InputFileError,
    OutputFileError,
    ReebScadError,
    ScadRuntimeError,
    ScadSyntaxError,
    SourcePos,
    UnsupportedError,
)
from reeb_scad.readwrite import write_outputs


@pytest.mark.parametrize(
    "source, kind",
    [
        ("cube(1", ScadSyntaxError),
        ("cube(1);;)", ScadSyntaxError),
        ("sphere(1);", UnsupportedError),  # under method="sweep", which takes boxes only
        ("assert(false);", ScadRuntimeError),
        ("cube(1e999);", BadValueError),
        ("cube(0);", BadValueError),
    ],
)
def test_each_kind_of_bad_program(source, kind):
    with pytest.raises(kind) as caught:
        reeb_scad.reeb_graph(reeb_scad.parse(source, "m.scad"), method="sweep")
    assert isinstance(caught.value, ReebScadError)
    assert str(caught.value).startswith("m.scad:")


def test_unreadable_input(tmp_path):
    with pytest.raises(InputFileError, match="cannot read the file"):
        reeb_scad.load(tmp_path / "missing.scad")
    bad = tmp_path / "bad.scad"
    bad.write_bytes(b"cube(1);\n\xff")
    with pytest.raises(InputFileError) as caught:
        reeb_scad.load(bad)
    assert str(caught.value) == f"{bad}:2:1: error: invalid UTF-8 byte 0xff"


def test_unwritable_output(tmp_path):
    with pytest.raises(OutputFileError, match="cannot write the output"):
        write_outputs([(str(tmp_path / "missing" / "g.json"), b"{}")])


def test_diagnostics_print_as_warnings_or_strict_errors():
    warning = Diagnostic("cube has no volume", SourcePos("m.scad", 2, 5))
    assert str(warning) == "m.scad:2:5: warning: cube has no volume"
    assert warning.as_error() == "m.scad:2:5: error: cube has no volume [--strict]"
    assert str(Diagnostic("no position", file="m.scad")) == "m.scad: warning: no position"


def test_warning_lines_are_the_lines_each_diagnostic_prints():
    """Shared positions, no position, a file only, long messages and long file names."""
    from reeb_scad.errors import MAX_MESSAGE, warning_lines

    short, long_name = SourcePos("m.scad", 3, 7), SourcePos("d/" * MAX_MESSAGE + "m.scad", 1, 2)
    diagnostics = [
        Diagnostic(message, pos, file)
        for pos in (short, long_name, None, SourcePos(None, 5, 1))
        for file in (None, "other.scad")
        for message in ("one", "x" * (MAX_MESSAGE + 1), "é" * MAX_MESSAGE, "")
    ]
    diagnostics += diagnostics[:5]
    assert warning_lines(diagnostics) == [str(d) for d in diagnostics]
