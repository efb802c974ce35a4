#include "granclock/render.hpp"

#include "viridis_table.hpp"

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
    // Between two of the table's 256 entries, linearly.
    const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 255.0;
    const int i = std::min(254, static_cast<int>(x));
    const auto f = static_cast<float>(x - i);
    const auto& below = detail::kViridis[i];
    const auto& above = detail::kViridis[i + 1];
    auto mix = [&](int c) { return below[c] + f * (above[c] - below[c]); };
    return {mix(0), mix(1), mix(2)};
}

} // namespace granclock::render
