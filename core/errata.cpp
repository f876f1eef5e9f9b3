#include "errata.h"

#include "tr.h"

namespace crashspeed {

const std::vector<Erratum>& errata() {
    static const std::vector<Erratum> all = {
        {"B1", CS_TR("Batista (2008) eq. (10)"),
         CS_TR("s1 = v0 cosθ t1 + g sinα t1²/2"),
         CS_TR("s1 = v0 cosθ t1 − g sinα t1²/2, as eq. (8) gives; Fig. 2's s1 = 9.90 m needs the minus sign")},
        {"B2", CS_TR("Batista (2008) Fig. 2, vy"),
         CS_TR("vy = 10.78 km/h"),
         CS_TR("vy = v0 sinθ − g cosα t1 = −19.79 km/h (−5.498 m/s), which Fig. 2's own vxp = 7.39 m/s needs")},
        {"B3", CS_TR("Batista (2008) eq. (38)"),
         CS_TR("(s1 p + h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(1+p²)(sP − s0 − μh)"),
         CS_TR("(s1 + p h)²(1 + μ tanθ)² = 4(p+μ)(s1 tanθ + h)(1 − p tanθ)(sP − s0 − μh), from equating eqs. (36) and (23)")},
        {"B4", CS_TR("Batista (2008) eq. (42)"),
         CS_TR("B_θ contains a stray factor h"),
         CS_TR("the coefficients are derived from the corrected eq. (38); eq. (43) follows from it at θ = 0")},
        {"B5", CS_TR("Batista (2008) eqs. (45)–(46)"),
         CS_TR("coefficients of the quartic partly garbled"),
         CS_TR("the quartic is the corrected eq. (38) with tanθ = μ, expanded (Fig. 8: a0..a4 = 96.432, 83.379, −340.03, −99.674, 95.12)")},
        {"B6", CS_TR("Batista (2008) eq. (55)"),
         CS_TR("f_μ = {μ[sP−s0−(2μ+p)h] − [(2μ+p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)]"),
         CS_TR("f_μ = μ{[sP−s0−(2μ+p)h] − [(μ+2p)(sP−s0) − pμh] tanθ} / [2(μ+p)(sP−s0−μh)(1+μ tanθ)], which equals the finite-difference derivative of eq. (21)")},
        {"B7", CS_TR("Batista (2008) Fig. 3"),
         CS_TR("f_μ = 0.213, COV out 0.065, vc0 min/max 46.77 / 53.22 km/h"),
         CS_TR("f_μ = 0.272, c_v = 0.0667, vc0 min/max 46.66 / 53.33 km/h (consequence of B6)")},
        {"B8", CS_TR("Batista (2008) eq. (49)"),
         CS_TR("c_v = sqrt(Σ (f_k c_k)²) / f"),
         CS_TR("c_v = sqrt(Σ (f_k c_k)²): the sensitivity coefficients f_k are already relative")},
        {"B9", CS_TR("Batista (2008) Table 1 caption"),
         CS_TR("s0 = 2 m, η = 0.95, h = 1.1 m"),
         CS_TR("the table is reproduced by s0 = 1 m, η = 1.0, h = 1.0 m (μ = 0.6, p = 0, mc = 1542 kg, mp = 80 kg)")},
        {"B10", CS_TR("Batista (2008) Table 2 caption"),
         CS_TR("mc = 1500 kg"),
         CS_TR("the table is reproduced by mc = 1460 kg, mp = 80 kg, η = 1.0, h = 1 m, s0 = 1 m, p = 0")},
        {"B11", CS_TR("Batista (2008) Table 6"),
         CS_TR("—"),
         CS_TR("reproduced exactly as captioned")},
        {"B12", CS_TR("Batista (2008) Table 7 caption"),
         CS_TR("h = 1.1 m"),
         CS_TR("the table is reproduced with h = 1.0 m")},
        {"B13", CS_TR("Batista (2008) Table 8 row 1"),
         CS_TR("μ = 0.37, 22.95 / 24.48 km/h"),
         CS_TR("the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h")},
        {"B14", CS_TR("Batista (2008) Fig. 8 labels"),
         CS_TR("“vc0 max 13.61 m/s, 48.99 km/h” labelled as a launch speed"),
         CS_TR("that row is the vehicle impact speed maximum vc0_max = 48.99 km/h, from eq. (30) with the quartic's μ")},
        {"B15", CS_TR("Batista (2008) §2.1"),
         CS_TR("g = 9.8 m/s²"),
         CS_TR("the spreadsheets use g = 9.81 m/s², the default of the throw forms")},
        {"B16", CS_TR("Batista (2008) eq. (23), as transcribed"),
         CS_TR("v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)] / [(1 + μ tanθ)√(1 + p²)]"),
         CS_TR("v_P0 = √[2g(p + μ)(1 + tan²θ)(sP − s0 − μh)/√(1 + p²)] / (1 + μ tanθ), which equals eq. (21) since sinα + μ cosα = (p + μ)/√(1 + p²); Fig. 3's v0 = 11.85 m/s needs it (the printed form gives 11.83 m/s)")},
        {"B17", CS_TR("Batista (2008) §3.2, eqs. (38)–(40)"),
         CS_TR("“the above relation is reduced to a quadratic equation”: both roots of (39) implied valid"),
         CS_TR("(38) equates (36) with (21), whose closed form squares v_x+ of eq. (12): a root with v_x+ < 0 (the pedestrian would stop at landing) is extraneous and rejected, for (39), the quartic (45) and (43) alike. At Fig. 7's data the other root tanθ = 3.396 (73.59°, vc0 65.64 km/h) gives sP = 11.90 m through Fig. 2's analysis, not 16 m")},
        {"G1", CS_TR("GB/T 33195-2016 Table A.1 row 6, rider term"),
         CS_TR("m_p·sqrt(2gμ_p)·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h))"),
         CS_TR("m_p·sqrt(2g)·μ_p·cosθ_p·(sqrt(h + s_p/μ_p) − sqrt(h)) (and likewise with sinθ_p): the rider's throw speed of row 9")},
        {"G2", CS_TR("GB/T 33195-2016 Table A.1 row 11"),
         CS_TR("v = sqrt(2gf(sqrt(h + x/f) − sqrt(h))) × 3.6"),
         CS_TR("v = sqrt(2g)·f·(sqrt(h + x/f) − sqrt(h)) × 3.6: as printed the units do not come out as a speed")},
        {"G3", CS_TR("GB/T 33195-2016 Table A.1 rows 3, 4, 7"),
         CS_TR("angles “单位为度 (rad)”"),
         CS_TR("angles are entered in degrees")},
        {"G4", CS_TR("GB/T 33195-2016 Table A.1 row 7"),
         CS_TR("v1 = sqrt(2gφks)·sinθ"),
         CS_TR("used as printed; it ignores the masses, so it is a lower bound for the two-wheeler")},
        {"G5", CS_TR("GB/T 33195-2016 Table A.1 row 14 note"),
         CS_TR("“experimental formula”"),
         CS_TR("11.27 = 3.6·sqrt(9.8): the exact formula of a 45° projectile")},
        {"G6", CS_TR("GB/T 33195-2016 Table A.1 row 5 note"),
         CS_TR("valid for motorcycles of 90–219 kg"),
         CS_TR("outside that range the result is given with a warning")},
        {"G7", CS_TR("GB/T 33195-2016 5.1.2.2"),
         CS_TR("ω′ “千米每小时（rad/s）”"),
         CS_TR("弧度每秒 (rad/s); no formula is affected")},
        {"G8", CS_TR("GB/T 33195-2016 Table B.1 header"),
         CS_TR("garbled header"),
         CS_TR("surface × {dry, wet} × {below 48 km/h, above 48 km/h}")},
        {"G9", CS_TR("GB/T 33195-2016 Table B.3"),
         CS_TR("“丰田” (Toyota) motorcycle models"),
         CS_TR("shown as printed; the source probably means another maker, as Toyota makes no motorcycles")},
    };
    return all;
}

const Erratum* findErratum(std::string_view id) {
    for (const auto& erratum : errata()) {
        if (id == erratum.id) {
            return &erratum;
        }
    }
    return nullptr;
}

} // namespace crashspeed
