#include "granclock/population_json.hpp"

namespace granclock {
namespace {

using nlohmann::json;

const char* species_key(int species) {
    return species == kSmall ? "small" : "large";
}

// `field` = j[key] when j has it.
template <class T>
void read(const json& j, const char* key, T& field) {
    field = j.value(key, field);
}

} // namespace

void to_json(json& j, const SpeciesSummary& s) {
    j = {{"mean_left", s.mean},
         {"mean_left_error", s.mean_error},
         {"batch_time", s.batch_time},
         {"batches", s.batches},
         {"correlation_time", s.correlation_time},
         {"min_left", s.min},
         {"max_left", s.max},
         {"low_left", s.low},
         {"high_left", s.high},
         {"crossings", s.crossings}};
}

void to_json(json& j, const PopulationSummary& s) {
    j = {{"state", s.state},
         {"reason", s.reason},
         {"looks_like", s.looks_like},
         {"period", s.period},
         {"period_error", s.period_error},
         {"oscillations", s.oscillations},
         {"from", s.from},
         {"to", s.to},
         {"orbit", {{"branch", s.orbit.branch}, {"branch_share", s.orbit.branch_share}}}};
    for (int species = 0; species < 2; ++species)
        j[species_key(species)] = s.species[species];
}

void from_json(const json& j, SpeciesSummary& s) {
    read(j, "mean_left", s.mean);
    read(j, "mean_left_error", s.mean_error);
    read(j, "batch_time", s.batch_time);
    read(j, "batches", s.batches);
    read(j, "correlation_time", s.correlation_time);
    read(j, "min_left", s.min);
    read(j, "max_left", s.max);
    read(j, "low_left", s.low);
    read(j, "high_left", s.high);
    read(j, "crossings", s.crossings);
}

void from_json(const json& j, PopulationSummary& s) {
    read(j, "state", s.state);
    read(j, "reason", s.reason);
    read(j, "looks_like", s.looks_like);
    read(j, "period", s.period);
    read(j, "period_error", s.period_error);
    read(j, "oscillations", s.oscillations);
    read(j, "from", s.from);
    read(j, "to", s.to);
    if (const auto orbit = j.find("orbit"); orbit != j.end()) {
        read(*orbit, "branch", s.orbit.branch);
        read(*orbit, "branch_share", s.orbit.branch_share);
    }
    for (int species = 0; species < 2; ++species)
        if (const auto it = j.find(species_key(species)); it != j.end())
            it->get_to(s.species[species]);
}

} // namespace granclock
