// What every benchmark measures with: the median of repeated timings, and the wall time
// since a start.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace granclock::bench {

inline double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace granclock::bench
