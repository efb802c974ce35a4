#include "granclock/atomic_file.hpp"
#include "granclock/disk_space.hpp"
#include "granclock/errors.hpp"
#include "granclock/runfile.hpp"
#include "run_layout.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

namespace granclock {
namespace fs = std::filesystem;
using runfile::Series;

namespace {

// Samples kept in memory before they go to the file: one HDF5 write per block keeps an
// append far below a microsecond.
constexpr std::size_t kBufferedSamples = 8192;

static_assert(sizeof(int) == sizeof(std::int32_t), "counts are stored as int32");

} // namespace

struct RunWriter::Impl {
    // What is open while the run goes on; finish() closes it.
    struct OpenFile {
        h5::Group root;
        Series counts;
        Series energy;
        Series frames;
        std::optional<Series> crossings; // absent in a resumed file of format 1.0
        std::optional<Series> profiles;  // only when the scene asks for them
    };

    Impl(RunHeader run_header, const std::string& path)
        : header(std::move(run_header)), final_path(path), partial_file(partial_path(path)) {}
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl();

    OpenFile& open_file();
    void flush_counts();
    void flush_energy();
    void flush_crossings();
    void flush_pending() {
        flush_counts();
        flush_energy();
        flush_crossings();
    }
    std::size_t particles() const { return header.species.size(); }
    std::size_t profile_bins() const { return profile_bin_count(header.scene); }

    // Runs one write; after a failed one the file is not written again (HDF5 would retry
    // the failed writes on every flush).
    template <class Write>
    void guarded(Write write) {
        if (broken)
            throw RunError(partial_file + ": an earlier write failed; the run cannot go on");
        try {
            write();
        } catch (const RunError&) {
            broken = true;
            throw;
        }
    }
    // Throws RunError when the disk cannot take what the run writes up to `until`.
    void check_room(double until, const std::string& consequence) const;

