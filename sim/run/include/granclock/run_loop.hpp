// The one run loop of granclock: a trajectory (a live simulation or a stored run)
// advanced from one sample time to the next, and samplers that take what they need at
// their own times. Every command that walks a run in time (run, render --movie, the
// benchmarks) goes through run_loop().
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/system.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace granclock {

inline constexpr double kNoSample = std::numeric_limits<double>::infinity();

// What samplers see of a run at a sample time.
class Trajectory {
  public:
    virtual ~Trajectory() = default;
    virtual double time() const = 0;
    virtual const System& system() const = 0;
    virtual const std::vector<std::uint8_t>& species() const = 0; // per sphere
    virtual void positions(std::vector<float>& xyz) const = 0;    // 3 per sphere
    virtual std::vector<float> speeds() const = 0;                // one per sphere
    virtual double floor_height() const = 0;
    // Moves on to absolute time t >= time().
    virtual void advance_to(double t) = 0;
    // The earliest time from which the run can be stopped and continued later.
    virtual double stop_point() const = 0;
};

// What the samplers have taken so far and share (a movie plots the counts).
struct RunLog {
    std::vector<Counts> counts;
};

// One output of a run. capture() is called when the trajectory reaches next_time(), and
// must move next_time() on.
class Sampler {
  public:
    virtual ~Sampler() = default;
    virtual double next_time() const = 0; // kNoSample when nothing more is due
    virtual void start(const Trajectory&, const RunLog&) {}
    virtual void capture(const Trajectory& trajectory, RunLog& log) = 0;
    // Closes what the sampler wrote (after a stop or a failure too); returns its files.
    virtual std::vector<std::string> finish() { return {}; }
};

// Times k * interval (k = 0, 1, ...), from the first one after `start`, or at `start`
// itself when `include_start`; none when interval is 0.
class Schedule {
  public:
    Schedule(double interval, double start, bool include_start);
    double next() const;
    void advance();
    // One step on, or further to the first sample time after t: one call however many
    // sample times it passes.
    void advance_past(double t);

  private:
    double interval_;
    long index_;
};

struct LoopOptions {
    double end = 0;                                 // the run's last time
    std::function<bool()> stop_requested;           // polled once a step; may be empty
    std::function<void(const Trajectory&)> on_step; // progress; may be empty
};

enum class LoopEnd { Finished, Stopped };

// Advances `trajectory` to options.end, capturing each sampler at its times, in the
// order given (a sampler sees what the earlier ones took at the same time). On a stop
// request the loop goes on to the trajectory's stop point, capturing on the way, and
// ends there.
LoopEnd run_loop(Trajectory& trajectory, std::span<Sampler* const> samplers, RunLog& log,
                 const LoopOptions& options);

} // namespace granclock
