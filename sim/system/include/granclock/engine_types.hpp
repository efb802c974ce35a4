// The simulator's plain data, shared with every library that stores or reports a run
// without running one: engine options, event types and their counts, populations,
// energies and the full dynamic state (docs/physics.md for units).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace granclock {

struct EngineOptions {
    double cell_size = 0.0; // 0: chosen from the largest contact distance
    // Times are re-expressed from a new origin at every multiple of this interval of
    // simulated time. The grid belongs to the scene alone, so no output setting can
    // change the trajectory; checkpoints are taken on it.
    double rebase_interval = 50;
};

enum class EventType : std::uint8_t {
    Pair,         // sphere-sphere contact
    SideWall,     // the four outer side walls x = 0, x = L, y = 0, y = depth
    Ceiling,      // z = height
    Floor,        // the driven floor
    DividerFace,  // the solid face of the divider
    HoleEdge,     // one of the hole's four edges
    HoleCorner,   // one of the hole's four corners
    CellCrossing, // a sphere's centre leaves its cell
};

// Names as stored in run files and printed by benchmarks, in EventType order.
inline constexpr std::array<std::string_view, 8> kEventTypeNames{
    "pair",         "side_wall", "ceiling",     "floor",
    "divider_face", "hole_edge", "hole_corner", "cell_crossing"};
inline constexpr int kEventTypeCount = static_cast<int>(kEventTypeNames.size());

inline constexpr std::string_view event_type_name(EventType type) {
    return kEventTypeNames[static_cast<int>(type)];
}

struct EventStats {
    std::array<std::uint64_t, kEventTypeCount> count{};
    std::uint64_t stale = 0; // predictions popped after a partner changed (lazy invalidation)

    std::uint64_t of(EventType type) const { return count[static_cast<int>(type)]; }
    // Sphere-sphere plus sphere-wall, floor included: every event but cell crossings.
    std::uint64_t collisions() const { return total() - of(EventType::CellCrossing); }
    // Every processed event, cell crossings included.
    std::uint64_t total() const {
        std::uint64_t sum = 0;
        for (const std::uint64_t n : count)
            sum += n;
        return sum;
    }
};

// Populations at one instant; left means centre x < divider.
struct Counts {
    double time = 0;
    std::array<int, 2> left{};  // N_{1,l}, N_{2,l}
    std::array<int, 2> right{}; // N_{1,r}, N_{2,r}
};

// Compartment indices: left is centre x < divider (as in Counts), right the rest.
inline constexpr std::uint8_t kLeftSide = 0, kRightSide = 1;

// A sphere's centre passing the divider's plane, which it can do only through the hole.
struct HoleCrossing {
    double time = 0;
    std::uint8_t species = 0; // kSmall or kLarge
    std::uint8_t from = 0;    // the compartment it left: kLeftSide or kRightSide
};

struct Energy {
    double time = 0;
    double kinetic = 0;
    double potential = 0; // m g z, from z = 0
    double total() const { return kinetic + potential; }
};

// The full dynamic state at a boundary of the rebase grid: enough to continue a run bit
// for bit.
struct EngineState {
    double time = 0;
    std::vector<std::uint8_t> species;        // per particle: kSmall or kLarge
    std::vector<double> position;             // 3N, x y z
    std::vector<double> velocity;             // 3N
    std::vector<double> since_last_collision; // N, for the TC model (inf: never)
    std::string rng_state;                    // std::mt19937_64 in its text form
    EventStats stats;
};

} // namespace granclock
