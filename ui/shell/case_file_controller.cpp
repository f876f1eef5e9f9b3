#include "shell/case_file_controller.h"

#include "shell/app_setup.h"
#include "models/case_document.h"
#include "casefile/case_export.h"
#include "shell/language.h"
#include "report/report.h"
#include "report/report_checks.h"
#include "casefile/safe_file.h"

#include <QApplication>
#include <QClipboard>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QEventLoop>
#include <QMessageBox>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <memory>

namespace crashspeed::ui {
namespace {
constexpr int kMaxRecentFiles = 8;
constexpr int kProgressSteps = 1000;
constexpr int kProgressDelayMs = 400;  // a report quicker than this shows no progress
} // namespace

CaseFileController::CaseFileController(CaseDocument& document, Language& language, QWidget* window)
    : QObject(window), document_(&document), language_(language), window_(window) {}

casefile::Language CaseFileController::caseLanguage() const {
    return language_.current() == QLatin1String("zh_CN") ? casefile::Language::Chinese : casefile::Language::English;
}

void CaseFileController::clearRecentFiles() {
    QSettings().remove(QLatin1String(settings_key::recentFiles));
    emit recentFilesChanged();
}

bool CaseFileController::maybeSave() {
    if (!document_->isModified()) {
        return true;
    }
    document_->autosaveNow();  // whatever the answer, nothing is lost while it is asked
    QMessageBox box(QMessageBox::Warning, tr("Unsaved Changes"),
                    tr("The case “%1” has changes that are not saved.").arg(document_->displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, window_);
    box.setObjectName(QStringLiteral("unsaved-changes"));
    box.setInformativeText(tr("Save them before you go on?"));
    box.setDefaultButton(QMessageBox::Save);
    box.button(QMessageBox::Save)->setText(tr("&Save"));
    box.button(QMessageBox::Discard)->setText(tr("&Don't Save"));
    box.button(QMessageBox::Cancel)->setText(tr("Cancel"));
    switch (box.exec()) {
    case QMessageBox::Save:
        return saveCase();
    case QMessageBox::Discard:
        document_->discard();
        return true;
    default:
        return false;
    }
}

bool CaseFileController::newCase() {
    if (!maybeSave()) {
        return false;
    }
    document_->newCase();
    emit statusMessage(tr("New case."), 4000);
    return true;
}

void CaseFileController::openDialog() {
    QSettings settings;
    const QString folder = settings.value(QLatin1String(settings_key::lastFolder)).toString();
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open Case"), folder,
                                                      tr("CrashSpeed cases (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        openCase(path);
    }
}

bool CaseFileController::openCase(const QString& path) {
    // Read first: a file that does not open costs the current case nothing.
    casefile::ReadResult r = casefile::loadCase(path);
    if (!r.ok()) {
        QMessageBox::critical(window_, tr("Open Case"),
                              tr("The case file cannot be opened.\n\n%1").arg(r.error.text()));
        return false;
    }
    bool readOnly = false;
    if (const auto holder = document_->otherHolder(path)) {
        const std::optional<bool> choice = askOpenLocked(path, *holder);
        if (!choice) {
            return false;
        }
        readOnly = *choice;
    }
    if (!maybeSave()) {
        return false;
    }
    document_->setCase(std::move(*r.value), path, readOnly);
    addRecentFile(document_->filePath());
    QSettings().setValue(QLatin1String(settings_key::lastFolder), QFileInfo(path).absolutePath());
    if (document_->calculationCount() > 0) {
        emit calculationToOpen(0, true);
    }
    emit statusMessage(tr("Opened %1").arg(QDir::toNativeSeparators(document_->filePath())), 4000);
    if (!r.warnings.isEmpty()) {
        QMessageBox::warning(window_, tr("Open Case"),
                             tr("The case is open. Please note:\n\n%1").arg(r.warnings.join(QLatin1Char('\n'))));
    }
    return true;
}

bool CaseFileController::saveCase() {
    if (document_->filePath().isEmpty() || document_->isReadOnly()) {
        return saveAsDialog();
    }
    return saveCaseAs(document_->filePath());
}

namespace {
// Shows `box` with one button per choice (text, role), the first the default
// and the last the one Escape takes; the index of the one clicked.
int choose(QMessageBox& box, const QList<std::pair<QString, QMessageBox::ButtonRole>>& choices) {
    QList<QPushButton*> buttons;
    for (const auto& [text, role] : choices) {
        buttons << box.addButton(text, role);
    }
    box.setDefaultButton(buttons.front());
    box.setEscapeButton(buttons.back());
    box.exec();
    const auto clicked = std::find(buttons.begin(), buttons.end(), box.clickedButton());
    return clicked == buttons.end() ? static_cast<int>(buttons.size()) - 1 : static_cast<int>(clicked - buttons.begin());
}
} // namespace

std::optional<bool> CaseFileController::askOpenLocked(const QString& path, const CaseFileGuard::Holder& holder) {
    QMessageBox box(QMessageBox::Warning, tr("Open Case"),
                    tr("“%1” is open in another CrashSpeed.").arg(QFileInfo(path).fileName()), QMessageBox::NoButton, window_);
    box.setObjectName(QStringLiteral("case-locked"));
    box.setInformativeText(tr("It is held by %1 (process %2 on %3). If you both save it, one of you loses the other's changes.\n\n"
                              "Open it read-only to look at it, or open it anyway if that CrashSpeed is no longer in use.")
                               .arg(holder.application.isEmpty() ? tr("CrashSpeed") : holder.application)
                               .arg(holder.pid)
                               .arg(holder.host.isEmpty() ? tr("this computer") : holder.host));
    switch (choose(box, {{tr("Open &Read-Only"), QMessageBox::AcceptRole},
                         {tr("Open &Anyway"), QMessageBox::DestructiveRole},
                         {tr("Cancel"), QMessageBox::RejectRole}})) {
    case 0:
        return true;
    case 1:
        return false;
    default:
        return std::nullopt;
    }
}

CaseFileController::ChangedOnDisk CaseFileController::askChangedOnDisk() {
    QMessageBox box(QMessageBox::Warning, tr("Save Case"),
                    tr("“%1” was changed on the disk since you opened or last saved it.").arg(document_->displayName()),
                    QMessageBox::NoButton, window_);
    box.setObjectName(QStringLiteral("changed-on-disk"));
    box.setInformativeText(tr("Another program, or CrashSpeed on another computer or in another window, wrote it. "
                              "Saving now replaces their changes with yours.\n\n"
                              "Save yours under another name, reload the file (your unsaved changes are then lost), or overwrite it."));
    // In the order of the enum.
    return static_cast<ChangedOnDisk>(choose(box, {{tr("Save &As…"), QMessageBox::AcceptRole},
                                                   {tr("&Reload"), QMessageBox::DestructiveRole},
                                                   {tr("&Overwrite"), QMessageBox::DestructiveRole},
                                                   {tr("Cancel"), QMessageBox::RejectRole}}));
}

QString CaseFileController::suggestedName(const QString& suffix) const {
    QString base;
    if (!document_->filePath().isEmpty()) {
        base = QFileInfo(document_->filePath()).completeBaseName();
    } else if (!document_->caseData().metadata.caseNumber.isEmpty()) {
        base = document_->caseData().metadata.caseNumber;
        static const QString forbidden = QStringLiteral("/\\:*?\"<>|");
        for (QChar& c : base) {
            if (forbidden.contains(c) || c.isSpace()) {
                c = QLatin1Char('_');
            }
        }
    } else {
        base = tr("case");
    }
    const QString folder = document_->filePath().isEmpty()
                               ? QSettings().value(QLatin1String(settings_key::lastFolder)).toString()
                               : QFileInfo(document_->filePath()).absolutePath();
    return folder.isEmpty() ? base + suffix : QDir(folder).filePath(base + suffix);
}

bool CaseFileController::saveAsDialog() {
    QString path = QFileDialog::getSaveFileName(window_, tr("Save Case As"), suggestedName(QStringLiteral(".json")),
                                                tr("CrashSpeed cases (*.json)"));
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".json");
    }
    return saveCaseAs(path);
}

