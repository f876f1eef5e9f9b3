// The case view (a dock): the case's number and file, its calculations with
// their main result, and the actions on them (open in its panel, add the
// current panel, rename, remove, case information).
#pragma once

#include "casefile/case_model.h"
#include "widgets/retranslating.h"

#include <QWidget>

#include <utility>
#include <vector>

class QLabel;
class QPushButton;
class QTimer;
class QTreeWidget;

namespace crashspeed::ui {

class CaseDocument;

class CaseView : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit CaseView(CaseDocument& document, QWidget* parent = nullptr);

    QTreeWidget* list() const { return list_; }
    int currentCalculation() const;  // -1 when none is selected
    void selectCalculation(int index);
    // Re-reads the case now (normally deferred, and only while visible).
    void refresh();

signals:
    void openRequested(int index);
    void addRequested();
    void removeRequested(int index);
    void renameRequested(int index);
    void infoRequested();

protected:
    void showEvent(QShowEvent* event) override;

private:
    void scheduleRefresh(int delayMs);
    void updateButtons();
    void retranslate() override;

    CaseDocument& document_;
    QLabel* header_;
    QLabel* caseName_;
    QLabel* empty_;
    QTreeWidget* list_;
    QPushButton* open_;
    QPushButton* add_;
    QPushButton* rename_;
    QPushButton* remove_;
    QPushButton* info_;
    QTimer* refreshTimer_;
    bool stale_ = true;
    // The main result of each calculation, recomputed only when it or a
    // calculation it takes inputs from changed (its chain, as the key).
    std::vector<std::pair<std::vector<casefile::Calculation>, QString>> results_;
};

} // namespace crashspeed::ui
