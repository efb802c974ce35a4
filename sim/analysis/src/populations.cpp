#include "granclock/populations.hpp"

#include "granclock/batch_means.hpp"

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

// Whether species `s`'s counts stay those of the first sample for the whole run
// (transient included): none of its spheres ever left the compartment it started in.
bool never_moved(const std::vector<Counts>& series, int s) {
    return std::all_of(series.begin(), series.end(), [&](const Counts& c) {
        return c.left[s] == series.front().left[s] && c.right[s] == series.front().right[s];
    });
}

// No sphere went through the hole in the whole run: a frozen packing, or a gas too
// weakly shaken to reach the hole (e = 0.1, V_b = 0.01). The populations then say
// nothing about HOM or ASC.
bool no_exchange(const std::vector<Counts>& series) {
    return never_moved(series, kSmall) && never_moved(series, kLarge);
}

OrbitSummary orbit_of(const std::vector<double>& smooth_large_left) {
    const auto left = std::count_if(smooth_large_left.begin(), smooth_large_left.end(),
                                    [](double v) { return v > 0.5; });
    const auto n = static_cast<double>(smooth_large_left.size());
    const double left_share = static_cast<double>(left) / n;
    // n_2r = 1 - n_2l: large ones mostly left means the orbit's lower branch.
    return {std::max(left_share, 1 - left_share), left_share >= 0.5 ? "large left" : "large right"};
}

std::string full_oscillations(int n) {
    return std::to_string(n) + (n == 1 ? " full oscillation" : " full oscillations");
}

void classify(PopulationSummary& s, const StateRules& rules) {
    const SpeciesSummary &small = s.species[kSmall], &large = s.species[kLarge];
    const bool small_swings = small.swing() > 0.4 && small.crossings >= 4;
    const bool large_swings = large.swing() > 0.5 && large.crossings >= 4;
    // d-OSC by the paper's definition: most large spheres stay in one compartment (the
    // orbit keeps to one branch) while most small ones swap.
    const bool one_branch = large.asymmetry() > 0.2 && s.orbit.branch_share >= 0.9;
    std::string oscillating;
    if (small_swings && large_swings)
        oscillating = "OSC";
    else if (small_swings && one_branch)
        oscillating = "d-OSC";
    if (!oscillating.empty()) {
        if (s.oscillations >= rules.min_periods) {
            s.state = oscillating;
            s.reason = full_oscillations(s.oscillations);
        } else {
            s.looks_like = oscillating;
            s.reason = oscillating + "-like, but " + full_oscillations(s.oscillations) +
                       " seen and " + std::to_string(rules.min_periods) + " needed";
        }
        return;
    }
    s.period = s.period_error = 0; // a period only where the populations oscillate
    if (small_swings) {
        s.reason = "small spheres swing, large ones neither swing with them nor keep to one "
                   "compartment (on their usual side " +
                   std::to_string(static_cast<int>(100 * s.orbit.branch_share)) + "% of the time)";
    } else if (small.asymmetry() > 0.2 && large.asymmetry() > 0.2) {
        // ASC is both species clustered in one compartment; leaning to opposite sides is
        // the segregation a start from the corners of the (n_1r, n_2r) square holds.
        const bool same_side = (small.mean > 0.5) == (large.mean > 0.5);
        s.state = same_side ? "ASC" : "segregated";
    } else if (small.asymmetry() < 0.1 && small.swing() < 0.3 && large.asymmetry() > 0.25) {
        s.state = "s-HOM";
    } else if (small.asymmetry() < 0.1 && small.swing() < 0.3 && large.asymmetry() < 0.15) {
        s.state = "HOM";
    } else {
        s.reason = "the populations match no state's rule (docs/states.md)";
    }
}

// The mean period between upward crossings and its standard error.
void set_period(PopulationSummary& s, const std::vector<double>& upward) {
    s.oscillations = upward.size() >= 2 ? static_cast<int>(upward.size()) - 1 : 0;
    if (s.oscillations == 0) return;
    s.period = (upward.back() - upward.front()) / s.oscillations;
    // The periods one by one are independent enough to be their own batches.
    std::vector<double> periods(upward.size() - 1);
    for (std::size_t i = 1; i < upward.size(); ++i)
        periods[i - 1] = upward[i] - upward[i - 1];
    s.period_error = batch_means(periods, 1).error; // 0 from a single oscillation
}

// The means' errors by batch means over batches of whole periods at least, once the
// period is known (an oscillation's swings would otherwise set the batch averages).
void set_mean_errors(PopulationSummary& s, const std::array<std::vector<double>, 2>& n,
                     double spacing) {
    const auto period_samples = static_cast<std::size_t>(std::ceil(s.period / spacing));
    for (int i = 0; i < 2; ++i) {
        const MeanEstimate estimate = estimate_mean(n[i], period_samples);
        SpeciesSummary& out = s.species[i];
        out.mean_error = estimate.error;
        out.batch_time = static_cast<double>(estimate.batch_length) * spacing;
        out.batches = static_cast<int>(estimate.batches);
        out.correlation_time = estimate.autocorrelation_time * spacing;
    }
}

} // namespace

PopulationSummary summarize_populations(const std::vector<Counts>& series,
                                        const StateRules& rules) {
    PopulationSummary summary;
    if (series.size() < 20) {
        summary.reason = "fewer than 20 count samples";
        return summary;
    }
    const double transient = rules.transient;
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
        const auto [min, max] = std::minmax_element(n[s].begin(), n[s].end());
        out.min = *min;
        out.max = *max;
        out.low = percentile(smooth, 0.05);
        out.high = percentile(smooth, 0.95);
        std::vector<double> up;
        out.crossings = crossings(smooth, t, up);
        if (s == kSmall) upward = up;
        if (s == kLarge) summary.orbit = orbit_of(smooth);
    }
    if (no_exchange(series)) {
        summary.state = "no exchange";
        summary.reason = "no sphere went through the hole in the whole run";
        return summary;
    }
    if (never_moved(series, kLarge)) {
        // Large spheres held where they were put show the first distribution, not a state.
        summary.reason = "the large spheres never left the compartments they started in "
                         "(" +
                         std::to_string(series.front().left[kLarge]) + " left, " +
                         std::to_string(series.front().right[kLarge]) +
                         " right throughout): the start is kept, which is no evidence of a state";
        return summary;
    }
    set_period(summary, upward);
    classify(summary, rules);
    if (t.size() >= 2)
        set_mean_errors(summary, n, (t.back() - t.front()) / static_cast<double>(t.size() - 1));
    return summary;
}

std::string state_label(const PopulationSummary& summary, const StateRules& rules) {
    if (!summary.looks_like.empty())
        return summary.looks_like + "-like (" + std::to_string(summary.oscillations) + " of " +
               std::to_string(rules.min_periods) + " periods)";
    return summary.state == "undetermined" ? "" : summary.state;
}

} // namespace granclock
