#!/usr/bin/env python3
"""Reads granclock's exports with other tools' readers and checks them against the run
file, read with h5py: extended XYZ through ASE, XDMF (and its data file) through an XML
parser and h5py.

    check_exports.py xyz RUN.h5 FILE.xyz
    check_exports.py xdmf RUN.h5 FILE.xdmf
Exits 1 with the first difference on stderr."""
import os
import sys
import xml.etree.ElementTree as ElementTree

import ase.io
import h5py
import numpy as np

NAMES = {0: "small", 1: "large"}


def fail(message):
    sys.stderr.write(message + "\n")
    sys.exit(1)


def check_xyz(run, path):
    frames = ase.io.read(path, index=":")
    positions = run["frames/positions"]
    if len(frames) != positions.shape[0]:
        fail(f"{len(frames)} frames read, the run has {positions.shape[0]}")
    species = run["particles/species"][:]
    radius = run["particles/radius"][:]
    params = run["parameters"].attrs
    box = [2 * params["container.compartment_width"], params["container.depth"],
           params["container.height"]]
    for k, atoms in enumerate(frames):
        if not np.array_equal(atoms.positions.astype(np.float32), positions[k]):
            fail(f"frame {k}: positions differ")
        if atoms.info["Time"] != run["frames/time"][k]:
            fail(f"frame {k}: time {atoms.info['Time']} != {run['frames/time'][k]}")
        if list(atoms.arrays["type"]) != [NAMES[s] for s in species]:
            fail(f"frame {k}: types differ")
        if not np.array_equal(atoms.arrays["radius"], radius):
            fail(f"frame {k}: radii differ")
        if not np.allclose(atoms.cell.lengths(), box, rtol=0, atol=0) or any(atoms.pbc):
            fail(f"frame {k}: box {atoms.cell.lengths()} (pbc {atoms.pbc}), expected {box}")


def hdf_items(root):
    for item in root.iter("DataItem"):
        if item.get("Format") == "HDF":
            yield item


def check_xdmf(run, path):
    root = ElementTree.parse(path).getroot()
    folder = os.path.dirname(os.path.abspath(path))
    items = list(hdf_items(root))
    if not items:
        fail("no HDF data items")
    for item in items:
        file, _, dataset = item.text.strip().partition(":")
        file = os.path.join(folder, file)
        if not os.path.exists(file):
            fail(f"{item.text}: no such file")
        with h5py.File(file, "r") as data:
            if dataset not in data:
                fail(f"{item.text}: no such dataset")
            shape = tuple(int(d) for d in item.get("Dimensions").split())
            if shape != data[dataset].shape:
                fail(f"{item.text}: Dimensions {shape}, the dataset is {data[dataset].shape}")
    times = [float(t.get("Value")) for t in root.iter("Time")]
    if times != list(run["frames/time"][:]):
        fail("the grids' times are not the frames' times")
    frames = root.find("Domain/Grid[@CollectionType='Temporal']")
    for k, grid in enumerate(frames.findall("Grid")):
        file, _, dataset = grid.find("Geometry/DataItem").text.strip().partition(":")
        with h5py.File(os.path.join(folder, file), "r") as data:
            if not np.array_equal(data[dataset][:], run["frames/positions"][k]):
                fail(f"grid {k} ({dataset}) does not hold frame {k}'s positions")
    check_container(root, folder, run)


def check_container(root, folder, run):
    """The container's lines: every corner of the box, the divider and the hole is a point."""
    grid = root.find("Domain/Grid[@Name='container']")
    if grid is None:
        fail("no container grid")
    file, _, dataset = grid.find("Geometry/DataItem").text.strip().partition(":")
    with h5py.File(os.path.join(folder, file), "r") as data:
        points = {tuple(p) for p in data[dataset][:]}
    params = run["parameters"].attrs
    length = 2 * params["container.compartment_width"]
    depth, height = params["container.depth"], params["container.height"]
    x = params["container.compartment_width"]
    y0 = params["container.hole_center_y"] - params["container.hole_width"] / 2
    z0 = params["container.hole_center_z"] - params["container.hole_height"] / 2
    corners = [(a, b, c) for a in (0, length) for b in (0, depth) for c in (0, height)]
    corners += [(x, y0, z0), (x, y0 + params["container.hole_width"], z0 + params["container.hole_height"])]
    for corner in corners:
        if tuple(float(v) for v in corner) not in points:
            fail(f"the container's lines miss the corner {corner}")


def main():
    kind, run_path, path = sys.argv[1:4]
    with h5py.File(run_path, "r") as run:
        {"xyz": check_xyz, "xdmf": check_xdmf}[kind](run, path)


if __name__ == "__main__":
    main()
