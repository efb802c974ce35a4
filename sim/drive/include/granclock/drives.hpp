// The floor drives the engine offers, one row each: the name a scene gives in
// drive.kind, the [drive] keys it reads, and the factory of its engine part (contact
// prediction, collision rule, reach). A drive lives in one file of src/drives/ and one
// line of src/drives/drive_table.cpp (docs/drives.md).
#pragma once

#include "granclock/system.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace granclock {

namespace detail {
class FloorDrive;
}

// One [drive] key and the Drive field it sets.
// The shortest strokes of the moving floors, measured on the CI scene (50 time units):
// the sinusoid's 1e-3 runs in 0.24 s, 1e-4 in 1.0 s and 1e-9 makes no progress; the
// saw-tooth's and the triangle's 1e-8 run as fast as longer ones (0.16 s) and 1e-300
// makes no progress. The vanishing stroke has its own exact drive (zero-amplitude).
inline constexpr double kSmallestSinusoidStroke = 1e-3;
inline constexpr double kSmallestLinearStroke = 1e-8;
// The fastest floor: V_b = 100 runs the CI scene's 20 time units in 1.5 s at most, 1000 in
// 5 to 10 s, and the paper's clock lies below 1.
inline constexpr double kFastestFloor = 100;

struct DriveParameter {
    std::string_view key; // full scene key, e.g. "drive.amplitude"
    double Drive::*field;
    double fallback;
    bool zero_allowed; // else the value must be > 0
    // The least positive value allowed: below it a run makes no progress (a stroke so
    // short that the floor's turns come faster than its collisions). 0: none.
    double smallest = 0;
    // The largest value allowed (the floor's speed: a gas heated far past it takes ever
    // more events per time unit).
    double largest = 1e300;
};

struct DriveInfo {
    DriveKind kind;
    std::string_view name; // drive.kind in scenes and run files
    std::span<const DriveParameter> parameters;
    // Checks that need the whole system (e.g. the stroke against the box); returns the
    // offending key and a message, or an empty key when the drive is fine.
    std::pair<std::string, std::string> (*check)(const System& system);
    std::unique_ptr<detail::FloorDrive> (*make)(const System& system);
    // Keys that fix others (the sinusoid's drive.frequency fixes drive.vb): called once
    // the keys are read, so that every stored key agrees; null when none do.
    void (*derive)(Drive& drive);
};

// Every drive, in the order the docs list them.
std::span<const DriveInfo* const> drive_catalog();
const DriveInfo& drive_info(DriveKind kind);
// Null when no drive has that name.
const DriveInfo* find_drive(std::string_view name);

} // namespace granclock
