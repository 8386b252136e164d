"""Run one method on one model, in its own process; print seconds and peak memory as JSON.

python bench/worker.py METHOD FAMILY N
"""

from __future__ import annotations

import json
import resource
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from families import FAMILIES  # noqa: E402


def run(method: str, boxes):
    """The timed part; meshing for the peers is done before the clock starts."""
    import reeb_scad
    from reeb_scad.api import mesh_reeb_graph
    from reeb_scad.mesh.meshing import mesh_boxes

    if method == "sweep":
        return lambda: reeb_scad.reeb_graph(boxes)
    if method == "sweep-arrays":
        from reeb_scad.sweep.solid import sweep_solid

        return lambda: sweep_solid(boxes)
    if method == "surface":
        return lambda: reeb_scad.reeb_graph(boxes, domain="surface")
    if method == "naive":
        return lambda: reeb_scad.reeb_graph(boxes, method="naive")
    if method == "union":
        return lambda: _union(boxes)
    if method == "mesh":
        return lambda: mesh_reeb_graph(mesh_boxes(boxes).mesh, 2)
    mesh = mesh_boxes(boxes).mesh
    if method == "cereeberus":
        from peers import cereeberus_graph

        return lambda: cereeberus_graph(mesh, 2)
    if method == "vtk":
        return lambda: _vtk_reeb(mesh.vertices, mesh.triangles)
    raise SystemExit(f"unknown method {method}")


def _union(boxes):
    from manifold3d import Manifold, OpType

    parts = [Manifold.cube(tuple(hi - lo), False).translate(tuple(lo)) for lo, hi in boxes]
    return Manifold.batch_boolean(parts, OpType.Add).to_mesh64()


def _vtk_reeb(vertices, triangles):
    """VTK's vtkPolyDataToReebGraphFilter with the height given as a point array."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkFiltersGeneral import vtkPolyDataToReebGraphFilter

    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(vertices), deep=True))
    cells = vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(
        numpy_to_vtkIdTypeArray(offsets, deep=True),
        numpy_to_vtkIdTypeArray(triangles.ravel().astype(np.int64), deep=True),
    )
    poly = vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(cells)
    height = numpy_to_vtk(np.ascontiguousarray(vertices[:, 2]), deep=True)
    height.SetName("height")
    field = poly.GetPointData().AddArray(height)
    reeb = vtkPolyDataToReebGraphFilter()
    reeb.SetInputData(poly)
    reeb.SetFieldId(field)  # always give the array: without it VTK uses a [0, 1] elevation
    reeb.Update()
    graph = reeb.GetOutput()
    return graph.GetNumberOfVertices(), graph.GetNumberOfEdges()


def _peak_mb() -> float:
    """This process's peak resident memory.

    VmHWM belongs to the address space made at exec; ru_maxrss would also
    count the parent's memory at fork time, since Linux keeps it across exec.
    """
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


SHORT = 0.1  # seconds: a call this short is repeated, as timeit does, and the median kept
REPEAT_FOR = 0.5  # seconds of repeated calls
REPEAT_MAX = 50


def timed(job) -> tuple[float, int]:
    """Seconds per call of ``job`` and the number of calls timed.

    One call, unless it takes under SHORT: then calls are repeated for about
    REPEAT_FOR seconds and the median kept, since a single call of a few
    milliseconds is mostly timer and scheduler noise on a shared machine.
    """
    start = time.perf_counter()
    job()
    times = [time.perf_counter() - start]
    if times[0] < SHORT:
        while sum(times) < REPEAT_FOR and len(times) < REPEAT_MAX:
            start = time.perf_counter()
            job()
            times.append(time.perf_counter() - start)
    times.sort()
    return times[len(times) // 2], len(times)


def main() -> None:
    method, family, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
    run(method, FAMILIES[family](2))()  # warm up: imports and first calls stay off the clock
    boxes = FAMILIES[family](n)
    seconds, calls = timed(run(method, boxes))
    peak_mb = _peak_mb()
    print(json.dumps({"seconds": seconds, "calls": calls, "peak_mb": peak_mb, "boxes": len(boxes)}))


if __name__ == "__main__":
    main()
