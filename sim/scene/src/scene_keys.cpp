#include "granclock/scene_keys.hpp"

#include "granclock/drives.hpp"
#include "granclock/scene.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <sstream>
#include <type_traits>

namespace granclock {
namespace {

// Where a run stops making progress, measured on the CI scene (50 time units, 0.17 s):
// spheres of radius 1e-4 (1e-3 runs as fast), gravity 1e9 (1e5 takes 2 s), a box side
// of 1e300 (1e6 takes 0.7 s), a rebase grid of 1e-300 (endless boundaries) or 1e6 (the
// last checkpoint waits a million time units). The ranges keep an order of magnitude or
// more from those. (Sample intervals: kFinestIntervalShare, scene_keys.hpp.)
constexpr Range kRadii{1e-3, 1e300};
constexpr Range kBoxSides{0.0, 1e6, true, false};
constexpr Range kGravity{0.0, 1e4, true, false};
constexpr Range kRebaseGrid{1e-2, 1e3};
// e = 0 is left out: a perfectly plastic contact ends in a sphere at rest on another,
// which an event-driven run can only resolve by endless contacts at one instant.
constexpr Range kRestitution{0.0, 1.0, true, false};
constexpr Range kAnyText{};

// The reader and the writer of one field of a Scene, of TOML type `type`: the pair of
// accessors every row holds.
#define SCENE_FIELD(type, member)                                                                  \
    [](const Scene& s) -> SceneValue { return static_cast<type>(s.member); },                      \
        [](Scene& s, const SceneValue& v) {                                                        \
            s.member = static_cast<std::remove_cvref_t<decltype(s.member)>>(std::get<type>(v));    \
        }

// Same material by default: mass scales with volume (m1 = 1 at r1 = 1).
template <int species>
SceneValue same_material_mass(const Scene& s) {
    const double r = s.system.species[species].radius;
    return r * r * r;
}

// The rows of the sample intervals are those with this text, which states
// kFinestIntervalShare.
constexpr std::string_view kIntervalDoc = "0 (none) or >= output.duration x 1e-12";

const SceneKey kKeys[] = {
    {"name", kAnyText, 0, 0, "", "letters, digits, `.` `_` `-` `+`, not starting with `.`",
     "names the run file `out/<name>.h5` and the media; `granclock run` with `--set` keys "
     "that change the run adds them (`out/fig4-psi3-vb0.60+drive.vb=0.37.h5`), so that it "
     "never overwrites the scene's own",
     false, SCENE_FIELD(std::string, name)},
    {"gravity", kGravity, 0, 0, "", "", "g (keep 1 for the paper's units)", true,
     SCENE_FIELD(double, system.gravity)},
    {"container.compartment_width", kBoxSides, 0, 0, "", "",
     "x extent of each compartment (divider at x = this)", true,
     SCENE_FIELD(double, system.container.compartment_width)},
    {"container.depth", kBoxSides, 0, 0, "", "", "y extent", true,
     SCENE_FIELD(double, system.container.depth)},
    {"container.height", kBoxSides, 0, 0, "", "", "z of the closed ceiling", true,
     SCENE_FIELD(double, system.container.height)},
    {"container.hole_width", positive(), 0, 0, "", "inside the wall", "W, along y", true,
     SCENE_FIELD(double, system.container.hole_width)},
    {"container.hole_height", positive(), 0, 0, "", "inside the wall", "H, along z", true,
     SCENE_FIELD(double, system.container.hole_height)},
    {"container.hole_center_y",
     {},
     0,
     0,
     "container.depth / 2",
     "the hole inside the wall",
     "the hole's centre along y",
     true,
     SCENE_FIELD(double, system.container.hole_center_y),
     [](const Scene& s) -> SceneValue { return 0.5 * s.system.container.depth; }},
    {"container.hole_center_z",
     {},
     0,
     0,
     "",
     "the hole inside the wall",
     "the hole's centre along z; its bottom h = hole_center_z - H/2",
     true,
     SCENE_FIELD(double, system.container.hole_center_z)},
    {"small.radius", kRadii, 0, 0, "", "", "r1 (any ratio to r2)", true,
     SCENE_FIELD(double, system.species[kSmall].radius)},
    {"small.mass", positive(), 0, 0, "small.radius^3", "",
     "m1; same material as the large by default", true,
     SCENE_FIELD(double, system.species[kSmall].mass), same_material_mass<kSmall>},
    {"small.count",
     {},
     0,
     10'000'000,
     "",
     "not both counts 0",
     "N1",
     true,
     SCENE_FIELD(long, system.species[kSmall].count)},
    {"large.radius", kRadii, 0, 0, "", "", "r2", true,
     SCENE_FIELD(double, system.species[kLarge].radius)},
    {"large.mass", positive(), 0, 0, "large.radius^3", "",
     "m2; same material by default (m2 = 8 m1 at r2 = 2 r1)", true,
     SCENE_FIELD(double, system.species[kLarge].mass), same_material_mass<kLarge>},
    {"large.count",
     {},
     0,
     10'000'000,
     "",
     "not both counts 0",
     "N2",
     true,
     SCENE_FIELD(long, system.species[kLarge].count)},
    {"collisions.particle_restitution", kRestitution, 0, 0, "", "",
     "e between spheres (0 is refused: a perfectly plastic contact leaves spheres resting "
     "on each other, which an event-driven run resolves only by endless contacts at one "
     "instant)",
     true, SCENE_FIELD(double, system.restitution.particle)},
    {"collisions.wall_restitution", kRestitution, 0, 0, "", "",
     "e against floor, walls, divider, ceiling (0 refused, as above)", true,
     SCENE_FIELD(double, system.restitution.wall)},
    {"collisions.contact_duration", non_negative(), 0, 0, "", "", "t_c of the TC model (0: off)",
     true, SCENE_FIELD(double, system.restitution.contact_duration)},
    {"initial.small_left_fraction", unit_interval(), 0, 0, "", "",
     "share of the small spheres put on "
     "the left",
     true, SCENE_FIELD(double, initial.left_fraction[kSmall])},
    {"initial.large_left_fraction", unit_interval(), 0, 0, "", "",
     "share of the large spheres put on "
     "the left",
     true, SCENE_FIELD(double, initial.left_fraction[kLarge])},
    {"initial.temperature", non_negative(), 0, 0, "", "",
     "Maxwellian k_B T of the first velocities", true, SCENE_FIELD(double, initial.temperature)},
    {"initial.fill_height", non_negative(), 0, 0, "0 (automatic)", "at most container.height",
     "top of the random placement region", true, SCENE_FIELD(double, initial.fill_height)},
    {"initial.seed",
     {},
     0,
     1L << 62,
     "",
     "",
     "the same seed and scene give the same run, bit for bit",
     true,
     SCENE_FIELD(long, initial.seed)},
    {"output.duration",
     {0.0, kLongestDuration, true, false},
     0,
     0,
     "",
     "",
     "simulated time to run",
     true,
     SCENE_FIELD(double, outputs.duration)},
    {"output.count_interval", non_negative(), 0, 0, "", kIntervalDoc,
     "sampling of N_{i,l}, N_{i,r}", true, SCENE_FIELD(double, outputs.count_interval)},
    {"output.frame_interval", non_negative(), 0, 0, "", kIntervalDoc,
     "positions of all spheres (for stills, strips, movies from runs)", true,
     SCENE_FIELD(double, outputs.frame_interval)},
    {"output.energy_interval", non_negative(), 0, 0, "", kIntervalDoc, "total energy samples", true,
     SCENE_FIELD(double, outputs.energy_interval)},
    {"output.checkpoint_interval", non_negative(), 0, 0, "", kIntervalDoc,
     "full state, at the first rebase boundary at or after each multiple (one is always "
     "written at the boundary at or after the end)",
     true, SCENE_FIELD(double, outputs.checkpoint_interval)},
    {"output.profile_interval", non_negative(), 0, 0, "", kIntervalDoc,
     "height profiles of each compartment and species: the centres in each height bin and "
     "the sums of their velocity components' powers (`granclock assumptions`, "
     "docs/flux-assumptions.md); 0 costs nothing",
     true, SCENE_FIELD(double, outputs.profile_interval)},
    {"output.profile_bin_height",
     {0.0, 1e6, true, false},
     0,
     0,
     "",
     "at least container.height / 10 000",
     "the profiles' bins, from z = 0 to the ceiling",
     true,
     SCENE_FIELD(double, outputs.profile_bin_height)},
    {"output.file", kAnyText, 0, 0, "`\"\"`: `out/<name>.h5`", "a path",
     "the run file (`--out` overrides)", true, SCENE_FIELD(std::string, outputs.file)},
    {"engine.cell_size", non_negative(), 0, 0, "0 (automatic: the largest contact distance)",
     "0 or >= 2 r_max",
     "the cells' width along x and y, and the height of the layers over the bed; the layers "
     "above grow to three times it (docs/engine.md)",
     true, SCENE_FIELD(double, engine.cell_size)},
    {"engine.rebase_interval", kRebaseGrid, 0, 0, "", "",
     "the rebase grid: times are re-expressed from a new origin at each multiple; "
     "checkpoints and stops fall on it",
     true, SCENE_FIELD(double, engine.rebase_interval)},
    {"limits.check_disk_space",
     {},
     0,
     0,
     "",
     "",
     "refuse (exit 2) a run whose run file, estimated with every chunk full, would not fit "
     "in the free space (or under the file size limit, `ulimit -f`); false runs it anyway. "
     "Either way a run stops (exit 1) at a complete checkpoint when the next checkpoint "
     "interval would not fit, and `--resume` continues it once there is room",
     false,
     SCENE_FIELD(bool, limits.check_disk_space)},
    {"limits.energy_growth",
     {1.0, 1e300, true, false},
     0,
     0,
     "",
     "",
     "stop (exit 1, \"runaway\") a run whose kinetic energy exceeds this many times what "
     "gravity and the drive can give (every sphere lifted to the ceiling and moving at the "
     "floor's speed, plus the temperatures); e = 1 with a shaken floor heats without bound",
     false,
     SCENE_FIELD(double, limits.energy_growth)},
    {"limits.max_wall_hours", positive(), 0, 0, "", "",
     "stop (exit 1) a run whose wall time, projected from its rate after its first 2 s, "
     "would exceed this",
     false, SCENE_FIELD(double, limits.max_wall_hours)},
};

#undef SCENE_FIELD

constexpr OtherTable kOtherTables[] = {
    {"camera", "pictures", "docs/rendering.md"}, {"colours", "pictures", "docs/rendering.md"},
    {"stills", "pictures", "docs/rendering.md"}, {"movie", "pictures", "docs/movies.md"},
    {"model", "model", "docs/flux-model.md"},
};

// Shortest text that reads back as the same double ("0.72", not "0.71999999999999997").
std::string number_text(double value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    std::string out(text, end);
    if (out.find_first_of(".eEn") == std::string::npos) out += ".0"; // a TOML float
    return out;
}

std::string value_text(const SceneValue& value) {
    if (const auto* d = std::get_if<double>(&value)) return number_text(*d);
    if (const auto* l = std::get_if<long>(&value)) return std::to_string(*l);
    if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
    std::ostringstream quoted; // TOML's own quoting and escapes
    quoted << toml::value<std::string>(std::get<std::string>(value));
    return quoted.str();
}

std::pair<std::string, std::string> split_table(const std::string& key) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) return {"", key};
    return {key.substr(0, dot), key.substr(dot + 1)};
}

