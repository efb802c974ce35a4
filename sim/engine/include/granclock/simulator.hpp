// The event-driven simulator: exact free flight under gravity between events, an
// event calendar over per-particle predictions, cells for neighbour search, and
// times kept relative to a moving origin. No time step anywhere.
#pragma once

#include "granclock/scene.hpp"
#include "granclock/system.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace granclock {

enum class EventType : int {
    Pair,         // sphere-sphere contact
    SideWall,     // the four outer side walls x = 0, x = L, y = 0, y = depth
    Ceiling,      // z = height
    Floor,        // the driven floor
    DividerFace,  // the solid face of the divider
    HoleEdge,     // one of the hole's four edges
    HoleCorner,   // one of the hole's four corners
    CellCrossing, // a sphere's centre leaves its cell
    Rebase,       // all spheres brought to one time, calendar rebuilt
};
inline constexpr int kEventTypeCount = 9;
std::string_view event_type_name(EventType type);

struct EventStats {
    std::array<std::uint64_t, kEventTypeCount> count{};
    std::uint64_t stale = 0; // predictions popped after a partner changed (lazy invalidation)

    std::uint64_t of(EventType type) const { return count[static_cast<int>(type)]; }
    std::uint64_t collisions() const; // sphere-sphere plus sphere-wall, floor included
    std::uint64_t total() const;      // every processed event, cell crossings included
};

// Populations at one instant; left means centre x < divider.
struct Counts {
    double time = 0;
    std::array<int, 2> left{};  // N_{1,l}, N_{2,l}
    std::array<int, 2> right{}; // N_{1,r}, N_{2,r}
};

struct Energy {
    double time = 0;
    double kinetic = 0;
    double potential = 0; // m g z, from z = 0
    double total() const { return kinetic + potential; }
};

// The full dynamic state, all at one time: enough to continue a run bit for bit.
struct EngineState {
    double time = 0;
    std::vector<std::uint8_t> species;        // per particle: kSmall or kLarge
    std::vector<double> position;             // 3N, x y z
    std::vector<double> velocity;             // 3N
    std::vector<double> since_last_collision; // N, for the TC model (inf: never)
    std::string rng_state;                    // std::mt19937_64 in its text form
    EventStats stats;
};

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

    // Processes every event up to absolute time t (> time()). Throws RunError when
    // simulated time stops advancing (inelastic collapse the TC model did not stop).
    void advance_to(double t);
    // Processes exactly `count` events (tests and benchmarks).
    void advance_events(std::uint64_t count);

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

    // Brings every sphere to time() and rebuilds the calendar; then returns the state.
    // A run resumed from this state continues exactly as this one does.
    EngineState checkpoint();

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

  private:
    struct Impl;
    explicit Simulator(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
