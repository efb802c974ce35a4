// A run's frames in the formats other tools open: extended XYZ (OVITO, ASE), H5MD (the
// convention for molecular-dynamics data in HDF5) and XDMF with its HDF5 data (ParaView,
// VisIt); its count series as CSV for any plotting tool. docs/export.md
// shows the tools opening them.
#pragma once

#include "granclock/runfile.hpp"

#include <string>

namespace granclock {

// Every frame as one extended XYZ block: the sphere count; a comment line with the box
// (Lattice, in r1), pbc="F F F", Time and the columns (type, pos, radius); then one line
// per sphere, "small" or "large", x y z and its radius. The species go in a "type"
// column, which OVITO takes as the particle type: a "species" column would have to hold
// chemical symbols for ASE.
void write_extended_xyz(const RunReader& run, const std::string& path);

// The frames as an H5MD 1.1 file: /h5md (version, author, creator), and
// /particles/all/{box (edges, no periodic boundaries), position/{step, time, value},
// species (0 small, 1 large), radius}.
void write_h5md(const RunReader& run, const std::string& path);

// An XDMF 3 file and the HDF5 file it reads, xdmf_data_path(path): a temporal
// collection with one grid of points per frame (its positions a dataset of their own,
// species and radius as point attributes), and a grid of the container's lines (the box,
// the divider and the hole). The XDMF file names its data file by its name alone: keep
// the two in one folder.
// Beside them, container_vtk_path(path) holds the container's lines alone as a legacy
// VTK file, for readers that take only the XDMF file's first grid.
void write_xdmf(const RunReader& run, const std::string& path);
std::string xdmf_data_path(const std::string& xdmf_path);     // path + ".h5"
std::string container_vtk_path(const std::string& xdmf_path); // F.xdmf: F.container.vtk

// The count series as CSV: a header line "time,small_left,small_right,large_left,
// large_right", then one line per count sample, the time (every digit) and the spheres
// of each species in each compartment.
void write_counts_csv(const RunReader& run, const std::string& path);

} // namespace granclock
