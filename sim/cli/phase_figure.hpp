// The data of `granclock plot RESULTS.h5 --phase-diagram F`: the sweep's grid points in
// the phi2 - V_b plane and their periods, beside the flux model's states and periods
// over phi2 and D for the sweep's base scene (docs/plots.md, Fig. 5).
#pragma once

#include "granclock/phase_plot.hpp"
#include "granclock/sweep_results.hpp"

#include <string>
#include <vector>

namespace granclock::cli {

// `model_scene` replaces the base scene the results file names, when not empty.
PhaseFigure phase_figure_of(const std::string& results_h5, const std::string& model_scene);

// A sweep over one axis (any key): each grid point's state and period against `key`.
SweepLineFigure sweep_line_of(const std::vector<CellResult>& cells, const std::string& key,
                              const std::string& results_h5);

// The figure a sweep's axes allow, written to `path`: the state-and-period line when one
// axis takes several values (the others one each), else Fig. 5 (phi2 and drive.vb);
// `size` 0 x 0: the figure's own.
void save_sweep_figure(const std::string& path, const std::string& results_h5,
                       const std::string& model_scene, FigureSize size);

} // namespace granclock::cli
