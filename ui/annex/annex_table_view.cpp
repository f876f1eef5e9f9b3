#include "annex/annex_table_view.h"

#include <QEvent>
#include <QHeaderView>

namespace crashspeed::ui {
namespace {

constexpr int kLabelColumns = 2;  // row group, condition
constexpr int kRowRole = Qt::UserRole;
constexpr int kColumnRole = Qt::UserRole + 1;

} // namespace

AnnexTableView::AnnexTableView(const AnnexTable& table, bool selectable, QWidget* parent)
    : QTableWidget(parent), table_(table), selectable_(selectable) {
    setObjectName(QStringLiteral("annex-table"));
    setSelectionMode(selectable ? QAbstractItemView::SingleSelection : QAbstractItemView::NoSelection);
    setSelectionBehavior(QAbstractItemView::SelectItems);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    verticalHeader()->setVisible(false);
    setWordWrap(true);
    setAlternatingRowColors(true);
    fill();
}

// Every column and row at the width and height their texts take.
QSize AnnexTableView::contentSize() const {
    int width = 2 * frameWidth() + 4;  // the grid line, and a pixel of rounding
    for (int c = 0; c < columnCount(); ++c) {
        width += columnWidth(c);
    }
    int height = 2 * frameWidth() + 2 + horizontalHeader()->sizeHint().height();
    for (int r = 0; r < rowCount(); ++r) {
        height += rowHeight(r);
    }
    return {width, height};
}

QSize AnnexTableView::sizeHint() const { return contentSize(); }

void AnnexTableView::fill() {
    const AnnexChoice selected = choice();
    clearSpans();
    clear();
    setColumnCount(kLabelColumns + static_cast<int>(table_.columns.size()));
    setRowCount(static_cast<int>(table_.rows.size()));
    QStringList headers{tr("Group"), tr("Condition")};
    for (const auto& column : table_.columns) {
        headers << annexColumnLabel(column);
    }
    setHorizontalHeaderLabels(headers);
    setAccessibleName(annexTableTitle(table_));
    QString previousGroup;
    for (std::size_t r = 0; r < table_.rows.size(); ++r) {
        const AnnexRow& row = table_.rows[r];
        const int line = static_cast<int>(r);
        AnnexRow groupOnly = row;
        groupOnly.label.clear();
        groupOnly.labelZh.clear();
        AnnexRow labelOnly = row;
        labelOnly.group.clear();
        labelOnly.groupZh.clear();
        const QString group = annexRowLabel(groupOnly);
        auto* groupItem = new QTableWidgetItem(group == previousGroup ? QString() : group);
        groupItem->setFlags(Qt::ItemIsEnabled);
        groupItem->setToolTip(group);
        previousGroup = group;
        auto* labelItem = new QTableWidgetItem(annexRowLabel(labelOnly));
        labelItem->setFlags(Qt::ItemIsEnabled);
        if (group.isEmpty()) {
            // A row outside any group: its label takes both label columns.
            setItem(line, 0, labelItem);
            setSpan(line, 0, 1, kLabelColumns);
            delete groupItem;
        } else {
            setItem(line, 0, groupItem);
            setItem(line, 1, labelItem);
        }
        for (std::size_t c = 0; c < row.cells.size() && c < table_.columns.size(); ++c) {
            auto* item = new QTableWidgetItem(annexCellText(row.cells[c], table_.id));
            item->setTextAlignment(Qt::AlignCenter);
            item->setData(kRowRole, line);
            item->setData(kColumnRole, static_cast<int>(c));
            Qt::ItemFlags flags = Qt::ItemIsEnabled;
            if (selectable_ && row.cells[c]) {
                flags |= Qt::ItemIsSelectable;
            }
            item->setFlags(row.cells[c] ? flags : Qt::NoItemFlags);
            setItem(line, kLabelColumns + static_cast<int>(c), item);
        }
    }
    resizeColumnsToContents();
    resizeRowsToContents();
    horizontalHeader()->setStretchLastSection(false);
    if (selected.valid()) {
        selectCell(selected.row, selected.column);
    }
}

AnnexChoice AnnexTableView::choice() const {
    const auto items = selectedItems();
    if (items.size() != 1 || !items.front()->data(kRowRole).isValid()) {
        return {};
    }
    return AnnexChoice{table_.id, items.front()->data(kRowRole).toInt(), items.front()->data(kColumnRole).toInt()};
}

bool AnnexTableView::selectCell(int row, int column) {
    QTableWidgetItem* cell = item(row, kLabelColumns + column);
    if (cell == nullptr || !(cell->flags() & Qt::ItemIsSelectable)) {
        return false;
    }
    clearSelection();
    setCurrentItem(cell);
    cell->setSelected(true);
    return choice().valid();
}

void AnnexTableView::changeEvent(QEvent* event) {
    QTableWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::FontChange) {
        fill();  // the columns and rows fit the texts in the new font or language
        updateGeometry();
    }
}

} // namespace crashspeed::ui
