// Contact times as roots of low-degree polynomials in time. A contact between a
// sphere and a fixed point or line under gravity is a quartic; between two spheres,
// or a sphere and a plane, a quadratic.
#pragma once

#include <array>
#include <limits>

namespace granclock::detail {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// p(t) = c[0] + c[1] t + ... + c[degree] t^degree, degree <= 4.
struct Polynomial {
    std::array<double, 5> c{};
    int degree = 0;

    double operator()(double t) const {
        double value = c[degree];
        for (int k = degree - 1; k >= 0; --k)
            value = value * t + c[k];
        return value;
    }
    Polynomial derivative() const;
};

// Sum of the squares of polynomials (each of degree <= 2): |d(t)|^2 for a distance vector.
Polynomial squared_norm(const Polynomial* parts, int count);

// The first time in [t_begin, t_end] at which `gap` (a squared distance minus the squared
// contact distance) turns from positive to non-positive: the first contact. If the gap is
// already closed at t_begin and closing further, that is t_begin; if it is closed but
// opening (just after a collision), the contact at t_begin is not counted. kNever if none.
// Every real root is bracketed between critical points, so grazing contacts are neither
// skipped nor invented beyond round-off.
double first_contact(const Polynomial& gap, double t_begin, double t_end);

} // namespace granclock::detail
