#include "granclock/populations.hpp"

#include <algorithm>
#include <cmath>

namespace granclock {
namespace {

std::vector<double> moving_average(const std::vector<double>& x, std::size_t width) {
    std::vector<double> out(x.size());
    const std::size_t half = std::max<std::size_t>(width / 2, 1);
    double sum = 0;
    std::size_t lo = 0, hi = 0; // window [lo, hi)
    for (std::size_t i = 0; i < x.size(); ++i) {
        while (hi < x.size() && hi <= i + half)
            sum += x[hi++];
        while (lo + half < i)
            sum -= x[lo++];
        out[i] = std::clamp(sum / static_cast<double>(hi - lo), 0.0, 1.0); // no round-off below 0
    }
    return out;
}

double percentile(std::vector<double> x, double q) {
    const auto k = static_cast<std::size_t>(q * static_cast<double>(x.size() - 1));
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
    return x[k];
}

// Crossings of 1/2 counted with a band of +-0.1, so that noise near 1/2 does not count;
// `times` receives the times of upward crossings.
int crossings(const std::vector<double>& x, const std::vector<double>& t, std::vector<double>& up) {
    int count = 0, side = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int now = x[i] > 0.6 ? 1 : x[i] < 0.4 ? -1 : 0;
        if (now == 0 || now == side) continue;
        if (side != 0) {
            ++count;
            if (now > 0) up.push_back(t[i]);
        }
        side = now;
    }
    return count;
}

std::string classify(const std::array<SpeciesSummary, 2>& s) {
    const SpeciesSummary &small = s[kSmall], &large = s[kLarge];
    const bool small_swings = small.swing() > 0.4 && small.crossings >= 4;
    const bool large_swings = large.swing() > 0.5 && large.crossings >= 4;
    if (small_swings && large_swings) return "OSC";
    if (small_swings && large.asymmetry() > 0.2) return "d-OSC";
    if (small.asymmetry() > 0.2 && large.asymmetry() > 0.2) return "ASC";
    if (small.asymmetry() < 0.1 && small.swing() < 0.3 && large.asymmetry() > 0.25) return "s-HOM";
    if (small.asymmetry() < 0.1 && small.swing() < 0.3 && large.asymmetry() < 0.15) return "HOM";
    return "undetermined";
}

} // namespace

PopulationSummary summarize_populations(const std::vector<Counts>& series, double transient) {
    PopulationSummary summary;
    if (series.size() < 20) return summary;
    const double t0 = series.front().time, t1 = series.back().time;
    summary.from = t0 + transient * (t1 - t0);
    summary.to = t1;
    std::vector<double> t;
    std::array<std::vector<double>, 2> n;
    for (const Counts& c : series) {
        if (c.time < summary.from) continue;
        t.push_back(c.time);
        for (int s = 0; s < 2; ++s) {
            const int total = c.left[s] + c.right[s];
            n[s].push_back(total > 0 ? static_cast<double>(c.left[s]) / total : 0.5);
        }
    }
    const std::size_t width = std::max<std::size_t>(t.size() / 100, 1);
    std::vector<double> upward;
    for (int s = 0; s < 2; ++s) {
        const std::vector<double> smooth = moving_average(n[s], width);
        SpeciesSummary& out = summary.species[s];
        double sum = 0;
        for (double v : n[s])
            sum += v;
        out.mean = sum / static_cast<double>(n[s].size());
        out.low = percentile(smooth, 0.05);
        out.high = percentile(smooth, 0.95);
        std::vector<double> up;
        out.crossings = crossings(smooth, t, up);
        if (s == kSmall) upward = up;
    }
    summary.state = classify(summary.species);
    if ((summary.state == "OSC" || summary.state == "d-OSC") && upward.size() >= 2)
        summary.period = (upward.back() - upward.front()) / static_cast<double>(upward.size() - 1);
    return summary;
}

} // namespace granclock
