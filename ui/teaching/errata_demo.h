// The live computations of the errata view: for each erratum that a number
// shows, the value that the reference's printed formula gives beside the one
// CrashSpeed computes (with the core's functions and forms, at the data of
// the paper's figure or the form's defaults), and the number that the paper
// prints. No widgets: the tests check the numbers directly.
#pragma once

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::ui {

struct DemoLine {
    enum class Role {
        printed,  // the reference's formula or caption as printed, computed
        applied,  // what CrashSpeed computes (the correction)
        check,    // an independent check (finite difference, a second equation)
        paper,    // a number printed in the paper's figure or table (data)
    };
    Role role;
    QString label;
    double value;
    std::string unit;  // display unit ("m", "km/h", "m/s", "")
    int decimals = -1;  // -1: as the unit's results
};

struct ErratumDemo {
    std::string id;
    QString data;  // the data the numbers are computed for
    std::vector<DemoLine> lines;
    // The line with this role whose label starts with `label` (any, when empty).
    const DemoLine* find(DemoLine::Role role, const QString& label = {}) const;
};

class ErrataDemos {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::ErrataDemos)

public:
    // The computation of one erratum, in the current language; none for an
    // erratum without numbers (G3, G4, G6-G9).
    static std::optional<ErratumDemo> compute(std::string_view id);
    static QString roleName(DemoLine::Role role);
};

} // namespace crashspeed::ui
