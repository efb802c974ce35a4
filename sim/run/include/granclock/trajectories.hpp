// The two trajectories the run loop walks: a live simulation, and the frames of a
// stored run (for movies and pictures made after the fact).
#pragma once

#include "granclock/run_loop.hpp"
#include "granclock/runfile.hpp"
#include "granclock/simulator.hpp"

#include <cstddef>
#include <vector>

namespace granclock {

class SimulatedTrajectory final : public Trajectory {
  public:
    explicit SimulatedTrajectory(Simulator& sim) : sim_(sim), species_(sim.species()) {}

    double time() const override { return sim_.time(); }
    const System& system() const override { return sim_.system(); }
    const std::vector<std::uint8_t>& species() const override { return species_; }
    void positions(std::vector<float>& xyz) const override { sim_.positions(xyz); }
    std::vector<float> speeds() const override;
    double floor_height() const override { return sim_.floor_height(); }
    void advance_to(double t) override { sim_.advance_to(t); }
    // A simulation can be continued exactly only from a boundary of its rebase grid.
    double stop_point() const override { return sim_.boundary_at_or_after(sim_.time()); }

  private:
    Simulator& sim_;
    std::vector<std::uint8_t> species_;
};

// The frames of a run file, one at a time. advance_to(t) shows the frame nearest t.
class StoredTrajectory final : public Trajectory {
  public:
    // Throws InputError when the run holds no frames.
    StoredTrajectory(const RunReader& run, std::string path);

    const std::vector<double>& frame_times() const { return times_; }
    // Index k checked against the frames there are (InputError naming the run).
    std::size_t checked_index(long k) const;
    std::size_t nearest_frame(double t) const;
    void go_to_frame(std::size_t k);

    double time() const override { return frame_.time; }
    const System& system() const override { return run_.header().scene.system; }
    const std::vector<std::uint8_t>& species() const override { return run_.header().species; }
    void positions(std::vector<float>& xyz) const override { xyz = frame_.positions; }
    // Frames hold no velocities: speeds are estimated from the displacement between the
    // neighbouring frames (meaningful when frames are close compared to free flights).
    std::vector<float> speeds() const override;
    double floor_height() const override { return frame_.floor_height; }
    void advance_to(double t) override { go_to_frame(nearest_frame(t)); }
    double stop_point() const override { return time(); }

  private:
    const RunReader& run_;
    std::string path_;
    std::vector<double> times_;
    std::size_t index_ = 0;
    FrameData frame_;
};

} // namespace granclock
