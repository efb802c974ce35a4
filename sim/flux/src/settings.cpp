// The [model] table of a scene and the JSON reports of the flux model.
#include "granclock/flux_io.hpp"

namespace granclock::flux {

ModelSettings read_model_settings(SceneReader& r) {
    ModelSettings s;
    IntegrationOptions& io = s.attractor.integration;
    io.duration = r.number("model.duration", io.duration, positive());
    io.sample_interval = r.number("model.sample_interval", io.sample_interval, positive());
    io.rtol = r.number("model.rtol", io.rtol, {1e-14, 0.1, false, false});
    io.atol = r.number("model.atol", io.atol, {1e-16, 0.1, false, false});
    io.method = method_from_string(r.text("model.method", to_string(io.method), method_names()));
    s.attractor.max_duration =
        r.number("model.max_duration", std::max(s.attractor.max_duration, io.duration), positive());
    if (s.attractor.max_duration < io.duration)
        throw r.error("model.max_duration", "must be at least model.duration");
    s.attractor.kick = r.number("model.kick", s.attractor.kick, {0.0, 0.5, false, false});
    s.field_grid = static_cast<int>(r.integer("model.field_grid", s.field_grid, 2, 1000));
    s.nullcline_samples =
        static_cast<int>(r.integer("model.nullcline_samples", s.nullcline_samples, 10, 100000));
    for (int i : {kSmall, kLarge}) {
        const std::string species = i == kSmall ? "model.small" : "model.large";
        TemperatureLaw& law = s.temperature_law;
        law.scale[i] =
            r.number(species + "_temperature_scale", law.scale[i], {0.0, 1e6, true, false});
        law.exponent[i] = r.number(species + "_temperature_exponent", law.exponent[i], {0.0, 10.0});
    }
    return s;
}

State initial_state(const InitialState& initial) {
    return {initial.left_fraction[kSmall], initial.left_fraction[kLarge]};
}

nlohmann::json to_json(const Parameters& p, const FluxModel& model) {
    const double N1 = p.species[kSmall].count, N2 = p.species[kLarge].count;
    return {{"D", p.D},
            {"K", model.K()},
            {"eta", model.eta()},
            {"floor_speed", p.floor_speed},
            {"vb", 0.5 * p.floor_speed},
            {"restitution", p.restitution},
            {"omega", p.omega},
            {"hole_width", p.hole_width},
            {"hole_height", p.hole_height},
            {"hole_bottom", p.hole_bottom},
            {"N1", N1},
            {"N2", N2},
            {"N", N1 + N2},
            {"Psi", N1 / N2},
            {"radius", {p.species[kSmall].radius, p.species[kLarge].radius}},
            {"mass", {p.species[kSmall].mass, p.species[kLarge].mass}},
            {"temperature_law",
             {{"scale", p.temperature_law.scale}, {"exponent", p.temperature_law.exponent}}}};
}

nlohmann::json to_json(const FixedPoint& fp) {
    nlohmann::json eigen = nlohmann::json::array();
    for (const auto& l : fp.eigenvalues)
        eigen.push_back({{"re", l.real()}, {"im", l.imag()}});
    return {{"n1l", fp.n[0]},
            {"n2l", fp.n[1]},
            {"n1r", 1 - fp.n[0]},
            {"n2r", 1 - fp.n[1]},
            {"eigenvalues", eigen},
            {"stability", to_string(fp.stability)},
            {"stable", is_stable(fp.stability)},
            {"symmetric", fp.symmetric()}};
}

nlohmann::json to_json(const std::vector<FixedPoint>& fps) {
    nlohmann::json list = nlohmann::json::array();
    for (const FixedPoint& fp : fps)
        list.push_back(to_json(fp));
    return list;
}

nlohmann::json to_json(const Attractor& a) {
    nlohmann::json j = {{"state", to_string(a.state)},
                        {"converged", a.converged},
                        {"damped", a.damped},
                        {"end", {{"n1l", a.end[0]}, {"n2l", a.end[1]}}},
                        {"time_integrated", a.time_integrated}};
    if (a.state == Regime::OSC) {
        j["period"] = a.period;
        j["amplitude_ratio"] = a.amplitude_ratio;
        for (std::size_t c = 0; c < kPopulationNames.size(); ++c) {
            const std::string name(kPopulationNames[c]);
            j["min"][name] = a.min[c];
            j["max"][name] = a.max[c];
        }
    } else {
        j["period"] = nullptr;
    }
    return j;
}

nlohmann::json to_json(const Scan& s) {
    const std::string variable = to_string(s.variable);
    nlohmann::json points = nlohmann::json::array();
    for (const ScanPoint& p : s.points) {
        nlohmann::json limit_cycle = nullptr;
        if (p.attractor.state == Regime::OSC)
            limit_cycle = {{"period", p.attractor.period},
                           {"n1l_min", p.attractor.min[0]},
                           {"n1l_max", p.attractor.max[0]}};
        points.push_back({{variable, p.value},
                          {"D", p.D},
                          {"fixed_points", to_json(p.fixed_points)},
                          {"attractor", to_json(p.attractor)},
                          {"limit_cycle", limit_cycle}});
    }
    nlohmann::json ranges = nlohmann::json::array();
    for (const StateRange& r : s.ranges)
        ranges.push_back({{"state", to_string(r.state)}, {"from", r.from}, {"to", r.to}});
    auto optional = [](const std::optional<double>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    return {{"variable", variable},
            {"points", points},
            {"ranges", ranges},
            {"hopf_D", optional(s.hopf_D)},
            {"pitchfork_D", optional(s.pitchfork_D)},
            {"bifurcation_tolerance", s.tolerance}};
}

} // namespace granclock::flux
