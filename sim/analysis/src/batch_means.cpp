#include "granclock/batch_means.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace granclock {
namespace {

double mean_of(std::span<const double> x) {
    return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

} // namespace

double integrated_autocorrelation_time(std::span<const double> x) {
    const std::size_t n = x.size();
    if (n < 2) return 0.5;
    const double mean = mean_of(x);
    std::vector<double> d(n);
    std::transform(x.begin(), x.end(), d.begin(), [&](double v) { return v - mean; });
    const double variance = std::inner_product(d.begin(), d.end(), d.begin(), 0.0);
    if (variance <= 0) return 0.5;
    double tau = 0.5;
    const std::size_t max_lag = std::max<std::size_t>(n / 10, 1);
    for (std::size_t lag = 1; lag <= max_lag; ++lag) {
        tau += std::inner_product(d.begin(), d.end() - static_cast<std::ptrdiff_t>(lag),
                                  d.begin() + static_cast<std::ptrdiff_t>(lag), 0.0) /
               variance;
        if (static_cast<double>(lag) >= 5 * tau) break;
    }
    return std::max(tau, 0.5); // an alternating series would give less; it is no better
}

MeanEstimate batch_means(std::span<const double> x, std::size_t batch_length) {
    MeanEstimate out;
    out.batch_length = std::max<std::size_t>(batch_length, 1);
    out.batches = x.size() / out.batch_length;
    if (x.empty()) return out;
    out.mean = mean_of(x);
    if (out.batches < 2) return out;
    std::vector<double> averages(out.batches);
    for (std::size_t b = 0; b < out.batches; ++b)
        averages[b] = mean_of(x.subspan(b * out.batch_length, out.batch_length));
    const double grand = mean_of(averages);
    double sum = 0;
    for (const double a : averages)
        sum += (a - grand) * (a - grand);
    const auto m = static_cast<double>(out.batches);
    out.error = std::sqrt(sum / (m - 1) / m);
    return out;
}

MeanEstimate estimate_mean(std::span<const double> x, std::size_t min_batch_length) {
    const double tau = integrated_autocorrelation_time(x);
    const auto by_tau = static_cast<std::size_t>(std::ceil(10 * tau));
    MeanEstimate out = batch_means(x, std::max(by_tau, min_batch_length));
    out.autocorrelation_time = tau;
    return out;
}

} // namespace granclock
