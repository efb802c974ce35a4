#include "granclock/run_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace granclock {

Schedule::Schedule(double interval, double start, bool include_start)
    : interval_(interval), index_(0) {
    if (interval_ <= 0) return;
    // The 1e-9 absorbs the round-off of a start time that is itself a sample time.
    const double k = start / interval_;
    index_ = include_start ? static_cast<long>(std::ceil(k - 1e-9))
                           : static_cast<long>(std::floor(k + 1e-9)) + 1;
}

Schedule::Schedule(std::vector<double> times) : times_(std::move(times)) {}

double Schedule::next() const {
    if (!times_.empty())
        return static_cast<std::size_t>(index_) < times_.size() ? times_[index_] : kNoSample;
    return interval_ > 0 ? static_cast<double>(index_) * interval_ : kNoSample;
}

void Schedule::advance_past(double t) {
    if (next() == kNoSample) return;
    if (!times_.empty()) {
        ++index_;
        return;
    }
    index_ = std::max(index_ + 1, static_cast<long>(std::floor(t / interval_)) + 1);
    while (next() <= t) // round-off of t / interval
        ++index_;
}

LoopEnd run_loop(Trajectory& trajectory, std::span<Sampler* const> samplers, RunLog& log,
                 const LoopOptions& options) {
    // Every capture moves the sampler's schedule on. Still due then, with no time of its
    // schedule left at `at`, it would be captured for ever: refused instead.
    const auto capture_due = [&](Sampler& s, double at) {
        while (s.next_time() <= at) {
            s.capture(trajectory, log);
            s.schedule_.advance_past(at);
            if (s.next_time() <= at && s.schedule_.next() > at) {
                char message[160];
                std::snprintf(message, sizeof message,
                              "a sampler is still due at t = %.17g after its capture there: its "
                              "next_time() does not move on",
                              at);
                throw std::logic_error(message);
            }
        }
    };
    for (Sampler* s : samplers)
        s->start(trajectory, log);
    double end = options.end;
    double at = trajectory.time();
    LoopEnd result = LoopEnd::Finished;
    bool first = true; // samples due at the start time are taken too
    while (at < end || first) {
        first = false;
        if (result == LoopEnd::Finished && options.stop_requested && options.stop_requested()) {
            const double stop = trajectory.stop_point();
            if (stop < end) end = stop, result = LoopEnd::Stopped;
        }
        double t = end;
        for (const Sampler* s : samplers)
            t = std::min(t, s->next_time());
        if (t > at) {
            trajectory.advance_to(t);
            at = t;
        }
        for (Sampler* s : samplers)
            capture_due(*s, at);
        if (options.on_step) options.on_step(trajectory);
    }
    return result;
}

} // namespace granclock
