// The scene schema: every key of the simulator's tables once, as a row (its type,
// default, range, one-line doc, and whether run files store it), with the drive keys
// taken from the drive table, and every table of the other parts with its owner. The
// scene reader, the run file's /parameters, the resolved scene a run file stores, the
// lists of "tables other parts own" and docs/scene-keys.md all come from these rows.
#pragma once

#include "granclock/scene_reader.hpp"

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace granclock {

struct Scene;

// A key's value, by its TOML type: a number, an integer, a boolean or a string.
using SceneValue = std::variant<double, long, bool, std::string>;

struct SceneKey {
    std::string_view key; // "container.depth"
    // What its value must be: a Range for numbers, [min, max] for integers.
    Range range;
    long min = 0, max = 0;
    // The docs' default when it is no plain value ("depth / 2"); empty: the value of a
    // default Scene.
    std::string_view default_doc;
    // The docs' allowed values beyond the range, checked with the others ("inside the
    // wall"); empty: the range alone.
    std::string_view allowed_doc;
    std::string_view meaning;
    bool stored; // in the run file's /parameters
    SceneValue (*get)(const Scene&);
    void (*set)(Scene&, const SceneValue&);
    // A default that depends on keys read before it (a mass from its radius); null: the
    // value of a default Scene.
    SceneValue (*fallback)(const Scene&) = nullptr;
};

// The keys of the simulator's own tables, in the order they are read and documented;
// the [drive] keys are the drive table's (granclock/drives.hpp).
std::span<const SceneKey> scene_keys();

// A sample interval (output.count_interval and the like) is 0, for no samples, or at
// least this share of output.duration: a shorter one is lost in the round-off of the
// times it is added to late in the run (double precision: 2.2e-16).
inline constexpr double kFinestIntervalShare = 1e-12;
bool is_sample_interval(const SceneKey& row);

// A table of another part of granclock, which the run does not read.
struct OtherTable {
    std::string_view table; // "camera"
    std::string_view owner; // "pictures": read where a command draws; "model": the flux model
    std::string_view doc;   // where its keys are documented
};
std::span<const OtherTable> other_tables();
// Marks the other parts' tables whose owner is `owner` (every one when empty) as read.
void skip_other_tables(SceneReader& reader, std::string_view owner = {});

// Every key of `scene` a run file stores, with its value: the rows marked stored, then
// drive.kind and the drive's own keys.
std::vector<std::pair<std::string, SceneValue>> stored_values(const Scene& scene);

// The scene as a run file stores it: every key of the simulator's tables at its resolved
// value (defaults and derived values written out, so that reading it back does not
// depend on the defaults of the program that reads it), then the other parts' tables of
// `reader` as they were given.
std::string resolved_scene_text(const SceneReader& reader, const Scene& scene);

// docs/scene-keys.md's table of the simulator's keys, as Markdown (`granclock keys`).
std::string scene_keys_markdown();

} // namespace granclock