// Which values of a drive a list holds: its values, or those a scene gives (the keys
// that others fix left at 0).
enum class DriveValues { Actual, AsGiven };

// The value of every key of the simulator's tables, stored or not.
std::vector<std::pair<std::string, SceneValue>> all_values(const Scene& scene, DriveValues which) {
    std::vector<std::pair<std::string, SceneValue>> values;
    for (const SceneKey& k : kKeys)
        values.emplace_back(std::string(k.key), k.get(scene));
    const Drive& drive = scene.system.drive;
    const DriveInfo& info = drive_info(drive.kind());
    values.emplace_back("drive.kind", std::string(info.name));
    for (const DriveParameter& p : info.parameters) {
        const bool left_to_others = which == DriveValues::AsGiven && p.zero_derives;
        values.emplace_back(std::string(p.key), left_to_others ? 0.0 : drive.value(p.value));
    }
    return values;
}

// A default as the docs' table writes it: six figures at most ("0.72", "1e+06").
std::string docs_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string default_text(const SceneKey& k) {
    if (!k.default_doc.empty()) return std::string(k.default_doc);
    const SceneValue value = k.get(Scene{});
    if (const auto* d = std::get_if<double>(&value)) return docs_number(*d);
    if (const auto* text = std::get_if<std::string>(&value)) return "`\"" + *text + "\"`";
    return value_text(value);
}

