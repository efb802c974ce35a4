// Run files: one HDF5 file per run, readable with h5py or h5dump without granclock.
// The layout is documented in docs/runfile.md.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/profile.hpp"
#include "granclock/scene.hpp"
#include "granclock/system.hpp"

#include <memory>
#include <string>
#include <vector>

namespace granclock {

// What a run file says about the run as a whole (written once, at creation).
struct RunHeader {
    std::string program_version;
    std::string scene_source; // the path it came from, or "<embedded>"
    std::string scene_text;   // the scene with every --set applied (SceneReader::resolved_text)
    Scene scene;              // every resolved parameter, stored as attributes too
    std::vector<std::uint8_t> species; // per particle, kSmall or kLarge (frames refer to it)
};

// A frame: all sphere centres at one time.
struct FrameData {
    double time = 0;
    double floor_height = 0;
    std::vector<float> positions; // 3 per particle, x y z, in RunHeader::species order
};

// An upper bound of the bytes the run file of `scene` holds once its series reach
// `time`: every chunk allocated whole and uncompressed (docs/runfile.md). The disk
// checks compare it with the room the file has.
std::uint64_t run_file_bytes(const Scene& scene, double time);

// True when `file` exists and is a run file whose header and checkpoint read back (not
// one killed while its header was being written).
bool has_resumable_checkpoint(const std::string& file);

// The file a resumed run continues: `path + ".partial"` when it holds a checkpoint (a
// killed run, or a killed continuation of a finished one), else the finished `path`.
// Throws InputError when neither exists.
std::string resume_source(const std::string& path);

// Prepares the finished run `path` to go on to a later `duration`: its `.partial` becomes
// a copy whose scene text and /parameters say the new duration, and a resume continues
// from the old end's checkpoint exactly as a run that long from the start would have.
// The finished file stays as it is until the longer run finishes. Throws InputError when
// `duration` is not longer than the run.
void extend_run_file(const std::string& path, double duration);

class RunWriter {
  public:
    // Starts a new run file. While the run goes on the data live in `path + ".partial"`,
    // flushed at every checkpoint so that a killed run leaves a readable file there;
    // finish() renames it to `path`. Missing parent folders are made. Throws InputError
    // when `path` is a folder, RunError when the disk has no room for the run's first
    // checkpoint interval (nothing is left behind then).
    static RunWriter create(const std::string& path, const RunHeader& header);
    // Reopens a run to continue it from its last checkpoint: the file resume_source()
    // names. Series samples later than the checkpoint's time are dropped. A file of a
    // newer format version, minor or major, is refused.
    static RunWriter resume(const std::string& path);
    RunWriter(RunWriter&&) noexcept;
    RunWriter& operator=(RunWriter&&) noexcept;
    // Without finish(): flushes and leaves the .partial file, unless a write failed
    // before the first checkpoint (then nothing worth resuming is there, and it goes).
    ~RunWriter();

    void append_counts(const Counts& counts);
    void append_energy(const Energy& energy);
    void append_frame(const FrameData& frame);
    // Written only when the scene asks for profiles (output.profile_interval > 0); a
    // resumed file without /profiles gets none.
    void append_profile(const ProfileSample& profile);
    // A passage through the hole. A resumed file of format 1.0 has no /crossings and
    // gets none, so that it never holds only part of them.
    void append_crossing(const HoleCrossing& crossing);
    // Replaces the previous checkpoint and flushes the file. Then, if the disk has no
    // room for the next checkpoint interval, throws RunError: the run stops at this
    // complete checkpoint instead of failing in a write that would damage the file.
    void write_checkpoint(const EngineState& state);
    // The time of the last complete checkpoint in the file; -1 when there is none.
    double checkpoint_time() const;
    void write_event_stats(const EventStats& stats, double wall_seconds);
    // Flushes, closes and renames the file to its final path.
    void finish();

    const RunHeader& header() const;
    const std::string& final_path() const;

  private:
    struct Impl;
    explicit RunWriter(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

class RunReader {
  public:
    // Opens `path` (or, if only that exists, `path + ".partial"`). Throws InputError
    // naming the file when it is missing, not a granclock run or of a newer major format
    // version (docs/runfile.md, Versions).
    explicit RunReader(const std::string& path);
    RunReader(RunReader&&) noexcept;
    RunReader& operator=(RunReader&&) noexcept;
    ~RunReader();

    const RunHeader& header() const;
    std::vector<Counts> counts() const;
    std::vector<Energy> energies() const;
    std::size_t frame_count() const;
    std::vector<double> frame_times() const;
    FrameData frame(std::size_t index) const;
    bool has_checkpoint() const;
    EngineState checkpoint() const;
    // False for files of format 1.0, written before passages through the hole were kept.
    bool has_crossings() const;
    // Every passage through the hole, in time order (empty without has_crossings()).
    std::vector<HoleCrossing> crossings() const;
    // False unless the run asked for profiles (output.profile_interval).
    bool has_profiles() const;
    // Every profile sample, in time order; bins as in profile_index() with
    // profile_bin_count(header().scene) bins.
    std::vector<ProfileSample> profiles() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
