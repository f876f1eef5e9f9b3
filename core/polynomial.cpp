// The only translation unit that includes Eigen's eigenvalue solver (slow to compile).
#include "polynomial.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace crashspeed {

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

std::vector<std::complex<double>> polynomialRoots(const std::vector<double>& descending) {
    std::size_t first = 0;
    while (first < descending.size() && descending[first] == 0.0) {
        ++first;
    }
    if (descending.size() - first < 2) {
        return {};
    }
    const auto n = static_cast<Eigen::Index>(descending.size() - first - 1);
    const double lead = descending[first];
    // Companion matrix: ones on the sub-diagonal, −c_k / c_0 in the first row.
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index k = 0; k < n; ++k) {
        companion(0, k) = -descending[first + 1 + static_cast<std::size_t>(k)] / lead;
    }
    for (Eigen::Index k = 1; k < n; ++k) {
        companion(k, k - 1) = 1.0;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
    std::vector<std::complex<double>> roots;
    if (solver.info() != Eigen::Success) {
        return roots;
    }
    for (Eigen::Index k = 0; k < n; ++k) {
        roots.push_back(solver.eigenvalues()(k));
    }
    return roots;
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
