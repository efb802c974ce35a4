#include "granclock/trajectories.hpp"

#include "granclock/errors.hpp"

#include <algorithm>
#include <cmath>

namespace granclock {

std::vector<float> SimulatedTrajectory::speeds() const {
    std::vector<float> out(sim_.particle_count());
    for (int i = 0; i < sim_.particle_count(); ++i) {
        const auto v = sim_.velocity_of(i);
        out[i] = static_cast<float>(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    return out;
}

StoredTrajectory::StoredTrajectory(const RunReader& run, std::string path)
    : run_(run), path_(std::move(path)), times_(run.frame_times()) {
    if (times_.empty())
        throw InputError(path_ + ": the run has no frames (set output.frame_interval)");
    frame_ = run_.frame(0);
}

std::size_t StoredTrajectory::checked_index(long k) const {
    if (k < 0 || static_cast<std::size_t>(k) >= times_.size())
        throw InputError("frame " + std::to_string(k) + " of " + path_ + ": the run has " +
                         std::to_string(times_.size()) + " frames (0.." +
                         std::to_string(times_.size() - 1) + ")");
    return static_cast<std::size_t>(k);
}

std::size_t StoredTrajectory::nearest_frame(double t) const {
    const auto it = std::lower_bound(times_.begin(), times_.end(), t);
    if (it == times_.end()) return times_.size() - 1;
    const auto k = static_cast<std::size_t>(it - times_.begin());
    if (k > 0 && t - times_[k - 1] < *it - t) return k - 1;
    return k;
}

void StoredTrajectory::go_to_frame(std::size_t k) {
    if (k == index_) return;
    index_ = k;
    frame_ = run_.frame(k);
}

std::vector<float> StoredTrajectory::speeds() const {
    const std::size_t a = index_ > 0 ? index_ - 1 : index_;
    const std::size_t b = index_ + 1 < times_.size() ? index_ + 1 : index_;
    std::vector<float> out(frame_.positions.size() / 3, 0.0f);
    if (a == b) return out;
    const FrameData before = a == index_ ? frame_ : run_.frame(a);
    const FrameData after = b == index_ ? frame_ : run_.frame(b);
    const double dt = after.time - before.time;
    for (std::size_t i = 0; i < out.size(); ++i) {
        double sq = 0;
        for (int c = 0; c < 3; ++c) {
            const double d = after.positions[3 * i + c] - before.positions[3 * i + c];
            sq += d * d;
        }
        out[i] = static_cast<float>(std::sqrt(sq) / dt);
    }
    return out;
}

} // namespace granclock
