#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/runfile.hpp"
#include "run_layout.hpp"

#include <filesystem>
#include <optional>

namespace granclock {
using runfile::Series;

struct RunReader::Impl {
    h5::Group root;
    RunHeader header;
    Series counts;
    Series energy;
    Series frames;
    std::optional<Series> crossings; // none in files of format 1.0

    const std::string& file() const { return root.file(); }
};

namespace {

std::string existing_run_file(const std::string& path) {
    if (std::filesystem::exists(path)) return path;
    const std::string partial = partial_path(path);
    if (std::filesystem::exists(partial)) return partial;
    throw InputError(path + ": no such run file");
}

} // namespace

RunReader::RunReader(const std::string& path) {
    h5::Group root = runfile::open_run_file(existing_run_file(path), false);
    RunHeader header = runfile::read_header(root);
    Series counts = Series::open(root, Series::counts_spec());
    Series energy = Series::open(root, Series::energy_spec());
    Series frames = Series::open(root, Series::frames_spec(header.species.size()));
    std::optional<Series> crossings;
    if (root.contains(Series::crossings_spec().group))
        crossings.emplace(Series::open(root, Series::crossings_spec()));
    impl_ =
        std::make_unique<Impl>(Impl{std::move(root), std::move(header), std::move(counts),
                                    std::move(energy), std::move(frames), std::move(crossings)});
}

RunReader::RunReader(RunReader&&) noexcept = default;
RunReader& RunReader::operator=(RunReader&&) noexcept = default;
RunReader::~RunReader() = default;

const RunHeader& RunReader::header() const {
    return impl_->header;
}

std::vector<Counts> RunReader::counts() const {
    const Series& series = impl_->counts;
    const hsize_t n = series.samples();
    const auto time = series.column(runfile::kCountTime).read<double>(0, n);
    const auto left = series.column(runfile::kCountLeft).read<std::int32_t>(0, n);
    const auto right = series.column(runfile::kCountRight).read<std::int32_t>(0, n);
    std::vector<Counts> counts(n);
    for (std::size_t i = 0; i < n; ++i) {
        counts[i].time = time[i];
        counts[i].left = {left[2 * i], left[2 * i + 1]};
        counts[i].right = {right[2 * i], right[2 * i + 1]};
    }
    return counts;
}

std::vector<Energy> RunReader::energies() const {
    const Series& series = impl_->energy;
    const hsize_t n = series.samples();
    const auto time = series.column(runfile::kEnergyTime).read<double>(0, n);
    const auto kinetic = series.column(runfile::kEnergyKinetic).read<double>(0, n);
    const auto potential = series.column(runfile::kEnergyPotential).read<double>(0, n);
    std::vector<Energy> energies(n);
    for (std::size_t i = 0; i < n; ++i)
        energies[i] = {time[i], kinetic[i], potential[i]};
    return energies;
}

std::size_t RunReader::frame_count() const {
    return impl_->frames.samples();
}

std::vector<double> RunReader::frame_times() const {
    return impl_->frames.column(runfile::kFrameTime).read<double>(0, frame_count());
}

FrameData RunReader::frame(std::size_t index) const {
    const std::size_t n = frame_count();
    if (index >= n)
        throw InputError(impl_->file() + ": frame " + std::to_string(index) +
                         " asked, the file holds " + std::to_string(n) + " frames");
    const Series& frames = impl_->frames;
    FrameData frame;
    frame.time = frames.column(runfile::kFrameTime).read<double>(index, 1).front();
    frame.floor_height = frames.column(runfile::kFrameFloor).read<double>(index, 1).front();
    frame.positions = frames.column(runfile::kFramePositions).read<float>(index, 1);
    return frame;
}

bool RunReader::has_checkpoint() const {
    return runfile::has_checkpoint(impl_->root);
}

EngineState RunReader::checkpoint() const {
    if (!runfile::has_checkpoint(impl_->root))
        throw InputError(impl_->file() + ": the run file holds no checkpoint");
    return runfile::read_checkpoint(impl_->root);
}

bool RunReader::has_crossings() const {
    return impl_->crossings.has_value();
}

std::vector<HoleCrossing> RunReader::crossings() const {
    if (!impl_->crossings) return {};
    const Series& series = *impl_->crossings;
    const hsize_t n = series.samples();
    const auto time = series.column(runfile::kCrossingTime).read<double>(0, n);
    const auto species = series.column(runfile::kCrossingSpecies).read<std::uint8_t>(0, n);
    const auto from = series.column(runfile::kCrossingFrom).read<std::uint8_t>(0, n);
    std::vector<HoleCrossing> crossings(n);
    for (std::size_t i = 0; i < n; ++i)
        crossings[i] = {time[i], species[i], from[i]};
    return crossings;
}

} // namespace granclock
