// Linked inputs as the GUI offers and shows them (issue #17): which outputs
// an input may take, how a link is named, which inputs take from a
// calculation, and a case without one calculation (its dependants' links
// turned into fixed values, the later links renumbered). The rules are
// casefile/case_chain.h's (mayLink, chainOrder); here are their texts.
#pragma once

#include "casefile/case_model.h"

#include <QString>

#include <vector>

namespace crashspeed {
struct InputSpec;
}

namespace crashspeed::casefile {
struct CalculationOutcome;
}

namespace crashspeed::ui {

// "Calculation 1 (label, or the form's short title)".
QString calculationName(const casefile::Case& c, int index);

// An output input `input` of calculation `downstream` may take: of another
// calculation, of the same unit, and making no cycle (mayLink).
struct LinkCandidate {
    casefile::InputLink link;
    // "Calculation 1 (…): v — speed at the instant of the accident [km/h] = 42.36 km/h"
    QString text;
};
std::vector<LinkCandidate> linkCandidates(const casefile::Case& c, int downstream, const InputSpec& input);

// Where a linked input takes its value: "= v of calculation 1".
QString linkSourceText(const casefile::Case& c, const casefile::InputLink& link);
// Why a linked field takes no typing: "follows v of calculation 1; Unlink to type a value".
QString linkedFieldReason(const casefile::Case& c, const casefile::InputLink& link);

// The inputs of other calculations that take an output of calculation `index`.
struct LinkedInput {
    int calculation = -1;
    QString parameter;
};
std::vector<LinkedInput> inputsLinkedTo(const casefile::Case& c, int index);
// "calculation 2 (…) takes v_end from calculation 1" for each of them, one a line.
QString linkedInputsText(const casefile::Case& c, int index);

// A linked entry as a fixed value: its value, or its band as a range (the
// basis stays, the link goes).
casefile::InputEntry unlinkedEntry(const casefile::InputEntry& entry);
// The link of an input after calculation `removed` goes: none when it took
// from that one, one less when from a later one.
std::optional<casefile::InputLink> linkAfterRemoval(const casefile::InputLink& link, int removed);
// The calculations of `c` without calculation `index`: entries linked to it
// become fixed values (unlinkedEntry), later links are renumbered.
std::vector<casefile::Calculation> calculationsWithout(const casefile::Case& c, int index);

} // namespace crashspeed::ui
