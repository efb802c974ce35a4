#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/runfile.hpp"
#include "run_layout.hpp"

#include <algorithm>
#include <cmath>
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
    std::optional<Series> profiles;  // only in runs that asked for them

    const std::string& file() const { return root.file(); }
};

namespace {

std::string existing_run_file(const std::string& path) {
    if (std::filesystem::exists(path)) return path;
    const std::string partial = partial_path(path);
    if (std::filesystem::exists(partial)) return partial;
    throw InputError(path + ": no such run file");
}

// Contents no run writes, though their checksums hold: a file made or altered by hand.
[[noreturn]] void refuse(const std::string& file, const std::string& object,
                         const std::string& what) {
    throw InputError(file + ": " + object + ": " + what + "; no run writes that");
}

// Sample k's time must be a number later than the sample before (or, `strictly` false,
// not earlier).
void check_time_order(const std::string& file, const char* object, const std::vector<double>& t,
                      bool strictly) {
    for (std::size_t k = 0; k < t.size(); ++k) {
        const bool ordered = k == 0 || (strictly ? t[k] > t[k - 1] : t[k] >= t[k - 1]);
        if (!std::isfinite(t[k]) || !ordered)
            refuse(file, object,
                   "sample " + std::to_string(k) + " has the time " + std::to_string(t[k]) +
                       (k == 0 ? "" : ", after " + std::to_string(t[k - 1])));
    }
}

void check_populations(const std::string& file, const RunHeader& header, std::size_t k,
                       const Counts& c) {
    for (int s : {kSmall, kLarge}) {
        const int count = header.scene.system.species[s].count;
        if (c.left[s] < 0 || c.right[s] < 0 || c.left[s] + c.right[s] != count)
            refuse(file, "/counts",
                   "sample " + std::to_string(k) + " holds " + std::to_string(c.left[s]) +
                       " left and " + std::to_string(c.right[s]) + " right of the " +
                       std::to_string(count) + (s == kSmall ? " small" : " large") + " spheres");
    }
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
    std::optional<Series> profiles;
    if (root.contains("profiles"))
        profiles.emplace(
            Series::open(root, Series::profiles_spec(profile_bin_count(header.scene))));
    impl_ = std::make_unique<Impl>(Impl{std::move(root), std::move(header), std::move(counts),
                                        std::move(energy), std::move(frames), std::move(crossings),
                                        std::move(profiles)});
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
    check_time_order(impl_->file(), "/counts", time, true);
    std::vector<Counts> counts(n);
    for (std::size_t i = 0; i < n; ++i) {
        counts[i].time = time[i];
        counts[i].left = {left[2 * i], left[2 * i + 1]};
        counts[i].right = {right[2 * i], right[2 * i + 1]};
        check_populations(impl_->file(), impl_->header, i, counts[i]);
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
    auto times = impl_->frames.column(runfile::kFrameTime).read<double>(0, frame_count());
    check_time_order(impl_->file(), "/frames", times, true);
    return times;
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
    const auto finite = [](double x) { return std::isfinite(x); };
    if (!std::isfinite(frame.time) || !std::isfinite(frame.floor_height) ||
        !std::all_of(frame.positions.begin(), frame.positions.end(), finite))
        refuse(impl_->file(), "/frames",
               "frame " + std::to_string(index) +
                   " holds a time, floor or position that is not "
                   "a finite number");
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
    check_time_order(impl_->file(), "/crossings", time, false);
    std::vector<HoleCrossing> crossings(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (species[i] > kLarge || from[i] > 1)
            refuse(impl_->file(), "/crossings",
                   "passage " + std::to_string(i) + " has species " + std::to_string(species[i]) +
                       " and side " + std::to_string(from[i]) + " (0 or 1 each)");
        crossings[i] = {time[i], species[i], from[i]};
    }
    return crossings;
}

bool RunReader::has_profiles() const {
    return impl_->profiles.has_value();
}

std::vector<ProfileSample> RunReader::profiles() const {
    if (!impl_->profiles) return {};
    const Series& series = *impl_->profiles;
    const hsize_t n = series.samples();
    const auto time = series.column(runfile::kProfileTimeColumn).read<double>(0, n);
    check_time_order(impl_->file(), "/profiles", time, true);
    const auto moments = series.column(runfile::kProfileMomentsColumn).read<double>(0, n);
    const std::size_t bins = 2 * 2 * profile_bin_count(impl_->header.scene);
    if (moments.size() != n * bins * kProfileMoments)
        refuse(impl_->file(), "/profiles/moments",
               "a shape that is not the " + std::to_string(bins) + " bins of each sample");
    std::vector<ProfileSample> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        samples[k].time = time[k];
        samples[k].bins.resize(bins);
        for (std::size_t b = 0; b < bins; ++b)
            std::copy_n(moments.begin() +
                            static_cast<std::ptrdiff_t>((k * bins + b) * kProfileMoments),
                        kProfileMoments, samples[k].bins[b].sum.begin());
    }
    return samples;
}

} // namespace granclock
