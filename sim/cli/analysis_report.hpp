// The state of a run as one line of text or as JSON (granclock run, granclock analyze).
#pragma once

#include "granclock/populations.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace granclock::cli {

std::string describe(const PopulationSummary& summary);
nlohmann::json to_json(const PopulationSummary& summary);

} // namespace granclock::cli
