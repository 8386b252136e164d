"""Syntax trees of source files kept between runs, as Python keeps bytecode.

A library such as threadlib's 200 KB table parses in 0.35 s and loads from
here in 0.03 s; every file a run reads from disk (the model, each ``include``
and ``use``) is looked up first.  The folder is ``$REEB_SCAD_CACHE`` when set
(``off`` or empty: no cache), else ``$XDG_CACHE_HOME/reeb-scad/parsed`` or
``~/.cache/reeb-scad/parsed``.

An entry is one file per source path, so the folder grows with the files
read, not with their edits; past :data:`MAX_ENTRIES` the entries used least
lately are removed (a hit touches its entry).  It starts with a digest of
the path, the text and the parser's own source (grammar, syntax tree
classes, literal reader), so an edited file, a new reeb-scad or another
Python misses and is parsed again.  The cache never changes an outcome: a
file that does not parse is not stored, and an entry that cannot be read or
written is passed over without a word.  Texts over :data:`MAX_CACHED_CHARS`
are not stored either: those are generated models, which parse faster than
their trees unpickle.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import sys
import tempfile
from functools import cache
from pathlib import Path

from reeb_scad.gcpause import paused_gc
from reeb_scad.scad import ast
from reeb_scad.scad.parser import parse_program

#: The longest text stored (characters).
MAX_CACHED_CHARS = 2**20
#: The most entries kept; past it, a store removes the quarter used least lately.
MAX_ENTRIES = 4096
_DIGEST = 32  # bytes of blake2b at the head of each entry


def cache_folder(environ=os.environ) -> Path | None:
    """Where parsed files are kept; ``None`` when caching is off."""
    chosen = environ.get("REEB_SCAD_CACHE")
    if chosen is not None:
        return None if chosen.strip().lower() in ("", "off", "0", "no") else Path(chosen)
    base = environ.get("XDG_CACHE_HOME") or (
        str(Path(environ["HOME"]) / ".cache") if environ.get("HOME") else None
    )
    return Path(base) / "reeb-scad" / "parsed" if base else None


def parse_file_text(text: str, file: str) -> ast.Program:
    """:func:`~reeb_scad.scad.parser.parse_program` of a file's text, from the cache if there."""
    folder = cache_folder()
    if folder is None or len(text) > MAX_CACHED_CHARS:
        return parse_program(text, file)
    name = file.encode("utf-8", "surrogatepass")
    entry = folder / (_digest(name).hex() + ".pickle")
    digest = _digest(name, text.encode("utf-8", "surrogatepass"))
    program = _load(entry, digest)
    if program is None:
        program = parse_program(text, file)
        _store(entry, digest, program)
    return program


@cache
def _fingerprint() -> bytes:
    """What a stored tree depends on besides its text: the parser's source and Python's."""
    from reeb_scad.scad import literal_calls, parser

    parts = [sys.version.encode(), parser.grammar_text().encode()]
    for module in (parser, ast, literal_calls):
        parts.append(Path(module.__file__).read_bytes())
    return hashlib.blake2b(b"\0".join(parts), digest_size=_DIGEST).digest()


def _digest(*parts: bytes) -> bytes:
    hashed = hashlib.blake2b(_fingerprint(), digest_size=_DIGEST)
    for part in parts:
        hashed.update(len(part).to_bytes(8, "little"))
        hashed.update(part)
    return hashed.digest()


def _load(entry: Path, digest: bytes) -> ast.Program | None:
    try:
        with open(entry, "rb") as stream:  # noqa: PTH123
            if stream.read(_DIGEST) != digest:
                return None
            with paused_gc():  # a tree is acyclic: collections only slow the load
                program = pickle.load(stream)
        if type(program) is not ast.Program:
            return None
        os.utime(entry)  # used now: the last to be pruned
    except Exception:  # noqa: BLE001 - a missing, partial or foreign entry is a miss
        return None
    return program


def _store(entry: Path, digest: bytes, program: ast.Program) -> None:
    try:
        with paused_gc():
            payload = pickle.dumps(program, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:  # noqa: BLE001 - a tree that does not pickle is not kept
        return
    if store_whole(entry, digest, payload):
        with contextlib.suppress(OSError):  # the folder may go while it is listed
            _prune(entry.parent)


def store_whole(entry: Path, *chunks: bytes) -> bool:
    """Write a cache entry whole (a temporary file renamed over it) or not at all;
    whether it was written (a cache that cannot be written is no cache)."""
    temporary = None
    try:
        entry.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=entry.parent, prefix=".", suffix=".part")
        with os.fdopen(handle, "wb") as stream:
            for chunk in chunks:
                stream.write(chunk)
        os.replace(temporary, entry)
        temporary = None
        return True
    except OSError:
        return False
    finally:
        if temporary is not None:
            with contextlib.suppress(OSError):
                os.unlink(temporary)


def _prune(folder: Path) -> None:
    """Past :data:`MAX_ENTRIES` entries, remove those used least lately down to 3/4 of it."""
    with os.scandir(folder) as listing:
        entries = [e for e in listing if e.name.endswith(".pickle")]
    if len(entries) <= MAX_ENTRIES:
        return
    used = []
    for found in entries:
        with contextlib.suppress(OSError):  # another run may have removed it
            used.append((found.stat().st_mtime_ns, found.path))
    used.sort()
    for _, path in used[: len(used) - MAX_ENTRIES * 3 // 4]:
        with contextlib.suppress(OSError):
            os.unlink(path)
