// Numbers in the program's messages as a reader of the paper writes them: counts with
// their noun in the right number, thousands grouped ("40 001"), rates in k or M.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace granclock {

// 1234567 -> "1 234 567", grouped by spaces as the docs write numbers.
inline std::string grouped(long long n) {
    const std::string digits = std::to_string(n < 0 ? -n : n);
    std::string text = n < 0 ? "-" : "";
    for (std::size_t k = 0; k < digits.size(); ++k) {
        if (k > 0 && (digits.size() - k) % 3 == 0) text += ' ';
        text += digits[k];
    }
    return text;
}

// "1 frame", "2 frames", "1 batch", "10 batches" (pass the plural when not noun + "s").
inline std::string count_of(long long n, const std::string& noun, const std::string& plural = "") {
    std::string text = grouped(n);
    text += ' ';
    text += n == 1 ? noun : plural.empty() ? noun + "s" : plural;
    return text;
}

// 850 -> "850 collisions/s", 12345 -> "12.3 k collisions/s", 2.5e6 -> "2.50 M ...": three
// figures or more, so that a small run does not read "0.00 M".
inline std::string per_second(double rate, const std::string& unit) {
    if (!std::isfinite(rate) || rate < 0) rate = 0;
    const char* prefix = rate >= 1e6 ? " M " : rate >= 1e3 ? " k " : " ";
    const double value = rate >= 1e6 ? rate / 1e6 : rate >= 1e3 ? rate / 1e3 : rate;
    const int decimals = rate < 1e3 || value >= 100 ? 0 : value >= 10 ? 1 : 2;
    char text[64];
    std::snprintf(text, sizeof text, "%.*f%s%s/s", decimals, value, prefix, unit.c_str());
    return text;
}

} // namespace granclock
