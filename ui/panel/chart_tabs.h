// The charts of a form panel, as tabs: the result-against-input chart for
// every form, Fig. 4 and Fig. 5 for the throw forms, the trajectory for the
// analysis form, the uncertainty section (Monte Carlo, tornado), and the
// calculation steps. A chart is built when its tab is
// first shown and redrawn only while it is visible.
#pragma once

#include "models/form_model.h"
#include "uncertainty/uncertainty_view.h"

#include <QTabWidget>

#include <vector>


namespace crashspeed::ui {

class CaseDocument;
class DerivationView;
class FactorChart;
class SweepChart;
class TrajectoryChart;

class ChartTabs : public QTabWidget {
    Q_OBJECT

public:
    enum class Kind { sweep, grade, angle, trajectory, uncertainty, steps };
    // The tabs of the panel of `formId` in `document` (the uncertainty tab
    // edits the document's set-up of that panel).
    ChartTabs(CaseDocument& document, const QString& formId, QWidget* parent = nullptr);
    // The model changed: redraw the visible tab, the others when shown.
    void refresh();
    bool hasChart(Kind kind) const;
    // Shows the tab of that kind (building it) and returns its widget.
    QWidget* showChart(Kind kind);
    SweepChart* sweepChart() const { return sweep_; }
    FactorChart* gradeChart() const { return grade_; }
    FactorChart* angleChart() const { return angle_; }
    TrajectoryChart* trajectoryChart() const { return trajectory_; }
    UncertaintyView* uncertaintyView() const { return uncertainty_; }
    DerivationView* derivationView() const { return steps_; }
    static QString kindName(Kind kind);  // "sweep", "grade-factor", …

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void ensureBuilt(int tab);
    void update(int tab);
    void retranslate();

    struct Page {
        Kind kind;
        QWidget* page;
        QWidget* content = nullptr;
        bool dirty = true;
    };
    CaseDocument& document_;
    QString formId_;
    const FormModel& model_;
    std::vector<Page> pages_;
    SweepChart* sweep_ = nullptr;
    FactorChart* grade_ = nullptr;
    FactorChart* angle_ = nullptr;
    TrajectoryChart* trajectory_ = nullptr;
    UncertaintyView* uncertainty_ = nullptr;
    DerivationView* steps_ = nullptr;
};

} // namespace crashspeed::ui
