// Real roots of real polynomials (the quartic (45) of throw-flight-searle).
#pragma once

#include <vector>

namespace crashspeed {

// The real roots of c[0] xⁿ + c[1] xⁿ⁻¹ + … + c[n] (leading zeros dropped,
// degree 16 at most: empty beyond), ascending, each to the last bits. A
// multiple root (an extremum touching zero, or a complex pair whose
// imaginary part is below 1e-7·max(1, |x|)) is listed as often as it counts.
std::vector<double> realPolynomialRoots(const std::vector<double>& descending);

// Horner evaluation.
double evaluatePolynomial(const std::vector<double>& descending, double x);

} // namespace crashspeed
