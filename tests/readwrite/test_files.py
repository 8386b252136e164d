"""Outputs are written whole or not at all, and never destroy what is not theirs.

Each test makes its own devices, FIFOs and links in its temporary folder.
"""

import os
import stat
import threading

import pytest
from conftest import run_cli

from reeb_scad.errors import OutputFileError
from reeb_scad.readwrite import files
from reeb_scad.readwrite.files import write_outputs

MODEL = "cube(1); translate([2, 0, 0]) cube(1);\n"


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "good.scad"
    path.write_text(MODEL)
    return path


def test_a_symlink_is_followed_and_stays(tmp_path, model):
    real = tmp_path / "real.json"
    real.write_text("old")
    link = tmp_path / "link.json"
    link.symlink_to(real)
    done = run_cli(model, "--json", link)
    assert done.returncode == 0, done.stderr
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text().startswith("{")


def test_a_fifo_is_written_into_not_replaced(tmp_path, model):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()))
    reader.start()
    done = run_cli(model, "--json", fifo)
    reader.join(timeout=60)
    assert done.returncode == 0, done.stderr
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert received and received[0].startswith(b"{")


@pytest.mark.skipif(os.geteuid() != 0, reason="making a device node needs root")
def test_a_device_is_written_into_not_replaced(tmp_path, model):
    null = tmp_path / "null"
    os.mknod(null, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # our own /dev/null, in tmp
    done = run_cli(model, "--json", null)
    assert done.returncode == 0, done.stderr
    assert stat.S_ISCHR(os.stat(null).st_mode)


def test_the_input_is_never_an_output(tmp_path, model):
    done = run_cli(model, "--json", model)
    assert done.returncode == 1
    assert "error: the output would overwrite the input model" in done.stderr
    assert model.read_text() == MODEL
    other = tmp_path / "alias.scad"
    other.symlink_to(model)
    assert run_cli(other, "--dot", model).returncode == 1
    assert model.read_text() == MODEL


def test_two_outputs_may_not_share_a_file(tmp_path, model):
    same = tmp_path / "same.out"
    done = run_cli(model, "--dot", same, "--json", same)
    assert done.returncode == 1 and "two outputs would write the same file" in done.stderr
    assert not same.exists()
    done = run_cli(model, "--dot", "-", "--json", "-")
    assert done.returncode == 1 and "two outputs go to standard output" in done.stderr
    assert done.stdout == ""


def test_an_option_given_twice_or_abbreviated_is_bad_usage(tmp_path, model):
    done = run_cli(model, "--json", tmp_path / "a.json", "--json", tmp_path / "b.json")
    assert done.returncode == 2 and "--json is given twice" in done.stderr
    assert run_cli(model, "--axis", "x", "--axis", "y").returncode == 2
    done = run_cli(model, "--ax", "y")
    assert done.returncode == 2 and "unrecognized arguments: --ax" in done.stderr
    done = run_cli(model, "--json", "")
    assert done.returncode == 1 and "an output file name is empty" in done.stderr


def test_long_names_are_written(tmp_path, model):
    long = tmp_path / ("g" * 250 + ".json")
    done = run_cli(model, "--json", long)
    assert done.returncode == 0, done.stderr
    assert long.read_text().startswith("{")


def test_a_failed_rename_puts_every_earlier_output_back(tmp_path, monkeypatch):
    first, second = tmp_path / "first.dot", tmp_path / "second.json"
    first.write_text("old first")
    second.write_text("old second")
    real_replace, calls = os.replace, []

    def failing(source, target):
        calls.append(target)
        if len(calls) == 2:
            raise PermissionError(1, "Operation not permitted")
        real_replace(source, target)

    monkeypatch.setattr(files.os, "replace", failing)
    with pytest.raises(OutputFileError, match="second.json: error: cannot write the output"):
        write_outputs([(str(first), b"new first"), (str(second), b"new second")])
    monkeypatch.setattr(files.os, "replace", real_replace)
    assert first.read_text() == "old first" and second.read_text() == "old second"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["first.dot", "second.json"]


def test_a_new_file_is_removed_when_a_later_one_fails(tmp_path, monkeypatch):
    first, second = tmp_path / "first.dot", tmp_path / "second.json"
    real_replace = os.replace

    def failing(source, target):
        if str(target).endswith("second.json"):
            raise PermissionError(1, "Operation not permitted")
        real_replace(source, target)

    monkeypatch.setattr(files.os, "replace", failing)
    with pytest.raises(OutputFileError):
        write_outputs([(str(first), b"new first"), (str(second), b"new second")])
    assert list(tmp_path.iterdir()) == []
