#include "run_layout.hpp"

#include "granclock/errors.hpp"
#include "granclock/input_file.hpp"
#include "granclock/scene_keys.hpp"
#include "granclock/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace granclock::runfile {
namespace {

// Event counts are stored under the engine's names for the event types.
std::string event_name(int type) {
    return std::string(event_type_name(EventType(type)));
}

// Every resolved parameter under its scene key, so that the file alone describes the run:
// the scene schema's stored keys, and the drive's own (another drive's would be values
// nobody used), with the floor's speed v_b beside V_b.
void write_parameters(const h5::Group& group, const Scene& scene) {
    for (const auto& [key, value] : stored_values(scene)) {
        if (const auto* number = std::get_if<double>(&value))
            group.set_number(key, *number);
        else if (const auto* integer = std::get_if<long>(&value))
            group.set_number<std::int64_t>(key, *integer);
        else if (const auto* text = std::get_if<std::string>(&value))
            group.set_text(key, *text);
        else
            group.set_number<std::int64_t>(key, std::get<bool>(value) ? 1 : 0);
    }
    if (scene.system.drive.speed_scale())
        group.set_number("drive.floor_speed", scene.system.drive.floor_speed());
}

void write_particles(const h5::Group& group, const RunHeader& header) {
    const System& system = header.scene.system;
    const hsize_t n = header.species.size();
    std::vector<double> radius;
    radius.reserve(n);
    for (const std::uint8_t s : header.species) {
        if (s != kSmall && s != kLarge) group.fail("species", "species must be 0 or 1");
        radius.push_back(system.species[s].radius);
    }
    h5::Dataset::write_array(group, "species", {n}, header.species.data());
    h5::Dataset::write_array(group, "radius", {n}, radius.data());
}

void write_event_counts(const h5::Group& group, const EventStats& stats) {
    for (int type = 0; type < kEventTypeCount; ++type)
        group.set_number<std::uint64_t>(event_name(type), stats.count[type]);
    group.set_number<std::uint64_t>("stale", stats.stale);
}

// By name, so that adding or removing an event type never makes a file unreadable: a
// count the file lacks is 0 and a name this version does not know is left alone.
std::uint64_t count_or_zero(const h5::Group& group, const std::string& name) {
    return group.has_attribute(name) ? group.number<std::uint64_t>(name) : 0;
}

EventStats read_event_counts(const h5::Group& group) {
    EventStats stats;
    for (int type = 0; type < kEventTypeCount; ++type)
        stats.count[type] = count_or_zero(group, event_name(type));
    stats.stale = count_or_zero(group, "stale");
    return stats;
}

struct FormatVersion {
    std::int64_t major, minor;
    std::string text() const { return std::to_string(major) + "." + std::to_string(minor); }
};

// Files written before the minor number existed are minor 0.
FormatVersion format_version(const h5::Group& root) {
    return {root.number<std::int64_t>("format_version"),
            root.has_attribute("format_minor") ? root.number<std::int64_t>("format_minor") : 0};
}

constexpr FormatVersion kOurs{kFormatMajor, kFormatMinor};

} // namespace

h5::Group open_run_file(const std::string& path, bool writable) {
    require_regular_file(path, "a granclock run file (.h5)");
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw InputError(path + ": not a granclock run file (not an HDF5 file)");
    h5::Group root = h5::Group::open_file(path, writable);
    if (!root.has_attribute("format"))
        throw InputError(path + ": not a granclock run file (format attribute missing)");
    const std::string format = root.text("format");
    if (format != kFormat)
        throw InputError(path + ": not a granclock run file (format is \"" + format + "\")");
    const FormatVersion theirs = format_version(root);
    if (theirs.major > kOurs.major)
        throw InputError(path + ": run file format " + theirs.text() +
                         " is newer than this granclock reads (" + kOurs.text() +
                         "); upgrade granclock");
    return root;
}

