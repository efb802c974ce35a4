// The measured flux through the hole as text or JSON (granclock analyze, granclock flux).
#pragma once

#include "granclock/hole_flux.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace granclock::cli {

// One line per species: passages per unit time out of each compartment, and per sphere.
std::string describe(const HoleFlux& flux);
nlohmann::json to_json(const HoleFlux& flux);

} // namespace granclock::cli
