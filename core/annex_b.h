// GB/T 33195-2016 Annex B: reference tables B.1-B.5, as data with English and
// Chinese labels (GLOSSARY.md). Each cell is a value or a range.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed {

struct AnnexValue {
    double min;
    double max;          // equal to min for a single value
    bool approximate;    // printed with 约 ("about")
};

struct AnnexColumn {
    std::string label;    // English
    std::string labelZh;  // as the standard prints it
};

struct AnnexRow {
    std::string group;    // English row group (e.g. "concrete"), may be empty
    std::string groupZh;
    std::string label;    // English row label (e.g. "new")
    std::string labelZh;
    std::vector<std::optional<AnnexValue>> cells;  // one per column
};

struct AnnexTable {
    std::string id;       // "B.1" … "B.5"
    std::string title;    // English (GLOSSARY.md)
    std::string titleZh;  // the standard's title
    std::string quantity; // what the values are: "φ", "μ", "f"
    std::vector<AnnexColumn> columns;
    std::vector<AnnexRow> rows;
    std::vector<std::string> notes;    // English notes (errata G8, G9)
    std::vector<std::string> notesZh;
};

const std::vector<AnnexTable>& annexTables();
const AnnexTable* findAnnexTable(std::string_view id);

} // namespace crashspeed
