"""Write outputs whole or not at all.

Every output is rendered before any file is touched; each file is written to
a temporary file beside it and renamed over the target only when all of them
were written, so an error leaves no new file and every old one untouched.
``-`` means the stream the caller gives (the command line's standard
output): the library itself prints nothing.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import BinaryIO

from reeb_scad.errors import OutputFileError


def write_outputs(outputs: list[tuple[str, bytes]], stdout: BinaryIO | None = None) -> None:
    """Write ``(path, content)`` pairs atomically; a path ``-`` goes to ``stdout``.

    Raises :class:`~reeb_scad.errors.OutputFileError` when one cannot be
    written, and :class:`ValueError` for ``-`` without a stream.
    """
    if stdout is None and any(path == "-" for path, _ in outputs):
        raise ValueError("an output to '-' needs a stdout stream")
    staged: list[tuple[str, Path]] = []
    try:
        for path, content in outputs:
            if path == "-":
                continue
            target = Path(path)
            if target.is_dir():
                raise OutputFileError(f"cannot write the output: {path} is a directory", file=path)
            try:
                fd, temp = tempfile.mkstemp(
                    prefix=f".{target.name}.", suffix=".tmp", dir=target.parent or "."
                )
            except OSError as exc:
                raise OutputFileError(
                    f"cannot write the output: {exc.strerror or exc}", file=path
                ) from None
            staged.append((path, Path(temp)))
            try:
                with os.fdopen(fd, "wb") as handle:
                    handle.write(content)
                if target.exists():
                    os.chmod(temp, target.stat().st_mode & 0o7777)
                else:
                    os.chmod(temp, 0o666 & ~_umask())
            except OSError as exc:
                raise OutputFileError(
                    f"cannot write the output: {exc.strerror or exc}", file=path
                ) from None
        for path, temp in staged:
            try:
                os.replace(temp, path)
            except OSError as exc:
                raise OutputFileError(
                    f"cannot write the output: {exc.strerror or exc}", file=path
                ) from None
        staged.clear()
    finally:
        for _, temp in staged:
            temp.unlink(missing_ok=True)
    for path, content in outputs:
        if path == "-":
            stdout.write(content)
            stdout.flush()


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask
