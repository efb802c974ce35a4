"""Opens granclock's XDMF export in ParaView's three XDMF readers (run with pvpython under
Xvfb) and checks each against the run file read with h5py: the frames' times, the
spheres' count and their species and radius arrays at the first and the last frame; the
container's lines in the legacy reader's second block and in the .vtk file beside; and
that the docs' glyph recipe (Point Gaussian scaled by radius) is one ParaView takes.

    pvpython check_paraview.py RUN.h5 FILE.xdmf
Exits 1 with the first difference on stderr."""
import sys

import h5py
import numpy as np
import paraview.simple as ps
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

READERS = {
    "XDMFReader": lambda path: ps.XDMFReader(FileNames=[path]),
    "Xdmf3ReaderS": lambda path: ps.Xdmf3ReaderS(FileName=[path]),
    "Xdmf3ReaderT": lambda path: ps.Xdmf3ReaderT(FileName=[path]),
}
CONTAINER_LINES = 24  # the box's floor, ceiling and two sides, the divider, the hole


def fail(message):
    sys.stderr.write(message + "\n")
    sys.exit(1)


def blocks(data):
    """The datasets of a reader's output: itself, or the leaves of a multiblock."""
    if not data.IsA("vtkMultiBlockDataSet"):
        return [data]
    found, it = [], data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        found.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return found


def check_reader(name, reader, run):
    times = list(run["frames/time"][:])
    reader.UpdatePipelineInformation()
    if list(reader.TimestepValues) != times:
        fail(f"{name}: times {list(reader.TimestepValues)[:5]}..., the run's {times[:5]}...")
    species = run["particles/species"][:]
    radius = run["particles/radius"][:]
    for k in (0, len(times) - 1):
        reader.UpdatePipeline(times[k])
        spheres = blocks(servermanager.Fetch(reader))[0]
        if spheres.GetNumberOfPoints() != len(species):
            fail(f"{name}: frame {k} has {spheres.GetNumberOfPoints()} points, "
                 f"the run {len(species)} spheres")
        points = vtk_to_numpy(spheres.GetPoints().GetData())
        if not np.array_equal(points.astype(np.float32), run["frames/positions"][k]):
            fail(f"{name}: frame {k}: positions differ from the run's")
        arrays = spheres.GetPointData()
        for array, expected in (("species", species), ("radius", radius)):
            if arrays.GetArray(array) is None:
                fail(f"{name}: no point array {array}")
            if not np.array_equal(vtk_to_numpy(arrays.GetArray(array)), expected):
                fail(f"{name}: frame {k}: {array} differs from the run's")
    print(f"{name}: {len(times)} time steps, {len(species)} points, species and radius")


def check_lines(name, data):
    if data.GetNumberOfCells() != CONTAINER_LINES:
        fail(f"{name}: {data.GetNumberOfCells()} lines, expected {CONTAINER_LINES}")
    print(f"{name}: the container's {CONTAINER_LINES} lines, bounds {data.GetBounds()}")


def check_glyphs(reader):
    """docs/export.md's recipe: Point Gaussian, scaled by radius with no scale function,
    so that a large sphere is drawn twice a small one's size."""
    shown = ps.Show(reader)
    shown.SetRepresentationType("Point Gaussian")
    shown.ScaleByArray = 1
    shown.SetScaleArray = ["POINTS", "radius"]
    shown.UseScaleFunction = 0
    shown.GaussianRadius = 1
    ps.Render()
    print("glyphs: Point Gaussian scaled by radius")


def main():
    run_path, xdmf = sys.argv[1:3]
    with h5py.File(run_path, "r") as run:
        for name, open_reader in READERS.items():
            reader = open_reader(xdmf)
            check_reader(name, reader, run)
        legacy = READERS["XDMFReader"](xdmf)
        legacy.UpdatePipeline(run["frames/time"][0])
        parts = blocks(servermanager.Fetch(legacy))
        if len(parts) != 2:
            fail(f"XDMFReader: {len(parts)} blocks, expected the spheres and the container")
        check_lines("XDMFReader's second block", parts[1])
        vtk = ps.LegacyVTKReader(FileNames=[xdmf.removesuffix(".xdmf") + ".container.vtk"])
        check_lines("LegacyVTKReader", servermanager.Fetch(vtk))
        check_glyphs(READERS["Xdmf3ReaderS"](xdmf))


if __name__ == "__main__":
    main()