void check_extendable(const h5::Group& root) {
    const FormatVersion theirs = format_version(root);
    if (theirs.major == kOurs.major && theirs.minor > kOurs.minor)
        throw InputError(root.file() + ": run file format " + theirs.text() +
                         " is newer than this granclock writes (" + kOurs.text() +
                         "); upgrade granclock to resume it");
}

void write_header(const h5::Group& root, const RunHeader& header) {
    const int particles = header.scene.system.particle_count();
    if (header.species.size() != static_cast<std::size_t>(particles))
        root.fail("/particles", "the header lists " + std::to_string(header.species.size()) +
                                    " species for a scene of " + std::to_string(particles) +
                                    " spheres");
    root.set_text("format", kFormat);
    root.set_number("format_version", kFormatMajor);
    root.set_number("format_minor", kFormatMinor);
    root.set_text("program_version", header.program_version);
    root.set_text("scene_source", header.scene_source);
    root.set_text("scene_name", header.scene.name);
    h5::Dataset::write_text(root, "scene_text", header.scene_text);
    write_parameters(root.create_group("parameters"), header.scene);
    write_particles(root.create_group("particles"), header);
}

void write_duration(const h5::Group& root, RunHeader& header, double duration) {
    char value[64];
    std::snprintf(value, sizeof value, "output.duration=%.17g", duration);
    SceneReader reader(header.scene_text, root.file(), {value});
    header.scene = read_scene(reader);
    header.scene_text = resolved_scene_text(reader, header.scene);
    h5::Dataset::write_text(root, "scene_text", header.scene_text);
    root.open_group("parameters").set_number("output.duration", duration);
}

namespace {

// /particles/species as a run writes it: codes 0 and 1, as many of each as the scene has.
void check_species(const h5::Group& root, const RunHeader& header) {
    int counted[2] = {0, 0};
    for (const std::uint8_t s : header.species) {
        if (s != kSmall && s != kLarge)
            throw InputError(root.file() + ": /particles/species: the code " + std::to_string(s) +
                             " (0 small, 1 large); no run writes that");
        ++counted[s];
    }
    for (int s : {kSmall, kLarge})
        if (counted[s] != header.scene.system.species[s].count)
            throw InputError(root.file() + ": /particles/species: " + std::to_string(counted[s]) +
                             (s == kSmall ? " small" : " large") + " spheres, the scene " +
                             std::to_string(header.scene.system.species[s].count) +
                             "; no run writes that");
}

} // namespace

RunHeader read_header(const h5::Group& root) {
    RunHeader header;
    header.program_version = root.text("program_version");
    header.scene_source = root.text("scene_source");
    header.scene_text = h5::Dataset::read_text(root, "scene_text");
    // No finish(): the scene may also hold keys that only the renderer reads.
    SceneReader reader(header.scene_text, root.file());
    header.scene = read_scene(reader);
    header.species =
        h5::Dataset::open(root.open_group("particles"), "species").read_all<std::uint8_t>();
    check_species(root, header);
    return header;
}

// ---- Series --------------------------------------------------------------------------

Series::Spec Series::counts_spec() {
    const h5::RowStorage storage{4096, 0};
    return {"counts",
            {{"time", H5T_NATIVE_DOUBLE, {}, storage},
             {"left", H5T_NATIVE_INT32, {2}, storage},
             {"right", H5T_NATIVE_INT32, {2}, storage}}};
}

Series::Spec Series::energy_spec() {
    const h5::RowStorage storage{4096, 0};
    return {"energy",
            {{"time", H5T_NATIVE_DOUBLE, {}, storage},
             {"kinetic", H5T_NATIVE_DOUBLE, {}, storage},
             {"potential", H5T_NATIVE_DOUBLE, {}, storage}}};
}

Series::Spec Series::frames_spec(hsize_t particles) {
    const h5::RowStorage scalars{1024, 0};
    const h5::RowStorage one_frame_per_chunk{1, 4};
    return {"frames",
            {{"time", H5T_NATIVE_DOUBLE, {}, scalars},
             {"floor_height", H5T_NATIVE_DOUBLE, {}, scalars},
             {"positions", H5T_NATIVE_FLOAT, {particles, 3}, one_frame_per_chunk}}};
}

