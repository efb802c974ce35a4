// The event calendar against a plain ordered set of (time, index) pairs: after every
// update both must name the same earliest particle at the same time. The engine's order
// of events, and so the reproducibility of every run, rests on this, ties included.
#include "calendar.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

using granclock::detail::Calendar;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The reference: the smallest (time, index) pair, so ties go to the lower index as in
// the calendar.
class Reference {
  public:
    void reset(const std::vector<double>& times) {
        times_ = times;
        order_.clear();
        for (int i = 0; i < static_cast<int>(times.size()); ++i)
            order_.insert({times[i], i});
    }
    void update(int i, double t) {
        order_.erase({times_[i], i});
        times_[i] = t;
        order_.insert({t, i});
    }
    int earliest() const { return order_.begin()->second; }
    double earliest_time() const { return order_.begin()->first; }

  private:
    std::vector<double> times_;
    std::set<std::pair<double, int>> order_;
};

// Times drawn from a few values only, so that ties are frequent, or from a continuum;
// some infinite, as for a particle with nothing ahead of it. Drawn from raw bits, so the
// sequence is the same with every standard library.
struct TimeSource {
    std::mt19937_64 rng;
    bool coarse;
    double next() {
        const std::uint64_t bits = rng();
        if (bits % 8 == 0) return kInf;
        const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
        return coarse ? static_cast<double>(static_cast<int>(u * 16)) : 1000.0 * u;
    }
};

void require_same(Calendar& calendar, const Reference& reference) {
    REQUIRE(calendar.earliest() == reference.earliest());
    REQUIRE(calendar.earliest_time() == reference.earliest_time());
}

void exercise(int n, bool coarse, int updates, std::uint64_t seed) {
    INFO("n = " << n << (coarse ? ", few distinct times" : ", continuous times"));
    TimeSource source{std::mt19937_64(seed), coarse};
    std::vector<double> times(static_cast<std::size_t>(n));
    for (double& t : times)
        t = source.next();
    Calendar calendar;
    Reference reference;
    calendar.reset(times);
    reference.reset(times);
    require_same(calendar, reference);
    for (int k = 0; k < updates; ++k) {
        // Half the updates move the current winner, as the engine does after an event;
        // the rest hit any particle.
        const std::uint64_t bits = source.rng();
        const int i = bits % 2 == 0 ? calendar.earliest() : static_cast<int>((bits >> 1) % n);
        const double t = source.next();
        calendar.update(i, t);
        reference.update(i, t);
        require_same(calendar, reference);
    }
}

} // namespace

TEST_CASE("the calendar names the earliest particle like an ordered set", "[calendar]") {
    std::uint64_t seed = 1;
    for (int n : {1, 2, 3, 5, 7, 8, 13, 64, 100, 1000, 1023, 1025})
        for (bool coarse : {true, false})
            exercise(n, coarse, 5000, seed++);
}

TEST_CASE("the calendar keeps up at the size of a large run", "[calendar]") {
    exercise(40000, true, 100000, 101);
    exercise(40000, false, 100000, 102);
}

TEST_CASE("calendar ties go to the lower index, infinite times included", "[calendar]") {
    Calendar calendar;
    calendar.reset(std::vector<double>(5, kInf));
    CHECK(calendar.earliest() == 0); // nothing ahead of anyone: still a valid index
    CHECK(calendar.earliest_time() == kInf);
    calendar.update(3, 2.0);
    calendar.update(4, 2.0);
    CHECK(calendar.earliest() == 3);
    calendar.update(1, 2.0);
    CHECK(calendar.earliest() == 1);
    calendar.update(1, kInf);
    CHECK(calendar.earliest() == 3);
    calendar.update(3, kInf);
    calendar.update(4, kInf);
    CHECK(calendar.earliest() == 0);
    CHECK(calendar.earliest_time() == kInf);

    Calendar one;
    one.reset({7.0});
    CHECK(one.earliest() == 0);
    CHECK(one.earliest_time() == 7.0);
    one.update(0, 3.0);
    CHECK(one.earliest_time() == 3.0);
    one.update(0, kInf);
    CHECK(one.earliest() == 0);
    CHECK(one.earliest_time() == kInf);
}

TEST_CASE("a calendar reset with new times forgets the old ones", "[calendar]") {
    Calendar calendar;
    calendar.reset({5.0, 1.0, 3.0, 4.0, 2.0});
    CHECK(calendar.earliest() == 1);
    // Fewer particles than before: the old leaves must not come back as winners.
    calendar.reset({9.0, 8.0, 7.0});
    CHECK(calendar.earliest() == 2);
    CHECK(calendar.earliest_time() == 7.0);
    calendar.update(2, kInf);
    CHECK(calendar.earliest() == 1);
    CHECK(calendar.earliest_time() == 8.0);
}
