// The uncertainty section of a form panel (its "Uncertainty" chart tab): the
// distribution of every input, N, the seed and the correlations; a Monte
// Carlo run off the GUI thread with a progress bar and Cancel; the chosen
// output's statistics, histogram and cumulative distribution; and the
// tornado of each uncertain input's effect on that output.
#pragma once

#include "models/uncertainty_model.h"
#include "widgets/retranslating.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableWidget;

namespace crashspeed::ui {

class CaseDocument;
class CdfChart;
class HistogramChart;
class TornadoChart;
class UncertaintyInputs;
class UncertaintyRunner;

class UncertaintyView : public Retranslating<QWidget> {
    Q_OBJECT

public:
    // The view of the set-up of `formId`'s panel in `document`: an edit asks
    // the document for the set-up it gives (the widgets edit a draft of it),
    // and the view follows the document's set-up (undo, redo, an opened
    // calculation).
    UncertaintyView(const FormModel& panel, CaseDocument& document, const QString& formId, QWidget* parent = nullptr);
    ~UncertaintyView() override;
    // Every widget shows the draft again.
    void reload();

    // The panel's values changed: the set-up follows them, the tornado is
    // redrawn, and a finished run is marked as belonging to the old values.
    void refresh();
    // Starts a run with the current set-up; false (with the reason shown)
    // when the set-up is invalid or a run is going on.
    bool run();
    void cancel();

    UncertaintyModel& model() { return model_; }
    UncertaintyRunner* runner() const { return runner_; }
    UncertaintyInputs* inputs() const { return inputs_; }
    QSpinBox* samplesBox() const { return samples_; }
    QSpinBox* seedBox() const { return seed_; }
    QPushButton* runButton() const { return run_; }
    QPushButton* cancelButton() const { return cancel_; }
    // "Keep in the case and the report": the set-up is saved with the
    // panel's calculation and printed in its report. Checked by the first
    // edit or run.
    QCheckBox* keepBox() const { return keep_; }
    QProgressBar* progressBar() const { return progress_; }
    QComboBox* outputCombo() const { return output_; }
    // The percentiles to report, "2.5; 5; 25; …": a list that is not one is
    // marked, its tooltip says why, and the set-up keeps the last good list.
    QLineEdit* percentilesEdit() const { return percentiles_; }
    int selectedOutput() const;
    QLabel* status() const { return status_; }
    QLabel* summary() const { return summary_; }
    // Statistics of the selected output: one row per statistic (mean, sd,
    // each percentile, min, max); column 1 holds the value (Qt::UserRole: the number).
    QTableWidget* statistics() const { return stats_; }
    HistogramChart* histogram() const { return histogram_; }
    CdfChart* cdf() const { return cdf_; }
    TornadoChart* tornado() const { return tornado_; }
    QTabWidget* resultTabs() const { return tabs_; }

signals:
    void runFinished();

private:
    void setupChanged();
    // The user changed the set-up: it is kept, and the edit is reported.
    void userEdited(const QString& what);
    void markPercentiles(const ParsedPercentiles& parsed);
    void finished();
    void showResult();
    void updateTornado();
    void retranslate() override;

    void follow();  // the document's set-up changed

    const FormModel& panel_;
    CaseDocument& document_;
    QString formId_;
    const UncertaintyModel& shared_;  // the document's
    UncertaintyModel model_;          // the draft the widgets edit
    UncertaintyRunner* runner_;
    UncertaintyInputs* inputs_;
    QLabel* samplesLabel_;
    QSpinBox* samples_;
    QLabel* seedLabel_;
    QSpinBox* seed_;
    QPushButton* run_;
    QPushButton* cancel_;
    QCheckBox* keep_;
    QProgressBar* progress_;
    QLabel* outputLabel_;
    QComboBox* output_;
    QLabel* percentilesLabel_;
    QLineEdit* percentiles_;
    QLabel* status_;
    QLabel* summary_;
    QTabWidget* tabs_;
    HistogramChart* histogram_;
    CdfChart* cdf_;
    TornadoChart* tornado_;
    QTableWidget* stats_;
    QString runText_;     // what the last run said
    bool stale_ = false;  // the shown run belongs to other values or another set-up
    QByteArray upstreamAtRun_;  // CaseDocument::upstreamState when the shown run started
};

} // namespace crashspeed::ui