Series::Spec Series::crossings_spec() {
    const h5::RowStorage storage{4096, 0};
    return {"crossings",
            {{"time", H5T_NATIVE_DOUBLE, {}, storage},
             {"species", H5T_NATIVE_UINT8, {}, storage},
             {"from", H5T_NATIVE_UINT8, {}, storage}}};
}

Series::Spec Series::profiles_spec(hsize_t bins) {
    // float32 (a sum's 7 digits are far below its noise) in chunks of about 64 KiB,
    // compressed at deflate's fastest level: the empty bins high up cost nearly nothing,
    // and the run hardly waits for zlib.
    const hsize_t row_floats = 2 * 2 * bins * kProfileMoments;
    const h5::RowStorage moments{std::max<hsize_t>(1, 16384 / row_floats), 1};
    return {"profiles",
            {{"time", H5T_NATIVE_DOUBLE, {}, h5::RowStorage{1024, 0}},
             {"moments", H5T_NATIVE_FLOAT, {2, 2, bins, kProfileMoments}, moments}}};
}

Series Series::create(const h5::Group& root, const Spec& spec) {
    const h5::Group group = root.create_group(spec.group);
    std::vector<h5::Dataset> columns;
    for (const Column& c : spec.columns)
        columns.push_back(h5::Dataset::create_rows(group, c.name, c.type, c.row_shape, c.storage));
    return Series(std::move(columns));
}

Series Series::open(const h5::Group& root, const Spec& spec) {
    const h5::Group group = root.open_group(spec.group);
    std::vector<h5::Dataset> columns;
    for (const Column& c : spec.columns)
        columns.push_back(h5::Dataset::open(group, c.name));
    return Series(std::move(columns));
}

hsize_t Series::samples() const {
    hsize_t least = columns_.front().rows();
    for (const h5::Dataset& c : columns_)
        least = std::min(least, c.rows());
    return least;
}

void Series::truncate_after(double time) {
    const std::vector<double> times = columns_.front().read<double>(0, samples());
    const auto kept = std::upper_bound(times.begin(), times.end(), time) - times.begin();
    for (h5::Dataset& c : columns_)
        c.truncate(static_cast<hsize_t>(kept));
}

// ---- Size estimate --------------------------------------------------------------------

namespace {

// What HDF5 adds for each chunk (its index entry and checksum) and for the file's
// structure (object headers, attributes, the scene text aside), rounded up.
constexpr std::uint64_t kChunkOverhead = 96;
constexpr std::uint64_t kFileOverhead = 64 * 1024;

std::uint64_t samples_by(double interval, double time) {
    return interval > 0 ? static_cast<std::uint64_t>(std::floor(time / interval)) + 1 : 0;
}

std::uint64_t series_bytes(const Series::Spec& spec, std::uint64_t samples) {
    std::uint64_t bytes = 0;
    for (const Series::Column& c : spec.columns) {
        const std::uint64_t rows = c.storage.chunk_rows;
        const std::uint64_t chunks = (samples + rows - 1) / rows;
        std::uint64_t row_bytes = H5Tget_size(c.type);
        for (const hsize_t extent : c.row_shape)
            row_bytes *= extent;
        bytes += chunks * (rows * row_bytes + kChunkOverhead);
    }
    return bytes;
}

} // namespace

// ---- Checkpoint and statistics -------------------------------------------------------

// Two slots, written in turn; the `slot` attribute of /checkpoint names the last complete
// one and is set only after that slot is written and flushed. A run killed while it
// writes a checkpoint so keeps the previous one whole.
namespace {
// The longest text of a std::mt19937_64 state: 312 words of up to 20 digits and spaces.
constexpr std::size_t kRngTextLength = 312 * 21 + 8;

std::string slot_name(int slot) {
    return "slot" + std::to_string(slot);
}

h5::Group current_slot(const h5::Group& root) {
    const h5::Group group = root.open_group("checkpoint");
    return group.open_group(slot_name(static_cast<int>(group.number<std::int64_t>("slot"))));
}
} // namespace

