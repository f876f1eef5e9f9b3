// Real roots of real polynomials: closed form for quadratics, and for higher
// degrees the extrema (roots of the derivative, recursively) bracket every
// real root, refined by safeguarded Newton steps.
#include "polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crashspeed {

namespace {
constexpr int kMaxDegree = 16;  // fixed-capacity arrays: no heap allocation
}

double evaluatePolynomial(const std::vector<double>& descending, double x) {
    double value = 0;
    for (double c : descending) {
        value = value * x + c;
    }
    return value;
}

namespace {

double horner(const double* c, int n, double x) {
    double value = c[0];
    for (int i = 1; i <= n; ++i) {
        value = value * x + c[i];
    }
    return value;
}

// The root of c (degree n, derivative d) in [lo, hi], where c has strictly
// opposite signs at the ends (flo at lo), from the first guess x: Newton
// steps while they stay inside the shrinking bracket, bisection otherwise,
// to the last bit.
double bracketedRoot(const double* c, const double* d, int n, double lo, double hi, double flo, double x) {
    if (!(x > lo && x < hi)) {
        x = 0.5 * (lo + hi);
    }
    for (int iteration = 0; iteration < 300; ++iteration) {
        const double fx = horner(c, n, x);
        if (fx == 0.0) {
            return x;
        }
        ((fx < 0) == (flo < 0) ? lo : hi) = x;
        const double slope = horner(d, n - 1, x);
        double next = slope != 0.0 ? x - fx / slope : 0.5 * (lo + hi);
        const bool inside = next > lo && next < hi;
        if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(x)) {
            return inside ? next : x;  // Newton has converged: what is left is rounding noise
        }
        if (!inside) {  // outside, or NaN: bisect
            next = 0.5 * (lo + hi);
            if (!(next > lo && next < hi)) {
                return x;  // lo and hi are neighbouring doubles
            }
        }
        x = next;
    }
    return x;
}

// A complex pair x ± iδ with δ ≤ 1e-7·max(1, |x|) counts as a double real
// root (the tolerance the eigenvalue method used). Near an extremum x of
// value f and half-curvature a, c ≈ a (t − x)² + f, so δ² = f / a.
bool touchesZero(double x, double f, double a) {
    const double tolerance = 1e-7 * std::max(1.0, std::abs(x));
    return f == 0.0 || (f * a > 0 && f / a <= tolerance * tolerance);
}

// The real roots of c[0] xⁿ + … + c[n] (c[0] ≠ 0), ascending, into out.
// Degree 2 in closed form; above, the extrema (the derivative's real roots,
// recursively) cut the line into monotone pieces, and each piece whose ends
// differ in sign holds one simple root. A multiple root is an extremum that
// touches zero (touchesZero), counted once more than it is a root of c'.
int realRoots(const double* c, int n, double* out) {
    if (n == 1) {
        out[0] = -c[1] / c[0];
        return 1;
    }
    if (n == 2) {
        const double disc = c[1] * c[1] - 4 * c[0] * c[2];
        const double centre = -c[1] / (2 * c[0]);
        if (disc < 0) {
            if (!touchesZero(centre, -disc / (4 * c[0]), c[0])) {
                return 0;
            }
            out[0] = out[1] = centre;
            return 2;
        }
        // Without cancellation: q = −(b + sign(b)·√disc)/2, roots q/a and c/q.
        const double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
        if (q == 0.0) {
            out[0] = out[1] = 0.0;
            return 2;
        }
        out[0] = q / c[0];
        out[1] = c[2] / q;
        if (out[0] > out[1]) {
            std::swap(out[0], out[1]);
        }
        return 2;
    }
    double d[kMaxDegree] = {};
    for (int i = 0; i < n; ++i) {
        d[i] = c[i] * static_cast<double>(n - i);
    }
    double extrema[3 * kMaxDegree];  // at most 3n − 2 values: a touching extremum counts twice
    int multiplicity[3 * kMaxDegree];  // as a root of the derivative
    int k = 0;
    const int found = realRoots(d, n - 1, extrema);
    for (int j = 0; j < found; ++j) {
        if (k > 0 && extrema[j] == extrema[k - 1]) {
            ++multiplicity[k - 1];
        } else {
            extrema[k] = extrema[j];
            multiplicity[k++] = 1;
        }
    }
    // Every root lies within Cauchy's bound 1 + max |c_i / c_0|.
    double bound = 0;
    for (int i = 1; i <= n; ++i) {
        bound = std::max(bound, std::abs(c[i] / c[0]));
    }
    bound = 2 * (1 + bound);
    // The value and half-curvature c''/2 at each extremum.
    double value[3 * kMaxDegree];
    double half[3 * kMaxDegree];
    for (int j = 0; j < k; ++j) {
        value[j] = horner(c, n, extrema[j]);
        double a = 0;
        for (int i = 0; i < n - 1; ++i) {
            a = a * extrema[j] + c[i] * static_cast<double>((n - i) * (n - i - 1)) / 2;
        }
        half[j] = a;
    }
    // A first guess next to an extremum: where its parabola crosses zero.
    const auto nearExtremum = [&](int j, double side) {
        const double t = -value[j] / half[j];
        return t > 0 ? extrema[j] + side * std::sqrt(t) : extrema[j];
    };
    double left = k > 0 ? std::min(-bound, extrema[0] - 1) : -bound;
    double fLeft = horner(c, n, left);
    int count = 0;
    for (int j = 0; j <= k; ++j) {
        const double right = j < k ? extrema[j] : std::max(bound, k > 0 ? extrema[k - 1] + 1 : bound);
        const double fRight = j < k ? value[j] : horner(c, n, right);
        if ((fLeft < 0 && fRight > 0) || (fLeft > 0 && fRight < 0)) {
            // Start from the extremum nearer zero (its parabola's crossing).
            double guess = 0.5 * (left + right);
            if (j < k && (j == 0 || std::abs(fRight) <= std::abs(fLeft))) {
                guess = nearExtremum(j, -1);
            } else if (j > 0) {
                guess = nearExtremum(j - 1, +1);
            }
            out[count++] = bracketedRoot(c, d, n, left, right, fLeft, guess);
        }
        if (j < k && touchesZero(right, fRight, half[j])) {
            for (int m = 0; m <= multiplicity[j]; ++m) {  // a root of c' of multiplicity m is one of c of m + 1
                out[count++] = right;
            }
        }
        left = right;
        fLeft = fRight;
    }
    return count;
}

} // namespace

std::vector<double> realPolynomialRoots(const std::vector<double>& descending) {
    std::size_t first = 0;
    while (first < descending.size() && descending[first] == 0.0) {
        ++first;
    }
    const int n = static_cast<int>(descending.size() - first) - 1;
    if (n < 1 || n > kMaxDegree) {
        return {};
    }
    double roots[3 * kMaxDegree];
    const int count = realRoots(descending.data() + first, n, roots);
    return {roots, roots + count};
}

} // namespace crashspeed
