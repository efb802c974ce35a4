// A run's frames in the formats other tools open: extended XYZ (OVITO, ASE), H5MD (the
// convention for molecular-dynamics data in HDF5) and an XDMF file that ParaView opens
// on the run file itself; its count series as CSV for any plotting tool. docs/export.md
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

// An XDMF 3 file for the run file `run_path`: a temporal collection with one grid of
// points per frame, each reading its positions from /frames/positions by a hyperslab,
// and species and radius as point attributes. The run file is named relative to the
// XDMF file's folder, so that the two can move together.
void write_xdmf(const RunReader& run, const std::string& run_path, const std::string& path);

// The count series as CSV: a header line "time,small_left,small_right,large_left,
// large_right", then one line per count sample, the time (every digit) and the spheres
// of each species in each compartment.
void write_counts_csv(const RunReader& run, const std::string& path);

} // namespace granclock
