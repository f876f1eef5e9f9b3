// The navigator's Annex B entries: one reference table, read-only, with its
// title and notes.
#pragma once

#include "annex_b.h"
#include "widgets/retranslating.h"

#include <QWidget>

class QLabel;

namespace crashspeed::ui {

class PanelTitle;

class AnnexTableView;

class AnnexPanel : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit AnnexPanel(const AnnexTable& table, QWidget* parent = nullptr);
    AnnexTableView* view() const { return view_; }

private:
    void retranslate() override;

    const AnnexTable& table_;
    PanelTitle* title_;
    AnnexTableView* view_;
    QLabel* notes_;
};

} // namespace crashspeed::ui
