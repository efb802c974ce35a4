#include "granclock/population_json.hpp"

namespace granclock {
namespace {

using nlohmann::json;

const char* species_key(int species) {
    return species == kSmall ? "small" : "large";
}

// Each summary's keys are listed once, in visit(): writing puts every field under its
// key, reading takes each key the JSON has and keeps the default of one it lacks.
struct Writer {
    json& j;
    template <class T>
    void operator()(const char* key, const T& field) const {
        j[key] = field;
    }
};
struct Reader {
    const json& j;
    template <class T>
    void operator()(const char* key, T& field) const {
        field = j.value(key, field);
    }
};

template <class Summary, class Visitor>
void visit_species(Summary& s, const Visitor& v) {
    v("mean_left", s.mean);
    v("mean_left_error", s.mean_error);
    v("batch_time", s.batch_time);
    v("batches", s.batches);
    v("correlation_time", s.correlation_time);
    v("min_left", s.min);
    v("max_left", s.max);
    v("low_left", s.low);
    v("high_left", s.high);
    v("crossings", s.crossings);
}

template <class Summary, class Visitor>
void visit_population(Summary& s, const Visitor& v) {
    v("state", s.state);
    v("reason", s.reason);
    v("looks_like", s.looks_like);
    v("period", s.period);
    v("period_error", s.period_error);
    v("oscillations", s.oscillations);
    v("from", s.from);
    v("to", s.to);
}

template <class Orbit, class Visitor>
void visit_orbit(Orbit& o, const Visitor& v) {
    v("branch", o.branch);
    v("branch_share", o.branch_share);
}

} // namespace

void to_json(json& j, const SpeciesSummary& s) {
    j = json::object();
    visit_species(s, Writer{j});
}

void to_json(json& j, const PopulationSummary& s) {
    j = json::object();
    visit_population(s, Writer{j});
    visit_orbit(s.orbit, Writer{j["orbit"]});
    for (int species = 0; species < 2; ++species)
        j[species_key(species)] = s.species[species];
}

void from_json(const json& j, SpeciesSummary& s) {
    visit_species(s, Reader{j});
}

void from_json(const json& j, PopulationSummary& s) {
    visit_population(s, Reader{j});
    if (const auto orbit = j.find("orbit"); orbit != j.end()) visit_orbit(s.orbit, Reader{*orbit});
    for (int species = 0; species < 2; ++species)
        if (const auto it = j.find(species_key(species)); it != j.end())
            it->get_to(s.species[species]);
}

} // namespace granclock
