#include "granclock/samplers.hpp"

#include <algorithm>
#include <cmath>

namespace granclock {

namespace {

Schedule times_of(const std::vector<Counts>& counts) {
    std::vector<double> times;
    for (const Counts& c : counts)
        times.push_back(c.time);
    return Schedule(std::move(times));
}

} // namespace

StoredCountSampler::StoredCountSampler(std::vector<Counts> counts)
    : Sampler(times_of(counts)), counts_(std::move(counts)) {}

void CountSampler::capture(const Trajectory&, RunLog& log) {
    const Counts c = sim_.counts();
    if (writer_) writer_->append_counts(c);
    log.counts.push_back(c);
}

void EnergySampler::capture(const Trajectory&, RunLog&) {
    writer_.append_energy(sim_.energy());
}

void FrameSampler::capture(const Trajectory& trajectory, RunLog&) {
    FrameData frame;
    frame.time = trajectory.time();
    frame.floor_height = trajectory.floor_height();
    trajectory.positions(frame.positions);
    writer_.append_frame(frame);
}

ProfileSampler::ProfileSampler(const Simulator& sim, Schedule schedule, double bin_height,
                               RunWriter& writer)
    : Sampler(std::move(schedule)), sim_(sim), bin_height_(bin_height),
      bin_count_(profile_bin_count(writer.header().scene)), writer_(writer) {}

void ProfileSampler::capture(const Trajectory& trajectory, RunLog&) {
    ProfileSample& sample = sample_;
    sample.time = trajectory.time();
    sample.bins.assign(2 * 2 * bin_count_, MomentSums{});
    const double divider = sim_.system().container.divider_x();
    for (int i = 0; i < sim_.particle_count(); ++i) {
        const std::array<double, 3> x = sim_.position_of(i);
        const std::size_t side = x[0] < divider ? kLeftSide : kRightSide;
        const auto bin = static_cast<std::size_t>(
            std::clamp(std::floor(x[2] / bin_height_), 0.0, static_cast<double>(bin_count_ - 1)));
        sample.bins[profile_index(side, sim_.species_of(i), bin, bin_count_)].add_velocity(
            sim_.velocity_of(i));
    }
    writer_.append_profile(sample);
}

void CheckpointSampler::capture(const Trajectory&, RunLog&) {
    writer_.write_checkpoint(sim_.checkpoint());
}

} // namespace granclock
