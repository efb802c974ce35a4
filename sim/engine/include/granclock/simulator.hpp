// The event-driven simulator: exact free flight under gravity between events, an
// event calendar over per-particle predictions, cells for neighbour search, and
// times kept relative to a moving origin. No time step anywhere.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/system.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace granclock {

class Simulator {
  public:
    // A new run: spheres placed at random without overlap from initial.seed. Throws
    // InputError when the spheres cannot be placed in the region allowed.
    Simulator(const System& system, const EngineOptions& options, const InitialState& initial);
    // A run continued from a saved state.
    Simulator(const System& system, const EngineOptions& options, const EngineState& state);
    // A given state (tests, tools): positions/velocities as given, time 0.
    static Simulator from_particles(const System& system, const EngineOptions& options,
                                    std::vector<std::uint8_t> species, std::vector<double> position,
                                    std::vector<double> velocity, std::uint64_t seed = 1);
    Simulator(Simulator&&) noexcept;
    Simulator& operator=(Simulator&&) noexcept;
    ~Simulator();

    // Processes every event up to absolute time t; nothing when t <= time(). Times are
    // rebased at every boundary of the rebase grid passed or reached, whatever t is, so
    // the trajectory does not depend on where a caller stops. Throws RunError when
    // simulated time stops advancing (inelastic collapse the TC model did not stop).
    void advance_to(double t);
    // Processes exactly `count` events (tests and benchmarks), rebasing on the same grid.
    void advance_events(std::uint64_t count);

    // The rebase grid: origin, origin + interval, ... (engine.rebase_interval).
    // True right after a rebase, before any later event: the only times a state can be
    // saved and resumed bit for bit.
    bool at_boundary() const;
    // The first boundary at or after absolute time t (t itself only when at_boundary()).
    double boundary_at_or_after(double t) const;

    double time() const;
    int particle_count() const;
    const System& system() const;
    Counts counts() const;
    Energy energy() const;
    // Centres at time(), x y z per particle, as float32 for frames.
    void positions(std::vector<float>& xyz) const;
    // Centre and velocity of one sphere at time() (tests).
    std::array<double, 3> position_of(int particle) const;
    std::array<double, 3> velocity_of(int particle) const;
    std::uint8_t species_of(int particle) const;
    std::vector<std::uint8_t> species() const; // per particle, kSmall or kLarge
    double floor_height() const;               // the floor's z at time()
    const EventStats& stats() const;
    // Contact searches against the hole's edges and corners since this simulator was
    // made (diagnostics: not saved with a checkpoint).
    std::uint64_t rim_searches() const;

    // The engine's own invariants (tests run it every few events): every sphere in the
    // cell its centre lies in and in that cell's list, the calendar consistent and its
    // winner the earliest prediction, no prediction in the past or after the sphere
    // leaves its cell, and the state valid (in the box, no overlap). Throws
    // std::logic_error naming the first that fails. Not const: it asks the calendar for
    // its winner, which moves the calendar on to it.
    void check_invariants();

    // The state at a boundary (at_boundary() must hold; std::logic_error otherwise). A
    // run resumed from it continues exactly as this one does.
    EngineState checkpoint() const;

    // Called after each collision (tests check conservation laws); null by default.
    struct CollisionRecord {
        EventType type;
        int a, b; // b = -1 for walls
        double time;
        double restitution;           // coefficient applied (1 under the TC rule)
        std::array<double, 3> normal; // unit, from b (or the wall) towards a
        std::array<double, 3> va_before, va_after, vb_before, vb_after;
    };
    using CollisionObserver = void (*)(const CollisionRecord&, void* user);
    void set_collision_observer(CollisionObserver observer, void* user);

    // Called at each passage of a centre through the hole, in time order (run files
    // store them); null by default.
    using HoleCrossingObserver = void (*)(const HoleCrossing&, void* user);
    void set_hole_crossing_observer(HoleCrossingObserver observer, void* user);

    // Polled every 65 536 events; when it returns true, advance_to and advance_events
    // throw RunAbandoned between two events. The simulator cannot go on after that: a
    // stop that cannot wait for the next rebase boundary. Null by default.
    using AbandonCheck = bool (*)(void* user);
    void set_abandon_check(AbandonCheck check, void* user);

  private:
    struct Impl;
    explicit Simulator(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
