// The cells of the container for neighbour search: columns of one width along x and y,
// layers along z that are thin over the dense bed at the floor and taller in the dilute
// gas above, where they save crossings. Every cell is at least the largest contact
// distance, so a sphere's partners lie in its cell or the 26 around it. A ring of empty
// ghost cells pads the grid, so the neighbour scans use fixed index offsets and no
// bounds checks.
#pragma once

#include "granclock/system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granclock::detail {

class CellGrid {
  public:
    // `size`: the columns' width and the bed's layer height; `bed_top`: the height up to
    // which the layers keep that height before they grow.
    CellGrid(const Container& c, double size, double bed_top) {
        // An even count along x puts the divider on a cell boundary.
        count_[0] = std::max(2, 2 * static_cast<int>(std::floor(c.compartment_width / size)));
        count_[1] = std::max(1, static_cast<int>(std::floor(c.depth / size)));
        width_ = {c.length() / count_[0], c.depth / count_[1]};
        for (int axis = 0; axis < 2; ++axis)
            for (int k = 0; k <= count_[axis]; ++k)
                faces_[axis].push_back(k * width_[axis]);
        faces_[2] = layer_faces(c.height, size, bed_top);
        count_[2] = static_cast<int>(faces_[2].size()) - 1;
        stride_ = {1, count_[0] + 2, (count_[0] + 2) * (count_[1] + 2)};
        make_offsets();
    }

    int count(int axis) const { return count_[axis]; }
    double low(int axis, int c) const { return faces_[axis][c]; }
    double high(int axis, int c) const { return faces_[axis][c + 1]; }
    // Cells including the ghost ring, for arrays indexed by index().
    std::size_t padded_size() const {
        return static_cast<std::size_t>(stride_[2]) * (count_[2] + 2);
    }
    int index(const std::array<int, 3>& c) const {
        return (c[0] + 1) * stride_[0] + (c[1] + 1) * stride_[1] + (c[2] + 1) * stride_[2];
    }
    // The cell holding a point, points outside taken to the nearest cell.
    std::array<int, 3> coords_of(const double* x) const {
        std::array<int, 3> c;
        for (int axis = 0; axis < 2; ++axis)
            c[axis] = std::clamp(static_cast<int>(std::floor(x[axis] / width_[axis])), 0,
                                 count_[axis] - 1);
        const auto above = std::upper_bound(faces_[2].begin(), faces_[2].end(), x[2]);
        c[2] = std::clamp(static_cast<int>(above - faces_[2].begin()) - 1, 0, count_[2] - 1);
        return c;
    }

    // Index offsets of a cell's 27 neighbours, itself included.
    const std::array<int, 27>& neighbourhood() const { return neighbourhood_; }
    // After entering a cell through one of its faces (2 * axis + 1 when moving up): the
    // 9 cells of the far slab, the only ones that just came into reach.
    const std::array<int, 9>& far_slab(int face) const { return far_slab_[face]; }

  private:
    // Thin layers over the bed, then each 1.5 times the last, up to 3 bed layers; the
    // last layer takes what is left up to the ceiling (measured on the default and the
    // clustered scene; see the engine benchmark's cell figures).
    static std::vector<double> layer_faces(double height, double size, double bed_top) {
        std::vector<double> faces{0.0};
        double layer = size;
        while (faces.back() + layer <= height) {
            faces.push_back(faces.back() + layer);
            if (faces.back() >= bed_top) layer = std::min(1.5 * layer, 3 * size);
        }
        if (faces.size() == 1) faces.push_back(height);
        faces.back() = height;
        return faces;
    }

    void make_offsets() {
        int k = 0;
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    neighbourhood_[k++] = dx * stride_[0] + dy * stride_[1] + dz * stride_[2];
        // In the neighbourhood's order, so that ties between contacts go the same way.
        std::array<int, 6> filled{};
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const std::array<int, 3> d{dx, dy, dz};
                    for (int face = 0; face < 6; ++face)
                        if (d[face / 2] == (face % 2 == 1 ? 1 : -1))
                            far_slab_[face][filled[face]++] =
                                dx * stride_[0] + dy * stride_[1] + dz * stride_[2];
                }
    }

    std::array<int, 3> count_{};
    std::array<double, 2> width_{};
    std::array<std::vector<double>, 3> faces_;
    std::array<int, 3> stride_{};
    std::array<int, 27> neighbourhood_{};
    std::array<std::array<int, 9>, 6> far_slab_{};
};

} // namespace granclock::detail
