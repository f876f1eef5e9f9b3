// The identification opinion (鉴定意见) drafted from a case's results, for a
// case whose opinion is empty: the report prints it, and the case
// information shows it as drafted until the examiner changes or confirms it
// (an empty opinion in the case file means "use the draft", so the draft
// follows the results and the file format is unchanged).
#pragma once

#include "casefile/case_eval.h"
#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include <QString>

#include <vector>

namespace crashspeed::report {

// One sentence a calculation, naming every speed (km/h) it gives with its
// band: "车 1 碰撞瞬间车速约为 41.88～43.49 km/h" (bands written by
// casefile::bandText). Empty when no calculation gives a speed.
QString draftOpinion(const casefile::Case& c, const std::vector<casefile::CalculationOutcome>& outcomes,
                     casefile::Language lang);
QString draftOpinion(const casefile::Case& c, casefile::Language lang);

// The opinion the report prints: the case's, or when it is empty the draft.
QString reportOpinion(const casefile::Case& c, const std::vector<casefile::CalculationOutcome>& outcomes,
                      casefile::Language lang);

} // namespace crashspeed::report
