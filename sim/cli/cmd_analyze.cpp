// granclock analyze: the state a run's count series shows, and its period.
#include "analysis_report.hpp"
#include "commands.hpp"
#include "flux_report.hpp"
#include "option_checks.hpp"
#include "granclock/text_format.hpp"

#include "granclock/population_json.hpp"
#include "granclock/runfile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

namespace granclock::cli {

namespace {

// "n_1l mean 0.50 +- 0.01 (0.12..0.88)"; no error from fewer than 2 batches.
std::string mean_text(const char* name, const SpeciesSummary& sp) {
    char text[120];
    if (sp.batches < 2)
        std::snprintf(text, sizeof text, "%s mean %.3f, no error: under 2 batches (%.2f..%.2f)",
                      name, sp.mean, sp.low, sp.high);
    else
        std::snprintf(text, sizeof text, "%s mean %.3f +- %.3f (%.2f..%.2f)", name, sp.mean,
                      sp.mean_error, sp.low, sp.high);
    return text;
}

// "10 batches of 1 514 time units": what a mean's error was made from.
std::string batches_text(const SpeciesSummary& sp) {
    return count_of(sp.batches, "batch", "batches") + " of " +
           grouped(std::llround(sp.batch_time)) + " time units";
}

// How the means' errors were made, in words; once when the species share the batches
// (the period sets them).
std::string errors_text(const SpeciesSummary& small, const SpeciesSummary& large) {
    const bool shared = small.batches == large.batches && small.batch_time == large.batch_time;
    const std::string batches =
        shared ? batches_text(small)
               : batches_text(small) + " for n_1l and " + batches_text(large) + " for n_2l";
    if (std::min(small.batches, large.batches) < 2) return " (the window holds " + batches + ")";
    return " (errors from " + batches + ")";
}

} // namespace

std::string describe(const PopulationSummary& s) {
    const SpeciesSummary &small = s.species[kSmall], &large = s.species[kLarge];
    char line[320];
    std::snprintf(line, sizeof line, "state %s over t in [%.0f, %.0f]: ", s.state.c_str(), s.from,
                  s.to);
    std::string text = line + mean_text("n_1l", small) + ", " + mean_text("n_2l", large) +
                       errors_text(small, large);
    if (s.period > 0) {
        std::snprintf(line, sizeof line, "; period %.0f +- %.0f over ", s.period, s.period_error);
        text += line + count_of(s.oscillations, "oscillation");
    }
    if (!s.reason.empty()) text += "; " + s.reason;
    return text;
}

void register_analyze(CLI::App& app, Command& chosen) {
    struct Flags {
        std::string run;
        StateRules rules;
        bool json = false;
    };
    auto flags = std::make_shared<Flags>();
    CLI::App* analyze = app.add_subcommand(
        "analyze",
        "The state a run shows (HOM, ASC, OSC, d-OSC, s-HOM, segregated) and its period, from "
        "its count series (docs/states.md)");
    analyze->add_option("run", flags->run, "run file (.h5)")->required();
    analyze
        ->add_option("--transient", flags->rules.transient,
                     "share of the run left out at the start")
        ->check(finite_number(0.0, 0.95));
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
            if (run.has_crossings()) {
                const auto crossings = run.crossings();
                flux = measure_hole_flux(counts.front(), crossings, summary.from, summary.to);
                set_rate_errors(*flux, crossings, summary.species[kSmall].batch_time);
            }
            if (flags->json) {
                nlohmann::json report = summary;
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
