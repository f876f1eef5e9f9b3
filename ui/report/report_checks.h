// What the examiner is told before a report is exported or printed: the
// inputs printed without a basis (未注明), the calculations whose results
// are not current, and an opinion that is the draft from the results.
// Nothing here stops the report; the GUI asks whether to go back or go on.
#pragma once

#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include <QStringList>

namespace crashspeed::report {

struct ExportCheck {
    // "calculation 1 (label): m1 (mass of car 1)", one an input the report prints.
    QStringList inputsWithoutBasis;
    // "calculation 2 (label): no result: …", or what differs from the results
    // the case file recorded.
    QStringList notCurrent;
    bool opinionDrafted = false;  // the case has no opinion: the report prints the draft
    bool clean() const { return inputsWithoutBasis.isEmpty() && notCurrent.isEmpty() && !opinionDrafted; }
};

ExportCheck exportCheck(const casefile::Case& c, casefile::Language lang);

} // namespace crashspeed::report
