#include "flux_report.hpp"

#include <cstdio>

namespace granclock::cli {
namespace {

constexpr const char* kSpeciesName[2] = {"small", "large"};
constexpr const char* kSideName[2] = {"left", "right"};

// "0.2596/t" or, with its error, "0.2596 +- 0.0104/t".
std::string rate_text(const Outflow& o, bool with_error) {
    char text[64];
    if (with_error)
        std::snprintf(text, sizeof text, "%.4g +- %.2g/t", o.rate, o.rate_error);
    else
        std::snprintf(text, sizeof text, "%.4g/t", o.rate);
    return text;
}

} // namespace

std::string describe(const HoleFlux& flux) {
    std::string text;
    const bool errors = flux.batch_time > 0;
    for (int i = 0; i < 2; ++i) {
        char line[256];
        const Outflow &left = flux.outflow[i][kLeftSide], &right = flux.outflow[i][kRightSide];
        std::snprintf(line, sizeof line,
                      "flux of %s spheres out of left %s (%.3g per sphere, mean N %.1f), "
                      "out of right %s (%.3g per sphere, mean N %.1f)\n",
                      kSpeciesName[i], rate_text(left, errors).c_str(), left.per_sphere(),
                      left.mean_population, rate_text(right, errors).c_str(), right.per_sphere(),
                      right.mean_population);
        text += line;
    }
    return text;
}

nlohmann::json to_json(const HoleFlux& flux) {
    nlohmann::json out{{"from", flux.from}, {"to", flux.to}};
    for (int i = 0; i < 2; ++i)
        for (int side = 0; side < 2; ++side) {
            const Outflow& o = flux.outflow[i][side];
            nlohmann::json& entry = out[kSpeciesName[i]]["from_" + std::string(kSideName[side])];
            entry = {{"crossings", o.crossings},
                     {"rate", o.rate},
                     {"mean_population", o.mean_population},
                     {"rate_per_sphere", o.per_sphere()}};
            if (flux.batch_time > 0) entry["rate_error"] = o.rate_error;
        }
    if (flux.batch_time > 0) out["batch_time"] = flux.batch_time;
    return out;
}

} // namespace granclock::cli
