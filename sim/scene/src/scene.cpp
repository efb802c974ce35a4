#include "granclock/scene.hpp"

#include "granclock/drives.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace granclock {
namespace {

// Where a run stops making progress, measured on the CI scene (50 time units, 0.17 s):
// spheres of radius 1e-4 (1e-3 runs as fast), gravity 1e9 (1e5 takes 2 s), a box side
// of 1e300 (1e6 takes 0.7 s), a rebase grid of 1e-300 (endless boundaries) or 1e6 (the
// last checkpoint waits a million time units), a sample interval of 1e-300 (samples
// pile up at one time). The ranges keep an order of magnitude or more from those.
// (Sample intervals: see kFinestInterval.)
constexpr Range kRadii{1e-3, 1e300};
constexpr Range kBoxSides{0.0, 1e6, true, false};
constexpr Range kGravity{0.0, 1e4, true, false};
constexpr Range kRebaseGrid{1e-2, 1e3};
// A sample interval below this share of the run's duration is lost in the round-off of
// the times it is added to, late in the run (double precision: 2.2e-16).
constexpr double kFinestInterval = 1e-12;

Container read_container(SceneReader& r) {
    Container c;
    c.compartment_width = r.number("container.compartment_width", c.compartment_width, kBoxSides);
    c.depth = r.number("container.depth", c.depth, kBoxSides);
    c.height = r.number("container.height", c.height, kBoxSides);
    c.hole_width = r.number("container.hole_width", c.hole_width, positive());
    c.hole_height = r.number("container.hole_height", c.hole_height, positive());
    c.hole_center_y = r.number("container.hole_center_y", 0.5 * c.depth);
    c.hole_center_z = r.number("container.hole_center_z", c.hole_center_z);
    const auto outside = [&](const char* axis, const char* size, double from, double to,
                             double wall) {
        char what[240];
        std::snprintf(what, sizeof what,
                      "the hole (%s from %g to %g) must lie within the wall, %s in [0, %g]: move "
                      "container.hole_center_%s or shrink container.%s",
                      axis, from, to, axis, wall, axis, size);
        return r.error(std::string("container.hole_center_") + axis, what);
    };
    if (c.hole_y_min() < 0 || c.hole_y_max() > c.depth)
        throw outside("y", "hole_width", c.hole_y_min(), c.hole_y_max(), c.depth);
    if (c.hole_z_min() < 0 || c.hole_z_max() > c.height)
        throw outside("z", "hole_height", c.hole_z_min(), c.hole_z_max(), c.height);
    return c;
}

Species read_species(SceneReader& r, const std::string& table, const Species& fallback) {
    Species s;
    s.radius = r.number(table + ".radius", fallback.radius, kRadii);
    // Same material by default: mass scales with volume (m1 = 1 at r1 = 1).
    s.mass = r.number(table + ".mass", s.radius * s.radius * s.radius, positive());
    s.count = static_cast<int>(r.integer(table + ".count", fallback.count, 0, 10'000'000));
    return s;
}

// Every drive's keys, each with the drives that read it.
std::map<std::string, std::vector<std::string>> drive_keys_and_readers() {
    std::map<std::string, std::vector<std::string>> readers;
    for (const DriveInfo* drive : drive_catalog())
        for (const DriveParameter& p : drive->parameters)
            readers[std::string(p.key)].emplace_back(drive->name);
    return readers;
}

// A key of another drive, unread, is refused by name: with the drives that read it and
// the keys the chosen one reads.
void explain_other_drives_keys(SceneReader& r, const DriveInfo& chosen) {
    std::vector<std::string> own;
    for (const DriveParameter& p : chosen.parameters)
        own.emplace_back(p.key);
    for (const auto& [key, readers] : drive_keys_and_readers())
        if (std::find(readers.begin(), readers.end(), chosen.name) == readers.end())
            r.explain_if_unread(key, "a key of drive.kind = " + comma_list(readers) + ", not of " +
                                         std::string(chosen.name) + " (which reads " +
                                         comma_list(own) + ")");
}

// The drive named by drive.kind, with the keys of its row in the engine's catalogue.
Drive read_drive(SceneReader& r) {
    std::vector<std::string> names;
    for (const DriveInfo* drive : drive_catalog())
        names.emplace_back(drive->name);
    const DriveInfo& info = *find_drive(r.text("drive.kind", names.front(), names));
    explain_other_drives_keys(r, info);
    Drive d;
    d.kind = info.kind;
    for (const DriveParameter& p : info.parameters) {
        const std::string key(p.key);
        d.*p.field = r.number(key, p.fallback, {0.0, p.largest, !p.zero_allowed, false});
        if (d.*p.field != 0 && d.*p.field < p.smallest)
            throw r.error(key, "must be " + Range{p.smallest}.describe() +
                                   ": a shorter stroke makes no progress; " +
                                   (p.zero_allowed ? "0 gives the limit of a vanishing one"
                                                   : "for the limit of a vanishing one use "
                                                     "drive.kind = \"zero-amplitude\""));
    }
    if (info.derive) {
        // Both fix the floor's speed (with the amplitude); only one may be given.
        if (r.has("drive.frequency") && r.has("drive.vb"))
            throw r.error("drive.frequency", "give drive.frequency or drive.vb, not both");
        info.derive(d);
        if (d.vb > kFastestFloor)
            throw r.error("drive.frequency", "gives V_b = " + std::to_string(d.vb) +
                                                 " with this drive.amplitude; at most " +
                                                 std::to_string(kFastestFloor) + " is allowed");
    }
    return d;
}

// What a drive needs of the whole system, checked once the system is known.
void check_drive(SceneReader& r, const System& system) {
    const auto [key, message] = drive_info(system.drive.kind).check(system);
    if (!key.empty()) throw r.error(key, message);
}

Restitution read_restitution(SceneReader& r) {
    Restitution e;
    // e = 0 is left out: a perfectly plastic contact ends in a sphere at rest on another,
    // which an event-driven run can only resolve by endless contacts at one instant.
    const Range above_zero{0.0, 1.0, true, false};
    e.particle = r.number("collisions.particle_restitution", e.particle, above_zero);
    e.wall = r.number("collisions.wall_restitution", e.wall, above_zero);
    e.contact_duration =
        r.number("collisions.contact_duration", e.contact_duration, non_negative());
    return e;
}

InitialState read_initial(SceneReader& r, const System& system) {
    InitialState s;
    s.left_fraction[kSmall] =
        r.number("initial.small_left_fraction", s.left_fraction[kSmall], unit_interval());
    s.left_fraction[kLarge] =
        r.number("initial.large_left_fraction", s.left_fraction[kLarge], unit_interval());
    s.temperature = r.number("initial.temperature", s.temperature, non_negative());
    s.fill_height = r.number("initial.fill_height", s.fill_height,
                             {0.0, system.container.height, false, false});
    s.seed = static_cast<std::uint64_t>(
        r.integer("initial.seed", static_cast<long>(s.seed), 0, 1L << 62));
    return s;
}

Outputs read_outputs(SceneReader& r) {
    Outputs o;
    o.duration = r.number("output.duration", o.duration, {0.0, kLongestDuration, true, false});
    o.count_interval = r.number("output.count_interval", o.count_interval, non_negative());
    o.frame_interval = r.number("output.frame_interval", o.frame_interval, non_negative());
    o.energy_interval = r.number("output.energy_interval", o.energy_interval, non_negative());
    o.checkpoint_interval =
        r.number("output.checkpoint_interval", o.checkpoint_interval, non_negative());
    o.profile_interval = r.number("output.profile_interval", o.profile_interval, non_negative());
    o.profile_bin_height =
        r.number("output.profile_bin_height", o.profile_bin_height, {0.0, 1e6, true, false});
    o.file = r.text("output.file", o.file);
    const std::pair<const char*, double> intervals[] = {
        {"output.count_interval", o.count_interval},
        {"output.frame_interval", o.frame_interval},
        {"output.energy_interval", o.energy_interval},
        {"output.checkpoint_interval", o.checkpoint_interval},
        {"output.profile_interval", o.profile_interval}};
    for (const auto& [key, interval] : intervals)
        if (interval > 0 && interval < kFinestInterval * o.duration)
            throw r.error(key, "must be 0 (none) or " +
                                   Range{kFinestInterval * o.duration}.describe() +
                                   " (output.duration x 1e-12): a shorter interval is lost in "
                                   "the round-off of the run's times, and samples pile up at one "
                                   "time");
    return o;
}

// A profile bin's sums are kept per sample: more bins than this cost memory and file
// space and leave each bin nearly empty.
constexpr std::size_t kMostProfileBins = 10000;

void check_profile_bins(SceneReader& r, const Scene& scene) {
    if (scene.outputs.profile_interval > 0 && profile_bin_count(scene) > kMostProfileBins)
        throw r.error("output.profile_bin_height",
                      "must be at least container.height / " + std::to_string(kMostProfileBins) +
                          " = " + std::to_string(scene.system.container.height / kMostProfileBins));
}

Limits read_limits(SceneReader& r) {
    Limits l;
    l.check_disk_space = r.boolean("limits.check_disk_space", l.check_disk_space);
    l.max_wall_hours = r.number("limits.max_wall_hours", l.max_wall_hours, positive());
    l.energy_growth = r.number("limits.energy_growth", l.energy_growth, {1.0, 1e300, true, false});
    return l;
}

// The name becomes file names (out/<name>.h5, out/<name>.mp4): one plain file name.
std::string read_name(SceneReader& r, const std::string& fallback) {
    const std::string name = r.text("name", fallback);
    const bool plain = !name.empty() && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](unsigned char c) {
                           return std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+';
                       });
    if (!plain)
        throw r.error("name", "\"" + name +
                                  "\": the name makes file names (out/<name>.h5); use letters, "
                                  "digits, '.', '_', '-' and '+', not starting with '.'");
    return name;
}

} // namespace

