// Text of the GB/T 33195 Annex B tables in the current language, and the
// basis recorded when a coefficient is taken from one of their cells.
#pragma once

#include "annex_b.h"

#include <QLocale>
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
QString annexCellText(const std::optional<AnnexValue>& cell, const QLocale& locale = QLocale());
QStringList annexNotes(const AnnexTable& table);

// The cell a choice names, when it exists.
const std::optional<AnnexValue>* annexCell(const AnnexChoice& choice);

// "GB/T 33195-2016 Table B.4: asphalt, dry: 0.45–0.60", in the current language.
QString annexBasisText(const AnnexChoice& choice);

} // namespace crashspeed::ui
