// The flux model's side of a scene ([model] table), its output files (HDF5, CSV) and
// its JSON reports. Layouts and fields are documented in docs/flux-model.md.
#pragma once

#include "granclock/flux.hpp"
#include "granclock/scene_reader.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace granclock::flux {

// The [model] table of a scene. Read with the scene's own reader so that finish()
// refuses unknown model.* keys.
struct ModelSettings {
    AttractorOptions attractor;
    int field_grid = 21;            // vector-field points per axis (Fig. 3)
    int nullcline_samples = 400;    // rows scanned for each nullcline
    TemperatureLaw temperature_law; // model.{small,large}_temperature_{scale,exponent}
};
ModelSettings read_model_settings(SceneReader& reader);

// The start of an integration: the scene's initial left fractions.
State initial_state(const InitialState& initial);

// ---- JSON reports -------------------------------------------------------------------
nlohmann::json to_json(const Parameters& p, const FluxModel& model);
nlohmann::json to_json(const FixedPoint& fp);
nlohmann::json to_json(const std::vector<FixedPoint>& fps);
nlohmann::json to_json(const Attractor& a);
nlohmann::json to_json(const Scan& s);

// ---- Files ----------------------------------------------------------------------------
// The time series of a run: HDF5 (group /model) unless the path ends in .csv. Written to
// PATH.partial and renamed when complete.
void write_time_series(const std::string& path, const FluxModel& model, const AttractorRun& run);

// The data of the paper's Fig. 3 in the n_{1r}-n_{2r} plane: the vector field
// (dn_{1l}/dt, dn_{2r}/dt) on a grid, points on both nullclines, a few trajectories and
// the fixed points.
struct FlowDiagram {
    std::vector<double> axis;                          // grid values of n_{1r} and of n_{2r}
    std::vector<std::vector<double>> dn1l_dt, dn2r_dt; // [n2r index][n1r index]
    std::vector<State> small_nullcline;                // (n1r, n2r) with dn_{1l}/dt = 0
    std::vector<State> large_nullcline;                // (n1r, n2r) with dn_{2l}/dt = 0
    std::vector<Trajectory> trajectories;              // states stored as (n1l, n2l)
    std::vector<FixedPoint> fixed_points;
};
FlowDiagram flow_diagram(const FluxModel& model, const ModelSettings& s);
void write_flow_diagram(const std::string& path, const FluxModel& model, const FlowDiagram& f);

} // namespace granclock::flux
