"""AMF files (Additive Manufacturing File Format, ISO/ASTM 52915): their triangles.

No well-kept Python library reads AMF (trimesh does not), and the part of the
format OpenSCAD 2021.01 reads and writes is small: each ``<object>`` holds one
``<mesh>`` of ``<vertices>`` (``<coordinates>`` of ``<x>``, ``<y>``, ``<z>``)
and ``<volume>`` elements of ``<triangle>`` (``<v1>``, ``<v2>``, ``<v3>``:
indices into that mesh's vertices).  Colours, materials, constellations and
curved-triangle ``<edge>`` data are ignored, as OpenSCAD ignores them; so is
the ``unit``.  A compressed AMF (a zip archive holding the XML document) is
read too.
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np


class AmfError(ValueError):
    """The file is not an AMF document of meshes."""


def read_amf(path: str | Path) -> list[tuple[np.ndarray, np.ndarray]]:
    """The (vertices, triangles) of each object of the AMF file at ``path``.

    >>> import tempfile, os
    >>> text = (
    ...     '<amf><object id="0"><mesh><vertices>'
    ...     + "".join(f"<vertex><coordinates><x>{x}</x><y>{y}</y><z>{z}</z></coordinates></vertex>"
    ...               for x, y, z in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
    ...     + "</vertices><volume>"
    ...     + "".join(f"<triangle><v1>{a}</v1><v2>{b}</v2><v3>{c}</v3></triangle>"
    ...               for a, b, c in [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)])
    ...     + "</volume></mesh></object></amf>")
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     name = os.path.join(folder, "t.amf")
    ...     _ = open(name, "w").write(text)
    ...     [(vertices, triangles)] = read_amf(name)
    >>> vertices.shape, triangles.tolist()[0]
    ((4, 3), [0, 2, 1])
    """
    data = Path(path).read_bytes()
    if data[:4] == b"PK\x03\x04":  # compressed AMF: the document is the archive's one file
        try:
            with zipfile.ZipFile(io.BytesIO(data)) as archive:
                names = [n for n in archive.namelist() if not n.endswith("/")]
                if not names:
                    raise AmfError("the archive holds no file")
                data = archive.read(names[0])
        except zipfile.BadZipFile:
            raise AmfError("the archive cannot be read") from None
    try:
        root = ElementTree.fromstring(data)
    except ElementTree.ParseError as exc:
        raise AmfError(f"the XML cannot be read ({exc})") from None
    if _local(root.tag) != "amf":
        raise AmfError(f"the document's root is <{_local(root.tag)}>, not <amf>")
    return [
        _mesh(mesh)
        for obj in root
        if _local(obj.tag) == "object"
        for mesh in obj
        if _local(mesh.tag) == "mesh"
    ]


def _mesh(mesh) -> tuple[np.ndarray, np.ndarray]:
    vertices: list[list[float]] = []
    triangles: list[list[int]] = []
    for part in mesh:
        tag = _local(part.tag)
        if tag == "vertices":
            for vertex in part:
                if _local(vertex.tag) == "vertex":
                    vertices.append(_coordinates(vertex))
        elif tag == "volume":
            for triangle in part:
                if _local(triangle.tag) == "triangle":
                    triangles.append(_corners(triangle))
    points = np.array(vertices, float).reshape(-1, 3)
    faces = np.array(triangles, np.int64).reshape(-1, 3)
    if len(faces) and (faces.min() < 0 or faces.max() >= len(points)):
        raise AmfError("a triangle names a vertex the mesh does not have")
    return points, faces


def _coordinates(vertex) -> list[float]:
    for child in vertex:
        if _local(child.tag) == "coordinates":
            values = {_local(c.tag): c.text for c in child}
            try:
                return [float(values[axis]) for axis in "xyz"]
            except (KeyError, TypeError, ValueError):
                raise AmfError("a vertex's coordinates are not three numbers x, y, z") from None
    raise AmfError("a vertex has no <coordinates>")


def _corners(triangle) -> list[int]:
    values = {_local(c.tag): c.text for c in triangle}
    try:
        return [int(values[k]) for k in ("v1", "v2", "v3")]
    except (KeyError, TypeError, ValueError):
        raise AmfError("a triangle's corners are not three vertex indices v1, v2, v3") from None


def _local(tag) -> str:
    """A tag without its XML namespace."""
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""
