#include "models/annex_format.h"

#include "models/core_text.h"
#include "models/number_format.h"

#include <QCoreApplication>

namespace crashspeed::ui {
namespace {

QString pick(const std::string& english, const std::string& chinese) {
    if (chineseActive() && !chinese.empty()) {
        return QString::fromStdString(chinese);
    }
    return QString::fromStdString(english.empty() ? chinese : english);
}

} // namespace

QString annexTableTitle(const AnnexTable& table) {
    return QCoreApplication::translate("crashspeed::ui", "Table %1 %2")
        .arg(QString::fromStdString(table.id), pick(table.title, table.titleZh));
}

QString annexColumnLabel(const AnnexColumn& column) { return pick(column.label, column.labelZh); }

QString annexRowLabel(const AnnexRow& row) {
    const QString group = pick(row.group, row.groupZh);
    const QString label = pick(row.label, row.labelZh);
    if (group.isEmpty() || group == label) {
        return label;
    }
    return label.isEmpty() ? group : group + QStringLiteral(" · ") + label;
}

QString annexCellText(const std::optional<AnnexValue>& cell, const std::string& table) {
    if (!cell) {
        return missingValue();
    }
    const QString lo = casefile::annexNumber(cell->min, table);
    QString text = cell->max != cell->min ? casefile::rangeText(lo, casefile::annexNumber(cell->max, table)) : lo;
    if (cell->approximate) {
        //: Prefix of an approximate table value (the standard prints 约).
        text = QCoreApplication::translate("crashspeed::ui", "about %1").arg(text);
    }
    return text;
}

QStringList annexNotes(const AnnexTable& table) {
    const auto& notes = chineseActive() && !table.notesZh.empty() ? table.notesZh : table.notes;
    QStringList out;
    for (const auto& note : notes) {
        out << QString::fromStdString(note);
    }
    return out;
}

const std::optional<AnnexValue>* annexCell(const AnnexChoice& choice) {
    const AnnexTable* table = findAnnexTable(choice.table);
    if (table == nullptr || !choice.valid() || choice.row >= static_cast<int>(table->rows.size())) {
        return nullptr;
    }
    const auto& row = table->rows[static_cast<std::size_t>(choice.row)];
    if (choice.column >= static_cast<int>(row.cells.size())) {
        return nullptr;
    }
    return &row.cells[static_cast<std::size_t>(choice.column)];
}

bool annexValueModified(const AnnexChoice& choice, const InputValue& value) {
    const auto basis = casefile::Basis::annex(QString::fromStdString(choice.table), choice.row, choice.column);
    return value.ranged() ? casefile::annexBasisModified(basis, *value.lo, *value.hi)
                          : casefile::annexBasisModified(basis, value.value, value.value);
}

QString annexBasisText(const AnnexChoice& choice, bool modified) {
    const QString basis = annexBasisText(choice);
    if (!modified || basis.isEmpty()) {
        return basis;
    }
    //: The basis of a value taken from an Annex B cell and then changed: %1 the cell ("GB/T 33195-2016 Table B.1: …").
    return QCoreApplication::translate("crashspeed::ui", "modified from %1").arg(basis);
}

QString annexBasisText(const AnnexChoice& choice) {
    const AnnexTable* table = findAnnexTable(choice.table);
    const auto* cell = annexCell(choice);
    if (table == nullptr || cell == nullptr) {
        return {};
    }
    const auto& row = table->rows[static_cast<std::size_t>(choice.row)];
    QString where = annexRowLabel(row);
    if (table->columns.size() > 1 && choice.column < static_cast<int>(table->columns.size())) {
        where += QStringLiteral(", ") +
                 annexColumnLabel(table->columns[static_cast<std::size_t>(choice.column)]);
    }
    //: Basis of a coefficient: %1 table id, %2 row and column, %3 the value or range.
    return QCoreApplication::translate("crashspeed::ui", "GB/T 33195-2016 Table %1: %2: %3")
        .arg(QString::fromStdString(table->id), where, annexCellText(*cell, table->id));
}

} // namespace crashspeed::ui
