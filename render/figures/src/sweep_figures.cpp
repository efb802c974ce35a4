#include "granclock/sweep_figures.hpp"

#include "granclock/errors.hpp"
#include "granclock/flux.hpp"

#include <cmath>
#include <cstdio>
#include <map>

namespace granclock {
namespace {

const std::string kPhi2 = "<i>φ</i><sub>2</sub>";
const std::string kVb = "<i>V</i><sub>b</sub> / (4<i>g</i><i>r</i><sub>1</sub>)<sup>1/2</sup>";
// Periods are in the simulation's time unit (docs/scene-keys.md).
const std::string kPeriod = "period / (<i>r</i><sub>1</sub>/<i>g</i>)<sup>1/2</sup>";

// The model's grid: phi2 in steps of 0.025 over the sweep's range, D over [10, 250],
// where its HOM, OSC and ASC lie for these mixtures.
constexpr double kPhi2Step = 0.025, kDFrom = 10, kDTo = 250, kDStep = 10;

double parameter(const CellResult& cell, const std::string& name, const std::string& file) {
    for (const auto& [key, value] : cell.parameters)
        if (key == name) return value;
    throw InputError(file +
                     ": the phase diagram needs the sweep axes phi2 and drive.vb; this "
                     "sweep has no " +
                     name);
}

std::string phi2_label(double phi2) {
    char text[64];
    std::snprintf(text, sizeof text, " = %.3g", phi2);
    return kPhi2 + text;
}

void add_simulation(PhaseFigure& figure, const std::vector<CellResult>& cells,
                    const std::string& file) {
    std::map<double, PeriodCurve> periods; // by phi2
    for (const CellResult& cell : cells) {
        const double phi2 = parameter(cell, "phi2", file), vb = parameter(cell, "drive.vb", file);
        const std::string shown = cell.looks_like.empty() ? cell.state : cell.looks_like + "-like";
        figure.simulation.marks.push_back({{phi2, vb}, shown, cell.agreement});
        const bool oscillates = cell.state == "OSC" || cell.state == "d-OSC";
        if ((oscillates || !cell.looks_like.empty()) && cell.period > 0) {
            PeriodCurve& curve = periods[phi2];
            curve.label = phi2_label(phi2);
            curve.points.push_back({vb, cell.period});
            curve.errors.push_back(cell.period_error);
            curve.open.push_back(!oscillates);
        }
    }
    for (auto& [phi2, curve] : periods)
        figure.simulation_period.curves.push_back(std::move(curve));
    figure.simulation.x_label = figure.model.x_label = kPhi2;
    figure.simulation.y_label = kVb;
    figure.simulation.title = "simulation: the replicas' majority (paler: less agreement)";
    figure.simulation_period.x_label = kVb;
    figure.simulation_period.y_label = kPeriod;
    figure.simulation_period.legend_beside = true;
    figure.simulation_period.title = "simulation: period (open: too few periods seen)";
}

// The window of D where the model may oscillate: from the Hopf point of O to where O
// turns saddle, or around the coarse grid's OSC points; empty when there is none.
std::pair<double, double> cycle_window(const flux::Scan& coarse) {
    if (coarse.hopf_D && coarse.pitchfork_D && *coarse.pitchfork_D > *coarse.hopf_D)
        return {*coarse.hopf_D, *coarse.pitchfork_D};
    std::pair<double, double> window{0, 0};
    for (const auto& point : coarse.points)
        if (point.attractor.state == flux::Regime::OSC) {
            if (window.second == 0) window.first = point.D - kDStep;
            window.second = point.D + kDStep;
        }
    return window;
}

// The model's states at one phi2 over D, its Hopf point, and the periods of its cycles
// (sampled finely across the window where it may oscillate, too narrow for the grid).
void add_model_column(PhaseFigure& figure, const flux::ModelScene& base, double phi2,
                      Polyline& hopf_line) {
    System system = base.scene.system;
    const int total = system.particle_count();
    system.species[kLarge].count = static_cast<int>(std::lround(phi2 * total));
    system.species[kSmall].count = total - system.species[kLarge].count;
    const flux::State start = flux::initial_state(base.scene.initial);
    const flux::Scan coarse = flux::scan(system, flux::ScanVariable::D, kDFrom, kDTo, kDStep, start,
                                         base.settings.attractor);
    for (const auto& point : coarse.points)
        figure.model.marks.push_back({{phi2, point.D}, flux::to_string(point.attractor.state), 1});
    if (coarse.hopf_D) hopf_line.push_back({phi2, *coarse.hopf_D});
    const auto [from, to] = cycle_window(coarse);
    if (to <= from) return;
    const flux::Scan fine = flux::scan(system, flux::ScanVariable::D, from, to, (to - from) / 12,
                                       start, base.settings.attractor);
    PeriodCurve curve{phi2_label(phi2), {}, {}, {}};
    for (const auto& point : fine.points)
        if (point.attractor.state == flux::Regime::OSC) {
            figure.model.marks.push_back({{phi2, point.D}, "OSC", 1});
            curve.points.push_back({point.D, point.attractor.period});
        }
    if (!curve.points.empty()) figure.model_period.curves.push_back(std::move(curve));
}

void add_model(PhaseFigure& figure, const std::vector<CellResult>& cells,
               const flux::ModelScene& base, const std::string& file) {
    double low = 1, high = 0;
    for (const CellResult& cell : cells) {
        low = std::min(low, parameter(cell, "phi2", file));
        high = std::max(high, parameter(cell, "phi2", file));
    }
    Polyline hopf;
    for (double phi2 = low; phi2 <= high + 1e-9; phi2 += kPhi2Step)
        add_model_column(figure, base, phi2, hopf);
    if (hopf.size() == 1) // one phi2 with a Hopf point: a short dash there
        hopf = {{hopf[0].x - 0.5 * kPhi2Step, hopf[0].y}, {hopf[0].x + 0.5 * kPhi2Step, hopf[0].y}};
    if (!hopf.empty()) {
        figure.model.lines.push_back(hopf);
        figure.model.line_label = "Hopf point of O";
    }
    figure.model.y_label =
        "<i>D</i> = "
        "16π<i>gh</i>(1−<i>e</i><sup>2</sup>)<sup>2</sup>/<i>v</i><sub>b</sub><sup>2</sup>";
    figure.model.title = "flux model";
    figure.model_period.x_label = "<i>D</i>";
    figure.model_period.y_label = kPeriod;
    figure.model_period.legend_beside = true;
    figure.model_period.title = "flux model: period of the limit cycle";
}

// The axes whose value differs between grid points (an axis of one value fixes a key).
std::vector<std::string> varying_axes(const std::vector<CellResult>& cells) {
    std::vector<std::string> varying;
    for (std::size_t k = 0; k < cells.front().parameters.size(); ++k)
        for (const CellResult& cell : cells)
            if (cell.parameters[k].second != cells.front().parameters[k].second) {
                varying.push_back(cell.parameters[k].first);
                break;
            }
    return varying;
}

std::vector<CellResult> cells_of(const std::string& results_h5) {
    std::vector<CellResult> cells = read_cells(results_h5);
    if (cells.empty()) throw InputError(results_h5 + ": the sweep has no grid points with results");
    if (cells.front().parameters.empty())
        throw InputError(results_h5 + ": the sweep has no axes to plot against");
    return cells;
}

} // namespace

SweepLineFigure sweep_line_of(const std::vector<CellResult>& cells, const std::string& key,
                              const std::string& results_h5) {
    SweepLineFigure figure;
    const std::string label = key == "drive.vb" ? kVb : key;
    PeriodCurve curve{"simulation", {}, {}, {}};
    for (const CellResult& cell : cells) {
        const double x = parameter(cell, key, results_h5);
        const std::string shown = cell.looks_like.empty() ? cell.state : cell.looks_like + "-like";
        figure.states.marks.push_back({{x, cell.agreement}, shown, 1});
        if (cell.period > 0) {
            curve.points.push_back({x, cell.period});
            curve.errors.push_back(cell.period_error);
            curve.open.push_back(cell.state != "OSC" && cell.state != "d-OSC");
        }
    }
    if (!curve.points.empty()) figure.periods.curves.push_back(std::move(curve));
    figure.states.x_label = figure.periods.x_label = label;
    figure.states.y_label = "agreement of the replicas";
    figure.states.title = "simulation: each grid point's majority state";
    figure.periods.y_label = kPeriod;
    figure.periods.legend_beside = true;
    figure.periods.title = "period, with its standard error (open: too few periods seen)";
    return figure;
}

WrittenFigure save_sweep_figure(const std::string& path, const std::string& results_h5,
                                const std::string& model_scene, std::optional<FigureSize> size,
                                const ModelReader& read_model) {
    const std::vector<CellResult> cells = cells_of(results_h5);
    const std::vector<std::string> varying = varying_axes(cells);
    if (varying.size() < 2) {
        if (!model_scene.empty())
            throw InputError("plot: --model goes with a sweep over phi2 and drive.vb; " +
                             results_h5 + " sweeps one axis");
        const std::string key =
            varying.empty() ? cells.front().parameters.front().first : varying.front();
        save_sweep_line_figure(path, sweep_line_of(cells, key, results_h5),
                               size.value_or(kSweepLineFigure));
    } else {
        save_phase_figure(path, phase_figure_of(results_h5, model_scene, read_model),
                          size.value_or(kPhaseFigure));
    }
    return {path, ""};
}

PhaseFigure phase_figure_of(const std::string& results_h5, const std::string& model_scene,
                            const ModelReader& read_model) {
    const std::vector<CellResult> cells = cells_of(results_h5);
    PhaseFigure figure;
    add_simulation(figure, cells, results_h5);
    add_model(figure, cells,
              read_model(model_scene.empty() ? results_scene(results_h5) : model_scene),
              results_h5);
    return figure;
}

} // namespace granclock
