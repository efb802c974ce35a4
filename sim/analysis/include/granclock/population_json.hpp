// A population summary as JSON, the one schema of `granclock analyze --json` and of a
// sweep's outcome files (keys in docs/states.md). The nlohmann::json conversions: a
// summary converts with `json j = summary` and back with `j.get<PopulationSummary>()`.
#pragma once

#include "granclock/populations.hpp"

#include <nlohmann/json.hpp>

namespace granclock {

// "mean_left", "mean_left_error", "batch_time", "batches", "correlation_time",
// "min_left", "max_left", "low_left", "high_left", "crossings".
void to_json(nlohmann::json& j, const SpeciesSummary& s);
// "state", "reason", "looks_like", "period", "period_error", "oscillations", "from",
// "to", "orbit" {"branch", "branch_share"}, and "small" and "large" as above.
void to_json(nlohmann::json& j, const PopulationSummary& s);

// A key missing keeps its default: a summary written before the key was kept still reads.
void from_json(const nlohmann::json& j, SpeciesSummary& s);
void from_json(const nlohmann::json& j, PopulationSummary& s);

} // namespace granclock