    RunHeader header;
    std::string final_path;
    std::string partial_file;
    std::optional<OpenFile> file;
    std::vector<Counts> pending_counts;
    std::vector<Energy> pending_energy;
    double last_checkpoint = -1;
    bool broken = false;
    std::vector<HoleCrossing> pending_crossings;
    std::vector<float> profile_row;
};

void RunWriter::Impl::check_room(double until, const std::string& consequence) const {
    const Scene& scene = header.scene;
    const std::uint64_t written = last_checkpoint < 0 ? 0 : run_file_bytes(scene, last_checkpoint);
    // A quarter more than the estimate: HDF5 may place a rewritten object anew before it
    // frees the old one.
    const std::uint64_t needed = (run_file_bytes(scene, until) - written) * 5 / 4;
    const Room room = room_for(partial_file);
    if (room.bytes >= needed) return;
    throw RunError(room.shortage(partial_file) + ": " + describe_bytes(room.bytes) +
                   " left, the run needs about " + describe_bytes(needed) + " more up to t = " +
                   std::to_string(static_cast<long long>(until)) + "; " + consequence);
}

namespace {

// Where the next checkpoint after one at `time` can lie at the latest: the next multiple
// of the interval rounded up to the rebase grid, and never past the end's boundary.
double next_checkpoint_bound(const Scene& scene, double time) {
    const double grid = scene.engine.rebase_interval;
    const double end = scene.outputs.duration + grid;
    const double interval = scene.outputs.checkpoint_interval;
    return interval > 0 ? std::min(time + interval + grid, end) : end;
}

} // namespace

RunWriter::Impl::~Impl() {
    if (!file) return;
    if (broken) {
        file.reset();
        // Without a checkpoint there is nothing to resume: leave nothing behind.
        if (last_checkpoint < 0) discard_file(partial_file);
        return;
    }
    // Not finished: keep what was recorded in the .partial file for resume or inspection.
    try {
        flush_pending();
        file->root.flush_file();
    } catch (const std::exception& error) {
        std::cerr << "granclock: " << error.what() << '\n';
    }
}

RunWriter::Impl::OpenFile& RunWriter::Impl::open_file() {
    if (!file) throw RunError(final_path + ": the run file is finished already");
    return *file;
}

void RunWriter::Impl::flush_counts() {
    if (pending_counts.empty()) return;
    const std::size_t n = pending_counts.size();
    std::vector<double> time;
    std::vector<std::int32_t> left, right;
    time.reserve(n);
    left.reserve(2 * n);
    right.reserve(2 * n);
    for (const Counts& c : pending_counts) {
        time.push_back(c.time);
        left.insert(left.end(), c.left.begin(), c.left.end());
        right.insert(right.end(), c.right.begin(), c.right.end());
    }
    Series& counts = open_file().counts;
    counts.column(runfile::kCountTime).append(time.data(), n);
    counts.column(runfile::kCountLeft).append(left.data(), n);
    counts.column(runfile::kCountRight).append(right.data(), n);
    pending_counts.clear();
}

void RunWriter::Impl::flush_energy() {
    if (pending_energy.empty()) return;
    const std::size_t n = pending_energy.size();
    std::vector<double> time, kinetic, potential;
    time.reserve(n);
    kinetic.reserve(n);
    potential.reserve(n);
    for (const Energy& e : pending_energy) {
        time.push_back(e.time);
        kinetic.push_back(e.kinetic);
        potential.push_back(e.potential);
    }
    Series& energy = open_file().energy;
    energy.column(runfile::kEnergyTime).append(time.data(), n);
    energy.column(runfile::kEnergyKinetic).append(kinetic.data(), n);
    energy.column(runfile::kEnergyPotential).append(potential.data(), n);
    pending_energy.clear();
}

void RunWriter::Impl::flush_crossings() {
    if (pending_crossings.empty()) return;
    const std::size_t n = pending_crossings.size();
    std::vector<double> time;
    std::vector<std::uint8_t> species, from;
    time.reserve(n);
    species.reserve(n);
    from.reserve(n);
    for (const HoleCrossing& c : pending_crossings) {
        time.push_back(c.time);
        species.push_back(c.species);
        from.push_back(c.from);
    }
    Series& crossings = *open_file().crossings;
    crossings.column(runfile::kCrossingTime).append(time.data(), n);
    crossings.column(runfile::kCrossingSpecies).append(species.data(), n);
    crossings.column(runfile::kCrossingFrom).append(from.data(), n);
    pending_crossings.clear();
}

RunWriter::RunWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RunWriter::RunWriter(RunWriter&&) noexcept = default;
RunWriter& RunWriter::operator=(RunWriter&&) noexcept = default;
RunWriter::~RunWriter() = default;

RunWriter RunWriter::create(const std::string& path, const RunHeader& header) {
    if (fs::is_directory(path)) throw InputError(path + ": is a folder; name the run file");
    auto impl = std::make_unique<Impl>(header, path);
    make_parent_folders(path);
    impl->check_room(
        next_checkpoint_bound(header.scene, 0),
        "nothing was written (free some space, or write the run elsewhere with --out)");
    try {
        h5::Group root = h5::Group::create_file(impl->partial_file);
        runfile::write_header(root, header);
        Series counts = Series::create(root, Series::counts_spec());
        Series energy = Series::create(root, Series::energy_spec());
        Series frames = Series::create(root, Series::frames_spec(impl->particles()));
        Series crossings = Series::create(root, Series::crossings_spec());
        std::optional<Series> profiles;
        if (header.scene.outputs.profile_interval > 0)
            profiles.emplace(Series::create(root, Series::profiles_spec(impl->profile_bins())));
        root.flush_file();
        impl->file.emplace(Impl::OpenFile{std::move(root), std::move(counts), std::move(energy),
                                          std::move(frames), std::move(crossings),
                                          std::move(profiles)});
    } catch (...) {
        discard_file(impl->partial_file); // nothing worth keeping was written yet
        throw;
    }
    return RunWriter(std::move(impl));
}

namespace {

std::optional<Series> open_if_present(const h5::Group& root, const Series::Spec& spec) {
    if (!root.contains(spec.group)) return std::nullopt;
    return Series::open(root, spec);
}

// The header of the run in `file`, which must be one this version can continue.
RunHeader continuable_header(const std::string& file) {
    const h5::Group root = runfile::open_run_file(file, false);
    runfile::check_extendable(root);
    if (!runfile::has_checkpoint(root)) throw InputError(file + ": no checkpoint to resume from");
    return runfile::read_header(root);
}

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

void copy_to_partial(const std::string& path) {
    std::error_code error;
    fs::copy_file(path, partial_path(path), fs::copy_options::overwrite_existing, error);
    if (error)
        throw RunError(path + ": cannot copy it to " + partial_path(path) + " (" + error.message() +
                       ")");
}

} // namespace

bool has_resumable_checkpoint(const std::string& file) {
    if (!fs::exists(file)) return false;
    try {
        return RunReader(file).has_checkpoint();
    } catch (const std::exception&) {
        return false; // killed while its header was being written
    }
}

std::string resume_source(const std::string& path) {
    const std::string partial = partial_path(path);
    if (fs::exists(partial) && (!fs::exists(path) || has_resumable_checkpoint(partial)))
        return partial;
    if (fs::exists(path)) return path;
    throw InputError(path + ": no such run file");
}

void extend_run_file(const std::string& path, double duration) {
    if (!fs::exists(path)) throw InputError(path + ": no finished run file to continue");
    RunHeader header = continuable_header(path);
    const double stored = header.scene.outputs.duration;
    if (!(duration > stored))
        throw InputError(path + ": output.duration: the run lasts " + number_text(stored) +
                         " already; a continuation must be longer");
    const double end = runfile::checkpoint_time(runfile::open_run_file(path, false));
    if (end != stored)
        throw InputError(
            path + ": output.duration: the run ended at " + number_text(stored) +
            ", between two points of the rebase grid (engine.rebase_interval = " +
            number_text(header.scene.engine.rebase_interval) + "), and its last state is at " +
            number_text(end) +
            ": the samples between were never taken. Only a run whose duration is a multiple "
            "of engine.rebase_interval continues without a gap");
    copy_to_partial(path);
    try {
        const h5::Group root = runfile::open_run_file(partial_path(path), true);
        runfile::write_duration(root, header, duration);
        root.flush_file();
    } catch (...) {
        discard_file(partial_path(path)); // a copy half made longer is nothing to resume
        throw;
    }
}

RunWriter RunWriter::resume(const std::string& path) {
    const std::string source = resume_source(path);
    RunHeader header = continuable_header(source);
    // A finished file stays untouched until the resumed run finishes in its turn.
    if (source == path) copy_to_partial(path);
    auto impl = std::make_unique<Impl>(std::move(header), path);
    h5::Group root = runfile::open_run_file(impl->partial_file, true);
    const double resumed_at = runfile::checkpoint_time(root);
    Series counts = Series::open(root, Series::counts_spec());
    Series energy = Series::open(root, Series::energy_spec());
    Series frames = Series::open(root, Series::frames_spec(impl->particles()));
    std::optional<Series> crossings = open_if_present(root, Series::crossings_spec());
    std::optional<Series> profiles =
        open_if_present(root, Series::profiles_spec(impl->profile_bins()));
    std::vector<Series*> kept{&counts, &energy, &frames};
    for (std::optional<Series>* optional : {&crossings, &profiles})
        if (*optional) kept.push_back(&**optional);
    for (Series* series : kept)
        series->truncate_after(resumed_at);
    // What the continued run keeps is read once: damage refuses the resume now, rather
    // than going into the finished file or failing the run later.
    try {
        for (const Series* series : kept)
            series->read_through();
    } catch (const DamagedFile& damage) {
        if (source == path) discard_file(impl->partial_file); // the copy made here
        throw InputError(std::string(damage.what()) +
                         "; the run cannot be continued from this file. Frames outside the "
                         "damage still draw (granclock render --still); to go on, run the "
                         "scene again from its start: the file stores it "
                         "(h5dump -d /scene_text)");
    }
    root.flush_file();
    impl->last_checkpoint = resumed_at;
    impl->file.emplace(Impl::OpenFile{std::move(root), std::move(counts), std::move(energy),
                                      std::move(frames), std::move(crossings),
                                      std::move(profiles)});
    return RunWriter(std::move(impl));
}

void RunWriter::append_counts(const Counts& counts) {
    impl_->open_file();
    impl_->pending_counts.push_back(counts);
    if (impl_->pending_counts.size() < kBufferedSamples) return;
    impl_->guarded([&] { impl_->flush_counts(); });
}

void RunWriter::append_energy(const Energy& energy) {
    impl_->open_file();
    impl_->pending_energy.push_back(energy);
    if (impl_->pending_energy.size() < kBufferedSamples) return;
    impl_->guarded([&] { impl_->flush_energy(); });
}

void RunWriter::append_crossing(const HoleCrossing& crossing) {
    if (!impl_->open_file().crossings) return;
    impl_->pending_crossings.push_back(crossing);
    if (impl_->pending_crossings.size() < kBufferedSamples) return;
    impl_->guarded([&] { impl_->flush_crossings(); });
}

void RunWriter::append_frame(const FrameData& frame) {
    Series& frames = impl_->open_file().frames;
    const std::size_t n = impl_->particles();
    if (frame.positions.size() != 3 * n)
        throw RunError(impl_->partial_file + ": /frames/positions: a frame of " +
                       std::to_string(frame.positions.size()) + " coordinates for " +
                       std::to_string(n) + " spheres (3 each)");
    impl_->guarded([&] {
        frames.column(runfile::kFrameTime).append(&frame.time, 1);
        frames.column(runfile::kFrameFloor).append(&frame.floor_height, 1);
        frames.column(runfile::kFramePositions).append(frame.positions.data(), 1);
    });
}

void RunWriter::append_profile(const ProfileSample& profile) {
    std::optional<Series>& profiles = impl_->open_file().profiles;
    if (!profiles) return;
    const std::size_t expected = 2 * 2 * impl_->profile_bins();
    if (profile.bins.size() != expected)
        throw RunError(impl_->partial_file + ": /profiles/moments: a sample of " +
                       std::to_string(profile.bins.size()) + " bins for a run of " +
                       std::to_string(expected));
    // As the file stores them: HDF5 converting each row itself costs a fresh buffer a row.
    std::vector<float>& row = impl_->profile_row;
    row.clear();
    for (const MomentSums& bin : profile.bins)
        row.insert(row.end(), bin.sum.begin(), bin.sum.end());
    impl_->guarded([&] {
        profiles->column(runfile::kProfileTimeColumn).append(&profile.time, 1);
        profiles->column(runfile::kProfileMomentsColumn).append(row.data(), 1);
    });
}

void RunWriter::write_checkpoint(const EngineState& state) {
    Impl::OpenFile& file = impl_->open_file();
    if (state.species.size() != impl_->particles())
        throw RunError(impl_->partial_file + ": /checkpoint: a state of " +
                       std::to_string(state.species.size()) + " spheres for a run of " +
                       std::to_string(impl_->particles()));
    impl_->guarded([&] {
        // Series first, so that the file is consistent up to the checkpoint's time.
        impl_->flush_pending();
        runfile::write_checkpoint(file.root, state);
        file.root.flush_file();
    });
    impl_->last_checkpoint = state.time;
    // After the end's checkpoint only the statistics follow.
    if (state.time < impl_->header.scene.outputs.duration)
        impl_->check_room(next_checkpoint_bound(impl_->header.scene, state.time),
                          "stopped at the complete checkpoint at t = " +
                              std::to_string(static_cast<long long>(state.time)));
}

double RunWriter::checkpoint_time() const {
    return impl_->last_checkpoint;
}

void RunWriter::write_event_stats(const EventStats& stats, double wall_seconds) {
    impl_->guarded(
        [&] { runfile::write_statistics(impl_->open_file().root, stats, wall_seconds); });
}

void RunWriter::finish() {
    Impl::OpenFile& file = impl_->open_file();
    impl_->guarded([&] {
        impl_->flush_pending();
        file.root.flush_file();
    });
    impl_->file.reset(); // closes every handle, so the file on disk is complete
    commit_file(impl_->partial_file, impl_->final_path);
}

const RunHeader& RunWriter::header() const {
    return impl_->header;
}
const std::string& RunWriter::final_path() const {
    return impl_->final_path;
}

} // namespace granclock
