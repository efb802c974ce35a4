// The run file's layout (docs/runfile.md), shared by the writer and the reader.
#pragma once

#include "granclock/hdf5_wrap.hpp"
#include "granclock/runfile.hpp"

#include <vector>

namespace granclock::runfile {

inline constexpr const char* kFormat = "granclock-run";
// The layout's version, major.minor (docs/runfile.md): a reader reads every minor of its
// major, older and newer, since a minor only adds what older readers may ignore.
inline constexpr std::int64_t kFormatMajor = 1;
// 1.1 added /crossings and a checksum on every dataset, 1.2 /profiles.
inline constexpr std::int64_t kFormatMinor = 2;

// Opens a file and checks that it is a granclock run file this version reads; throws
// InputError naming the file otherwise.
h5::Group open_run_file(const std::string& path, bool writable);
// Throws InputError unless this version may extend the file: it would leave out what a
// newer minor adds, and a resumed run would end with an inconsistent file.
void check_extendable(const h5::Group& root);

// Root attributes, /parameters and /particles.
void write_header(const h5::Group& root, const RunHeader& header);
// Rewrites the stored scene text and /parameters for a run that now lasts `duration`,
// and updates `header` to match.
void write_duration(const h5::Group& root, RunHeader& header, double duration);
// Scene parsed again from the stored text, so that it holds exactly what the run used.
RunHeader read_header(const h5::Group& root);

// One time series: datasets in one group that share their first dimension, the sample
// index; "time" comes first.
class Series {
  public:
    struct Column {
        const char* name;
        hid_t type;
        std::vector<hsize_t> row_shape;
        h5::RowStorage storage;
    };
    struct Spec {
        const char* group;
        std::vector<Column> columns;
    };
    static Spec counts_spec();
    static Spec energy_spec();
    static Spec frames_spec(hsize_t particles);
    static Spec crossings_spec();
    static Spec profiles_spec(hsize_t bins);

    static Series create(const h5::Group& root, const Spec& spec);
    static Series open(const h5::Group& root, const Spec& spec);

    h5::Dataset& column(std::size_t index) { return columns_[index]; }
    const h5::Dataset& column(std::size_t index) const { return columns_[index]; }
    // Samples every column holds (they differ only in a file killed between two writes).
    hsize_t samples() const;
    // Drops the samples later than `time`.
    void truncate_after(double time);
    // Reads every column through once (h5::Dataset::read_through).
    void read_through() const {
        for (const h5::Dataset& column : columns_)
            column.read_through();
    }

  private:
    explicit Series(std::vector<h5::Dataset> columns) : columns_(std::move(columns)) {}
    std::vector<h5::Dataset> columns_;
};

// Column indices within the specs above.
enum CountColumn : std::size_t { kCountTime, kCountLeft, kCountRight };
enum EnergyColumn : std::size_t { kEnergyTime, kEnergyKinetic, kEnergyPotential };
enum FrameColumn : std::size_t { kFrameTime, kFrameFloor, kFramePositions };
enum CrossingColumn : std::size_t { kCrossingTime, kCrossingSpecies, kCrossingFrom };
enum ProfileColumn : std::size_t { kProfileTimeColumn, kProfileMomentsColumn };

bool has_checkpoint(const h5::Group& root);
double checkpoint_time(const h5::Group& root);
void write_checkpoint(const h5::Group& root, const EngineState& state);
EngineState read_checkpoint(const h5::Group& root);

void write_statistics(const h5::Group& root, const EventStats& stats, double wall_seconds);

} // namespace granclock::runfile
