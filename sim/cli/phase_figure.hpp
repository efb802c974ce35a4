// The data of `granclock plot RESULTS.h5 --phase-diagram F`: the sweep's grid points in
// the phi2 - V_b plane and their periods, beside the flux model's states and periods
// over phi2 and D for the sweep's base scene (docs/plots.md, Fig. 5).
#pragma once

#include "granclock/phase_plot.hpp"

#include <string>

namespace granclock::cli {

// `model_scene` replaces the base scene the results file names, when not empty.
PhaseFigure phase_figure_of(const std::string& results_h5, const std::string& model_scene);

} // namespace granclock::cli
