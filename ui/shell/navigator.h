// The navigator: the forms and tables grouped as their sources are (the
// Batista spreadsheets, GB/T 33195 Table A.1 rows, GB/T 33195 Annex B), by
// their short titles (INTERFACE.md short_title, short_title_zh), which are
// unique; the full title is the panel's heading and the tooltip.
#pragma once

#include "widgets/retranslating.h"

#include <QTreeWidget>

namespace crashspeed::ui {

class Navigator : public Retranslating<QTreeWidget> {
    Q_OBJECT

public:
    explicit Navigator(QWidget* parent = nullptr);

    // Entry ids: a form id ("throw-analysis", "gbt-pedestrian") or
    // "annex:B.1" for a table.
    QStringList entries() const;
    QString currentEntry() const;
    bool selectEntry(const QString& id);
    // Moves the selection to the next or previous entry (wrapping).
    void step(int delta);

    static QString annexEntry(const std::string& tableId);
    static bool isAnnexEntry(const QString& id);

signals:
    void entrySelected(const QString& id);

public:
    // The width that shows every form's short title and every group's
    // heading on one line (the tables' and teaching entries' longer titles
    // wrap): the navigator is never narrower, so nothing is elided, in
    // either language, at any zoom.
    int neededWidth() const;
    QSize sizeHint() const override;

protected:
    void changeEvent(QEvent* event) override;

private:
    void build();
    void retranslate() override;
    void setGroupFonts();
    QTreeWidgetItem* itemFor(const QString& id) const;

    QTreeWidgetItem* batista_ = nullptr;
    QTreeWidgetItem* gbt_ = nullptr;
    QTreeWidgetItem* annex_ = nullptr;
    QTreeWidgetItem* teaching_ = nullptr;  // paper verification, errata
};

} // namespace crashspeed::ui
