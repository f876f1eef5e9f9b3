// The navigator's "Paper verification" entry (group "Teaching and
// verification"): Batista (2008) Tables 1, 2, 6, 7 and 8 re-computed from
// their inputs (with the corrected captions of ERRATA.md B9-B13) through the
// registry's forms, each printed value beside the computed one and the
// residual, and the chart of computed against reference speed with ±15 %.
#pragma once

#include "widgets/retranslating.h"

#include <QWidget>

class QLabel;
class QTabWidget;
class QTableWidget;

namespace crashspeed::ui {

class PanelTitle;

class VerificationChart;

class VerificationView : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit VerificationView(QWidget* parent = nullptr);

    // Residuals up to this are the printed rounding (two decimals).
    static constexpr double kTolerance = 0.005;
    // Roles of the cells of a table: the printed, computed and residual
    // cells carry their number (Qt::UserRole) and the column's kind.
    enum CellRole { valueRole = Qt::UserRole, kindRole = Qt::UserRole + 1 };
    enum CellKind { label = 0, reference, printed, computed, residual, mean, error, note };

    QTabWidget* tabs() const { return tabs_; }
    int tableCount() const;
    QTableWidget* table(int k) const;
    VerificationChart* chart() const { return chart_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate() override;  // the tables computed and captioned anew in the current language
    void fitTables();

    PanelTitle* title_;
    QLabel* intro_;
    QTabWidget* tabs_;
    VerificationChart* chart_;
    std::vector<QLabel*> captions_;
    std::vector<QTableWidget*> tables_;
};

} // namespace crashspeed::ui
