// `granclock model SCENE`: the paper's flux model for a scene (docs/flux-model.md).
//   model SCENE               integrate from the scene's initial populations
//   model fixed-points SCENE  every fixed point with eigenvalues and stability
//   model scan SCENE --scan D=FROM:TO:STEP   attractors, fixed points, Hopf point
//   model field SCENE --out F.h5             data of the paper's Fig. 3
#include "commands.hpp"
#include "file_names.hpp"
#include "granclock/model_scene.hpp"
#include "option_checks.hpp"
#include "granclock/text_format.hpp"

#include "granclock/flux_io.hpp"
#include "granclock/input_file.hpp"
#include "granclock/scene.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace granclock::cli {
namespace {

using nlohmann::json;

struct ModelArgs {
    std::string scene;
    std::vector<std::string> sets;
    std::optional<double> D, vb;
    std::string method; // empty: the scene's model.method
    std::string out;
    std::string scan; // VAR=FROM:TO:STEP
    bool json = false;
};

using Loaded = flux::ModelScene;

Loaded load(const ModelArgs& a) {
    if (a.scene.empty()) throw InputError("model: give a SCENE file (granclock model SCENE)");
    require_separate_outputs({{"scene", a.scene}}, {{"--out", a.out}});
    Loaded l = flux::load_model_scene(a.scene, a.sets, a.D, a.vb);
    if (!a.method.empty())
        l.settings.attractor.integration.method = flux::method_from_string(a.method);
    return l;
}

json header(const Loaded& l, const flux::FluxModel& model) {
    return {{"scene", l.scene.name}, {"parameters", flux::to_json(l.parameters, model)}};
}

void print(const json& j) {
    std::cout << j.dump(2) << '\n';
}

std::string describe(const flux::FixedPoint& fp) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "  n1l = %.6f  n2l = %.6f  %-14s  eigenvalues %.4g%+.4gi, %.4g%+.4gi", fp.n[0],
                  fp.n[1], flux::to_string(fp.stability).c_str(), fp.eigenvalues[0].real(),
                  fp.eigenvalues[0].imag(), fp.eigenvalues[1].real(), fp.eigenvalues[1].imag());
    return line;
}

void print_fixed_points(const std::vector<flux::FixedPoint>& fps) {
    std::printf("%s\n", count_of(static_cast<long long>(fps.size()), "fixed point").c_str());
    for (const auto& fp : fps)
        std::printf("%s\n", describe(fp).c_str());
}

int integrate_command(const ModelArgs& a) {
    if (!a.out.empty()) require_extension("--out", a.out, "the time series", {".h5", ".csv"});
    const Loaded l = load(a);
    const flux::FluxModel model(l.parameters);
    const auto run =
        flux::find_attractor(model, flux::initial_state(l.scene.initial), l.settings.attractor);
    const auto fps = model.fixed_points();
    if (!a.out.empty()) flux::write_time_series(a.out, model, run);
    const flux::Attractor& at = run.attractor;
    if (a.json) {
        json j = header(l, model);
        j["start"] = {{"n1l", run.start[0]}, {"n2l", run.start[1]}, {"kicked", run.kicked}};
        j["method"] = flux::to_string(run.trajectory.method);
        j["rhs_evaluations"] = run.trajectory.steps;
        j["attractor"] = flux::to_json(at);
        j["fixed_points"] = flux::to_json(fps);
        j["out"] = a.out.empty() ? json(nullptr) : json(a.out);
        print(j);
        return 0;
    }
    std::printf("D = %.6g  K = %.6g  v_b = %.6g (V_b = %.6g)  method %s\n", l.parameters.D,
                model.K(), l.parameters.floor_speed, 0.5 * l.parameters.floor_speed,
                flux::to_string(run.trajectory.method).c_str());
    std::printf("attractor: %s%s%s after t = %.6g\n", flux::to_string(at.state).c_str(),
                at.damped ? " (damped oscillation)" : "", at.converged ? "" : " (undecided trend)",
                at.time_integrated);
    if (at.state == flux::Regime::OSC) {
        std::printf("period: %.6g\n", at.period);
        for (std::size_t c = 0; c < flux::kPopulationNames.size(); ++c)
            std::printf("  %s in [%.6f, %.6f]\n", std::string(flux::kPopulationNames[c]).c_str(),
                        at.min[c], at.max[c]);
    } else {
        std::printf("end: n1l = %.6f  n2l = %.6f\n", at.end[0], at.end[1]);
    }
    print_fixed_points(fps);
    if (!a.out.empty()) std::printf("wrote %s\n", a.out.c_str());
    return 0;
}

int fixed_points_command(const ModelArgs& a) {
    const Loaded l = load(a);
    const flux::FluxModel model(l.parameters);
    const auto fps = model.fixed_points();
    if (a.json) {
        json j = header(l, model);
        j["fixed_points"] = flux::to_json(fps);
        print(j);
    } else {
        std::printf("D = %.6g\n", l.parameters.D);
        print_fixed_points(fps);
    }
    return 0;
}

struct ScanSpec {
    flux::ScanVariable variable;
    double from, to, step;
};

ScanSpec parse_scan(const std::string& text) {
    const auto fail = [&] {
        return InputError("--scan \"" + text + "\": expected D=FROM:TO:STEP or vb=FROM:TO:STEP");
    };
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw fail();
    const auto variable = flux::scan_variable_from_string(text.substr(0, eq));
    if (!variable) throw fail();
    ScanSpec s{*variable, 0, 0, 0};
    double* fields[] = {&s.from, &s.to, &s.step};
    std::size_t pos = eq + 1;
    for (int k = 0; k < 3; ++k) {
        const auto end = k < 2 ? text.find(':', pos) : text.size();
        if (end == std::string::npos) throw fail();
        try {
            std::size_t used = 0;
            *fields[k] = std::stod(text.substr(pos, end - pos), &used);
            if (used != end - pos) throw fail();
        } catch (const std::logic_error&) {
            throw fail();
        }
        pos = end + 1;
    }
    return s;
}