Scene read_scene(SceneReader& r) {
    Scene scene;
    scene.name = read_name(r, scene.name);
    scene.system.container = read_container(r);
    for (int s : {kSmall, kLarge})
        scene.system.species[s] =
            read_species(r, s == kSmall ? "small" : "large", scene.system.species[s]);
    if (scene.system.particle_count() == 0)
        throw r.error("small.count", "the scene holds no spheres: give small.count or "
                                     "large.count > 0");
    scene.system.restitution = read_restitution(r);
    scene.system.drive = read_drive(r);
    scene.system.gravity = r.number("gravity", scene.system.gravity, kGravity);
    check_drive(r, scene.system);
    scene.initial = read_initial(r, scene.system);
    scene.outputs = read_outputs(r);
    check_profile_bins(r, scene);
    scene.limits = read_limits(r);
    scene.engine.cell_size = r.number("engine.cell_size", scene.engine.cell_size, non_negative());
    scene.engine.rebase_interval =
        r.number("engine.rebase_interval", scene.engine.rebase_interval, kRebaseGrid);
    const double largest = 2.0 * scene.system.max_radius();
    if (scene.engine.cell_size != 0 && scene.engine.cell_size < largest)
        throw r.error("engine.cell_size", "must be 0 (automatic) or at least the largest "
                                          "contact distance " +
                                              std::to_string(largest));
    const Container& c = scene.system.container;
    if (largest >= c.hole_width || largest >= c.hole_height)
        throw r.error("large.radius", "spheres of diameter " + std::to_string(largest) +
                                          " cannot pass the hole; make it larger than that");
    return scene;
}

void skip_other_commands_tables(SceneReader& reader) {
    for (const char* table : {"camera", "colours", "stills", "movie", "model"})
        reader.skip(table);
}

const std::string& default_scene_text() {
    // Fig. 2(a2) of the paper: Psi = 19, N = 400, V_b = 0.72, where it reports oscillation.
    static const std::string text = R"(# Embedded default scene: the paper's Fig. 2(a2).
name = "default-psi19-vb0.72"

[small]
radius = 1.0
count = 380

[large]
radius = 2.0
count = 20

[drive]
kind = "zero-amplitude" # its V_b, drive.vb, is 0.72 unless set

[collisions]
particle_restitution = 0.9
wall_restitution = 0.9

[initial]
small_left_fraction = 0.5
large_left_fraction = 0.5
seed = 1

[output]
duration = 20000.0
count_interval = 1.0
)";
    return text;
}

} // namespace granclock
