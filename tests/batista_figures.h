// The printed values of Batista (2008) Figs. 2, 3, 6, 7 and 8, at their
// printed precision, with the corrections of ERRATA.md. The five forms'
// defaults are the paper's example, so each value is checked at the
// defaults: by tests/test_batista.cpp as an output of evaluate, by
// tests/test_derivation_batista.cpp as a cell of the derivation.
#pragma once

namespace crashspeed::testing {

struct FigureValue {
    const char* name;  // the test row
    const char* form;
    const char* output;  // the output of evaluate that shows it; nullptr: a derivation cell only
    const char* cell;    // the derivation's cell; nullptr: an output only
    double printed;
    double tolerance;
    double outputPerPrinted = 1;  // 3.6: printed in m/s, the output is in km/h
};

inline constexpr double kTwoDecimals = 0.005;
inline constexpr double kMs = 3.6;  // km/h per m/s

inline constexpr FigureValue kFigureValues[] = {
    // Fig. 2; vy corrected by erratum B2.
    {"fig2-v0-kmh", "throw-analysis", "v0", "v0", 42.66, kTwoDecimals},
    {"fig2-v0-ms", "throw-analysis", "v0", "v0_ms", 11.85, kTwoDecimals, kMs},
    {"fig2-t1", "throw-analysis", "t1", "t1", 0.90, kTwoDecimals},
    {"fig2-s1-erratum-B1", "throw-analysis", "s1", "s1", 9.90, kTwoDecimals},
    {"fig2-t0+t1", "throw-analysis", "t_ground", "t_ground", 1.10, kTwoDecimals},
    {"fig2-s0+s1", "throw-analysis", "s_ground", "s_ground", 11.90, kTwoDecimals},
    {"fig2-vx", "throw-analysis", "vx", "vx", 38.49, kTwoDecimals},
    {"fig2-vy-erratum-B2", "throw-analysis", "vy", "vy", -19.79, kTwoDecimals},
    {"fig2-vxp-ms", "throw-analysis", "vxp", "vxp_ms", 7.39, kTwoDecimals, kMs},
    {"fig2-vxp-kmh", "throw-analysis", "vxp", "vxp", 26.61, kTwoDecimals},
    {"fig2-t2", "throw-analysis", "t2", "t2", 1.11, kTwoDecimals},
    {"fig2-s2", "throw-analysis", "s2", "s2", 4.11, kTwoDecimals},
    {"fig2-tp", "throw-analysis", "tp", "tp", 2.21, kTwoDecimals},
    {"fig2-sp", "throw-analysis", "sp", "sp", 16.00, kTwoDecimals},
    // Fig. 3; the sensitivity of μ corrected by erratum B6, the spread by B7.
    {"fig3-v0-ms", "throw-reconstruction", "v0", "v0_ms", 11.85, kTwoDecimals, kMs},
    {"fig3-v0-kmh", "throw-reconstruction", "v0", "v0", 42.66, kTwoDecimals},
    {"fig3-vc0", "throw-reconstruction", "vc0", "vc0", 49.99, kTwoDecimals},
    {"fig3-f_h", "throw-reconstruction", "sens_h", "sens_h", -0.022, 0.0005},
    {"fig3-f_sp", "throw-reconstruction", "sens_sp", "sens_sp", 0.597, 0.0005},
    {"fig3-f_s0", "throw-reconstruction", "sens_s0", "sens_s0", -0.075, 0.0005},
    {"fig3-f_p", "throw-reconstruction", "sens_p", "sens_p", 0.056, 0.0005},
    {"fig3-f_theta", "throw-reconstruction", "sens_theta", "sens_theta", -0.075, 0.0005},
    {"fig3-f_mu-erratum-B6", "throw-reconstruction", "sens_mu", "sens_mu", 0.272, 0.0005},
    {"fig3-cv-erratum-B7", "throw-reconstruction", "cv", "cv", 0.0667, 0.00005},
    {"fig3-min-erratum-B7", "throw-reconstruction", "vc0_min", "vc0_min", 46.66, kTwoDecimals},
    {"fig3-max-erratum-B7", "throw-reconstruction", "vc0_max", "vc0_max", 53.33, kTwoDecimals},
    // Fig. 6.
    {"fig6-theta", "throw-searle", "theta_min", "theta_min", 30.96, kTwoDecimals},
    {"fig6-theta-crit", "throw-searle", "theta_crit", "theta_crit", 61.93, kTwoDecimals},
    {"fig6-v0min-ms", "throw-searle", "v0_min", "v0_min_ms", 11.45, kTwoDecimals, kMs},
    {"fig6-v0min-kmh", "throw-searle", "v0_min", "v0_min", 41.21, kTwoDecimals},
    {"fig6-vc0min", "throw-searle", "vc0_min", "vc0_min", 48.30, kTwoDecimals},
    {"fig6-v0max-ms", "throw-searle", "v0_max", "v0_max_ms", 13.35, kTwoDecimals, kMs},
    {"fig6-v0max-kmh", "throw-searle", "v0_max", "v0_max", 48.06, kTwoDecimals},
    {"fig6-vc0max", "throw-searle", "vc0_max", "vc0_max", 56.32, kTwoDecimals},
    // Fig. 7; its "Solve quadratic" block from the corrected (38) (erratum B3).
    {"fig7-s1", "throw-flight", "s1", "s1", 9.90, kTwoDecimals},
    {"fig7-A", "throw-flight", nullptr, "A", -64.72, kTwoDecimals},
    {"fig7-B", "throw-flight", nullptr, "B", 238.4, 0.05},
    {"fig7-C", "throw-flight", nullptr, "C", -63.15, kTwoDecimals},
    {"fig7-D", "throw-flight", nullptr, "D", 40484, 0.5},
    {"fig7-tan-theta", "throw-flight", nullptr, "tan_theta", 0.2873, 0.00005},
    {"fig7-theta", "throw-flight", "theta", "theta", 16.03, kTwoDecimals},
    {"fig7-v0-ms", "throw-flight", "v0", "v0_r1", 11.85, kTwoDecimals, kMs},
    {"fig7-v0-kmh", "throw-flight", "v0", "v0", 42.65, kTwoDecimals},
    {"fig7-vc0", "throw-flight", "vc0", "vc0", 49.99, kTwoDecimals},
    // Erratum B17: the other root, 3.396, fed into Fig. 2's analysis, stops at
    // landing (v_x+ = −7.38 m/s, docs/formulas.md) and ends the throw at
    // 11.90 m: it is extraneous, and the output theta_alt is null
    // (test_batista fig7OtherRootIsExtraneous).
    {"fig7-other-root-erratum-B17", "throw-flight", nullptr, "tan_theta_2", 3.396, 0.0005},
    {"fig7-other-root-vxp-erratum-B17", "throw-flight", nullptr, "vxp_ms_r2", -7.38, kTwoDecimals},
    {"fig7-other-root-sp-erratum-B17", "throw-flight", nullptr, "sp_r2", 11.90, kTwoDecimals},
    {"fig7-used-root-sp", "throw-flight", nullptr, "sp_r1", 16.00, kTwoDecimals},
    // Fig. 8: its "Solve quartic" block (erratum B5) and its results, labels
    // corrected by erratum B14.
    {"fig8-s1", "throw-flight-searle", "s1", nullptr, 9.90, kTwoDecimals},
    {"fig8-a0-erratum-B5", "throw-flight-searle", nullptr, "a0", 96.432, 0.0005},
    {"fig8-a1-erratum-B5", "throw-flight-searle", nullptr, "a1", 83.379, 0.0005},
    {"fig8-a2-erratum-B5", "throw-flight-searle", nullptr, "a2", -340.03, kTwoDecimals},
    {"fig8-a3-erratum-B5", "throw-flight-searle", nullptr, "a3", -99.674, 0.0005},
    {"fig8-a4-erratum-B5", "throw-flight-searle", nullptr, "a4", 95.12, kTwoDecimals},
    {"fig8-mu-newton", "throw-flight-searle", "mu_min", "mu_1", 0.4278, 0.00005},
    {"fig8-mu", "throw-flight-searle", "mu_min", "mu_min", 0.43, kTwoDecimals},
    {"fig8-theta", "throw-flight-searle", "theta_min", "theta_min", 23.16, kTwoDecimals},
    {"fig8-v0min-ms", "throw-flight-searle", "v0_min", "v0_q1", 10.67, kTwoDecimals, kMs},
    {"fig8-v0min-kmh", "throw-flight-searle", "v0_min", "v0_min", 38.43, kTwoDecimals},
    {"fig8-vc0min", "throw-flight-searle", "vc0_min", "vc0_min", 45.04, kTwoDecimals},
    {"fig8-vc0max-ms-erratum-B14", "throw-flight-searle", "vc0_max", "vc0_max_ms", 13.61, kTwoDecimals, kMs},
    {"fig8-vc0max-erratum-B14", "throw-flight-searle", "vc0_max", "vc0_max", 48.99, kTwoDecimals},
    {"fig8-mu-horizontal", "throw-flight-searle", "mu_horizontal", "mu_minus", 1.99, kTwoDecimals},
    {"fig8-v0max-horizontal-ms", "throw-flight-searle", "v0_max_horizontal", "v0_h1", 22.07, kTwoDecimals, kMs},
    {"fig8-v0max-horizontal", "throw-flight-searle", "v0_max_horizontal", "v0_max_horizontal", 79.44, kTwoDecimals},
    {"fig8-vc0max-horizontal", "throw-flight-searle", "vc0_max_horizontal", "vc0_max_horizontal", 93.1076, 0.00005},
};

} // namespace crashspeed::testing
