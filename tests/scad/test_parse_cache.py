"""The parse cache: a stored tree is the tree the parser makes, and the cache never
changes an outcome (a stale, broken or unwritable entry is a miss)."""

from dataclasses import fields, is_dataclass
from fractions import Fraction
from pathlib import Path

import pytest
from conftest import run_cli

from reeb_scad.errors import ScadSyntaxError, SourcePos
from reeb_scad.scad import ast, parse_cache
from reeb_scad.scad.parser import parse_program, read_source

CORPUS = Path(__file__).resolve().parents[1] / "corpus"


def dump(node):
    """Everything a syntax tree says, as nested tuples (the nodes compare by identity)."""
    if isinstance(node, ast.NumberVector):
        return ("NumberVector", node.values, node.text, node.pos, dump(node.items))
    if is_dataclass(node) and not isinstance(node, SourcePos):
        return (type(node).__name__, *(dump(getattr(node, f.name)) for f in fields(node)))
    if isinstance(node, tuple | list):
        return tuple(dump(item) for item in node)
    assert node is None or isinstance(node, str | int | float | Fraction | SourcePos), node
    return node


def entries(folder: Path) -> list[Path]:
    """The parsed files kept in ``folder`` (the lexer keeps its patterns beside them)."""
    return sorted(folder.glob("*.pickle")) if folder.exists() else []


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """A cache folder of the test's own, and a count of the parses that ran."""
    folder = tmp_path / "cache"
    monkeypatch.setenv("REEB_SCAD_CACHE", str(folder))
    parses = []

    def counted(text, file=None):
        parses.append(file)
        return parse_program(text, file)

    monkeypatch.setattr(parse_cache, "parse_program", counted)
    return folder, parses


SOURCE = (
    "include <lib.scad>\nmodule m(a = [1, -2.5, 3e2]) { cube(a); }\nm();\n"
    "x = [for (i = [0:2]) let (j = i / 3) j];\n"
)


def test_a_stored_tree_is_the_parsed_tree_and_is_read_back(cache):
    folder, parses = cache
    first = parse_cache.parse_file_text(SOURCE, "m.scad")
    second = parse_cache.parse_file_text(SOURCE, "m.scad")
    assert parses == ["m.scad"] and len(entries(folder)) == 1
    assert first is not second and dump(second) == dump(parse_program(SOURCE, "m.scad"))


def test_an_edited_file_is_parsed_again_in_the_same_entry(cache):
    folder, parses = cache
    parse_cache.parse_file_text("cube(1);", "m.scad")
    program = parse_cache.parse_file_text("cube(2);", "m.scad")
    assert program.body[0].arguments[0].value.value == 2
    assert parses == ["m.scad", "m.scad"] and len(entries(folder)) == 1
    parse_cache.parse_file_text("cube(2);", "other.scad")  # positions name the file
    assert parses[-1] == "other.scad" and len(entries(folder)) == 2


