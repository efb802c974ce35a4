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
#include <utility>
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

// Times k * interval (k = 0, 1, ...), from the first one after `start`, or at `start`
// itself when `include_start`; none when interval is 0. Or given times, in order (the
// stills a scene asks for, the samples of a stored run). No times: default-constructed.
class Schedule {
  public:
    Schedule() = default;
    Schedule(double interval, double start, bool include_start);
    explicit Schedule(std::vector<double> times);
    double next() const;
    // Moves on from a sample taken at t. Regular times go to the first after t, in one call
    // however many it passes; given times to the next one, so that each is taken even when
    // several are due at t.
    void advance_past(double t);

  private:
    double interval_ = 0;
    long index_ = 0;
    std::vector<double> times_;
};

struct LoopOptions {
    double end = 0;                                 // the run's last time
    std::function<bool()> stop_requested;           // polled once a step; may be empty
    std::function<void(const Trajectory&)> on_step; // progress; may be empty
};

enum class LoopEnd { Finished, Stopped };

class Sampler;

// Advances `trajectory` to options.end, capturing each sampler at its times, in the
// order given (a sampler sees what the earlier ones took at the same time). On a stop
// request the loop goes on to the trajectory's stop point, capturing on the way, and
// ends there. std::logic_error for a sampler still due after its capture with no time of
// its schedule left there (a next_time() that does not move on): never a loop that spins.
LoopEnd run_loop(Trajectory& trajectory, std::span<Sampler* const> samplers, RunLog& log,
                 const LoopOptions& options);

// One output of a run: capture() takes what it needs when the trajectory reaches
// next_time(), and the loop then moves the sampler's schedule on, so that no capture
// has to remember to (and a capture that does nothing still lets the loop end).
class Sampler {
  public:
    virtual ~Sampler() = default;
    // The schedule's next time (kNoSample when nothing more is due). A sampler whose times
    // follow the trajectory's own grid maps its schedule onto it; one without a schedule
    // keeps its own time and moves it on in capture().
    virtual double next_time() const { return schedule_.next(); }
    virtual void start(const Trajectory&, const RunLog&) {}
    virtual void capture(const Trajectory& trajectory, RunLog& log) = 0;
    // Closes what the sampler wrote (after a stop or a failure too); returns its files.
    virtual std::vector<std::string> finish() { return {}; }

  protected:
    Sampler() = default; // no schedule: next_time() is the sampler's own
    explicit Sampler(Schedule schedule) : schedule_(std::move(schedule)) {}
    const Schedule& schedule() const { return schedule_; }
    // For a sampler whose times are known only once the run starts (start()).
    void reschedule(Schedule schedule) { schedule_ = std::move(schedule); }

  private:
    friend LoopEnd run_loop(Trajectory&, std::span<Sampler* const>, RunLog&, const LoopOptions&);
    Schedule schedule_;
};

} // namespace granclock
