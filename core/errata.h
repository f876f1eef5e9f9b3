// The verified errata of the two references (ERRATA.md), as data: the forms
// cite them by id, and the UI and the report show them.
#pragma once

#include <string_view>
#include <vector>

namespace crashspeed {

struct Erratum {
    const char* id;        // "B1" … "B17", "G1" … "G9"
    const char* where;     // e.g. "Batista (2008) eq. (10)", CS_TR-marked
    const char* printed;   // what the reference prints, CS_TR-marked
    const char* applied;   // what CrashSpeed uses instead, CS_TR-marked
};

const std::vector<Erratum>& errata();
const Erratum* findErratum(std::string_view id);

} // namespace crashspeed