bool CaseFileController::saveCaseAs(const QString& path) {
    const bool ownFile = !document_->filePath().isEmpty() && QFileInfo(path).absoluteFilePath() == document_->filePath();
    if (ownFile && document_->fileChangedOnDisk()) {
        switch (askChangedOnDisk()) {
        case ChangedOnDisk::SaveAs:
            return saveAsDialog();
        case ChangedOnDisk::Reload: {
            casefile::ReadResult reread = casefile::loadCase(path);
            if (!reread.ok()) {
                QMessageBox::critical(window_, tr("Open Case"), tr("The case file cannot be opened.\n\n%1").arg(reread.error.text()));
                return false;
            }
            document_->discard();
            document_->setCase(std::move(*reread.value), path, document_->isReadOnly());
            emit statusMessage(tr("Reloaded %1").arg(QDir::toNativeSeparators(path)), 4000);
            return false;
        }
        case ChangedOnDisk::Overwrite:
            break;
        case ChangedOnDisk::Cancel:
            return false;
        }
    }
    const casefile::SaveResult r = document_->saveAs(path);
    if (!r.ok) {
        QMessageBox box(QMessageBox::Critical, tr("Save Case"), tr("The case could not be saved."), QMessageBox::Ok, window_);
        box.setObjectName(QStringLiteral("save-failed"));
        // Say where the changes are only as far as it is true.
        const QString kept = document_->recoveryIsCurrent()
                                 ? tr("Any file already there is unchanged. Your changes are still here, and in the recovery file %1 until they are saved; save them somewhere else with File ▸ Save As.")
                                       .arg(QDir::toNativeSeparators(document_->recoveryFile()))
                                 : tr("Any file already there is unchanged. Your changes are still here, but NOT in a recovery file (it cannot be written either): save them somewhere else with File ▸ Save As now.");
        box.setInformativeText(r.error + QStringLiteral("\n\n") + kept);
        box.exec();
        return false;
    }
    addRecentFile(document_->filePath());
    QSettings().setValue(QLatin1String(settings_key::lastFolder), QFileInfo(document_->filePath()).absolutePath());
    const QStringList invalid = document_->invalidInputs();
    if (invalid.isEmpty()) {
        emit statusMessage(tr("Saved %1").arg(QDir::toNativeSeparators(document_->filePath())), 4000);
    } else {
        emit statusMessage(tr("Saved %1. Invalid fields kept their last valid value: %2")
                                     .arg(QDir::toNativeSeparators(document_->filePath()), invalid.join(QStringLiteral("; "))),
                                 15000);
    }
    return true;
}

