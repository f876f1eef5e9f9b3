// The navigator: the forms and tables grouped as their sources are (the
// Batista spreadsheets, GB/T 33195 Table A.1 rows, GB/T 33195 Annex B).
#pragma once

#include <QTreeWidget>

namespace crashspeed::ui {

class Navigator : public QTreeWidget {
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

protected:
    void changeEvent(QEvent* event) override;

private:
    void build();
    void retranslate();
    QTreeWidgetItem* itemFor(const QString& id) const;

    QTreeWidgetItem* batista_ = nullptr;
    QTreeWidgetItem* gbt_ = nullptr;
    QTreeWidgetItem* annex_ = nullptr;
    QTreeWidgetItem* teaching_ = nullptr;  // paper verification, errata
};

} // namespace crashspeed::ui
