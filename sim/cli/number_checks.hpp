// Checks for number flags. CLI11's Range lets NaN through (every comparison with NaN is
// false), so a flag given "nan" would reach the code as NaN; these refuse it, and the
// infinities, with the value and what is allowed in the message.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace granclock::cli {

// A finite number in [low, high] (any finite number by default).
inline CLI::Validator finite_number(double low = -HUGE_VAL, double high = HUGE_VAL) {
    const std::string allowed = std::isfinite(low)
                                    ? "a finite number from " + CLI::detail::to_string(low) +
                                          " to " + CLI::detail::to_string(high)
                                    : "a finite number";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            const bool number = end != text.c_str() && *end == '\0';
            if (!number || !std::isfinite(value) || value < low || value > high)
                return "value " + text + " is not " + allowed;
            return {};
        },
        allowed);
}

} // namespace granclock::cli
