// A hash grid of spheres for overlap checks in O(1) per sphere: the placement of a first
// state and the check of a loaded one share it.
#pragma once

#include "granclock/system.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace granclock::detail {

class SphereGrid {
  public:
    // `cell` at least the largest contact distance, so that neighbours are one cell away.
    SphereGrid(double cell, const System& system, const std::vector<std::uint8_t>& species,
               const std::vector<double>& position)
        : cell_(cell), system_(system), species_(species), position_(position) {}

    // The first sphere of the grid that a sphere of `radius` at p overlaps by more than
    // `slack` (a fraction of the contact distance); -1 when none.
    int overlapping(const double* p, double radius, double slack) const {
        const auto [cx, cy, cz] = cell_of(p);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto found = cells_.find(key(cx + dx, cy + dy, cz + dz));
                    if (found == cells_.end()) continue;
                    for (int j : found->second)
                        if (overlap(p, radius, j, slack)) return j;
                }
        return -1;
    }

    // Sphere `index` of the arrays, now placed.
    void insert(int index) {
        const auto [cx, cy, cz] = cell_of(&position_[3 * index]);
        cells_[key(cx, cy, cz)].push_back(index);
    }

  private:
    bool overlap(const double* p, double radius, int j, double slack) const {
        const double* q = &position_[3 * j];
        const double sigma = radius + system_.species[species_[j]].radius;
        const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                          (p[2] - q[2]) * (p[2] - q[2]);
        return d2 < sigma * sigma * (1 - slack);
    }
    std::array<long, 3> cell_of(const double* p) const {
        return {static_cast<long>(std::floor(p[0] / cell_)),
                static_cast<long>(std::floor(p[1] / cell_)),
                static_cast<long>(std::floor(p[2] / cell_))};
    }
    static long key(long x, long y, long z) {
        return (x * 73856093L) ^ (y * 19349663L) ^ (z * 83492791L);
    }

    double cell_;
    const System& system_;
    const std::vector<std::uint8_t>& species_;
    const std::vector<double>& position_;
    std::unordered_map<long, std::vector<int>> cells_;
};

} // namespace granclock::detail
