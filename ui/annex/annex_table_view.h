// One GB/T 33195-2016 Annex B table as a table widget, in the current
// language: row group and condition, then one column per column of the table.
#pragma once

#include "models/annex_format.h"

#include <QTableWidget>

namespace crashspeed::ui {

class AnnexTableView : public QTableWidget {
    Q_OBJECT

public:
    AnnexTableView(const AnnexTable& table, bool selectable, QWidget* parent = nullptr);

    const AnnexTable& annexTable() const { return table_; }
    // The selected cell, or an invalid choice.
    AnnexChoice choice() const;
    bool selectCell(int row, int column);
    QSize sizeHint() const override;
    // The size that shows every cell without scrolling.
    QSize contentSize() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void fill();

    const AnnexTable& table_;
    bool selectable_;
};

} // namespace crashspeed::ui
