// granclock analyze: the state a run's count series shows, and its period.
#include "analysis_report.hpp"
#include "commands.hpp"
#include "flux_report.hpp"

#include "granclock/runfile.hpp"

#include <cstdio>
#include <memory>
#include <optional>

namespace granclock::cli {

std::string describe(const PopulationSummary& s) {
    char line[320];
    const SpeciesSummary &small = s.species[kSmall], &large = s.species[kLarge];
    std::snprintf(line, sizeof line,
                  "state %s over t in [%.0f, %.0f]: n_1l mean %.2f (%.2f..%.2f), n_2l mean "
                  "%.2f (%.2f..%.2f)",
                  s.state.c_str(), s.from, s.to, small.mean, small.low, small.high, large.mean,
                  large.low, large.high);
    std::string text = line;
    if (s.period > 0) {
        std::snprintf(line, sizeof line, "; period %.0f +- %.0f", s.period, s.period_error);
        text += line;
    }
    if (!s.reason.empty()) text += "; " + s.reason;
    return text;
}

nlohmann::json to_json(const PopulationSummary& s) {
    nlohmann::json out{
        {"state", s.state},
        {"reason", s.reason},
        {"looks_like", s.looks_like},
        {"period", s.period},
        {"period_error", s.period_error},
        {"oscillations", s.oscillations},
        {"from", s.from},
        {"to", s.to},
        {"orbit", {{"branch", s.orbit.branch}, {"branch_share", s.orbit.branch_share}}}};
    for (int i = 0; i < 2; ++i) {
        const SpeciesSummary& sp = s.species[i];
        out[i == kSmall ? "small" : "large"] = {
            {"mean_left", sp.mean}, {"min_left", sp.min},   {"max_left", sp.max},
            {"low_left", sp.low},   {"high_left", sp.high}, {"crossings", sp.crossings}};
    }
    return out;
}

void register_analyze(CLI::App& app, Command& chosen) {
    struct Flags {
        std::string run;
        StateRules rules;
        bool json = false;
    };
    auto flags = std::make_shared<Flags>();
    CLI::App* analyze = app.add_subcommand(
        "analyze", "The state a run shows (HOM, ASC, OSC, d-OSC, s-HOM) and its period, from "
                   "its count series (docs/states.md)");
    analyze->add_option("run", flags->run, "run file (.h5)")->required();
    analyze
        ->add_option("--transient", flags->rules.transient,
                     "share of the run left out at the start")
        ->check(CLI::Range(0.0, 0.95));
    analyze
        ->add_option("--min-periods", flags->rules.min_periods,
                     "full oscillations needed to call OSC or d-OSC (default 15)")
        ->check(CLI::Range(1, 1000));
    analyze->add_flag("--json", flags->json, "print one JSON object");
    analyze->callback([&chosen, flags] {
        chosen = [flags] {
            const RunReader run(flags->run);
            const auto counts = run.counts();
            if (counts.size() < 20)
                throw InputError(flags->run + ": " + std::to_string(counts.size()) +
                                 " count samples; at least 20 are needed (output.count_interval)");
            const PopulationSummary summary = summarize_populations(counts, flags->rules);
            // Files of format 1.0 hold no passages through the hole.
            std::optional<HoleFlux> flux;
            if (run.has_crossings())
                flux = measure_hole_flux(counts.front(), run.crossings(), summary.from, summary.to);
            if (flags->json) {
                nlohmann::json report = to_json(summary);
                if (flux) report["hole_flux"] = to_json(*flux);
                std::printf("%s\n", report.dump(2).c_str());
            } else {
                std::printf("%s: %s\n", flags->run.c_str(), describe(summary).c_str());
                if (flux) std::printf("%s", describe(*flux).c_str());
            }
            return 0;
        };
    });
}

} // namespace granclock::cli
