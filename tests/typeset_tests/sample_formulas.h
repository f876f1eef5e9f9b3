// The formulas of issue #14 in the style the core writes them, for the
// typesetter's tests and its benchmark.
#pragma once

#include <QString>
#include <QStringList>

namespace crashspeed::typeset::samples {

inline QStringList formulas() {
    return {
        QStringLiteral("v_{1} = 105.3\\,x_{1} + \\frac{m_{1}\\sqrt{2\\varphi_{1} g s_{1} k_{1}} - "
                       "m_{2}\\sqrt{2\\varphi_{2} g s_{2} k_{2}}}{m_{1} + m_{2}} \\times 3.6"),
        QStringLiteral("x_{1} = \\frac{y_{10}}{y_{11}} \\cdot \\frac{x_{10} + x_{11}}{2}"),
        QStringLiteral("v_{C0} = \\left(1 + \\frac{m_{P}}{m_{C}}\\right)\\frac{v_{P0}}{\\eta}"),
        QStringLiteral("\\tan\\theta = \\frac{-B - \\sqrt{B^{2} - 4AC}}{2A}"),
        QStringLiteral("v_{1} = \\sqrt{2 \\times 0.7 \\times 9.8\\,\\mathrm{m/s^{2}} \\times 3\\,\\mathrm{m}} "
                       "\\times 3.6 = 22.98\\,\\mathrm{km/h}"),
        QStringLiteral("s_{P} = s_{0} + \\frac{v_{P0}^{2}\\cos^{2}\\theta}{g}\\left(\\tan\\theta + "
                       "\\sqrt{\\tan^{2}\\theta + \\frac{2gh}{v_{P0}^{2}\\cos^{2}\\theta}}\\right)"),
        QStringLiteral("\\text{车 1 碰撞瞬间车速} \\approx 41.9～43.5\\,\\mathrm{km/h}"),
    };
}

// The longest of them (the benchmark's).
inline QString longest() { return formulas().at(5); }

} // namespace crashspeed::typeset::samples
