#include "granclock/scene.hpp"

#include "granclock/drives.hpp"
#include "granclock/scene_keys.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace granclock {
namespace {

// The hole must lie within the divider.
void check_hole(SceneReader& r, const Container& c) {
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

// The drive named by drive.kind, with the keys of its row in the drive table.
Drive read_drive(SceneReader& r) {
    std::vector<std::string> names;
    for (const DriveInfo* drive : drive_catalog())
        names.emplace_back(drive->name);
    const DriveInfo& info = *find_drive(r.text("drive.kind", names.front(), names));
    explain_other_drives_keys(r, info);
    Drive d(info.kind, {});
    for (const DriveParameter& p : info.parameters) {
        const std::string key(p.key);
        const double value = r.number(key, p.fallback, {0.0, p.largest, !p.zero_allowed, false});
        if (value != 0 && value < p.smallest)
            throw r.error(key, "must be " + Range{p.smallest}.describe() +
                                   ": a shorter stroke makes no progress; " +
                                   (p.zero_allowed ? "0 gives the limit of a vanishing one"
                                                   : "for the limit of a vanishing one use "
                                                     "drive.kind = \"zero-amplitude\""));
        d.set(p.value, value);
    }
    if (info.derive) {
        // Both fix the floor's speed (with the amplitude); only one may be given.
        if (d.frequency() > 0 && r.has("drive.vb"))
            throw r.error("drive.frequency", "give drive.frequency or drive.vb, not both");
        info.derive(d);
        if (d.vb() > kFastestFloor)
            throw r.error("drive.frequency", "gives V_b = " + std::to_string(d.vb()) +
                                                 " with this drive.amplitude; at most " +
                                                 std::to_string(kFastestFloor) + " is allowed");
    }
    return d;
}

// What a drive needs of the whole system, checked once the system is known.
void check_drive(SceneReader& r, const System& system) {
    const auto [key, message] = drive_info(system.drive.kind()).check(system);
    if (!key.empty()) throw r.error(key, message);
}

void check_initial(SceneReader& r, const Scene& scene) {
    const double height = scene.system.container.height;
    if (scene.initial.fill_height > height)
        throw r.error("initial.fill_height",
                      "must be at most container.height = " + std::to_string(height));
}

void check_intervals(SceneReader& r, const Scene& scene) {
    const double finest = kFinestIntervalShare * scene.outputs.duration;
    for (const SceneKey& row : scene_keys()) {
        if (!is_sample_interval(row)) continue;
        const double interval = std::get<double>(row.get(scene));
        if (interval > 0 && interval < finest)
            throw r.error(std::string(row.key),
                          "must be 0 (none) or " + Range{finest}.describe() +
                              " (output.duration x 1e-12): a shorter interval is lost in the "
                              "round-off of the run's times, and samples pile up at one time");
    }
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

// The name becomes file names (out/<name>.h5, out/<name>.mp4): one plain file name.
void check_name(SceneReader& r, const std::string& name) {
    const bool plain = !name.empty() && name.front() != '.' &&
                       std::all_of(name.begin(), name.end(), [](unsigned char c) {
                           return std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '+';
                       });
    if (!plain)
        throw r.error("name", "\"" + name +
                                  "\": the name makes file names (out/<name>.h5); use letters, "
                                  "digits, '.', '_', '-' and '+', not starting with '.'");
}

void check_cells(SceneReader& r, const Scene& scene) {
    const double largest = 2.0 * scene.system.max_radius();
    if (scene.engine.cell_size != 0 && scene.engine.cell_size < largest)
        throw r.error("engine.cell_size", "must be 0 (automatic) or at least the largest "
                                          "contact distance " +
                                              std::to_string(largest));
    const Container& c = scene.system.container;
    if (largest >= c.hole_width || largest >= c.hole_height)
        throw r.error("large.radius", "spheres of diameter " + std::to_string(largest) +
                                          " cannot pass the hole; make it larger than that");
}

// A key's value as the scene gives it, of the fallback's type, or the fallback.
SceneValue read_value(SceneReader& r, const SceneKey& k, const SceneValue& fallback) {
    const std::string key(k.key);
    if (const auto* d = std::get_if<double>(&fallback)) return r.number(key, *d, k.range);
    if (const auto* l = std::get_if<long>(&fallback)) return r.integer(key, *l, k.min, k.max);
    if (const auto* b = std::get_if<bool>(&fallback)) return r.boolean(key, *b);
    return r.text(key, std::get<std::string>(fallback));
}

} // namespace

Scene read_scene(SceneReader& r) {
    Scene scene;
    for (const SceneKey& k : scene_keys())
        k.set(scene, read_value(r, k, k.fallback ? k.fallback(scene) : k.get(scene)));
    check_name(r, scene.name);
    check_hole(r, scene.system.container);
    if (scene.system.particle_count() == 0)
        throw r.error("small.count", "the scene holds no spheres: give small.count or "
                                     "large.count > 0");
    scene.system.drive = read_drive(r);
    check_drive(r, scene.system);
    check_initial(r, scene);
    check_intervals(r, scene);
    check_profile_bins(r, scene);
    check_cells(r, scene);
    return scene;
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
