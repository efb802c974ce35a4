// The event calendar: one prediction time per particle, and the earliest of them. A
// calendar queue: a ring of buckets of equal width over a window of time ahead, each an
// unsorted list, and an overflow list for what lies beyond the window. An update moves a
// particle between lists in O(1); the earliest is found by stepping to the first
// non-empty bucket and scanning it, which holds a couple of entries when the width
// matches the event rate. Times that are equal fall in one bucket, and the scan takes
// the lowest index among them, so the order of events is exactly that of (time, index)
// whatever the width: the width changes speed, never a trajectory.
#pragma once

#include "slot_lists.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace granclock::detail {

class Calendar {
  public:
    // All times anew; the bucket width from their spread: about two events fall in a
    // bucket, and the window of four buckets a particle spans eight times the mean time
    // to a particle's next event, so that few predictions wait in the overflow
    // (measured on the default scene: fewer instructions than one bucket a particle).
    void reset(const std::vector<double>& times) {
        time_ = times;
        time_.push_back(kInf); // the end marker's, later than every particle's
        const int n = static_cast<int>(times.size());
        bucket_count_ = 1;
        while (bucket_count_ < kBucketsPerParticle * n)
            bucket_count_ *= 2;
        origin_ = lowest_finite();
        width_ = choose_width(n);
        inverse_width_ = 1.0 / width_;
        rebuild();
    }

    void update(int particle, double time) {
        lists_.unlink(particle);
        time_[particle] = time;
        const std::int64_t bucket = bucket_of(time);
        if (bucket != kNoTime && bucket < current_) {
            // Earlier than the bucket the calendar stands at: the engine never does this
            // (predictions lie ahead of the event that made them); tests may.
            if (bucket < window_start_) return reset(times());
            current_ = bucket;
        }
        link(particle, bucket);
        if (earliest_known_) keep_two_earliest(particle);
    }

    // Not const: finding the earliest moves the calendar on to it.
    int earliest() {
        if (!earliest_known_) find_earliest();
        return earliest_;
    }
    double earliest_time() { return time_[earliest()]; }
    double time_of(int particle) const { return time_[particle]; }

    // What is wrong with the lists, or nothing: every particle linked both ways in the
    // list its time belongs to, and no bucket before the current one in use.
    std::string fault() const {
        std::vector<int> seen(lists_.end(), 0);
        for (int list = 0; list < list_count(); ++list)
            for (int i = lists_.first(list), before = -1; i != lists_.end();
                 before = i, i = lists_.next(i)) {
                ++seen[i];
                if (!lists_.linked_after(i, before, list))
                    return "particle " + std::to_string(i) + " is linked wrongly";
                const std::int64_t bucket = bucket_of(time_[i]);
                if (list_of(bucket) != list)
                    return "particle " + std::to_string(i) + " is not in its time's list";
                if (list < bucket_count_ && bucket < current_)
                    return "particle " + std::to_string(i) + " is behind the current bucket";
            }
        for (std::size_t i = 0; i < seen.size(); ++i)
            if (seen[i] != 1) return "particle " + std::to_string(i) + " is not listed once";
        return {};
    }

  private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    static constexpr int kBucketsPerParticle = 4;
    // The bucket number of an infinite time, below every other.
    static constexpr std::int64_t kNoTime = std::numeric_limits<std::int64_t>::min();

    // Without short cuts, so that it compiles to a selection rather than branches.
    bool before(int a, int b) const {
        const double ta = time_[a], tb = time_[b];
        return (ta < tb) | ((ta == tb) & (a < b));
    }

    double lowest_finite() const {
        double lowest = kInf;
        for (const double t : time_)
            lowest = std::min(lowest, t);
        return std::isfinite(lowest) ? lowest : 0.0;
    }

    // Twice the mean time ahead of a particle, shared among the particles.
    double choose_width(int n) const {
        double sum = 0;
        int finite = 0;
        for (const double t : time_)
            if (std::isfinite(t)) sum += t - origin_, ++finite;
        const double mean_ahead = finite > 0 ? sum / finite : 0.0;
        return mean_ahead > 0 ? 2.0 * mean_ahead / std::max(n, 1) : 1.0;
    }

    void rebuild() {
        const int n = static_cast<int>(time_.size()) - 1;
        lists_.reset(n, list_count());
        window_start_ = current_ = 0;
        for (int i = 0; i < n; ++i)
            link(i, bucket_of(time_[i]));
        earliest_known_ = false;
    }

