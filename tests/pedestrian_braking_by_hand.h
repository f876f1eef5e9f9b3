// The example resources/examples/pedestrian-braking.json worked by hand, for
// the tests of its chain (test_case_chain, test_ui_links): Table A.1 row 9
// and GB/T 33195 5.2 written out, independent of the forms.
#pragma once

#include <cmath>

namespace crashspeed::test {

// Table A.1 row 9, written out: v = √(2g) · μp · (√(h + x/μp) − √h), in m/s.
inline double row9(double mup, double x, double h, double g) {
    return std::sqrt(2 * g) * mup * (std::sqrt(h + x / mup) - std::sqrt(h));
}

// 5.2.1 and 5.2.2 over the example's two segments, braked towards the point
// of impact: v² − v0² = 2as′ with a = −g(φk + i/100) in each, so going back
// from the speed at impact, v_start² = v_end² + 2g(φk + i/100)s per segment.
// Speeds in m/s; the example's k = 1, i = −1 %, s1 = 9.8 m, s2 = 6.4 m.
inline double startOfBraking(double vImpact, double phi1, double phi2, double g = 9.8) {
    const double grade = -1.0 / 100;
    const double v1 = std::sqrt(vImpact * vImpact + 2 * g * (phi2 + grade) * 6.4);
    return std::sqrt(v1 * v1 + 2 * g * (phi1 + grade) * 9.8);
}

} // namespace crashspeed::test
