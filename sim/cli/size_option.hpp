// "--size WIDTHxHEIGHT", read the same way by render (pixels) and plot (points).
#pragma once

#include "granclock/errors.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <utility>

namespace granclock::cli {

// One side of a size: digits only, from 1 to 100 000 (0 when not); `end` is left after
// the digits. strtol with its range check, since sscanf's %d would wrap a side past
// INT_MAX round to a small one (4294967360x48 came out as 64x48).
inline int size_side(const char* from, const char** end) {
    *end = from;
    if (!std::isdigit(static_cast<unsigned char>(*from))) return 0;
    errno = 0;
    char* stop = nullptr;
    const long value = std::strtol(from, &stop, 10);
    *end = stop;
    return errno == 0 && value >= 1 && value <= 100000 ? static_cast<int>(value) : 0;
}

inline std::pair<int, int> parse_size(const std::string& text) {
    const char* end = nullptr;
    const int w = size_side(text.c_str(), &end);
    const int h = w > 0 && *end == 'x' ? size_side(end + 1, &end) : 0;
    if (w == 0 || h == 0 || *end != '\0')
        throw InputError("--size: '" + text +
                         "' is not WIDTHxHEIGHT with sides from 1 to 100000, e.g. 1920x1080");
    return {w, h};
}

} // namespace granclock::cli
