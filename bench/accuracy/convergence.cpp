#include "convergence.hpp"
#include "bench_timing.hpp"

#include "granclock/simulator.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

namespace granclock::accuracy {

std::vector<Checkpoint> converge(const Scene& scene, std::uint64_t seed,
                                 const std::vector<double>& durations) {
    InitialState initial = scene.initial;
    initial.seed = seed;
    Simulator sim(scene.system, scene.engine, initial);
    const double interval = scene.outputs.count_interval;
    std::vector<Counts> counts{sim.counts()};
    std::vector<Checkpoint> out;
    double wall = 0;
    for (const double duration : durations) {
        const auto start = std::chrono::steady_clock::now();
        // Samples at whole multiples of the interval, as the run loop takes them.
        for (auto k = static_cast<long>(counts.size()); k * interval <= duration + 1e-9; ++k) {
            sim.advance_to(static_cast<double>(k) * interval);
            counts.push_back(sim.counts());
        }
        wall += bench::seconds_since(start);
        out.push_back({duration, wall, sim.stats().total(), summarize_populations(counts)});
    }
    return out;
}

namespace {

AcrossSeeds across(const std::vector<std::pair<double, double>>& estimates) {
    AcrossSeeds a;
    a.seeds = static_cast<int>(estimates.size());
    if (a.seeds == 0) return a;
    for (const auto& [value, error] : estimates) {
        a.mean += value / a.seeds;
        a.estimated_error += error / a.seeds;
    }
    if (a.seeds < 2) return a;
    double sum = 0;
    for (const auto& [value, error] : estimates)
        sum += (value - a.mean) * (value - a.mean);
    a.spread = std::sqrt(sum / (a.seeds - 1));
    return a;
}

} // namespace

std::vector<ConvergenceRow> combine(const std::vector<std::vector<Checkpoint>>& runs) {
    std::vector<ConvergenceRow> rows;
    const double seeds = static_cast<double>(runs.size());
    for (std::size_t d = 0; d < runs.front().size(); ++d) {
        ConvergenceRow row;
        row.duration = runs.front()[d].duration;
        std::vector<std::pair<double, double>> periods;
        std::array<std::vector<std::pair<double, double>>, 2> means;
        for (const auto& run : runs) {
            const Checkpoint& c = run[d];
            row.wall += c.wall / seeds;
            row.events += static_cast<double>(c.events) / seeds;
            // A period with an error needs two whole oscillations.
            if (c.summary.period > 0 && c.summary.period_error > 0)
                periods.emplace_back(c.summary.period, c.summary.period_error);
            for (int s = 0; s < 2; ++s)
                if (c.summary.species[s].batches >= 2)
                    means[s].emplace_back(c.summary.species[s].mean,
                                          c.summary.species[s].mean_error);
        }
        row.period = across(periods);
        for (int s = 0; s < 2; ++s)
            row.mean_left[s] = across(means[s]);
        rows.push_back(row);
    }
    return rows;
}

Crossing reaching(const std::vector<ConvergenceRow>& rows, double level,
                  double (*relative)(const ConvergenceRow&)) {
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const double a = relative(rows[i - 1]), b = relative(rows[i]);
        if (!(a > level && b <= level && b > 0)) continue;
        const double f = std::log(a / level) / std::log(a / b); // share of the way in log
        const auto between = [f](double x, double y) {
            return std::exp(std::log(x) + f * (std::log(y) - std::log(x)));
        };
        return {between(rows[i - 1].duration, rows[i].duration),
                between(rows[i - 1].wall, rows[i].wall)};
    }
    return {};
}

namespace {

// "0.512 ± 0.004 (0.006)": the seeds' mean, its spread, and the mean estimated error.
std::string cell(const AcrossSeeds& a, const char* format) {
    if (a.seeds == 0) return "– | – | –";
    char text[96], f[64];
    std::snprintf(f, sizeof f, "%s | %s | %s", format, format, format);
    std::snprintf(text, sizeof text, f, a.mean, a.spread, a.estimated_error);
    return text;
}

} // namespace

std::string markdown_table(const std::vector<ConvergenceRow>& rows, int seeds) {
    std::string out =
        "| simulated duration | wall s (per seed) | events (per seed) | seeds with a period | "
        "period | spread | est. error | n_1l | spread | est. error | n_2l | spread | est. "
        "error |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConvergenceRow& r : rows) {
        char head[160];
        std::snprintf(head, sizeof head, "| %.0f | %.1f | %.3g | %d of %d | ", r.duration, r.wall,
                      r.events, r.period.seeds, seeds);
        out += head + cell(r.period, "%.0f") + " | " + cell(r.mean_left[0], "%.4f") + " | " +
               cell(r.mean_left[1], "%.4f") + " |\n";
    }
    return out;
}

} // namespace granclock::accuracy
