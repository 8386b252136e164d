"""Mesh files OpenSCAD 2021.01 writes (OFF, STL, AMF, 3MF) read back by reeb-scad.

Each is read two ways, as a model given on the command line (``load_mesh``)
and through ``import()`` in a program (``mesh_tree``), and must give what
OpenSCAD's program gives: the same volume and the same surface graph as our
own mesh of the program, node heights within OpenSCAD's printing.
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest
from openscad import export, openscad
from oracle import close_graphs

from reeb_scad.api import mesh_reeb_graph, parse_tree
from reeb_scad.errors import BadValueError, InputFileError
from reeb_scad.mesh.files import load_mesh
from reeb_scad.mesh.meshing import mesh_tree

FORMATS = (".off", ".stl", ".amf", ".3mf")

#: A frame lying flat (a loop on the surface) beside a tilted torus: boxes and curves.
SOURCE = (
    "difference() { cube([10, 10, 2]); translate([3, 3, -1]) cube([4, 4, 4]); }\n"
    "translate([20, 5, 4]) rotate([30, 10, 0]) rotate_extrude($fn = 14)"
    " translate([3, 0]) circle(1, $fn = 9);\n"
)


@pytest.fixture(scope="module")
def exported(tmp_path_factory) -> dict[str, object]:
    openscad()
    folder = tmp_path_factory.mktemp("formats")
    files = {}
    for suffix in FORMATS:
        done, out = export(SOURCE, folder, suffix)
        assert done.returncode == 0, done.stderr
        files[suffix] = out.rename(folder / f"exported{suffix}")
    return files


@pytest.fixture(scope="module")
def ours():
    return mesh_tree(parse_tree(SOURCE).tree)


@pytest.mark.parametrize("suffix", FORMATS)
def test_an_exported_mesh_reads_as_the_program(exported, ours, suffix):
    theirs = load_mesh(exported[suffix])
    assert theirs.volume() == pytest.approx(ours.volume, rel=1e-4)
    assert theirs.components().max() + 1 == ours.parts == 2
    for axis in range(3):
        a, b = mesh_reeb_graph(theirs, axis), mesh_reeb_graph(ours.mesh, axis)
        assert close_graphs(a, b, 1e-4), axis


@pytest.mark.parametrize("suffix", FORMATS)
def test_import_reads_what_openscad_wrote(exported, ours, suffix):
    program = f'import("{exported[suffix].name}");'
    path = exported[suffix].parent / f"import_{suffix[1:]}.scad"
    path.write_text(program)
    imported = mesh_tree(parse_tree(program, str(path)).tree, str(path))
    assert imported.volume == pytest.approx(ours.volume, rel=1e-4)
    assert imported.parts == 2


def _amf(objects: list[tuple[list, list]]) -> str:
    parts = []
    for vertices, triangles in objects:
        parts.append(
            '<object id="0"><mesh><vertices>'
            + "".join(
                f"<vertex><coordinates><x>{x}</x><y>{y}</y><z>{z}</z></coordinates></vertex>"
                for x, y, z in vertices
            )
            + "</vertices><volume>"
            + "".join(
                f"<triangle><v1>{a}</v1><v2>{b}</v2><v3>{c}</v3></triangle>"
                for a, b, c in triangles
            )
            + "</volume></mesh></object>"
        )
    return '<?xml version="1.0"?><amf unit="millimeter">' + "".join(parts) + "</amf>"


def _cube(origin, size):
    from reeb_scad.mesh.meshing import mesh_boxes

    mesh = mesh_boxes(np.array([[origin, np.add(origin, size)]], float)).mesh
    return mesh.vertices.tolist(), mesh.triangles.tolist()


def test_an_amf_of_several_objects_is_their_union_and_may_be_compressed(tmp_path):
    """Two overlapping cubes, one object each, as OpenSCAD's AMF import joins them."""
    (tmp_path / "two.amf").write_text(
        _amf([_cube((0, 0, 0), (2, 2, 2)), _cube((1, 1, 1), (2, 2, 2))])
    )
    with zipfile.ZipFile(tmp_path / "zipped.amf", "w", zipfile.ZIP_DEFLATED) as archive:
        archive.write(tmp_path / "two.amf", "two.amf")
    for name in ("two.amf", "zipped.amf"):
        path = tmp_path / f"{name}.scad"
        path.write_text(f'import("{name}");')
        solid = mesh_tree(parse_tree(path.read_text(), str(path)).tree, str(path))
        assert solid.volume == pytest.approx(8 + 8 - 1)
        assert solid.parts == 1
        # Given as the model itself, each object is a closed surface of its own.
        assert load_mesh(tmp_path / name).components().max() + 1 == 2


def test_a_broken_amf_is_a_positioned_error(tmp_path):
    (tmp_path / "bad.amf").write_text("<amf><object><mesh><vertices><vertex>")
    path = tmp_path / "m.scad"
    path.write_text('cube(1);\nimport("bad.amf");')
    with pytest.raises(
        BadValueError, match=r"cannot read the AMF file .*bad\.amf: the XML"
    ) as caught:
        mesh_tree(parse_tree(path.read_text(), str(path)).tree, str(path))
    assert caught.value.pos.line == 2
    with pytest.raises(InputFileError, match="cannot read the mesh: the XML"):
        load_mesh(tmp_path / "bad.amf")
    (tmp_path / "index.amf").write_text(_amf([([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 7)])]))
    with pytest.raises(InputFileError, match="names a vertex the mesh does not have"):
        load_mesh(tmp_path / "index.amf")
