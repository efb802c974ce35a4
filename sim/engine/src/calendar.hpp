// The event calendar: one prediction per particle, kept in a tournament tree so that
// the earliest is found in O(1) and a changed prediction costs O(log N).
#pragma once

#include <vector>

namespace granclock::detail {

class Calendar {
  public:
    // `times` holds one prediction time per particle; the calendar keeps a pointer to it.
    void reset(const std::vector<double>* times) {
        times_ = times;
        const int n = static_cast<int>(times->size());
        leaves_ = 1;
        while (leaves_ < n)
            leaves_ *= 2;
        winner_.assign(2 * leaves_, -1);
        for (int i = 0; i < n; ++i)
            winner_[leaves_ + i] = i;
        for (int node = leaves_ - 1; node >= 1; --node)
            winner_[node] = earlier(node);
    }

    // Call after the prediction of `particle` changed.
    void update(int particle) {
        for (int node = (leaves_ + particle) >> 1; node >= 1; node >>= 1) {
            const int best = earlier(node);
            if (winner_[node] == best && best != particle) break; // nothing above changes
            winner_[node] = best;
        }
    }

    int earliest() const { return winner_[1]; }

  private:
    int earlier(int node) const {
        const int a = winner_[2 * node], b = winner_[2 * node + 1];
        if (a < 0) return b;
        if (b < 0) return a;
        return (*times_)[b] < (*times_)[a] ? b : a;
    }

    const std::vector<double>* times_ = nullptr;
    std::vector<int> winner_;
    int leaves_ = 1;
};

} // namespace granclock::detail
