"""Real files through the mesh route: our graphs equal those of OpenSCAD's own mesh.

The files of the corpus (``tests/corpus``) whose ``openscad -o out.off`` takes
a few seconds at most (``python scripts/mesh_corpus_report.py`` measures all of
them, ``bench/corpus_meshes.md``): each through the default route of the
command line, and OpenSCAD's export through our mesh method, the two surface
graphs and the two solid graphs on z compared (isomorphic, with node heights
within 10^-5 of the model's size: OpenSCAD prints 6 digits).
"""

import json
import os

import networkx as nx
import pytest
from conftest import run_cli as run
from openscad import openscad
from oracle import close_graphs
from test_openscad_corpus import CORPUS, LIBRARY_PATH

FILES = [
    "openscad+examples/Advanced/assert.scad",
    "openscad+examples/Advanced/offset.scad",
    "openscad+examples/Basics/CSG.scad",
    "openscad+examples/Basics/LetterBlock.scad",
    "openscad+examples/Basics/linear_extrude.scad",
    "openscad+examples/Basics/projection.scad",
    "openscad+examples/Basics/text_on_cube.scad",
    "openscad+examples/Functions/functions.scad",
    "openscad+examples/Old/example001.scad",
    "openscad+examples/Old/example002.scad",
    "openscad+examples/Old/example003.scad",
    "openscad+examples/Old/example004.scad",
    "openscad+examples/Old/example007.scad",  # DXF drawings: layers, in both extrusions
    "openscad+examples/Old/example008.scad",
    "openscad+examples/Old/example011.scad",
    "openscad+examples/Old/example012.scad",
    "openscad+examples/Old/example013.scad",  # a DXF drawing of blocks (INSERT)
    "openscad+examples/Old/example014.scad",
    "openscad+examples/Old/example016.scad",
    "openscad+examples/Parametric/sign.scad",
    "openscad+MCAD/bitmap/alphabet_block.scad",
    "openscad+MCAD/bitmap/height_map.scad",
    "cfinke+LEGO.scad/scripts/LEGO-Angle-Plate.scad",
    "cfinke+LEGO.scad/examples/2431.scad",
    "adrianschlatter+threadlib/docs/img_prep/bolt.scad",
    "adrianschlatter+threadlib/docs/img_prep/flexible.scad",
    "adrianschlatter+threadlib/docs/img_prep/nut.scad",
    "adrianschlatter+threadlib/docs/img_prep/nut_sides.scad",
    "adrianschlatter+threadlib/docs/img_prep/tap.scad",
    # OpenSCAD's mesh of these has slivers its 6 digits fold: read with them dropped
    "robotfreak+badge-creator/tutorial/examples/uebung6.scad",
    "robotfreak+badge-creator/tutorial/examples/pokal.scad",
    "robotfreak+badge-creator/badge-creator.scad",  # an SVG logo (OpenSCAD: 11 s)
    # manifold3d's mesh of this has a flat sliver along an edge that is cut
    "TeXitoi+keyseebee/cad/cutting_pattern.printing.scad",
]


@pytest.fixture(autouse=True)
def library_path(monkeypatch):
    monkeypatch.setenv("OPENSCADPATH", os.pathsep.join(map(str, LIBRARY_PATH)))


def _graph(done) -> nx.MultiDiGraph:
    assert done.returncode == 0, done.stderr
    return nx.node_link_graph(json.loads(done.stdout), edges="edges")


@pytest.mark.parametrize("name", FILES)
def test_real_file_has_the_graph_of_openscads_mesh(name, tmp_path):
    import subprocess

    path = CORPUS / name
    off = tmp_path / "out.off"
    done = subprocess.run(
        [openscad(), "-o", str(off), str(path)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0 and off.exists(), done.stderr
    for domain in ("surface", "solid"):
        ours = _graph(run(path, "--domain", domain, "--json", "-"))
        theirs = _graph(run(off, "--domain", domain, "--json", "-"))
        heights = [abs(h) for _, h in theirs.nodes(data="height")] or [1.0]
        tol = 1e-5 * max(1.0, *heights)
        assert close_graphs(ours, theirs, tol), (domain, ours.graph, len(ours), len(theirs))
