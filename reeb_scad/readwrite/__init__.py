"""Writers: each format renders a graph to bytes; :mod:`.files` writes them safely.

Each format's module publishes its :class:`~reeb_scad.readwrite.writer.Writer`
in a ``WRITERS`` dict; :data:`WRITERS` merges them, and the command line makes
an option of each (``--dot FILE``, ``--json FILE``, ...): a new format is one
module and one entry here.

>>> list(WRITERS)
['dot', 'json', 'graphml', 'png', 'svg']
>>> import reeb_scad
>>> graph = reeb_scad.reeb_graph(reeb_scad.parse("cube(1);"))
>>> WRITERS["dot"].export(graph, None).splitlines()[0]
b'digraph "reeb" {'
"""

from reeb_scad.readwrite import dot, graphml, json, picture
from reeb_scad.readwrite.dot import to_dot
from reeb_scad.readwrite.files import write_outputs
from reeb_scad.readwrite.graphml import to_graphml
from reeb_scad.readwrite.json import from_json, to_json
from reeb_scad.readwrite.writer import Writer

WRITERS: dict[str, Writer] = {**dot.WRITERS, **json.WRITERS, **graphml.WRITERS, **picture.WRITERS}

__all__ = ["WRITERS", "Writer", "from_json", "to_dot", "to_graphml", "to_json", "write_outputs"]