bool has_checkpoint(const h5::Group& root) {
    return root.contains("checkpoint") && root.open_group("checkpoint").has_attribute("slot");
}

double checkpoint_time(const h5::Group& root) {
    return current_slot(root).number<double>("time");
}

void write_checkpoint(const h5::Group& root, const EngineState& state) {
    const hsize_t n = state.species.size();
    if (state.position.size() != 3 * n || state.velocity.size() != 3 * n ||
        state.since_last_collision.size() != n)
        root.fail("/checkpoint",
                  "the state's arrays do not match its " + std::to_string(n) + " spheres");
    const h5::Group group = root.open_or_create_group("checkpoint");
    const int target =
        group.has_attribute("slot") ? 1 - static_cast<int>(group.number<std::int64_t>("slot")) : 0;
    const h5::Group slot = group.open_or_create_group(slot_name(target));
    // Same shapes every time: the datasets are rewritten in place and the file keeps its size.
    h5::Dataset::write_array(slot, "species", {n}, state.species.data());
    h5::Dataset::write_array(slot, "position", {n, 3}, state.position.data());
    h5::Dataset::write_array(slot, "velocity", {n, 3}, state.velocity.data());
    h5::Dataset::write_array(slot, "since_last_collision", {n}, state.since_last_collision.data());
    write_event_counts(slot.open_or_create_group("events"), state.stats);
    // Padded to one length (NULs, which reading drops), so that it is rewritten in place.
    std::string rng_text = state.rng_state;
    rng_text.resize(std::max(rng_text.size(), kRngTextLength), '\0');
    slot.set_text("rng_state", rng_text);
    slot.set_number("time", state.time);
    root.flush_file();
    group.set_number("slot", std::int64_t{target});
}

EngineState read_checkpoint(const h5::Group& root) {
    const h5::Group slot = current_slot(root);
    EngineState state;
    state.time = slot.number<double>("time");
    state.rng_state = slot.text("rng_state");
    state.species = h5::Dataset::open(slot, "species").read_all<std::uint8_t>();
    state.position = h5::Dataset::open(slot, "position").read_all<double>();
    state.velocity = h5::Dataset::open(slot, "velocity").read_all<double>();
    state.since_last_collision = h5::Dataset::open(slot, "since_last_collision").read_all<double>();
    state.stats = read_event_counts(slot.open_group("events"));
    return state;
}

void write_statistics(const h5::Group& root, const EventStats& stats, double wall_seconds) {
    const h5::Group group = root.open_or_create_group("statistics");
    write_event_counts(group, stats);
    group.set_number("wall_seconds", wall_seconds);
}

} // namespace granclock::runfile

namespace granclock {

std::uint64_t run_file_bytes(const Scene& scene, double time) {
    using runfile::Series;
    const Outputs& o = scene.outputs;
    const auto n = static_cast<std::uint64_t>(scene.system.particle_count());
    // Two checkpoint slots: species, position, velocity, time since the last collision.
    const std::uint64_t checkpoints = 2 * n * (1 + 3 * 8 + 3 * 8 + 8);
    return runfile::kFileOverhead + 2 * n * 9 + checkpoints +
           runfile::series_bytes(Series::counts_spec(),
                                 runfile::samples_by(o.count_interval, time)) +
           runfile::series_bytes(Series::energy_spec(),
                                 runfile::samples_by(o.energy_interval, time)) +
           runfile::series_bytes(Series::frames_spec(n),
                                 runfile::samples_by(o.frame_interval, time)) +
           runfile::series_bytes(Series::profiles_spec(profile_bin_count(scene)),
                                 runfile::samples_by(o.profile_interval, time)) +
           // Passages through the hole come at the gas's own rate: one chunk is allowed for.
           runfile::series_bytes(Series::crossings_spec(), 1);
}

} // namespace granclock
