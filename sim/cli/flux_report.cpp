#include "flux_report.hpp"

#include <cstdio>

namespace granclock::cli {
namespace {

constexpr const char* kSpeciesName[2] = {"small", "large"};
constexpr const char* kSideName[2] = {"left", "right"};

} // namespace

std::string describe(const HoleFlux& flux) {
    std::string text;
    for (int i = 0; i < 2; ++i) {
        char line[256];
        const Outflow &left = flux.outflow[i][kLeftSide], &right = flux.outflow[i][kRightSide];
        std::snprintf(line, sizeof line,
                      "flux of %s spheres out of left %.4g/t (%.3g per sphere, mean N %.1f), "
                      "out of right %.4g/t (%.3g per sphere, mean N %.1f)\n",
                      kSpeciesName[i], left.rate, left.per_sphere(), left.mean_population,
                      right.rate, right.per_sphere(), right.mean_population);
        text += line;
    }
    return text;
}

nlohmann::json to_json(const HoleFlux& flux) {
    nlohmann::json out{{"from", flux.from}, {"to", flux.to}};
    for (int i = 0; i < 2; ++i)
        for (int side = 0; side < 2; ++side) {
            const Outflow& o = flux.outflow[i][side];
            out[kSpeciesName[i]]["from_" + std::string(kSideName[side])] = {
                {"crossings", o.crossings},
                {"rate", o.rate},
                {"mean_population", o.mean_population},
                {"rate_per_sphere", o.per_sphere()}};
        }
    return out;
}

} // namespace granclock::cli
