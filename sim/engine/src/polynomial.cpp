#include "polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::detail {

Polynomial Polynomial::derivative() const {
    Polynomial d;
    d.degree = degree > 0 ? degree - 1 : 0;
    for (int k = 1; k <= degree; ++k)
        d.c[k - 1] = k * c[k];
    return d;
}

Polynomial squared_norm(const Polynomial* parts, int count) {
    Polynomial sum;
    sum.degree = 0;
    for (int i = 0; i < count; ++i) {
        const Polynomial& p = parts[i];
        for (int a = 0; a <= p.degree; ++a)
            for (int b = 0; b <= p.degree; ++b)
                sum.c[a + b] += p.c[a] * p.c[b];
        sum.degree = std::max(sum.degree, 2 * p.degree);
    }
    return sum;
}

namespace {

// The root of p in [lo, hi] where p(lo) and p(hi) have opposite signs and p is monotone:
// Newton steps kept inside a shrinking bracket (bisection when a step leaves it).
double refine_root(const Polynomial& p, const Polynomial& dp, double lo, double hi, double p_lo) {
    double t = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 100; ++iteration) {
        const double value = p(t);
        if (value == 0) return t;
        if ((value > 0) == (p_lo > 0))
            lo = t;
        else
            hi = t;
        const double slope = dp(t);
        double next = slope != 0 ? t - value / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t)) || hi - lo <= 0) return next;
        t = next;
    }
    return t;
}

// All real roots of p strictly inside (lo, hi), ascending; returns their number (<= 4).
int real_roots(const Polynomial& p, double lo, double hi, double* roots) {
    if (p.degree == 0) return 0;
    if (p.degree == 1) {
        if (p.c[1] == 0) return 0;
        const double t = -p.c[0] / p.c[1];
        if (t > lo && t < hi) {
            roots[0] = t;
            return 1;
        }
        return 0;
    }
    // p is monotone between consecutive critical points.
    const Polynomial dp = p.derivative();
    double breaks[6];
    int n_breaks = 0;
    breaks[n_breaks++] = lo;
    n_breaks += real_roots(dp, lo, hi, breaks + n_breaks);
    breaks[n_breaks++] = hi;

    int count = 0;
    for (int k = 0; k + 1 < n_breaks; ++k) {
        const double a = breaks[k], b = breaks[k + 1];
        const double pa = p(a), pb = p(b);
        if (pb == 0 && b < hi) {
            roots[count++] = b;
        } else if ((pa < 0 && pb > 0) || (pa > 0 && pb < 0)) {
            roots[count++] = refine_root(p, dp, a, b, pa);
        }
    }
    return count;
}

} // namespace

double first_contact(const Polynomial& gap, double t_begin, double t_end) {
    if (!(t_end > t_begin)) return kNever;
    const Polynomial slope = gap.derivative();
    if (gap(t_begin) <= 0 && slope(t_begin) < 0) return t_begin;

    // Walk the monotone pieces; the first piece that goes from open to closed holds it.
    double breaks[6];
    int n_breaks = 0;
    breaks[n_breaks++] = t_begin;
    n_breaks += real_roots(slope, t_begin, t_end, breaks + n_breaks);
    breaks[n_breaks++] = t_end;
    for (int k = 0; k + 1 < n_breaks; ++k) {
        const double a = breaks[k], b = breaks[k + 1];
        const double ga = gap(a), gb = gap(b);
        if (ga > 0 && gb <= 0) return gb == 0 ? b : refine_root(gap, slope, a, b, ga);
    }
    return kNever;
}

} // namespace granclock::detail
