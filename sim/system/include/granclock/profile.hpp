// Height profiles of the gas (docs/flux-assumptions.md): at one instant, for each
// compartment, species and height bin, the number of centres there and the sums of the
// powers of their velocity components. Sums rather than means, so that samples, bins and
// compartments pool by adding; the flux model's assumptions are checked from them.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

namespace granclock {

// The sums kept of one (compartment, species, height bin), in this order.
// clang-format off
enum ProfileMoment : std::size_t {
    kMomentCount,                       // centres in the bin
    kMomentVx, kMomentVy, kMomentVz,    // sum of v_alpha
    kMomentVx2, kMomentVy2, kMomentVz2, // sum of v_alpha^2
    kMomentVx4, kMomentVy4, kMomentVz4, // sum of v_alpha^4
    kMomentAbsVx,                       // sum of |v_x|: what carries centres through the hole
};
// clang-format on
inline constexpr std::size_t kProfileMoments = 11;
inline constexpr std::array<std::string_view, kProfileMoments> kProfileMomentNames{
    "count", "vx", "vy", "vz", "vx2", "vy2", "vz2", "vx4", "vy4", "vz4", "abs_vx"};

// The sums of one bin, or of any pool of bins and samples (they add).
struct MomentSums {
    std::array<double, kProfileMoments> sum{};

    void add_velocity(const std::array<double, 3>& v) {
        sum[kMomentCount] += 1;
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const double v2 = v[axis] * v[axis];
            sum[kMomentVx + axis] += v[axis];
            sum[kMomentVx2 + axis] += v2;
            sum[kMomentVx4 + axis] += v2 * v2;
        }
        sum[kMomentAbsVx] += std::abs(v[0]);
    }
    MomentSums& operator+=(const MomentSums& other) {
        for (std::size_t k = 0; k < kProfileMoments; ++k)
            sum[k] += other.sum[k];
        return *this;
    }
    double count() const { return sum[kMomentCount]; }
    // m <(v_alpha - <v_alpha>)^2>: the granular temperature along one axis (k_B = 1); NaN
    // for fewer than two centres, whose spread says nothing.
    double temperature(std::size_t axis, double mass) const {
        const double n = count();
        if (n < 2) return std::numeric_limits<double>::quiet_NaN();
        const double mean = sum[kMomentVx + axis] / n;
        return mass * (sum[kMomentVx2 + axis] / n - mean * mean);
    }
    // The mean over the three axes.
    double temperature(double mass) const {
        return (temperature(0, mass) + temperature(1, mass) + temperature(2, mass)) / 3;
    }
    double mean_abs_vx() const { return sum[kMomentAbsVx] / count(); }
    // <v^4> / <v^2>^2 of one component, about zero (3 for a Maxwellian at rest).
    double kurtosis(std::size_t axis) const {
        const double n = count();
        if (n < 2) return std::numeric_limits<double>::quiet_NaN();
        const double v2 = sum[kMomentVx2 + axis] / n;
        return sum[kMomentVx4 + axis] / n / (v2 * v2);
    }
};

// A sample's bins are stored as one block of doubles.
static_assert(sizeof(MomentSums) == kProfileMoments * sizeof(double));

// One profile sample: bins[(side * 2 + species) * bin_count + bin], bin b covering
// heights [b, b + 1) * bin_height from z = 0.
struct ProfileSample {
    double time = 0;
    std::vector<MomentSums> bins;
};

inline std::size_t profile_index(std::size_t side, std::size_t species, std::size_t bin,
                                 std::size_t bin_count) {
    return (side * 2 + species) * bin_count + bin;
}

} // namespace granclock