@pytest.mark.parametrize("damage", ["truncated", "foreign", "not a tree", "empty"])
def test_a_broken_entry_is_a_miss_and_is_written_again(cache, damage):
    import pickle

    folder, parses = cache
    expected = dump(parse_cache.parse_file_text(SOURCE, "m.scad"))
    (entry,) = entries(folder)
    data = entry.read_bytes()
    broken = {
        "truncated": data[: len(data) // 2],
        "foreign": data[:32] + b"\x80\x05garbage",
        "not a tree": data[:32] + pickle.dumps([1, 2, 3]),
        "empty": b"",
    }[damage]
    entry.write_bytes(broken)
    assert dump(parse_cache.parse_file_text(SOURCE, "m.scad")) == expected
    assert len(parses) == 2 and entry.read_bytes() == data


def test_off_an_unwritable_folder_and_long_texts_store_nothing(cache, tmp_path, monkeypatch):
    folder, parses = cache
    monkeypatch.setattr(parse_cache, "MAX_CACHED_CHARS", 10)
    parse_cache.parse_file_text("cube(1); cube(2);", "m.scad")
    assert not folder.exists()
    monkeypatch.setattr(parse_cache, "MAX_CACHED_CHARS", 2**20)
    for off in ("off", "", "0"):
        monkeypatch.setenv("REEB_SCAD_CACHE", off)
        parse_cache.parse_file_text("cube(1);", "m.scad")
    assert not folder.exists()
    blocker = tmp_path / "a file"
    blocker.write_text("")
    monkeypatch.setenv("REEB_SCAD_CACHE", str(blocker / "cache"))
    assert parse_cache.parse_file_text("cube(1);", "m.scad").body
    assert len(parses) == 5 and blocker.read_text() == ""


def test_a_program_that_does_not_parse_is_not_stored(cache):
    folder, _ = cache
    with pytest.raises(ScadSyntaxError, match=r"m.scad:2:1"):
        parse_cache.parse_file_text("cube(1)\n}", "m.scad")
    assert not entries(folder)


def test_past_its_size_the_cache_drops_the_entries_used_least_lately(cache, monkeypatch):
    import os

    folder, parses = cache
    monkeypatch.setattr(parse_cache, "MAX_ENTRIES", 4)
    for name in "abcd":
        parse_cache.parse_file_text("cube(1);", f"{name}.scad")
    for age, entry in enumerate(sorted(entries(folder), key=lambda e: e.stat().st_mtime_ns)):
        os.utime(entry, ns=(age * 10**9, age * 10**9))  # a, b, c, d: oldest first
    oldest = {entry.name: entry.stat().st_mtime_ns for entry in entries(folder)}
    assert sorted(oldest.values()) == [0, 10**9, 2 * 10**9, 3 * 10**9]
    parse_cache.parse_file_text("cube(1);", "a.scad")  # a hit: a is used now
    assert len(parses) == 4
    parse_cache.parse_file_text("cube(1);", "e.scad")  # five entries: down to three
    assert len(entries(folder)) == 3
    for name in "ade":
        parse_cache.parse_file_text("cube(1);", f"{name}.scad")
    assert len(parses) == 5  # a, d and e were kept
    parse_cache.parse_file_text("cube(1);", "b.scad")
    assert parses[-1] == "b.scad" and len(parses) == 6  # b was not


def test_the_cache_folder_follows_the_environment():
    home = {"HOME": "/home/u"}
    assert parse_cache.cache_folder(home) == Path("/home/u/.cache/reeb-scad/parsed")
    assert parse_cache.cache_folder({**home, "XDG_CACHE_HOME": "/c"}) == Path("/c/reeb-scad/parsed")
    assert parse_cache.cache_folder({**home, "REEB_SCAD_CACHE": "/x"}) == Path("/x")
    assert parse_cache.cache_folder({**home, "REEB_SCAD_CACHE": "OFF"}) is None
    assert parse_cache.cache_folder({}) is None


def _corpus_files():
    names = (CORPUS / "inputs.txt").read_text().split("\n")[:-1]
    libraries = ["libraries/threadlib/THREAD_TABLE.scad", "cfinke+LEGO.scad/LEGO.scad"]
    return [CORPUS / name for name in names + libraries]


def test_every_corpus_file_reads_back_as_parsed(cache):
    """Each real file's tree, stored and loaded, says all the parsed one says."""
    read = 0
    for path in _corpus_files():
        text = read_source(path)
        try:
            parsed = parse_program(text, str(path))
        except ScadSyntaxError:  # OpenSCAD rejects these too
            continue
        parse_cache.parse_file_text(text, str(path))
        cached = parse_cache.parse_file_text(text, str(path))
        assert dump(cached) == dump(parsed), path
        read += 1
    assert read > 250


def test_the_command_reads_an_edited_library_and_errors_stay_positioned(tmp_path):
    library = tmp_path / "lib.scad"
    model = tmp_path / "m.scad"
    model.write_text("include <lib.scad>\nthing();\n")
    library.write_text("module thing() cube(1);\n")
    outputs = []
    for body in ("cube(1);", "cube(2);", "cube(2);"):
        library.write_text(f"module thing() {body}\n")
        done = run_cli(model, "--csg", "-")
        assert done.returncode == 0, done.stderr
        outputs.append(done.stdout)
    assert outputs[0] != outputs[1] == outputs[2]
    assert "size = [2, 2, 2]" in outputs[2]
    library.write_text('x = 1;\n\nmodule thing() assert(x > 2, "small");\n')
    said = [run_cli(model, "--csg", "-").stderr for _ in range(2)]
    assert said[0] == said[1] and f"{library}:3:" in said[0], said
