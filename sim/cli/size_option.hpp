// "--size WIDTHxHEIGHT", read the same way by render (pixels) and plot (points).
#pragma once

#include "granclock/errors.hpp"

#include <cstdio>
#include <string>
#include <utility>

namespace granclock::cli {

inline std::pair<int, int> parse_size(const std::string& text) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1)
        throw InputError("--size: '" + text + "' is not WIDTHxHEIGHT, e.g. 1920x1080");
    return {w, h};
}

} // namespace granclock::cli