int scan_command(const ModelArgs& a) {
    if (a.scan.empty()) throw InputError("model scan: give --scan D=FROM:TO:STEP");
    const ScanSpec spec = parse_scan(a.scan);
    const Loaded l = load(a);
    const flux::FluxModel base(l.parameters);
    const flux::Scan s = flux::scan(l.scene.system, spec.variable, spec.from, spec.to, spec.step,
                                    flux::initial_state(l.scene.initial), l.settings.attractor,
                                    l.parameters.temperature_law);
    if (a.json) {
        json j = header(l, base);
        j.update(flux::to_json(s));
        print(j);
        return 0;
    }
    const char* name = spec.variable == flux::ScanVariable::D ? "D" : "V_b";
    for (const flux::ScanPoint& p : s.points) {
        int stable = 0;
        for (const auto& fp : p.fixed_points)
            stable += flux::is_stable(fp.stability);
        std::printf("%s = %-10.6g ", name, p.value);
        if (spec.variable != flux::ScanVariable::D) std::printf("D = %-10.6g ", p.D);
        std::printf("%s  %s (%d stable)", flux::to_string(p.attractor.state).c_str(),
                    count_of(static_cast<long long>(p.fixed_points.size()), "fixed point").c_str(),
                    stable);
        if (p.attractor.state == flux::Regime::OSC)
            std::printf("  limit cycle, period %.6g", p.attractor.period);
        std::printf("\n");
    }
    for (const auto& r : s.ranges)
        std::printf("%s: %s from %.6g to %.6g\n", flux::to_string(r.state).c_str(), name, r.from,
                    r.to);
    if (s.hopf_D)
        std::printf("Hopf point of O: D = %.10g (rel. tol. %.0e)\n", *s.hopf_D, s.tolerance);
    if (s.pitchfork_D) std::printf("O turns saddle (A, B born): D = %.10g\n", *s.pitchfork_D);
    return 0;
}

int field_command(const ModelArgs& a) {
    if (a.out.empty()) throw InputError("model field: give --out FILE.h5");
    require_extension("--out", a.out, "the flow diagram", {".h5"});
    const Loaded l = load(a);
    const flux::FluxModel model(l.parameters);
    const flux::FlowDiagram f = flux::flow_diagram(model, l.settings);
    flux::write_flow_diagram(a.out, model, f);
    if (a.json) {
        json j = header(l, model);
        j["out"] = a.out;
        j["grid"] = f.axis.size();
        j["nullcline_points"] = {{"small", f.small_nullcline.size()},
                                 {"large", f.large_nullcline.size()}};
        j["trajectories"] = f.trajectories.size();
        j["fixed_points"] = flux::to_json(f.fixed_points);
        print(j);
    } else {
        std::printf("wrote %s (grid %zu x %zu, %zu trajectories)\n", a.out.c_str(), f.axis.size(),
                    f.axis.size(), f.trajectories.size());
    }
    return 0;
}

// The options every model command shares; SCENE is optional on the parent so that a
// subcommand name can follow `model`.
void add_common(CLI::App* app, ModelArgs& a, bool scene_required) {
    auto* scene = app->add_option("SCENE", a.scene, "scene file (TOML)");
    if (scene_required) scene->required();
    app->add_option("--set", a.sets, "override a scene key: dotted.key=value (repeatable)")
        ->check(one_line());
    auto* d = app->add_option("--D", a.D, "use this D (v_b follows from it)")
                  ->check(finite_number(0, HUGE_VAL));
    auto* vb = app->add_option("--vb", a.vb, "use this V_b (units of sqrt(4 g r1))")
                   ->check(finite_number(0, HUGE_VAL));
    d->excludes(vb);
    app->add_option("--method", a.method, "auto, explicit (dopri5) or stiff (rosenbrock4)")
        ->check(CLI::IsMember(flux::method_names()));
    app->add_flag("--json", a.json, "print one JSON object on stdout");
}

} // namespace

void register_model(CLI::App& app, Command& chosen) {
    auto args = std::make_shared<ModelArgs>();
    auto* model = app.add_subcommand("model", "the paper's flux model for a scene: integrate "
                                              "and report the attractor");
    add_common(model, *args, false);
    model->add_option("--out", args->out, "write the time series (.h5, or .csv)");
    model->add_option("--scan", args->scan, "scan instead: D=FROM:TO:STEP or vb=FROM:TO:STEP");
    model->require_subcommand(0, 1);

    auto* fixed =
        model->add_subcommand("fixed-points", "every fixed point, eigenvalues, stability");
    add_common(fixed, *args, true);
    auto* scan =
        model->add_subcommand("scan", "attractor and fixed points over a range of D or V_b");
    add_common(scan, *args, true);
    scan->add_option("--scan", args->scan, "D=FROM:TO:STEP or vb=FROM:TO:STEP")->required();
    auto* field = model->add_subcommand("field", "data of the flow diagram (paper's Fig. 3)");
    add_common(field, *args, true);
    field->add_option("--out", args->out, "HDF5 file to write")->required();

    model->callback([fixed, scan, field, args, &chosen] {
        if (fixed->parsed())
            chosen = [args] { return fixed_points_command(*args); };
        else if (scan->parsed() || !args->scan.empty())
            chosen = [args] { return scan_command(*args); };
        else if (field->parsed())
            chosen = [args] { return field_command(*args); };
        else
            chosen = [args] { return integrate_command(*args); };
    });
}

} // namespace granclock::cli
