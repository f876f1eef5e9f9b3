// The paper's verification tables (Batista 2008, Tables 1, 2, 6, 7, 8) as
// data: the printed values beside the inputs that reproduce them (with the
// corrected captions of ERRATA.md B9-B13), for the verification view.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace crashspeed {

using ParameterValues = std::vector<std::pair<std::string, double>>;

struct PaperColumn {
    std::string output;  // output id of the table's form
    const char* label;   // column heading, CS_TR-marked
};

struct PaperRow {
    std::string label;       // test, trial or simulated speed
    double reference;        // measured (field test) or simulated impact speed, km/h
    ParameterValues inputs;  // the row's own inputs
    std::vector<std::optional<double>> printed;  // one per column; nullopt: not printed
    // Per-column output ids that differ from the table's (Table 2's starred rows).
    std::vector<std::pair<std::size_t, std::string>> outputOverrides;
    const char* note = nullptr;  // e.g. erratum B13, CS_TR-marked
};

struct PaperTable {
    std::string id;          // "table1"
    const char* caption;     // CS_TR-marked
    std::string formId;
    ParameterValues common;  // inputs shared by all rows (corrected caption)
    std::vector<std::string> errata;
    std::vector<PaperColumn> columns;
    std::vector<PaperRow> rows;
    const char* referenceLabel;  // "measured" or "simulated", CS_TR-marked
};

const std::vector<PaperTable>& paperTables();

struct ComputedRow {
    std::vector<std::optional<double>> values;  // one per column
    std::optional<double> mean;    // mean of the speed bounds (or the single speed)
    std::optional<double> errorPercent;  // (reference − mean)/reference × 100, the paper's Err
    std::string error;             // English message when the row did not evaluate
};

// Evaluates one row with the registry's form.
ComputedRow computePaperRow(const PaperTable& table, const PaperRow& row);

} // namespace crashspeed
