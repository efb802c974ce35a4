// The event calendar: one prediction time per particle, and the earliest of them. A
// calendar queue: a ring of buckets of equal width over a window of time ahead, each an
// unsorted list, and an overflow list for what lies beyond the window. An update moves a
// particle between lists in O(1); the earliest is found by stepping to the first
// non-empty bucket and scanning it, which holds a couple of entries when the width
// matches the event rate. Times that are equal fall in one bucket, and the scan takes
// the lowest index among them, so the order of events is exactly that of (time, index)
// whatever the width: the width changes speed, never a trajectory.
#pragma once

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
        entry_.assign(times.size(), Entry{});
        for (std::size_t i = 0; i < times.size(); ++i)
            entry_[i].time = times[i];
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
        unlink(particle);
        entry_[particle].time = time;
        const std::int64_t bucket = bucket_of(time);
        if (bucket != kNoTime && bucket < current_) {
            // Earlier than the bucket the calendar stands at: the engine never does this
            // (predictions lie ahead of the event that made them); tests may.
            if (bucket < window_start_) return reset(times());
            current_ = bucket;
        }
        link(particle, bucket);
        if (!earliest_known_) return;
        if (particle == earliest_)
            earliest_known_ = false;
        else if (before(particle, earliest_))
            earliest_ = particle;
    }

    // Not const: finding the earliest moves the calendar on to it.
    int earliest() {
        if (!earliest_known_) find_earliest();
        return earliest_;
    }
    double earliest_time() { return entry_[earliest()].time; }
    double time_of(int particle) const { return entry_[particle].time; }

    // What is wrong with the lists, or nothing: every particle linked both ways in the
    // list its time belongs to, and no bucket before the current one in use.
    std::string fault() const {
        std::vector<int> seen(entry_.size(), 0);
        for (int list = 0; list < static_cast<int>(head_.size()); ++list)
            for (int i = head_[list], before = -1; i >= 0; before = i, i = entry_[i].next) {
                ++seen[i];
                const Entry& e = entry_[i];
                if (e.list != list || e.prev != before)
                    return "particle " + std::to_string(i) + " is linked wrongly";
                const std::int64_t bucket = bucket_of(e.time);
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

    bool before(int a, int b) const {
        const double ta = entry_[a].time, tb = entry_[b].time;
        return ta < tb || (ta == tb && a < b);
    }

    double lowest_finite() const {
        double lowest = kInf;
        for (const Entry& e : entry_)
            lowest = std::min(lowest, e.time);
        return std::isfinite(lowest) ? lowest : 0.0;
    }

    // Twice the mean time ahead of a particle, shared among the particles.
    double choose_width(int n) const {
        double sum = 0;
        int finite = 0;
        for (const Entry& e : entry_)
            if (std::isfinite(e.time)) sum += e.time - origin_, ++finite;
        const double mean_ahead = finite > 0 ? sum / finite : 0.0;
        return mean_ahead > 0 ? 2.0 * mean_ahead / std::max(n, 1) : 1.0;
    }

    void rebuild() {
        const int n = static_cast<int>(entry_.size());
        head_.assign(bucket_count_ + 2, -1);
        window_start_ = current_ = 0;
        for (int i = 0; i < n; ++i)
            link(i, bucket_of(entry_[i].time));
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
    int list_of(std::int64_t bucket) const {
        if (bucket == kNoTime) return no_time_list();
        if (bucket >= window_start_ + bucket_count_) return overflow_list();
        return static_cast<int>(bucket & (bucket_count_ - 1));
    }

    void link(int i, std::int64_t bucket) {
        const int list = list_of(bucket);
        int& head = head_[list];
        Entry& e = entry_[i];
        e.list = list;
        e.prev = -1;
        e.next = head;
        if (head >= 0) entry_[head].prev = i;
        head = i;
    }

    void unlink(int i) {
        const Entry& e = entry_[i];
        if (e.prev >= 0)
            entry_[e.prev].next = e.next;
        else
            head_[e.list] = e.next;
        if (e.next >= 0) entry_[e.next].prev = e.prev;
    }

    // Steps to the first non-empty bucket, moving the window on over the overflow when
    // the ring is empty, and scans that bucket.
    void find_earliest() {
        while (true) {
            for (; current_ < window_start_ + bucket_count_; ++current_) {
                const int head = head_[current_ & (bucket_count_ - 1)];
                if (head >= 0) return take_earliest_of(head);
            }
            if (head_[overflow_list()] < 0) return take_earliest_of(head_[no_time_list()]);
            advance_window();
        }
    }

    void take_earliest_of(int head) {
        earliest_ = head >= 0 ? head : 0; // nothing ahead of anyone: still a valid index
        for (int i = head; i >= 0; i = entry_[i].next)
            if (before(i, earliest_)) earliest_ = i;
        earliest_known_ = true;
    }

    // The ring is empty: the window starts again at the earliest overflowing time, and
    // what now falls inside it moves from the overflow into the buckets.
    void advance_window() {
        std::int64_t first = std::numeric_limits<std::int64_t>::max();
        for (int i = head_[overflow_list()]; i >= 0; i = entry_[i].next)
            first = std::min(first, bucket_of(entry_[i].time));
        window_start_ = current_ = first;
        int i = head_[overflow_list()];
        head_[overflow_list()] = -1;
        while (i >= 0) {
            const int following = entry_[i].next;
            link(i, bucket_of(entry_[i].time));
            i = following;
        }
    }

    // A particle's time and its place in its list, side by side: an update touches one
    // entry, not four arrays.
    struct Entry {
        double time = kInf;
        int next = -1, prev = -1, list = 0;
    };
    std::vector<double> times() const {
        std::vector<double> out;
        for (const Entry& e : entry_)
            out.push_back(e.time);
        return out;
    }

    std::vector<Entry> entry_;
    std::vector<int> head_; // per list
    int bucket_count_ = 1;  // a power of two
    double origin_ = 0, width_ = 1, inverse_width_ = 1;
    std::int64_t window_start_ = 0, current_ = 0; // bucket numbers
    int earliest_ = 0;
    bool earliest_known_ = false;
};

} // namespace granclock::detail
