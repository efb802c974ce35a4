// The event calendar: one prediction time per particle, kept in a tournament tree so that
// the earliest is found in O(1) and a changed prediction costs O(log N). Each node holds
// its winner's time as well as its index: siblings then sit side by side in memory
// (measured: a variant that kept the running winner in registers was slower).
#pragma once

#include <limits>
#include <vector>

namespace granclock::detail {

class Calendar {
  public:
    void reset(const std::vector<double>& times) {
        const int n = static_cast<int>(times.size());
        leaves_ = 1;
        while (leaves_ < n)
            leaves_ *= 2;
        time_.assign(2 * leaves_, std::numeric_limits<double>::infinity());
        winner_.assign(2 * leaves_, -1);
        for (int i = 0; i < n; ++i) {
            time_[leaves_ + i] = times[i];
            winner_[leaves_ + i] = i;
        }
        for (int node = leaves_ - 1; node >= 1; --node)
            play(node);
    }

    void update(int particle, double time) {
        int node = leaves_ + particle;
        time_[node] = time;
        for (node >>= 1; node >= 1; node >>= 1)
            play(node);
    }

    int earliest() const { return winner_[1]; }
    double earliest_time() const { return time_[1]; }

  private:
    // The earlier child wins; on a tie the left one, so that the order is reproducible.
    void play(int node) {
        const int child = 2 * node + (time_[2 * node + 1] < time_[2 * node] ? 1 : 0);
        time_[node] = time_[child];
        winner_[node] = winner_[child];
    }

    std::vector<double> time_;
    std::vector<int> winner_;
    int leaves_ = 1;
};

} // namespace granclock::detail
