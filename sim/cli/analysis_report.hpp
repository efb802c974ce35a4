// The state of a run as one line of text (granclock run, granclock analyze); as JSON it
// is population_json.hpp's.
#pragma once

#include "granclock/populations.hpp"

#include <string>

namespace granclock::cli {

std::string describe(const PopulationSummary& summary);

} // namespace granclock::cli
