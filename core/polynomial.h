// Roots of real polynomials via the eigenvalues of the companion matrix (Eigen).
#pragma once

#include <complex>
#include <vector>

namespace crashspeed {

// All complex roots of c[0] xⁿ + c[1] xⁿ⁻¹ + … + c[n] (leading zeros dropped),
// degree 16 at most (empty beyond).
std::vector<std::complex<double>> polynomialRoots(const std::vector<double>& descending);

// The real roots, polished with Newton steps and sorted ascending.
std::vector<double> realPolynomialRoots(const std::vector<double>& descending);

// Horner evaluation.
double evaluatePolynomial(const std::vector<double>& descending, double x);

} // namespace crashspeed