std::string allowed_text(const SceneKey& k) {
    const SceneValue example = k.get(Scene{});
    std::string allowed;
    if (std::holds_alternative<double>(example) && (k.range.min > -1e299 || k.range.max < 1e299))
        allowed = k.range.describe();
    else if (std::holds_alternative<long>(example))
        allowed = "integer in [" + std::to_string(k.min) + ", " + std::to_string(k.max) + "]";
    else if (std::holds_alternative<bool>(example))
        allowed = "true, false";
    if (!k.allowed_doc.empty())
        allowed += (allowed.empty() ? "" : "; ") + std::string(k.allowed_doc);
    return allowed;
}

// A docs cell of what each drive says of a key, the drives that say the same grouped:
// "0.72", or "[0, 100] (zero-amplitude); (0, 100] (saw-tooth, sinusoidal, triangle)".
class PerDriveCell {
  public:
    void add(std::string_view drive, const std::string& text) {
        for (auto& [said, drives] : groups_)
            if (said == text) {
                drives.emplace_back(drive);
                return;
            }
        groups_.push_back({text, {std::string(drive)}});
    }
    std::string text(bool name_a_single_group) const {
        if (groups_.size() == 1 && !name_a_single_group) return groups_.front().first;
        std::string cell;
        for (const auto& [said, drives] : groups_)
            cell += (cell.empty() ? "" : "; ") + said + " (" + comma_list(drives) + ")";
        return cell;
    }

