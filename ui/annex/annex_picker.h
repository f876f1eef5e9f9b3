// The "from Annex B" picker: one GB/T 33195-2016 Annex B table in the current
// language; choosing a cell gives the value (or range) and its basis.
#pragma once

#include "models/annex_format.h"
#include "widgets/retranslating.h"

#include <QDialog>

class QDialogButtonBox;
class QLabel;

namespace crashspeed::ui {

class AnnexTableView;

class AnnexPicker : public Retranslating<QDialog> {
    Q_OBJECT

public:
    // symbol names the input being filled.
    AnnexPicker(const AnnexTable& table, const QString& symbol, QWidget* parent = nullptr);

    AnnexChoice choice() const;
    bool selectCell(int row, int column);
    AnnexTableView* table() const { return view_; }

private:
    void retranslate() override;
    void fitToScreen();

    const AnnexTable& table_;
    QString symbol_;
    QLabel* intro_;
    AnnexTableView* view_;
    QLabel* notes_;
    QDialogButtonBox* buttons_;
};

} // namespace crashspeed::ui
