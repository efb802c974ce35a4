#include "granclock/samplers.hpp"

namespace granclock {

void CountSampler::capture(const Trajectory&, RunLog& log) {
    const Counts c = sim_.counts();
    if (writer_) writer_->append_counts(c);
    log.counts.push_back(c);
    schedule_.advance();
}

void EnergySampler::capture(const Trajectory&, RunLog&) {
    writer_.append_energy(sim_.energy());
    schedule_.advance();
}

void FrameSampler::capture(const Trajectory& trajectory, RunLog&) {
    FrameData frame;
    frame.time = trajectory.time();
    frame.floor_height = trajectory.floor_height();
    trajectory.positions(frame.positions);
    writer_.append_frame(frame);
    schedule_.advance();
}

void CheckpointSampler::capture(const Trajectory& trajectory, RunLog&) {
    writer_.write_checkpoint(sim_.checkpoint());
    due_.advance_past(trajectory.time());
}

} // namespace granclock
