"""Write outputs whole or not at all, and never destroy what is not ours to replace.

Every output is rendered before any file is touched.  A regular file (or a
new one) is written to a short-named temporary file beside it and renamed
over the target only when every output was staged; if a rename fails, the
targets already replaced get their old files back (kept as hard links until
then), so an error leaves every existing file as it was.  A symbolic link is
followed: its target is written, the link stays.  A FIFO, a character
device or a socket cannot be replaced atomically and must not be replaced
at all: it is written into, after the regular files.  An output that is the
input file, or that two outputs name, is refused before anything is written,
as is ``-`` twice.  ``-`` means the stream the caller gives (the command
line's standard output): the library itself prints nothing.
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path
from typing import BinaryIO

from reeb_scad.errors import OutputFileError


def write_outputs(
    outputs: list[tuple[str, bytes]],
    stdout: BinaryIO | None = None,
    *,
    inputs: tuple[str, ...] = (),
) -> None:
    """Write ``(path, content)`` pairs atomically; a path ``-`` goes to ``stdout``.

    ``inputs`` are files the run read: an output onto one of them is refused.
    Raises :class:`~reeb_scad.errors.OutputFileError` when one cannot be
    written, and :class:`ValueError` for ``-`` without a stream.
    """
    if stdout is None and any(path == "-" for path, _ in outputs):
        raise ValueError("an output to '-' needs a stdout stream")
    _check_targets([path for path, _ in outputs], inputs)
    files = [(path, content) for path, content in outputs if path != "-" and not _special(path)]
    streams = [(path, content) for path, content in outputs if path != "-" and _special(path)]
    _replace_all(files)
    for path, content in streams:
        try:
            with open(path, "wb") as handle:  # noqa: PTH123 - a device or FIFO, written into
                handle.write(content)
        except OSError as exc:
            raise _cannot(path, exc) from None
    for path, content in outputs:
        if path == "-":
            stdout.write(content)
            stdout.flush()


def _check_targets(paths: list[str], inputs: tuple[str, ...]) -> None:
    if paths.count("-") > 1:
        raise OutputFileError("two outputs go to standard output ('-'); give one a file", file="-")
    seen: dict[str, str] = {}
    for path in paths:
        if path == "-":
            continue
        if path == "":
            raise OutputFileError("an output file name is empty", file="''")
        where = os.path.realpath(path)
        if where in seen:
            raise OutputFileError(
                f"two outputs would write the same file ({seen[where]} and {path})", file=path
            )
        seen[where] = path
        for source in inputs:
            if source != "-" and os.path.realpath(source) == where:
                raise OutputFileError(
                    "the output would overwrite the input model; choose another name", file=path
                )
        if os.path.isdir(where):
            raise OutputFileError(f"cannot write the output: {path} is a directory", file=path)


def _special(path: str) -> bool:
    """An existing file that is not a regular one (a device, FIFO or socket), links followed."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return not stat.S_ISREG(mode)


def _replace_all(files: list[tuple[str, bytes]]) -> None:
    """Stage every file, then rename them all over their targets, or none."""
    staged: list[tuple[str, Path, Path]] = []  # (path, target, temp)
    done: list[tuple[Path, Path | None, bool]] = []  # (target, backup of it, it existed)
    try:
        for path, content in files:
            target = Path(os.path.realpath(path))  # a link is followed, and stays
            staged.append((path, target, _stage(path, target, content)))
        for path, target, temp in staged:
            existed = target.exists()
            backup = _backup(target) if existed else None
            try:
                os.replace(temp, target)
            except OSError as exc:
                if backup is not None:
                    backup.unlink(missing_ok=True)
                raise _cannot(path, exc) from None
            done.append((target, backup, existed))
        for _, backup, _ in done:
            if backup is not None:
                backup.unlink(missing_ok=True)
        done.clear()
        staged.clear()
    finally:
        for target, backup, existed in reversed(done):  # an error: put back what was there
            if backup is not None:
                os.replace(backup, target)
            elif not existed:
                target.unlink(missing_ok=True)
        for _, _, temp in staged:
            temp.unlink(missing_ok=True)


def _stage(path: str, target: Path, content: bytes) -> Path:
    try:
        fd, temp = tempfile.mkstemp(prefix=".reeb-", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise _cannot(path, exc) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(content)
        if target.exists():
            os.chmod(temp, target.stat().st_mode & 0o7777)
        else:
            os.chmod(temp, 0o666 & ~_umask())
    except OSError as exc:
        Path(temp).unlink(missing_ok=True)
        raise _cannot(path, exc) from None
    return Path(temp)


def _backup(target: Path) -> Path | None:
    """A hard link to the file at ``target`` under a temporary name, to put back on error."""
    for attempt in range(100):
        backup = target.parent / f".reeb-{os.getpid()}-{attempt}.old"
        try:
            os.link(target, backup)
        except FileExistsError:
            continue
        except OSError:
            return None  # no hard links here: the old file cannot be kept
        return backup
    return None


def _cannot(path: str, exc: OSError) -> OutputFileError:
    return OutputFileError(f"cannot write the output: {exc.strerror or exc}", file=path)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
