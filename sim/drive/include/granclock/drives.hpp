// The floor drives granclock offers, one row each: the name a scene gives in
// drive.kind, the [drive] keys it reads and their values in `Drive`, what it needs of
// the whole system, and the keys that fix others. The scene reader, the run files, the
// flux model and the pictures learn every drive from here; the engine keeps, beside
// this table, the factory of each drive's engine part (docs/drives.md).
#pragma once

#include "granclock/system.hpp"

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace granclock {

// The shortest strokes of the moving floors, measured on the CI scene (50 time units):
// the sinusoid's 1e-3 runs in 0.24 s, 1e-4 in 1.0 s and 1e-9 makes no progress; the
// saw-tooth's and the triangle's 1e-8 run as fast as longer ones (0.16 s) and 1e-300
// makes no progress. The vanishing stroke has its own exact drive (zero-amplitude).
inline constexpr double kSmallestSinusoidStroke = 1e-3;
inline constexpr double kSmallestLinearStroke = 1e-8;
// The fastest floor: V_b = 100 runs the CI scene's 20 time units in 1.5 s at most, 1000 in
// 5 to 10 s, and the paper's clock lies below 1.
inline constexpr double kFastestFloor = 100;

// One [drive] key and the Drive value it sets.
struct DriveParameter {
    std::string_view key; // full scene key, e.g. "drive.amplitude"
    DriveValue value;
    std::string_view doc; // what it is, for docs/scene-keys.md
    double fallback;
    bool zero_allowed; // else the value must be > 0
    // The least positive value allowed: below it a run makes no progress (a stroke so
    // short that the floor's turns come faster than its collisions). 0: none.
    double smallest = 0;
    // The largest value allowed (the floor's speed: a gas heated far past it takes ever
    // more events per time unit).
    double largest = 1e300;
    // 0 lets the drive's other keys fix it (the sinusoid's frequency, from V_b): a
    // resolved scene writes it as 0, so that it never gives two keys that fix each other.
    bool zero_derives = false;
};

// What a check of the whole system found: the offending key and a message, or an
// empty key when the drive is fine.
using DriveProblem = std::pair<std::string, std::string>;

struct DriveInfo {
    DriveKind kind;
    std::string_view name; // drive.kind in scenes and run files
    std::span<const DriveParameter> parameters;
    // Checks that need the whole system (e.g. the stroke against the box).
    DriveProblem (*check)(const System& system);
    // Keys that fix others (the sinusoid's drive.frequency fixes drive.vb): called once
    // the keys are read, so that every stored key agrees; null when none do.
    void (*derive)(Drive& drive);
};

// Every drive, in the order the docs list them.
std::span<const DriveInfo* const> drive_catalog();
const DriveInfo& drive_info(DriveKind kind);
// Null when no drive has that name.
const DriveInfo* find_drive(std::string_view name);

// The drive in a report line, a caption or a plot title: its speed scale ("V_b = 0.72"),
// or for a floor without one its own value ("thermal, T = 25"). `number_format` is a
// printf format of one double, e.g. "%.2f"; the markup form is Pango's
// ("<i>V</i><sub>b</sub> = 0.72").
enum class TextStyle { Plain, Markup };
std::string describe_drive(const Drive& drive, const char* number_format,
                           TextStyle style = TextStyle::Plain);

// A drive of `kind` with the given values and the defaults of the others it has, its
// derived values set. Throws std::logic_error for a value the drive does not have (a
// program's own mistake: scenes are checked key by key by the scene reader).
Drive make_drive(DriveKind kind, std::initializer_list<std::pair<DriveValue, double>> values = {});

} // namespace granclock
