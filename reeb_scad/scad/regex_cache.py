"""The lexer's regular expressions kept compiled between runs, beside the parse cache.

Lark's contextual lexer scans in each parser state with one regular
expression, the alternation of the terminals that state accepts; it builds
each the first time a state is met.  The statement states' alternations
hold the literal-call terminals (kilobytes of pattern), and Python's ``re``
takes milliseconds to compile each: a run that parses a ten-line file spent
30 ms of its 130 ms there, in every process.  :class:`PatternCache` stands in
for the ``re`` module in Lark's lexers: a pattern compiled once has its
compiled code (the program Python's regular-expression engine runs) kept in
a file of the cache folder, and later runs hand that code to the engine
directly, as ``re.compile`` itself does once it has compiled.

The engine's code format belongs to the Python version, so entries are keyed
by ``sys.version`` as well as by the pattern; anything that cannot be read,
written or used falls back to ``re.compile``, so the cache never changes a
match.
"""

from __future__ import annotations

import hashlib
import marshal
import re
import sys
from array import array
from collections.abc import Callable
from pathlib import Path

_DIGEST = 32


class PatternCache:
    """``re``, with :meth:`compile` answered from compiled code kept in the folder
    ``folder()`` names at the time (``None``: no cache, ``re.compile`` alone).

    >>> import os, tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     first = PatternCache(lambda: Path(folder)).compile(r"(?P<A>a+)|(?P<B>b+)")
    ...     again = PatternCache(lambda: Path(folder)).compile(r"(?P<A>a+)|(?P<B>b+)")
    ...     stored = len(os.listdir(folder))
    >>> again.match("bbb").lastgroup, again.groupindex == first.groupindex, stored
    ('B', True, 1)
    """

    error = re.error

    def __init__(self, folder: Callable[[], Path | None]) -> None:
        self.folder = folder
        self._made: dict[tuple, re.Pattern] = {}

    def compile(self, pattern, flags=0) -> re.Pattern:
        key = (pattern, int(flags))
        made = self._made.get(key)
        if made is None:
            folder = self.folder()
            if folder is None:
                made = re.compile(pattern, flags)
            else:
                entry = _entry(folder, *key)
                made = _loaded(entry, pattern) or _compiled(entry, *key)
            self._made[key] = made
        return made

    def match(self, pattern, string, flags=0):
        return self.compile(pattern, flags).match(string)

    def __getattr__(self, name: str):  # whatever else Lark asks of the module
        return getattr(re, name)


def _entry(folder: Path, pattern, flags: int) -> tuple[Path, bytes]:
    """The file that keeps ``pattern``'s code, and the digest at its head."""
    text = pattern if isinstance(pattern, bytes) else pattern.encode("utf-8", "surrogatepass")
    hashed = hashlib.blake2b(sys.version.encode(), digest_size=_DIGEST)
    hashed.update(type(pattern).__name__.encode() + b"\0" + str(flags).encode() + b"\0")
    hashed.update(text)
    digest = hashed.digest()
    return folder / f"{digest[:16].hex()}.re", digest


def _loaded(entry: tuple[Path, bytes], pattern) -> re.Pattern | None:
    import _sre

    path, digest = entry
    try:
        data = path.read_bytes()
        if data[:_DIGEST] != digest:
            return None
        final_flags, code, groups, groupindex, indexgroup = marshal.loads(data[_DIGEST:])
        words = array("I")
        words.frombytes(code)
        code = words.tolist()
        return _sre.compile(pattern, final_flags, code, groups, groupindex, indexgroup)
    except Exception:  # noqa: BLE001 - missing, partial, foreign: compiled afresh
        return None


def _compiled(entry: tuple[Path, bytes], pattern, flags: int) -> re.Pattern:
    """``re.compile``'s work, done as it does it, with the code kept on the way."""
    try:
        import _sre
        from re import _compiler, _parser

        parsed = _parser.parse(pattern, flags)
        code = _compiler._code(parsed, flags)
        state = parsed.state
        indexgroup = [None] * state.groups
        for name, index in state.groupdict.items():
            indexgroup[index] = name
        compiled = (flags | state.flags, code, state.groups - 1, dict(state.groupdict),
                    tuple(indexgroup))  # fmt: skip
        made = _sre.compile(pattern, *compiled)
    except Exception:  # noqa: BLE001 - re's internals differ here: no cache
        return re.compile(pattern, flags)
    _store(entry, compiled)
    return made


def _store(entry: tuple[Path, bytes], compiled: tuple) -> None:
    from reeb_scad.scad.parse_cache import store_whole

    final_flags, code, groups, groupindex, indexgroup = compiled
    try:
        payload = marshal.dumps(
            (final_flags, array("I", code).tobytes(), groups, groupindex, indexgroup)
        )
    except (ValueError, OverflowError):  # nothing marshal or a 32-bit array holds
        return
    path, digest = entry
    store_whole(path, digest, payload)
