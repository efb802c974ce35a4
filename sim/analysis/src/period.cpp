#include "granclock/period.hpp"

#include "granclock/errors.hpp"

#include <numeric>

namespace granclock {
namespace {

std::vector<double> centred(std::span<const double> x) {
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    std::vector<double> out(x.begin(), x.end());
    for (auto& v : out)
        v -= mean;
    return out;
}

double autocorrelation(const std::vector<double>& x, std::size_t lag) {
    double sum = 0.0;
    for (std::size_t i = 0; i + lag < x.size(); ++i)
        sum += x[i] * x[i + lag];
    return sum / static_cast<double>(x.size() - lag);
}

} // namespace

double dominant_period(std::span<const double> t, std::span<const double> x) {
    const InputError no_oscillation("count series: n_1l(t) shows no oscillation to take a "
                                    "period from; give the times with --from and --to");
    if (t.size() != x.size() || x.size() < 8) throw no_oscillation;
    const auto c = centred(x);
    const std::size_t max_lag = c.size() / 2;
    std::vector<double> ac(max_lag + 1);
    for (std::size_t lag = 0; lag <= max_lag; ++lag)
        ac[lag] = autocorrelation(c, lag);
    if (ac[0] <= 0.0) throw no_oscillation;
    // Past the first positive lobe and the negative one after it, the largest value of
    // the next positive lobe is the first repeat.
    std::size_t lag = 1;
    while (lag < max_lag && ac[lag] > 0.0)
        ++lag;
    while (lag < max_lag && ac[lag] <= 0.0)
        ++lag;
    if (lag == max_lag) throw no_oscillation;
    std::size_t best = lag;
    for (; lag < max_lag && ac[lag] > 0.0; ++lag)
        if (ac[lag] > ac[best]) best = lag;
    // Only a clear repeat counts: the correlation there must be substantially positive.
    if (ac[best] < 0.2 * ac[0] || best + 1 > max_lag) throw no_oscillation;
    const double left = ac[best - 1], mid = ac[best], right = ac[best + 1];
    const double denominator = left - 2.0 * mid + right;
    const double offset = denominator < 0.0 ? 0.5 * (left - right) / denominator : 0.0;
    const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    return (static_cast<double>(best) + offset) * dt;
}

std::vector<double> one_period_times(std::span<const double> t, std::span<const double> x,
                                     int count) {
    const double period = dominant_period(t, x);
    const auto c = centred(x);
    double start = t.front();
    for (std::size_t i = 1; i < c.size(); ++i) {
        const bool upward = c[i - 1] < 0.0 && c[i] >= 0.0;
        if (upward && t[i] + period <= t.back()) start = t[i];
    }
    std::vector<double> times;
    for (int k = 0; k < count; ++k)
        times.push_back(start + period * k / count);
    return times;
}

} // namespace granclock
