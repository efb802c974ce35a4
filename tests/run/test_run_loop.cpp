// The run loop against a trajectory of known behaviour: samplers see their own times,
// in order, and a stop request ends the loop at the trajectory's stop point.
#include "granclock/run_loop.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <span>
#include <utility>

using namespace granclock;

namespace {

// A clock with stop points every `grid` time units; it records where it was sent.
class GridClock final : public Trajectory {
  public:
    explicit GridClock(double grid) : grid_(grid) {}
    double time() const override { return t_; }
    const System& system() const override { return system_; }
    const std::vector<std::uint8_t>& species() const override { return species_; }
    void positions(std::vector<float>& xyz) const override { xyz.clear(); }
    std::vector<float> speeds() const override { return {}; }
    double floor_height() const override { return 0; }
    void advance_to(double t) override {
        REQUIRE(t >= t_); // never backwards
        t_ = t;
        visited.push_back(t);
    }
    double stop_point() const override { return std::ceil(t_ / grid_) * grid_; }
    std::vector<double> visited;

  private:
    double grid_, t_ = 0;
    System system_;
    std::vector<std::uint8_t> species_;
};

// Records the times it was captured at, tagged with its name, into a shared list.
class Recorder final : public Sampler {
  public:
    Recorder(char name, Schedule schedule, std::vector<std::pair<char, double>>& seen)
        : Sampler(std::move(schedule)), name_(name), seen_(seen) {}
    void capture(const Trajectory& t, RunLog&) override { seen_.emplace_back(name_, t.time()); }

  private:
    char name_;
    std::vector<std::pair<char, double>>& seen_;
};

} // namespace

TEST_CASE("a schedule starts at its start or just after it", "[run]") {
    Schedule from_zero(2.5, 0, true);
    CHECK(from_zero.next() == 0);
    from_zero.advance_past(0);
    CHECK(from_zero.next() == 2.5);
    CHECK(Schedule(2.5, 10, false).next() == 12.5); // a resumed run wrote t = 10 before
    CHECK(Schedule(2.5, 11, false).next() == 12.5);
    CHECK(Schedule(2.5, 11, true).next() == 12.5);
    CHECK(Schedule(0, 0, true).next() == kNoSample); // not asked for
}

TEST_CASE("a schedule advances past a time to the first sample after it", "[run]") {
    Schedule fine(1e-6, 0, false);
    fine.advance_past(50);
    CHECK(fine.next() > 50);
    CHECK(fine.next() <= 50 + 1e-6 * (1 + 1e-9));
    Schedule coarse(20, 0, false);
    coarse.advance_past(5); // already past 5: one step on
    CHECK(coarse.next() == 40);
    coarse.advance_past(60);
    CHECK(coarse.next() == 80);
}

TEST_CASE("a schedule of given times steps through each, repeated ones too", "[run]") {
    Schedule given({1, 4, 4, 9});
    std::vector<double> seen;
    for (; given.next() != kNoSample; given.advance_past(given.next()))
        seen.push_back(given.next());
    CHECK(seen == std::vector<double>{1, 4, 4, 9});
    CHECK(Schedule().next() == kNoSample);
    CHECK(Schedule(std::vector<double>{}).next() == kNoSample);
}

TEST_CASE("samplers are captured at their own times, in the order given", "[run]") {
    GridClock clock(50);
    std::vector<std::pair<char, double>> seen;
    Recorder a('a', Schedule(10, 0, true), seen), b('b', Schedule(25, 0, true), seen);
    Sampler* const samplers[] = {&a, &b};
    RunLog log;
    LoopOptions options;
    options.end = 50;
    CHECK(run_loop(clock, samplers, log, options) == LoopEnd::Finished);
    const std::vector<std::pair<char, double>> expected{{'a', 0},  {'b', 0},  {'a', 10},
                                                        {'a', 20}, {'b', 25}, {'a', 30},
                                                        {'a', 40}, {'a', 50}, {'b', 50}};
    CHECK(seen == expected);
    CHECK(clock.time() == 50);
}

namespace {

// One sampler every 10 time units on a clock with stop points every 50, asked to stop
// once it has reached t = 60; returns how the loop ended.
struct StopAt60 {
    GridClock clock{50};
    std::vector<std::pair<char, double>> seen;

    LoopEnd run(double end) {
        Recorder a('a', Schedule(10, 0, true), seen);
        Sampler* const samplers[] = {&a};
        RunLog log;
        LoopOptions options;
        options.end = end;
        options.stop_requested = [&] { return clock.time() >= 60; };
        return run_loop(clock, samplers, log, options);
    }
};

} // namespace

TEST_CASE("a stop request runs on to the stop point, sampling on the way", "[run]") {
    StopAt60 loop;
    CHECK(loop.run(1000) == LoopEnd::Stopped);
    CHECK(loop.clock.time() == 100); // the next stop point
    REQUIRE_FALSE(loop.seen.empty());
    CHECK(loop.seen.back() == std::pair<char, double>{'a', 100});
    CHECK(loop.seen.size() == 11); // 0, 10, ..., 100: none skipped
}

TEST_CASE("a stop request after the last stop point before the end finishes the run", "[run]") {
    StopAt60 loop;
    CHECK(loop.run(80) == LoopEnd::Finished); // the stop point 100 lies beyond the end
    CHECK(loop.clock.time() == 80);
}

namespace {

// Takes nothing: the loop alone moves its schedule on.
class Idle final : public Sampler {
  public:
    explicit Idle(Schedule schedule) : Sampler(std::move(schedule)) {}
    void capture(const Trajectory&, RunLog&) override { ++captures; }
    int captures = 0;
};

// Keeps its own time and never moves it on, as a sampler that forgets to would.
class Stuck final : public Sampler {
  public:
    double next_time() const override { return 20; }
    void capture(const Trajectory&, RunLog&) override {}
};

LoopEnd run_to(double end, std::span<Sampler* const> samplers, GridClock& clock) {
    RunLog log;
    LoopOptions options;
    options.end = end;
    return run_loop(clock, samplers, log, options);
}

} // namespace

TEST_CASE("a sampler whose capture does nothing still ends the loop", "[run]") {
    GridClock clock(50);
    Idle idle(Schedule(10, 0, true));
    Sampler* const samplers[] = {&idle};
    CHECK(run_to(100, samplers, clock) == LoopEnd::Finished);
    CHECK(idle.captures == 11); // 0, 10, ..., 100
    CHECK(clock.time() == 100);
}

TEST_CASE("samples of given times before the start are all taken at the start", "[run]") {
    GridClock clock(50);
    clock.advance_to(30); // a stored run's movie from t = 30 plots the counts before it
    std::vector<std::pair<char, double>> seen;
    Recorder given('g', Schedule({0, 10, 10, 40}), seen);
    Sampler* const samplers[] = {&given};
    CHECK(run_to(50, samplers, clock) == LoopEnd::Finished);
    const std::vector<std::pair<char, double>> expected{{'g', 30}, {'g', 30}, {'g', 30}, {'g', 40}};
    CHECK(seen == expected);
}

TEST_CASE("a sampler that never moves its own time on is refused, not spun on", "[run]") {
    GridClock clock(50);
    Stuck stuck;
    Sampler* const samplers[] = {&stuck};
    CHECK_THROWS_WITH(run_to(100, samplers, clock), Catch::Contains("still due at t = 20") &&
                                                        Catch::Contains("does not move on"));
    CHECK(clock.time() == 20);
}
