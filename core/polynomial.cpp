// The only translation unit that includes Eigen's eigenvalue solver (slow to compile).
#include "polynomial.h"

#include <Eigen/Eigenvalues>

#include <cmath>

#include <algorithm>
#include <cmath>

namespace crashspeed {

namespace {
constexpr int kMaxDegree = 16;  // fixed-capacity matrices: no heap allocation
}

double evaluatePolynomial(const std::vector<double>& descending, double x) {
    double value = 0;
    for (double c : descending) {
        value = value * x + c;
    }
    return value;
}

static double evaluateDerivative(const std::vector<double>& descending, double x) {
    double value = 0;
    const std::size_t n = descending.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        value = value * x + descending[i] * static_cast<double>(n - 1 - i);
    }
    return value;
}

namespace {

// Eigenvalues of the companion matrix of a monic polynomial (coefficients
// c[0..n-1] of x^(n-1) … x^0 after the leading 1). The companion matrix —
// −c_k in the first row, ones on the sub-diagonal — is upper Hessenberg
// already, so its real Schur form is computed from it directly.
template <typename Matrix>
std::vector<std::complex<double>> companionEigenvalues(const double* c, Eigen::Index n) {
    Matrix companion = Matrix::Zero(n, n);
    for (Eigen::Index k = 0; k < n; ++k) {
        companion(0, k) = -c[k];
    }
    for (Eigen::Index k = 1; k < n; ++k) {
        companion(k, k - 1) = 1.0;
    }
    Eigen::RealSchur<Matrix> schur(n);
    schur.computeFromHessenberg(companion, Matrix::Identity(n, n), false);
    std::vector<std::complex<double>> roots;
    if (schur.info() != Eigen::Success) {
        return roots;
    }
    // T is quasi-triangular: 1×1 blocks are real eigenvalues, 2×2 blocks a
    // real or complex pair.
    const Matrix& t = schur.matrixT();
    roots.reserve(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n;) {
        if (i == n - 1 || t(i + 1, i) == 0.0) {
            roots.emplace_back(t(i, i), 0.0);
            ++i;
            continue;
        }
        const double p = 0.5 * (t(i, i) - t(i + 1, i + 1));
        const double q = p * p + t(i + 1, i) * t(i, i + 1);
        const double z = std::sqrt(std::abs(q));
        const double centre = t(i + 1, i + 1) + p;
        if (q >= 0) {
            roots.emplace_back(centre + z, 0.0);
            roots.emplace_back(centre - z, 0.0);
        } else {
            roots.emplace_back(centre, z);
            roots.emplace_back(centre, -z);
        }
        i += 2;
    }
    return roots;
}

} // namespace

std::vector<std::complex<double>> polynomialRoots(const std::vector<double>& descending) {
    std::size_t first = 0;
    while (first < descending.size() && descending[first] == 0.0) {
        ++first;
    }
    if (descending.size() - first < 2) {
        return {};
    }
    const auto n = static_cast<Eigen::Index>(descending.size() - first - 1);
    if (n > kMaxDegree) {
        return {};
    }
    double monic[kMaxDegree];
    for (Eigen::Index k = 0; k < n; ++k) {
        monic[k] = descending[first + 1 + static_cast<std::size_t>(k)] / descending[first];
    }
    // The quartic (45) is the hot case: a fixed 4×4 matrix lets Eigen unroll.
    if (n == 4) {
        return companionEigenvalues<Eigen::Matrix4d>(monic, n);
    }
    return companionEigenvalues<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDegree, kMaxDegree>>(monic, n);
}

std::vector<double> realPolynomialRoots(const std::vector<double>& descending) {
    std::vector<double> real;
    for (const auto& root : polynomialRoots(descending)) {
        const double scale = std::max(1.0, std::abs(root));
        if (std::abs(root.imag()) > 1e-7 * scale) {
            continue;
        }
        double x = root.real();
        for (int i = 0; i < 3; ++i) {  // Newton polish of the eigenvalue
            const double d = evaluateDerivative(descending, x);
            if (d == 0.0) {
                break;
            }
            const double next = x - evaluatePolynomial(descending, x) / d;
            if (!std::isfinite(next) || std::abs(next - x) > 1e-6 * scale) {
                break;
            }
            x = next;
        }
        real.push_back(x);
    }
    std::sort(real.begin(), real.end());
    return real;
}

} // namespace crashspeed
