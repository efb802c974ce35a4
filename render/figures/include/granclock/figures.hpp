// The paper's figures of a run and of the flux model, made from their data: the counts
// (Fig. 2, with the model below for the whole figure), the orbit (Fig. 4b) and the flow
// diagram (Fig. 3), each converted into the plot library's inputs and written as PDF, SVG
// or PNG by the file's extension (docs/plots.md). The program reads the files and scenes
// and says what was written.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/flux_io.hpp"
#include "granclock/model_scene.hpp"
#include "granclock/plot.hpp"

#include <optional>
#include <string>
#include <vector>

namespace granclock {

// ---- Conversions of the simulator's and the model's data into the plots' --------------

CountSeries count_series(const std::vector<Counts>& counts);
// The model's state is (n_1l, n_2l); the right fractions are their complements.
CountSeries count_series(const flux::Trajectory& trajectory);

// The model samples a nullcline as scattered points (roots along rows and columns of a
// grid); the plot draws lines. Points are chained to their nearest neighbour, and a new
// line starts where the nearest one is farther than `max_gap` (a separate branch).
std::vector<Polyline> chain_points(const std::vector<flux::State>& points, double max_gap);

// In the n_1r - n_2r plane, the nullclines chained, the fixed points labelled as the
// paper does: O the symmetric one, A, B, ... the others; filled when stable.
FlowPlot flow_plot_of(const flux::FlowDiagram& diagram, int nullcline_samples);

// ---- Figures --------------------------------------------------------------------------

// The count series figures asked for, and how they are shown.
struct SeriesFigures {
    std::string counts, orbit;        // the files (Fig. 2, Fig. 4b); empty: not drawn
    std::optional<double> from, to;   // the time window shown; open when not given
    std::optional<double> smooth;     // the orbit's moving average, in time units
    std::optional<FigureSize> size;   // each figure's own when not given
    std::optional<std::string> title; // Pango markup, in place of the figure's own
};

// A file written, and what it holds when there is more to say ("120 samples").
struct WrittenFigure {
    std::string path;
    std::string holds;
};

// The counts and the orbit of `series` inside the window, titled `own_title` unless the
// request gives one. The orbit's moving average is, unless the request gives it, the
// share `smoothing_share` of the span shown. InputError for an empty window; none when
// the request asks for neither.
std::vector<WrittenFigure> save_series_figures(const SeriesFigures& request,
                                               const CountSeries& series,
                                               const std::string& own_title,
                                               double smoothing_share);

// The paper's Fig. 2 on one page, to request.counts: a run's counts above and below
// them the flux model of the run's own scene (its time series from the scene's
// [initial] fractions).
WrittenFigure save_counts_with_model(const SeriesFigures& request, const CountSeries& run,
                                     const std::string& own_title, const flux::ModelScene& model);

// The model's flow diagram to `flow` (when not empty), then its count series figures.
std::vector<WrittenFigure> save_model_figures(const flux::ModelScene& model,
                                              const std::string& flow,
                                              const SeriesFigures& request);

} // namespace granclock
