// Text of the GB/T 33195 Annex B tables in the current language, and the
// basis recorded when a coefficient is taken from one of their cells.
#pragma once

#include "annex_b.h"
#include "band.h"

#include <QString>

#include <optional>
#include <string>

namespace crashspeed::ui {

// Where a value came from: one cell of an Annex B table.
struct AnnexChoice {
    std::string table;  // "B.1" … "B.5"
    int row = -1;
    int column = -1;

    bool valid() const { return !table.empty() && row >= 0 && column >= 0; }
    friend bool operator==(const AnnexChoice&, const AnnexChoice&) = default;
};

QString annexTableTitle(const AnnexTable& table);  // "表 B.4 着装人体与地面摩擦系数参考值"
QString annexColumnLabel(const AnnexColumn& column);
QString annexRowLabel(const AnnexRow& row);  // group and label joined
// A cell of `table` as the standard prints it, in the interface's language:
// "0.80–1.00" / "0.80～1.00", "about 0.5" / "约 0.5"; "—" when empty.
QString annexCellText(const std::optional<AnnexValue>& cell, const std::string& table);
QStringList annexNotes(const AnnexTable& table);

// The cell a choice names, when it exists.
const std::optional<AnnexValue>* annexCell(const AnnexChoice& choice);

// "GB/T 33195-2016 Table B.4: asphalt, dry: 0.45–0.60", in the current language.
QString annexBasisText(const AnnexChoice& choice);
// The same for an input whose value was taken from the cell: "modified from
// GB/T 33195-2016 Table B.1: …" / "由 GB/T 33195-2016 表 B.1：… 修改" once
// the value no longer equals the cell's (typed over; annexValueModified).
QString annexBasisText(const AnnexChoice& choice, bool modified);
// Whether `value` (a range or one number) differs from the cell it cites.
bool annexValueModified(const AnnexChoice& choice, const InputValue& value);

} // namespace crashspeed::ui