  private:
    std::vector<std::pair<std::string, std::vector<std::string>>> groups_;
};

// One row of the docs' table for each [drive] key: its default, range and meaning in
// each drive that reads it.
std::string drive_rows() {
    std::vector<std::string> names;
    for (const DriveInfo* d : drive_catalog())
        names.push_back("`" + std::string(d->name) + "`");
    std::string rows = "| `drive.kind` | `\"" + std::string(drive_catalog().front()->name) +
                       "\"` | " + comma_list(names) + " | the floor (docs/drives.md) |\n";
    std::vector<std::string_view> keys;
    std::map<std::string_view, PerDriveCell> defaults, allowed, meaning;
    for (const DriveInfo* d : drive_catalog())
        for (const DriveParameter& p : d->parameters) {
            if (std::find(keys.begin(), keys.end(), p.key) == keys.end()) keys.push_back(p.key);
            defaults[p.key].add(d->name, docs_number(p.fallback));
            allowed[p.key].add(
                d->name, p.smallest > 0 ? std::string(p.zero_allowed ? "0 or " : "") +
                                              ">= " + number_text(p.smallest)
                                        : Range{0.0, p.largest, !p.zero_allowed, false}.describe());
            meaning[p.key].add(d->name, std::string(p.doc));
        }
    for (const std::string_view key : keys)
        rows += "| `" + std::string(key) + "` | " + defaults[key].text(false) + " | " +
                allowed[key].text(true) + " | " + meaning[key].text(true) + " |\n";
    return rows;
}

} // namespace

std::span<const SceneKey> scene_keys() {
    return kKeys;
}

bool is_sample_interval(const SceneKey& row) {
    return row.allowed_doc == kIntervalDoc;
}

std::span<const OtherTable> other_tables() {
    return kOtherTables;
}

void skip_other_tables(SceneReader& reader, std::string_view owner) {
    for (const OtherTable& t : kOtherTables)
        if (owner.empty() || t.owner == owner) reader.skip(std::string(t.table));
}

std::vector<std::pair<std::string, SceneValue>> stored_values(const Scene& scene) {
    std::vector<std::pair<std::string, SceneValue>> stored;
    for (auto& [key, value] : all_values(scene, DriveValues::Actual)) {
        bool kept = true;
        for (const SceneKey& k : kKeys)
            if (k.key == key) kept = k.stored;
        if (kept) stored.emplace_back(key, std::move(value));
    }
    return stored;
}

std::string resolved_scene_text(const SceneReader& reader, const Scene& scene) {
    // Top-level keys first, then each table in the schema's order: TOML puts a key in
    // the table whose header came last.
    std::vector<std::pair<std::string, std::string>> tables; // name, its lines
    std::string text = "# The scene as this run resolved it: every key of the run's tables\n";
    for (const auto& [key, value] : all_values(scene, DriveValues::AsGiven)) {
        const auto [table, leaf] = split_table(key);
        const std::string line = leaf + " = " + value_text(value) + "\n";
        if (table.empty()) {
            text += line;
            continue;
        }
        if (tables.empty() || tables.back().first != table) tables.emplace_back(table, "");
        tables.back().second += line;
    }
    for (const auto& [table, lines] : tables)
        text += "\n[" + table + "]\n" + lines;
    std::vector<std::string> others_names;
    for (const OtherTable& t : kOtherTables)
        others_names.emplace_back(t.table);
    const std::string others = reader.text_of_tables(others_names);
    return others.empty() ? text : text + "\n" + others;
}

std::string scene_keys_markdown() {
    std::string table = "| key | default | allowed | meaning |\n|---|---|---|---|\n";
    for (const SceneKey& k : kKeys)
        table += "| `" + std::string(k.key) + "` | " + default_text(k) + " | " + allowed_text(k) +
                 " | " + std::string(k.meaning) + " |\n";
    return table + drive_rows();
}

} // namespace granclock