QStringList CaseFileController::recentFiles() const {
    return QSettings().value(QLatin1String(settings_key::recentFiles)).toStringList();
}

void CaseFileController::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles) {
        files.removeLast();
    }
    QSettings().setValue(QLatin1String(settings_key::recentFiles), files);
    emit recentFilesChanged();
}

bool CaseFileController::offerRecovery() {
    const QStringList files = CaseDocument::orphanedRecoveryFiles();
    if (files.isEmpty()) {
        return false;
    }
    const QString file = files.front();  // the newest; older ones are offered next time
    const casefile::ReadResult r = casefile::loadRecovery(file);
    QString what;
    if (r.ok()) {
        const QString original = r.recovery ? r.recovery->originalPath : QString();
        what = tr("Case: %1\nFile: %2\nCalculations: %3\nAutosaved: %4")
                   .arg(r.value->metadata.caseNumber.isEmpty() ? tr("no case number") : r.value->metadata.caseNumber,
                        original.isEmpty() ? tr("never saved") : QDir::toNativeSeparators(original))
                   .arg(r.value->calculations.size())
                   .arg(r.writtenBy && r.writtenBy->saved.isValid()
                            ? QLocale().toString(r.writtenBy->saved.toLocalTime(), QLocale::ShortFormat)
                            : QLocale().toString(QFileInfo(file).lastModified(), QLocale::ShortFormat));
    } else {
        what = tr("The recovery file cannot be read: %1").arg(r.error.text());
    }
    QMessageBox box(QMessageBox::Question, tr("Restore Unsaved Case"),
                    tr("CrashSpeed did not close normally last time. A case with unsaved changes was kept."),
                    QMessageBox::NoButton, window_);
    box.setObjectName(QStringLiteral("offer-recovery"));
    box.setInformativeText(what);
    QPushButton* restore = r.ok() ? box.addButton(tr("&Restore"), QMessageBox::AcceptRole) : nullptr;
    QPushButton* discard = box.addButton(tr("&Delete It"), QMessageBox::DestructiveRole);
    QPushButton* later = box.addButton(tr("&Not Now"), QMessageBox::RejectRole);
    restore != nullptr ? box.setDefaultButton(restore) : box.setDefaultButton(later);
    box.setEscapeButton(later);
    box.exec();
    if (restore != nullptr && box.clickedButton() == restore) {
        QString error;
        if (!document_->restoreRecovery(file, &error)) {
            QMessageBox::critical(window_, tr("Restore Unsaved Case"), error);
            return false;
        }
        if (document_->calculationCount() > 0) {
            emit calculationToOpen(0, false);
        }
        emit statusMessage(tr("The case was restored; save it to keep it."), 8000);
        return true;
    }
    if (box.clickedButton() == discard) {
        CaseDocument::removeRecoveryFile(file);
    }
    return false;
}

