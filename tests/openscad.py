"""Run Debian's OpenSCAD and read back its evaluated tree (.csg) as boxes."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

_TOKEN = re.compile(
    r"multmatrix\(\[\[(?P<matrix>[^()]*?)\]\]\)"
    r"|cube\(size = \[(?P<size>[^\]]*)\], center = (?P<center>true|false)\)"
    r"|(?P<call>[A-Za-z_]\w*\([^()]*\))"
    r"|(?P<open>\{)|(?P<close>\})|(?P<semi>;)"
)


def openscad() -> str:
    """The OpenSCAD binary; a missing binary fails under CI, is skipped elsewhere."""
    path = shutil.which("openscad")
    if path is None:
        if os.environ.get("CI"):
            pytest.fail("openscad is not installed (make test installs Debian's openscad)")
        pytest.skip("openscad is not installed")
    return path


def export(
    source: str, workdir: Path, suffix: str = ".csg"
) -> tuple[subprocess.CompletedProcess, Path]:
    model = workdir / "model.scad"
    model.write_text(source)
    out = workdir / f"model{suffix}"
    out.unlink(missing_ok=True)  # a folder used again (hypothesis) must not show an old export
    done = subprocess.run(
        [openscad(), "-o", str(out), str(model)], capture_output=True, text=True, timeout=120
    )
    return done, out


def csg_boxes(text: str) -> np.ndarray:
    """Boxes of a .csg file written by OpenSCAD for cubes under translations."""
    stack = [np.zeros(3)]
    pending = None
    boxes = []
    for match in _TOKEN.finditer(text):
        if match["matrix"] is not None:
            rows = [[float(v) for v in row.split(",")] for row in match["matrix"].split("], [")]
            linear = np.array([r[:3] for r in rows[:3]])
            if not np.allclose(linear, np.eye(3)):
                raise ValueError("only translations are expected")
            pending = stack[-1] + np.array([r[3] for r in rows[:3]])
        elif match["size"] is not None:
            size = np.array([float(v) for v in match["size"].split(",")])
            if (size > 0).all():
                lo = stack[-1] - size / 2 if match["center"] == "true" else stack[-1].copy()
                boxes.append([lo, lo + size])
            pending = None
        elif match["call"] is not None:
            pending = stack[-1]
        elif match["open"]:
            stack.append(pending if pending is not None else stack[-1])
            pending = None
        elif match["close"]:
            stack.pop()
        else:
            pending = None
    return np.array(boxes, float).reshape(-1, 2, 3)


def same_boxes(a: np.ndarray, b: np.ndarray, tol: float = 1e-6) -> bool:
    """Equal as multisets of boxes, up to OpenSCAD's 6 printed digits."""
    if a.shape != b.shape:
        return False
    key = lambda boxes: boxes[np.lexsort(boxes.reshape(len(boxes), 6).T[::-1])]  # noqa: E731
    scale = np.maximum(1.0, np.abs(a).max(initial=0))
    return bool(np.allclose(key(a), key(b), atol=tol * scale, rtol=1e-5))
