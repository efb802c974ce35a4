// The simulator's numerical error against its cost: energy drift of elastic runs, the
// rebase interval, the TC model's contact duration, and how close contacts are solved.
#pragma once

#include "granclock/scene.hpp"

#include <string>
#include <vector>

namespace granclock::accuracy {

// Each returns a markdown table. energy_drift also gives its rows as `points`, for the
// figure.
struct DriftPoint {
    double events = 0, wall = 0, time = 0, drift = 0; // drift: |E - E0| / E0
};
std::string energy_drift(const Scene& scene, double max_events, std::vector<DriftPoint>& points);
std::string rebase_effect(const Scene& scene, double events);
std::string contact_duration_effect(const Scene& scene, double duration);
std::string contact_residuals(const Scene& scene, double events);

// The scene made elastic (e = 1 everywhere) over a fixed floor (V_b = 0).
Scene elastic_fixed_floor(Scene scene);

} // namespace granclock::accuracy