    // The bucket number of a time, counted from the origin; kNoTime for an infinite one.
    std::int64_t bucket_of(double time) const {
        if (!(time < kInf)) return kNoTime;
        // Truncation, not floor (a library call here): any rounding that never decreases
        // with time keeps the order, and equal times share a bucket.
        const double index = (time - origin_) * inverse_width_;
        const double last = static_cast<double>(std::numeric_limits<std::int64_t>::max() / 2);
        return static_cast<std::int64_t>(std::clamp(index, -last, last));
    }

    // Lists: the ring's buckets, then the overflow, then the infinite times.
    int overflow_list() const { return bucket_count_; }
    int no_time_list() const { return bucket_count_ + 1; }
    int list_count() const { return bucket_count_ + 2; }
    int list_of(std::int64_t bucket) const {
        if (bucket == kNoTime) return no_time_list();
        if (bucket >= window_start_ + bucket_count_) return overflow_list();
        return static_cast<int>(bucket & (bucket_count_ - 1));
    }

    void link(int i, std::int64_t bucket) { lists_.link(i, list_of(bucket)); }

    // Steps to the first non-empty bucket, moving the window on over the overflow when
    // the ring is empty, and scans that bucket.
    void find_earliest() {
        while (true) {
            for (; current_ < window_start_ + bucket_count_; ++current_) {
                const int first = lists_.first(static_cast<int>(current_ & (bucket_count_ - 1)));
                if (first != lists_.end()) return take_earliest_of(first);
            }
            if (lists_.empty(overflow_list()))
                return take_earliest_of(lists_.first(no_time_list()));
            advance_window();
        }
    }

    // The earliest of the bucket and the next after it in the bucket, if any: every
    // later bucket's times are later. As selections: which comes first is a guess.
    void take_earliest_of(int first) {
        const int none = lists_.end();            // its time is later than every particle's
        int earliest = first != none ? first : 0; // nothing ahead: still a valid index
        int next = none;
        for (int i = first != none ? lists_.next(first) : none; i != none; i = lists_.next(i)) {
            const bool earlier = before(i, earliest);
            next = earlier ? earliest : (before(i, next) ? i : next);
            earliest = earlier ? i : earliest;
        }
        earliest_ = earliest;
        runner_up_ = next;
        earliest_known_ = true;
    }

    // After `particle` moved: the earliest and the runner-up as far as they are still
    // known, so that most events find the next earliest without a scan. The runner-up is
    // unknown (the end marker) when the particle that moved may now be behind some
    // particle the calendar has not looked at.
    void keep_two_earliest(int particle) {
        const int unknown = lists_.end();
        if (particle == earliest_) {
            if (runner_up_ == unknown) {
                earliest_known_ = false;
            } else if (!before(particle, runner_up_)) {
                earliest_ = runner_up_;
                runner_up_ = unknown;
            }
        } else if (before(particle, earliest_)) {
            runner_up_ = earliest_;
            earliest_ = particle;
        } else if (particle == runner_up_) {
            runner_up_ = unknown;
        } else if (runner_up_ != unknown && before(particle, runner_up_)) {
            runner_up_ = particle;
        }
    }

    // The ring is empty: the window starts again at the earliest overflowing time, and
    // what now falls inside it moves from the overflow into the buckets.
    void advance_window() {
        std::int64_t first = std::numeric_limits<std::int64_t>::max();
        for (int i = lists_.first(overflow_list()); i != lists_.end(); i = lists_.next(i))
            first = std::min(first, bucket_of(time_[i]));
        window_start_ = current_ = first;
        int i = lists_.first(overflow_list());
        lists_.clear(overflow_list());
        while (i != lists_.end()) {
            const int following = lists_.next(i);
            link(i, bucket_of(time_[i]));
            i = following;
        }
    }

    std::vector<double> times() const { return {time_.begin(), time_.end() - 1}; }

    std::vector<double> time_; // per particle, then the end marker's (infinite)
    SlotLists lists_;          // the ring's buckets, the overflow, the infinite times
    int bucket_count_ = 1;     // a power of two
    double origin_ = 0, width_ = 1, inverse_width_ = 1;
    std::int64_t window_start_ = 0, current_ = 0; // bucket numbers
    int earliest_ = 0;
    int runner_up_ = 0; // the end marker when unknown
    bool earliest_known_ = false;
};

} // namespace granclock::detail