bool CaseFileController::caseHasCalculations(const QString& title) {
    if (document_->calculationCount() > 0) {
        return true;
    }
    QMessageBox::information(window_, title,
                             tr("The case has no calculations yet. Add the current panel's values with Case ▸ Add to Case."));
    return false;
}

QString CaseFileController::askExportPath(const QString& title, const QString& suffix, const QString& filter) {
    if (!caseHasCalculations(title)) {
        return {};
    }
    document_->autosaveNow();
    return QFileDialog::getSaveFileName(window_, title, suggestedName(suffix), filter);
}

void CaseFileController::exportPdfDialog() {
    if (!caseHasCalculations(tr("Export Report")) || !confirmReport(tr("Export Report"))) {
        return;
    }
    // PDF to sign and file, or OpenDocument text to finish in a word processor.
    const QString pdf = tr("PDF documents (*.pdf)");
    const QString odt = tr("OpenDocument text, for a word processor (*.odt)");
    QString filter = pdf;
    document_->autosaveNow();
    QString path = QFileDialog::getSaveFileName(window_, tr("Export Report"), suggestedName(QStringLiteral(".pdf")),
                                                pdf + QStringLiteral(";;") + odt, &filter);
    if (path.isEmpty()) {
        return;
    }
    const bool odtChosen = filter == odt;
    if (QFileInfo(path).suffix().isEmpty()) {
        path += odtChosen ? QStringLiteral(".odt") : QStringLiteral(".pdf");
    }
    exportPdf(path);
}

bool CaseFileController::confirmReport(const QString& title) {
    const report::ExportCheck check = report::exportCheck(document_->caseData(), caseLanguage());
    const QStringList invalid = document_->invalidInputs();
    if (check.clean() && invalid.isEmpty()) {
        return true;
    }
    // At most a screenful of each list.
    const auto listed = [](const QStringList& items) {
        constexpr qsizetype most = 12;
        QStringList lines;
        for (qsizetype k = 0; k < items.size() && k < most; ++k) {
            lines << QStringLiteral("• ") + items[k];
        }
        if (items.size() > most) {
            lines << tr("… and %n more", nullptr, static_cast<int>(items.size() - most));
        }
        return lines.join(QLatin1Char('\n'));
    };
    QStringList parts;
    if (!check.inputsWithoutBasis.isEmpty()) {
        parts << tr("Inputs without a basis (the report prints \"not given\"):") + QLatin1Char('\n') + listed(check.inputsWithoutBasis);
    }
    if (!check.notCurrent.isEmpty() || !invalid.isEmpty()) {
        QStringList notCurrent = check.notCurrent;
        for (const QString& input : invalid) {
            notCurrent << tr("%1: the field holds text that is no value; the report uses the last valid value").arg(input);
        }
        parts << tr("Calculations that are not current:") + QLatin1Char('\n') + listed(notCurrent);
    }
    if (check.opinionDrafted) {
        parts << tr("The opinion is the draft from the results; Case Information changes or confirms it.");
    }
    QMessageBox box(QMessageBox::Warning, title, tr("Before the report is made, look at these:"), QMessageBox::NoButton, window_);
    box.setObjectName(QStringLiteral("report-check"));
    box.setInformativeText(parts.join(QStringLiteral("\n\n")));
    QPushButton* goOn = box.addButton(tr("&Go On"), QMessageBox::AcceptRole);
    QPushButton* back = box.addButton(tr("Go &Back"), QMessageBox::RejectRole);
    box.setDefaultButton(goOn);
    box.setEscapeButton(back);
    box.exec();
    return box.clickedButton() == goOn;
}

