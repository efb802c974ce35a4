// The figure of a sweep's results file (`granclock plot RESULTS.h5 --phase-diagram F`):
// the paper's Fig. 5, the sweep's grid points in the phi2 - V_b plane and their periods
// beside the flux model's states and periods over phi2 and D for the sweep's base scene;
// or, for a sweep over one axis, each grid point's state and period against it
// (docs/plots.md).
#pragma once

#include "granclock/figures.hpp"
#include "granclock/phase_plot.hpp"
#include "granclock/sweep_results.hpp"

#include <functional>
#include <string>
#include <vector>

namespace granclock {

// Reads a scene file for the flux model, as the program reads one (its [model] table).
using ModelReader = std::function<flux::ModelScene(const std::string& scene_file)>;

// Fig. 5 from the results file, the model of `model_scene` (read with `read_model`), or
// of the sweep's base scene when that is empty. InputError without the axes phi2 and
// drive.vb.
PhaseFigure phase_figure_of(const std::string& results_h5, const std::string& model_scene,
                            const ModelReader& read_model);

// A sweep over one axis (any key): each grid point's state and period against `key`.
SweepLineFigure sweep_line_of(const std::vector<CellResult>& cells, const std::string& key,
                              const std::string& results_h5);

// The figure a sweep's axes allow, written to `path`: the state-and-period line when one
// axis takes several values (the others one each; `model_scene` is then refused), else
// Fig. 5. `size`: the figure's own when not given.
WrittenFigure save_sweep_figure(const std::string& path, const std::string& results_h5,
                                const std::string& model_scene, std::optional<FigureSize> size,
                                const ModelReader& read_model);

} // namespace granclock
