// The case's file commands and their questions, apart from the window's
// layout: new, open (and the lock of a case open elsewhere), save and save as
// (and a file changed on the disk meanwhile), the recent files, the offer of
// a recovery file after a crash, and the exports (PDF, CSV, print, the
// clipboard). The window builds the menus and shows what it reports.
#pragma once

#include "models/case_file_guard.h"
#include "report/report.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

class QWidget;

namespace crashspeed::ui {

class CaseDocument;
class Language;

class CaseFileController : public QObject {
    Q_OBJECT

public:
    // Dialogs open over `window`; `language` chooses the exports' language.
    CaseFileController(CaseDocument& document, Language& language, QWidget* window);

    // Each asks about unsaved changes where it replaces the case; false when
    // cancelled or failed (an error was shown).
    bool newCase();
    void openDialog();
    bool openCase(const QString& path);
    bool saveCase();  // to the case's file (asks for a name when it has none or is read-only)
    bool saveAsDialog();
    bool saveCaseAs(const QString& path);
    // Asks to save unsaved changes: true when the case may be replaced.
    bool maybeSave();

    bool exportPdf(const QString& path);  // PDF, or .odt when the path ends so
    bool exportCsv(const QString& path);
    void exportPdfDialog();
    void exportCsvDialog();
    void printCase();
    void copyCaseResults();

    // At start-up: a recovery file left by a crash is offered for restoring;
    // true when a case was restored.
    bool offerRecovery();
    QStringList recentFiles() const;
    void clearRecentFiles();

signals:
    void statusMessage(const QString& text, int ms);
    // A case was opened or restored: show calculation `index` (and select it in the case view).
    void calculationToOpen(int index, bool select);
    void recentFilesChanged();

private:
    enum class ChangedOnDisk { SaveAs, Reload, Overwrite, Cancel };
    // Another CrashSpeed holds the file's lock: true to open read-only, false
    // to open anyway, nothing to cancel.
    std::optional<bool> askOpenLocked(const QString& path, const CaseFileGuard::Holder& holder);
    // The case's file was changed on the disk since it was opened or saved.
    ChangedOnDisk askChangedOnDisk();
    void addRecentFile(const QString& path);
    bool caseHasCalculations(const QString& title);
    // Before a report is exported or printed: lists the inputs without a
    // basis, the calculations that are not current and a drafted opinion
    // (report/report_checks.h); true to go on (nothing blocks), false to go
    // back. True at once when there is nothing to list.
    bool confirmReport(const QString& title);
    // The path to export to, or empty when the case has no calculations
    // (the user is told) or the dialog was cancelled; autosaves first.
    QString askExportPath(const QString& title, const QString& suffix, const QString& filter);
    QString suggestedName(const QString& suffix) const;
    casefile::Language caseLanguage() const;
    // Runs a report off the GUI thread, with a progress dialog and Cancel.
    using ReportJob = std::function<report::ReportResult(const report::ReportOptions&)>;
    report::ReportResult runReport(const QString& title, const ReportJob& job);

    CaseDocument* document_;
    Language& language_;
    QWidget* window_;
};

} // namespace crashspeed::ui
