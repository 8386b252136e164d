"""The lexer's kept patterns: a pattern read back matches as ``re.compile``'s does, a
broken or foreign entry is compiled afresh, and the parser reads the same trees with
the cache cold, warm and off."""

import os
import pickle
import re
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from test_parse_cache import CORPUS, dump

from reeb_scad.scad.parser import _parser, parse_program, read_source
from reeb_scad.scad.regex_cache import PatternCache

PATTERNS = [
    r"(?P<NAME>[A-Za-z_$][A-Za-z0-9_]*)|(?P<NUMBER>\d+(\.\d*)?([eE][-+]?\d+)?)",
    r"(?P<STRING>\"(\\.|[^\"\\])*\")|(?P<WS>\s+)|(?P<COMMENT>//[^\n]*)",
    r"(?i)(?P<word>include|use)\s*<(?P<path>[^>]*)>",
    r"(?s)/\*.*?\*/",
    r"(?m)^\s*#.*$",
]


def test_a_kept_pattern_matches_as_re_compiles_it(tmp_path):
    texts = ["abc_1", "12.5e-3", '"a\\"b"', "include <x.scad>", "USE<y>", "/* a\n */", "  # c"]
    for pattern in PATTERNS:
        expected = re.compile(pattern)
        for cache in (PatternCache(lambda: tmp_path), PatternCache(lambda: tmp_path)):
            made = cache.compile(pattern)  # the first compiles and keeps, the second reads
            assert (made.pattern, made.flags, made.groups) == (
                expected.pattern, expected.flags, expected.groups)  # fmt: skip
            assert made.groupindex == expected.groupindex
            for text in texts:
                a, b = made.match(text), expected.match(text)
                assert (a and (a.span(), a.lastgroup, a.groups())) == (
                    b and (b.span(), b.lastgroup, b.groups()))  # fmt: skip
    assert len(list(tmp_path.glob("*.re"))) == len(PATTERNS)


@given(st.text(alphabet="ab()|*+?", min_size=1, max_size=12), st.text(alphabet="ab", max_size=8))
def test_any_pattern_is_kept_or_left_to_re(tmp_path_factory, pattern, text):
    try:
        expected = re.compile(pattern)
    except re.error:
        with pytest.raises(re.error):
            PatternCache(lambda: tmp_path_factory.getbasetemp()).compile(pattern)
        return
    folder = tmp_path_factory.mktemp("patterns")
    PatternCache(lambda: folder).compile(pattern)
    again = PatternCache(lambda: folder).compile(pattern)
    a, b = again.fullmatch(text), expected.fullmatch(text)
    assert (a and a.groups()) == (b and b.groups())


def test_a_broken_entry_is_compiled_afresh(tmp_path):
    pattern = PATTERNS[0]
    PatternCache(lambda: tmp_path).compile(pattern)
    (entry,) = tmp_path.glob("*.re")
    for damaged in (b"", entry.read_bytes()[:40], b"\0" * 32 + b"junk", entry.read_bytes()[:-9]):
        entry.write_bytes(damaged)
        made = PatternCache(lambda: tmp_path).compile(pattern)
        assert made.match("abc").lastgroup == "NAME"


def test_with_the_cache_off_nothing_is_written(tmp_path):
    made = PatternCache(lambda: None).compile(PATTERNS[1])
    assert made.match("  ").lastgroup == "WS" and not any(tmp_path.iterdir())


def test_the_parser_reads_the_same_trees_cold_warm_and_off(tmp_path):
    """Each in a process of its own, whose lexers build every scanner afresh."""
    names = ["openscad+examples/Basics/CSG.scad", "openscad+MCAD/curves.scad"]
    script = (
        "import pickle, sys\n"
        "sys.path[:0] = [sys.argv[1], sys.argv[1] + '/..']\n"
        "from test_parse_cache import dump\n"
        "from reeb_scad.scad.parser import parse_program, read_source\n"
        "trees = [dump(parse_program(read_source(n), n)) for n in sys.argv[2:]]\n"
        "sys.stdout.buffer.write(pickle.dumps(trees))\n"
    )
    tests = Path(__file__).resolve().parent
    outputs = []
    for cache in ("cache", "cache", "off"):  # cold, warm, off
        folder = tmp_path / cache if cache != "off" else "off"
        done = subprocess.run(
            [sys.executable, "-c", script, str(tests), *(str(CORPUS / n) for n in names)],
            capture_output=True,
            env={**os.environ, "REEB_SCAD_CACHE": str(folder)},
            check=True,
        )
        outputs.append(done.stdout)
    assert outputs[0] == outputs[1] == outputs[2]
    assert list((tmp_path / "cache" / "lexer").glob("*.re"))
    expected = [dump(parse_program(read_source(CORPUS / n), str(CORPUS / n))) for n in names]
    assert pickle.loads(outputs[0]) == expected


def test_every_state_lexer_compiles_through_the_cache():
    lexer = _parser()[0].parser.lexer
    kept = {type(state.re).__name__ for state in lexer.lexers.values()}
    assert kept == {"PatternCache"}
