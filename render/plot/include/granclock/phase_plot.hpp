// The paper's Fig. 5 and its companions on one page: the states of a sweep over two
// parameters (one marker per state, paler where the replicas disagreed) beside the flux
// model's states over the same phi2 and D with its Hopf line, and below them the period
// against the control parameter of each. PDF, SVG or PNG by the file's extension.
#pragma once

#include "granclock/plot.hpp"

#include <string>
#include <vector>

namespace granclock {

struct StateMark {
    Point at;
    // OSC, d-OSC, s-HOM, ASC, segregated, HOM, no exchange, OSC-like and d-OSC-like (undetermined
    // for too few periods: open markers), undetermined
    std::string state;
    double agreement = 1; // share of the replicas in this state: the marker's opacity
};

struct StateMap {
    std::vector<StateMark> marks;
    std::vector<Polyline> lines; // e.g. the Hopf line, dashed
    std::string line_label;      // its legend entry (Pango markup)
    std::string x_label, y_label, title;
};

struct PeriodCurve {
    std::string label;          // e.g. "φ<sub>2</sub> = 0.05"
    std::vector<Point> points;  // (control parameter, period)
    std::vector<double> errors; // of each period; empty: none drawn
    std::vector<bool> open;     // drawn as an open marker (e.g. too few periods); empty: none
};

struct PeriodPlot {
    std::vector<PeriodCurve> curves;
    std::string x_label, y_label, title;
    bool y_from_zero = true;    // false: the y axis spans the data alone
    bool legend_below = false;  // the legend in the bottom right corner, not the top right
    bool legend_beside = false; // the legend in a column right of the axes, off the data
};

struct PhaseFigure {
    StateMap simulation, model;
    PeriodPlot simulation_period, model_period;
};

// A sweep over one parameter: above, each grid point's majority state as its marker at
// (parameter, agreement); below, the periods with their errors against the parameter.
struct SweepLineFigure {
    StateMap states;
    PeriodPlot periods;
};
struct SweepLineMaps {
    DataToDevice states, periods; // where data go in each panel, in the file's units
};
// The sweep figures' own sizes: the state-and-period line, and Fig. 5.
inline constexpr FigureSize kSweepLineFigure{612, 432};
inline constexpr FigureSize kPhaseFigure{612, 540};

SweepLineMaps save_sweep_line_figure(const std::string& path, const SweepLineFigure& figure,
                                     FigureSize size = kSweepLineFigure);

// The states a marker can show, in legend order.
const std::vector<std::string>& state_names();

void save_phase_figure(const std::string& path, const PhaseFigure& figure,
                       FigureSize size = kPhaseFigure);

// A PeriodPlot alone on a page: labelled curves of any (x, y) points, such as an error
// against a cost (for a log axis pass log10 values with a label that says so). Returns
// where data go, in the file's units (points of a PDF or SVG, pixels of a PNG).
DataToDevice save_curve_plot(const std::string& path, const PeriodPlot& plot, FigureSize size = {});

} // namespace granclock
