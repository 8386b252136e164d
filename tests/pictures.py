"""Reading pictures back in tests: PNG size and pixels, SVG element ids."""

import io
import re
import struct

import numpy as np


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def png_pixels(data: bytes) -> np.ndarray:
    from matplotlib.image import imread

    return imread(io.BytesIO(data), format="png")


def svg_ids(svg: str, pattern: str) -> list[str]:
    """Element ids matching a pattern; asserts that ids are unique, as SVG requires."""
    ids = re.findall(rf'id="([^"]*{pattern}[^"]*)"', svg)
    assert len(ids) == len(set(ids))
    return ids
