#include "granclock/render.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace granclock::render {

Rgb parse_colour(const std::string& text) {
    const std::string hex = !text.empty() && text[0] == '#' ? text.substr(1) : text;
    const bool valid = hex.size() == 6 && std::all_of(hex.begin(), hex.end(), [](unsigned char c) {
                           return std::isxdigit(c) != 0;
                       });
    if (!valid) throw std::invalid_argument("'" + text + "' is not a colour; expected #rrggbb");
    auto channel = [&](int i) { return std::stoi(hex.substr(2 * i, 2), nullptr, 16) / 255.0f; };
    return {channel(0), channel(1), channel(2)};
}

Rgb colour_map(double t) {
    // Nine samples of matplotlib's viridis at t = 0, 1/8, ..., 1, interpolated linearly.
    static constexpr float samples[9][3] = {
        {0.267f, 0.005f, 0.329f}, {0.279f, 0.175f, 0.483f}, {0.230f, 0.322f, 0.546f},
        {0.173f, 0.449f, 0.558f}, {0.128f, 0.567f, 0.551f}, {0.158f, 0.684f, 0.502f},
        {0.369f, 0.789f, 0.383f}, {0.678f, 0.864f, 0.190f}, {0.993f, 0.906f, 0.144f}};
    const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
    const int i = std::min(7, static_cast<int>(x));
    const auto f = static_cast<float>(x - i);
    auto mix = [&](int c) { return samples[i][c] + f * (samples[i + 1][c] - samples[i][c]); };
    return {mix(0), mix(1), mix(2)};
}

} // namespace granclock::render
