// The samplers of a run's own outputs: counts, energies, frames, profiles and checkpoints. (The
// pictures, stills and the live movie, are samplers of the capture library.)
#pragma once

#include "granclock/run_loop.hpp"
#include "granclock/runfile.hpp"
#include "granclock/simulator.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace granclock {

// Populations N_{i,l}, N_{i,r}: into the log, and into the run file when one is given.
class CountSampler final : public Sampler {
  public:
    CountSampler(const Simulator& sim, Schedule schedule, RunWriter* writer)
        : Sampler(std::move(schedule)), sim_(sim), writer_(writer) {}
    void capture(const Trajectory&, RunLog& log) override;

  private:
    const Simulator& sim_;
    RunWriter* writer_;
};

// The count samples of a stored run, handed to the log at their times, one capture each.
class StoredCountSampler final : public Sampler {
  public:
    explicit StoredCountSampler(std::vector<Counts> counts);
    void capture(const Trajectory&, RunLog& log) override {
        log.counts.push_back(counts_[next_++]);
    }

  private:
    std::vector<Counts> counts_;
    std::size_t next_ = 0;
};

class EnergySampler final : public Sampler {
  public:
    EnergySampler(const Simulator& sim, Schedule schedule, RunWriter& writer)
        : Sampler(std::move(schedule)), sim_(sim), writer_(writer) {}
    void capture(const Trajectory&, RunLog&) override;

  private:
    const Simulator& sim_;
    RunWriter& writer_;
};

// All sphere centres (float32) and the floor's height.
class FrameSampler final : public Sampler {
  public:
    FrameSampler(Schedule schedule, RunWriter& writer)
        : Sampler(std::move(schedule)), writer_(writer) {}
    void capture(const Trajectory& trajectory, RunLog&) override;

  private:
    RunWriter& writer_;
};

// Height profiles (granclock/profile.hpp): each sphere's velocity added to the bin of
// its compartment, species and height.
class ProfileSampler final : public Sampler {
  public:
    ProfileSampler(const Simulator& sim, Schedule schedule, double bin_height, RunWriter& writer);
    void capture(const Trajectory& trajectory, RunLog&) override;

  private:
    const Simulator& sim_;
    double bin_height_;
    std::size_t bin_count_;
    RunWriter& writer_;
    ProfileSample sample_; // reused: a fresh 100 KiB block per sample costs page faults
};

// The full state, at the first boundary of the rebase grid at or after each multiple of
// the interval: a checkpoint is always one the run can continue from bit for bit. (The
// loop moves the schedule past the boundary reached, however many multiples it passed.)
class CheckpointSampler final : public Sampler {
  public:
    CheckpointSampler(const Simulator& sim, Schedule schedule, RunWriter& writer)
        : Sampler(std::move(schedule)), sim_(sim), writer_(writer) {}
    double next_time() const override {
        const double due = schedule().next();
        return due == kNoSample ? kNoSample : sim_.boundary_at_or_after(due);
    }
    void capture(const Trajectory&, RunLog&) override;

  private:
    const Simulator& sim_;
    RunWriter& writer_;
};

} // namespace granclock
