#include "granclock/run_loop.hpp"

#include <algorithm>
#include <cmath>

namespace granclock {

Schedule::Schedule(double interval, double start, bool include_start)
    : interval_(interval), index_(0) {
    if (interval_ <= 0) return;
    // The 1e-9 absorbs the round-off of a start time that is itself a sample time.
    const double k = start / interval_;
    index_ = include_start ? static_cast<long>(std::ceil(k - 1e-9))
                           : static_cast<long>(std::floor(k + 1e-9)) + 1;
}

double Schedule::next() const {
    return interval_ > 0 ? static_cast<double>(index_) * interval_ : kNoSample;
}

void Schedule::advance() {
    ++index_;
}

void Schedule::advance_past(double t) {
    if (interval_ <= 0) return;
    index_ = std::max(index_ + 1, static_cast<long>(std::floor(t / interval_)) + 1);
    while (next() <= t) // round-off of t / interval
        ++index_;
}

LoopEnd run_loop(Trajectory& trajectory, std::span<Sampler* const> samplers, RunLog& log,
                 const LoopOptions& options) {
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
            while (s->next_time() <= at)
                s->capture(trajectory, log);
        if (options.on_step) options.on_step(trajectory);
    }
    return result;
}

} // namespace granclock
