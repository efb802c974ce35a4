#include "polynomial.hpp"

#include <catch2/catch.hpp>

using granclock::detail::first_contact;
using granclock::detail::kNever;
using granclock::detail::Polynomial;

namespace {
// (t - a)(t - b)(t - c)(t - d) expanded.
Polynomial quartic_with_roots(double a, double b, double c, double d) {
    Polynomial p{{1}, 0};
    for (double root : {a, b, c, d}) {
        Polynomial next{{}, p.degree + 1};
        for (int k = 0; k <= p.degree; ++k) {
            next.c[k + 1] += p.c[k];
            next.c[k] -= root * p.c[k];
        }
        p = next;
    }
    return p;
}
} // namespace

TEST_CASE("first_contact finds the first root where the gap closes", "[polynomial]") {
    // Positive before 1, negative in (1, 2), positive in (2, 3), negative in (3, 4).
    const Polynomial p = quartic_with_roots(1, 2, 3, 4);
    CHECK(first_contact(p, 0, 10) == Approx(1).epsilon(1e-14));
    CHECK(first_contact(p, 1.5, 10) == Approx(3).epsilon(1e-14)); // opening at 1.5: next closing
    CHECK(first_contact(p, 0, 0.9) == kNever);                    // beyond the horizon
}

TEST_CASE("first_contact separates grazing from near misses", "[polynomial]") {
    // (t - 1)^2 + s: a double root at t = 1 when s = 0.
    for (double s : {1e-9, -1e-9}) {
        const Polynomial p{{1 + s, -2, 1}, 2};
        const double t = first_contact(p, 0, 5);
        if (s > 0)
            CHECK(t == kNever);
        else
            CHECK(t == Approx(1).margin(1e-4));
    }
    const Polynomial tangent = quartic_with_roots(2, 2, 5, 6); // touches zero at t = 2
    CHECK(first_contact(tangent, 0, 10) == Approx(2).margin(1e-6));
}

TEST_CASE("first_contact: a closed gap counts only while it keeps closing", "[polynomial]") {
    const Polynomial closing{{-1e-12, -1}, 1};
    CHECK(first_contact(closing, 0, 1) == 0.0);
    const Polynomial opening{{-1e-12, 1, -1}, 2}; // just after a collision, then closes at ~1
    CHECK(first_contact(opening, 0, 5) == Approx(1.0).epsilon(1e-9));
}