report::ReportResult CaseFileController::runReport(const QString& title, const ReportJob& job) {
    // Off the GUI thread, with progress and Cancel: the window keeps its
    // event loop (repaints, autosave) while a long report (Monte Carlo runs,
    // many pages) is made. The dialog shows only when it takes a while.
    QProgressDialog dialog(tr("Making the report…"), tr("Cancel"), 0, kProgressSteps, window_);
    dialog.setObjectName(QStringLiteral("report-progress"));
    dialog.setWindowTitle(title);
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(kProgressDelayMs);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    std::atomic<bool> cancel{false};
    report::ReportOptions options;
    options.language = caseLanguage();
    options.cancel = &cancel;
    options.progress = [&dialog](double fraction) {
        // From the report's threads: posted, dropped once the dialog is gone.
        QMetaObject::invokeMethod(
            &dialog,
            [&dialog, fraction] {
                if (!dialog.wasCanceled()) {  // a value would show the cancelled dialog again
                    dialog.setValue(static_cast<int>(fraction * kProgressSteps));
                }
            },
            Qt::QueuedConnection);
    };
    connect(&dialog, &QProgressDialog::canceled, &dialog, [&cancel, &dialog] {
        cancel = true;
        dialog.setLabelText(tr("Cancelling…"));
    });
    report::ReportResult result;
    std::unique_ptr<QThread> worker(QThread::create([&result, &job, &options] { result = job(options); }));
    QEventLoop loop;
    connect(worker.get(), &QThread::finished, &loop, &QEventLoop::quit);
    worker->start();
    loop.exec();
    worker->wait();
    return result;
}

bool CaseFileController::exportPdf(const QString& path) {
    const casefile::Case c = document_->caseData();  // the report's own copy
    const report::ReportResult r = runReport(tr("Export Report"), [&c, &path](const report::ReportOptions& options) {
        return report::writeReport(c, path, options);  // PDF, or .odt by the suffix
    });
    if (r.cancelled) {
        emit statusMessage(tr("The report was cancelled; nothing was written."), 6000);
        return false;
    }
    if (!r.ok) {
        QMessageBox::critical(window_, tr("Export Report"), tr("The report could not be written.\n\n%1").arg(r.error));
        return false;
    }
    if (report::isOdtPath(path)) {
        emit statusMessage(tr("Report written to %1").arg(QDir::toNativeSeparators(path)), 6000);
    } else {
        emit statusMessage(tr("Report written to %1 (%n page(s)).", nullptr, r.pages).arg(QDir::toNativeSeparators(path)), 6000);
    }
    return true;
}

void CaseFileController::exportCsvDialog() {
    const QString path = askExportPath(tr("Export CSV"), QStringLiteral(".csv"), tr("CSV files (*.csv)"));
    if (!path.isEmpty()) {
        exportCsv(path);
    }
}

bool CaseFileController::exportCsv(const QString& path) {
    // With a byte-order mark: Excel and WPS then read the Chinese texts right.
    const QByteArray bytes = casefile::exportCsv(document_->caseData(), caseLanguage(), true);
    if (const QString error = casefile::writeFileSafely(path, bytes); !error.isEmpty()) {
        QMessageBox::critical(window_, tr("Export CSV"),
                              tr("The CSV file could not be written; any file already there is unchanged.\n\n%1").arg(error));
        return false;
    }
    emit statusMessage(tr("CSV written to %1").arg(QDir::toNativeSeparators(path)), 6000);
    return true;
}

void CaseFileController::copyCaseResults() {
    QApplication::clipboard()->setText(casefile::resultsSummary(document_->caseData(), caseLanguage()));
    emit statusMessage(tr("The case's results were copied to the clipboard."), 4000);
}

void CaseFileController::printCase() {
    if (!caseHasCalculations(tr("Print Report")) || !confirmReport(tr("Print Report"))) {
        return;
    }
    document_->autosaveNow();
    QPrinter printer(QPrinter::HighResolution);
    printer.setDocName(suggestedName(QString()));
    // The pages first, then Print (the preview's own button, which asks
    // for the printer). Each painting (the preview, the print) is made here,
    // on the GUI thread: QPrintPreviewDialog paints in its signal.
    QPrintPreviewDialog preview(&printer, window_);
    preview.setObjectName(QStringLiteral("print-preview"));
    preview.setWindowTitle(tr("Print Report"));
    const casefile::Case c = document_->caseData();
    report::ReportResult last;
    connect(&preview, &QPrintPreviewDialog::paintRequested, &preview, [this, &c, &last](QPrinter* target) {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        report::ReportOptions options;
        options.language = caseLanguage();
        last = report::paintReport(c, *target, options);
        QApplication::restoreOverrideCursor();
        if (!last.ok) {
            QMessageBox::critical(window_, tr("Print Report"), tr("The report could not be printed.\n\n%1").arg(last.error));
        }
    });
    if (preview.exec() != QDialog::Accepted) {
        return;
    }
    if (last.ok) {
        emit statusMessage(tr("Report sent to the printer (%n page(s)).", nullptr, last.pages), 6000);
    }
}

} // namespace crashspeed::ui
