// The simulator's accuracy against its cost: every table and figure of docs/accuracy.md's
// simulator sections (the renderer and encoder have their own benchmarks).
//   build/bench/accuracy/sim_accuracy SCENE [--seeds 8] [--durations D,...]
//       [--only convergence|numerics|leave-out] [--out out/accuracy] [--figures media]
// Writes OUT/simulator-tables.md and the figures; prints progress and the headline.
#include "bench_args.hpp"
#include "convergence.hpp"
#include "leave_out.hpp"
#include "numerics.hpp"

#include "granclock/errors.hpp"
#include "granclock/loglog_plot.hpp"
#include "granclock/scene_reader.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace granclock;
using namespace granclock::accuracy;

namespace {

struct Options {
    std::string scene;
    int seeds = 8;
    std::vector<double> durations{25'000, 50'000, 100'000, 200'000, 500'000};
    double tc_duration = 100'000;
    double drift_events = 1e7;
    std::string only;
    std::string out = "out/accuracy";
    std::string figures = "out/accuracy";
};

double spread_of_period(const ConvergenceRow& r) {
    return r.period.relative_spread();
}
double error_of_period(const ConvergenceRow& r) {
    return r.period.relative_error();
}

using Quantity = const AcrossSeeds& (*)(const ConvergenceRow&);
const AcrossSeeds& period(const ConvergenceRow& r) {
    return r.period;
}
const AcrossSeeds& small_left(const ConvergenceRow& r) {
    return r.mean_left[kSmall];
}
const AcrossSeeds& large_left(const ConvergenceRow& r) {
    return r.mean_left[kLarge];
}

LogLogSeries series_of(const std::vector<ConvergenceRow>& rows, const std::string& label,
                       bool by_wall, bool estimated, Quantity quantity, int mark) {
    LogLogSeries s{label + (estimated ? ", estimated" : ", spread"), {}, estimated, mark};
    for (const ConvergenceRow& r : rows) {
        const AcrossSeeds& a = quantity(r);
        s.points.push_back(
            {by_wall ? r.wall : r.duration, estimated ? a.relative_error() : a.relative_spread()});
    }
    return s;
}

void convergence_figure(const std::vector<ConvergenceRow>& rows, bool by_wall,
                        const std::string& path) {
    LogLogPlot plot;
    plot.x_label = by_wall ? "wall time per run (s)" : "simulated duration";
    plot.y_label = "relative error";
    plot.title = "spread over seeds (solid) and estimated error (dashed)";
    plot.references = {0.05};
    const std::pair<const char*, Quantity> quantities[] = {{"period", period},
                                                           {"<i>n</i><sub>1l</sub>", small_left},
                                                           {"<i>n</i><sub>2l</sub>", large_left}};
    int mark = 0;
    for (const auto& [label, quantity] : quantities) {
        for (const bool estimated : {false, true})
            plot.series.push_back(series_of(rows, label, by_wall, estimated, quantity, mark));
        ++mark;
    }
    save_loglog_plot(path, plot);
    std::printf("wrote %s\n", path.c_str());
}

std::string headline(const std::vector<ConvergenceRow>& rows) {
    const Crossing by_error = reaching(rows, 0.05, error_of_period);
    const Crossing by_spread = reaching(rows, 0.05, spread_of_period);
    char text[320];
    std::snprintf(text, sizeof text,
                  "5%% period: the estimated error reaches it at a simulated duration of %.0f "
                  "(%.0f s of wall time); the spread over seeds at %.0f (%.0f s). 0: not "
                  "reached between the durations run.\n",
                  by_error.duration, by_error.wall, by_spread.duration, by_spread.wall);
    return text;
}

std::string convergence_section(const Options& o, const Scene& scene) {
    std::vector<std::vector<Checkpoint>> runs;
    for (int seed = 1; seed <= o.seeds; ++seed) {
        std::printf("convergence: seed %d to t = %.0f ...\n", seed, o.durations.back());
        std::fflush(stdout);
        runs.push_back(converge(scene, static_cast<std::uint64_t>(seed), o.durations));
        std::printf("  %.1f s, %llu events\n", runs.back().back().wall,
                    static_cast<unsigned long long>(runs.back().back().events));
    }
    const auto rows = combine(runs);
    convergence_figure(rows, false, o.figures + "/accuracy-convergence.png");
    convergence_figure(rows, true, o.figures + "/accuracy-convergence-wall.png");
    std::string text = "## Convergence (" + std::to_string(o.seeds) + " seeds)\n\n" +
                       markdown_table(rows, o.seeds) + "\n" + headline(rows);
    std::printf("%s", headline(rows).c_str());
    return text;
}

void drift_figure(const std::vector<DriftPoint>& points, const std::string& path) {
    LogLogPlot plot;
    plot.x_label = "events";
    plot.y_label = "|<i>E</i> − <i>E</i><sub>0</sub>| / <i>E</i><sub>0</sub>";
    plot.title = "elastic run (e = 1), fixed floor";
    LogLogSeries drift{"energy drift", {}, false, 0};
    for (const DriftPoint& p : points)
        drift.points.push_back({p.events, p.drift});
    plot.series = {drift};
    save_loglog_plot(path, plot);
    std::printf("wrote %s\n", path.c_str());
}

std::string numerics_section(const Options& o, const Scene& scene) {
    std::printf("numerics: energy drift, rebase interval, contact residuals ...\n");
    std::fflush(stdout);
    std::vector<DriftPoint> drift;
    std::string text = "## Energy drift of an elastic run (e = 1, fixed floor)\n\n" +
                       energy_drift(scene, o.drift_events, drift);
    drift_figure(drift, o.figures + "/accuracy-energy-drift.png");
    text += "\n## engine.rebase_interval (the same elastic run)\n\n" +
            rebase_effect(scene, o.drift_events / 10);
    text += "\n## Contact residuals\n\n" + contact_residuals(scene, 1e6);
    std::printf("numerics: contact duration over %.0f ...\n", o.tc_duration);
    text += "\n## collisions.contact_duration (seed " + std::to_string(scene.initial.seed) +
            ", duration " + std::to_string(static_cast<long>(o.tc_duration)) + ")\n\n" +
            contact_duration_effect(scene, o.tc_duration);
    return text;
}

std::string leave_out_section(const Options& o) {
    std::printf("leave out: counts-only against the bare engine ...\n");
    std::fflush(stdout);
    std::string text =
        "## Counts only\n\n" + counts_only_cost(o.scene, 5000, 5, o.out + "/counts-only.h5") +
        "\n## The hole out of reach (duration 5000)\n\n" + far_hole_events(o.scene, 5000);
    return text;
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"The simulator's statistical and numerical error against its cost"};
    app.add_option("scene", o.scene, "scene file")->required()->check(CLI::ExistingFile);
    app.add_option("--seeds", o.seeds, "seeds of the convergence runs")->check(CLI::Range(2, 64));
    app.add_option("--durations", o.durations, "simulated durations, increasing")->delimiter(',');
    app.add_option("--tc-duration", o.tc_duration, "duration of each contact_duration run");
    app.add_option("--drift-events", o.drift_events, "events of the elastic run");
    app.add_option("--only", o.only, "one section")
        ->check(CLI::IsMember({"convergence", "numerics", "leave-out"}));
    app.add_option("--out", o.out, "folder of the tables and run files");
    app.add_option("--figures", o.figures, "folder of the figures");
    if (const auto exit_code = granclock::bench::parse_arguments(app, argc, argv))
        return *exit_code;
    try {
        if (!std::is_sorted(o.durations.begin(), o.durations.end()))
            throw InputError("--durations: give them in increasing order");
        std::filesystem::create_directories(o.out);
        std::filesystem::create_directories(o.figures);
        SceneReader reader = SceneReader::from_file(o.scene, {});
        const Scene scene = read_scene(reader);
        if (scene.outputs.count_interval <= 0)
            throw InputError(o.scene + ": output.count_interval must be > 0 for the analysis");
        std::string text = "# Simulator accuracy tables for " + o.scene + "\n\n";
        if (o.only.empty() || o.only == "convergence") text += convergence_section(o, scene) + "\n";
        if (o.only.empty() || o.only == "numerics") text += numerics_section(o, scene) + "\n";
        if (o.only.empty() || o.only == "leave-out") text += leave_out_section(o);
        const std::string path =
            o.out + "/simulator-tables" + (o.only.empty() ? "" : "-" + o.only) + ".md";
        std::ofstream(path) << text;
        std::printf("wrote %s\n", path.c_str());
    } catch (const InputError& e) {
        std::fprintf(stderr, "sim_accuracy: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
