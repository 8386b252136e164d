"""Benchmarks' child processes: a command's wall time and peak memory, a snippet's output.

Each measurement runs in a process of its own, so that its peak memory is
its own and nothing one case leaves behind reaches the next.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: The children's environment: this source tree, Debian's tools, no screen, and no
#: parse cache (every run parses its program: the figures are the front end's own).
ENV = {
    "PYTHONPATH": str(ROOT),
    "PATH": "/usr/bin:/bin",
    "MPLBACKEND": "Agg",
    "REEB_SCAD_CACHE": "off",
}

# Runs its arguments and prints the child's status and peak memory (KB).
_WRAPPER = (
    "import resource, subprocess, sys\n"
    "done = subprocess.run(sys.argv[1:], capture_output=True)\n"
    "print(done.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n"
)


def whole_process(command: list[str], cwd: Path, timeout: float = 1800) -> tuple[float, float, int]:
    """(seconds, peak MB, exit status) of a command as a whole process.

    Past ``timeout`` the command and everything it started are stopped, and
    :class:`subprocess.TimeoutExpired` is raised.
    """
    start = time.perf_counter()
    child = subprocess.Popen(
        [sys.executable, "-c", _WRAPPER, *command],
        cwd=cwd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=ENV,
        start_new_session=True,  # a group of its own, to stop whole
    )
    try:
        out, _ = child.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(child.pid, signal.SIGKILL)
        child.communicate()
        raise
    seconds = time.perf_counter() - start
    status, peak = out.split()
    return seconds, int(peak) / 1024, int(status)


def child_output(code: str, *args: str, timeout: float = 1800) -> str:
    """What ``python -c CODE ARGS`` prints, in a fresh process (an error if it fails)."""
    done = subprocess.run(
        [sys.executable, "-c", code, *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        check=True,
        env=ENV,
    )
    return done.stdout
