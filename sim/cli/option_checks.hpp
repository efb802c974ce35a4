// Checks for flags that CLI11 has none for. Its Range lets NaN through (every comparison
// with NaN is false), so a number flag given "nan" would reach the code as NaN; an empty
// path would be taken as no flag at all; and a newline in a value would cut a scene key
// short or add a line to a job script.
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

// A non-empty value on one line: a path, a KEY=VALUE, an option for a job script.
inline CLI::Validator one_line() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (text.empty()) return "an empty value; give one";
            if (text.find_first_of("\n\r") != std::string::npos)
                return "a value with a line break; give it on one line";
            return {};
        },
        "");
}

} // namespace granclock::cli
