#include "shell/main_window.h"

#include "teaching/teaching_entries.h"

#include "shell/about.h"
#include "widgets/action_icons.h"
#include "annex/annex_panel.h"
#include "shell/app_setup.h"
#include "models/case_document.h"
#include "models/case_links.h"
#include "shell/case_file_controller.h"
#include "case/case_info_dialog.h"
#include "report/report_opinion.h"
#include "case/case_view.h"
#include "panel/chart_tabs.h"
#include "models/core_text.h"
#include "models/form_model.h"
#include "panel/form_panel.h"
#include "shell/language.h"
#include "shell/navigator.h"
#include "registry.h"
#include "casefile/safe_file.h"
#include "shell/zoom.h"

#include <QAbstractButton>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>

#include <cmath>
#include <optional>

namespace crashspeed::ui {

QSize firstWindowSize(const QSize& available, double zoom) {
    const QSize base(1280, 800);
    const QSize wanted = (QSizeF(base) * zoom).toSize();
    return wanted.boundedTo((QSizeF(available) * 0.95).toSize()).expandedTo(base);
}

MainWindow::MainWindow(Language& language, Zoom& zoom, QWidget* parent)
    : Retranslating(parent), language_(language), zoom_(zoom), document_(new CaseDocument(this)),
      files_(new CaseFileController(*document_, language, this)),
      navigator_(new Navigator(this)), caseView_(new CaseView(*document_, this)),
      leftColumn_(new QSplitter(Qt::Vertical, this)), stack_(new QStackedWidget(this)),
      splitter_(new QSplitter(Qt::Horizontal, this)), zoomLabel_(new QLabel(this)), stateLabel_(new QLabel(this)) {
    setObjectName(QStringLiteral("main-window"));
    splitter_->setObjectName(QStringLiteral("main-splitter"));
    // The left column: the forms and tables above, the case below.
    leftColumn_->setObjectName(QStringLiteral("left-column"));
    leftColumn_->addWidget(navigator_);
    leftColumn_->addWidget(caseView_);
    leftColumn_->setStretchFactor(0, 3);
    leftColumn_->setStretchFactor(1, 2);
    leftColumn_->setChildrenCollapsible(false);
    splitter_->addWidget(leftColumn_);
    splitter_->addWidget(stack_);
    splitter_->setStretchFactor(0, 0);
    splitter_->setStretchFactor(1, 1);
    splitter_->setSizes({navigator_->sizeHint().width(), 1000});
    // Hidden side panes give their room to the panel: with the navigator
    // and the case view both hidden the left column goes too.
    navigator_->installEventFilter(this);
    caseView_->installEventFilter(this);
    setCentralWidget(splitter_);
    stateLabel_->setObjectName(QStringLiteral("state"));
    statusBar()->addPermanentWidget(stateLabel_);
    statusBar()->addPermanentWidget(zoomLabel_);
    createActions();
    createMenus();
    connect(navigator_, &Navigator::entrySelected, this, [this](const QString& id) { showEntry(id); });
    connect(&zoom_, &Zoom::changed, this, [this] { updateStatus(); });
    connect(&language_, &Language::changed, this, [this](const QString& code) {
        if (QAction* a = action(QStringLiteral("language-") + code)) {
            a->setChecked(true);
        }
    });

    // The document: title, bindings of the panels, undo and redo.
    connect(document_, &CaseDocument::modifiedChanged, this, [this] { updateTitle(); });
    connect(document_, &CaseDocument::fileChanged, this, [this] { updateTitle(); });
    connect(document_, &CaseDocument::calculationsChanged, this, [this] {
        for (const auto& [id, widget] : panels_) {
            updateBinding(id);
        }
        updateCaseActions();
    });
    connect(document_, &CaseDocument::bindingChanged, this, &MainWindow::updateBinding);
    connect(document_, &CaseDocument::panelEdited, this, [this](const QString& formId) {
        if (followChanges_) {
            showEntry(formId);  // undo and redo from the menu show the panel they change
        }
    });
    connect(files_, &CaseFileController::statusMessage, this, [this](const QString& text, int ms) {
        statusBar()->showMessage(text, ms);
    });
    connect(files_, &CaseFileController::calculationToOpen, this, [this](int index, bool select) {
        openCalculation(index);
        if (select) {
            caseView_->selectCalculation(index);
        }
    });
    connect(files_, &CaseFileController::recentFilesChanged, this, &MainWindow::updateRecentMenu);
    connect(document_, &CaseDocument::autosaveFailed, this, [this](const QString& error) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 10000);
    });
    QUndoStack* undo = document_->undoStack();
    auto undoState = [this, undo] {
        QAction* u = action(QStringLiteral("undo"));
        QAction* r = action(QStringLiteral("redo"));
        u->setEnabled(undo->canUndo());
        r->setEnabled(undo->canRedo());
        u->setText(undo->canUndo() ? tr("&Undo %1").arg(undo->undoText()) : tr("&Undo"));
        r->setText(undo->canRedo() ? tr("&Redo %1").arg(undo->redoText()) : tr("&Redo"));
        // The toolbar keeps short texts; the tooltip says what.
        u->setIconText(tr("Undo"));
        r->setIconText(tr("Redo"));
        u->setToolTip(QString(u->text()).remove(QLatin1Char('&')));
        r->setToolTip(QString(r->text()).remove(QLatin1Char('&')));
    };
    connect(undo, &QUndoStack::indexChanged, this, undoState);
    connect(undo, &QUndoStack::cleanChanged, this, undoState);
    connect(&language_, &Language::changed, this, undoState);

    connect(caseView_, &CaseView::openRequested, this, [this](int i) { openCalculation(i); });
    connect(caseView_, &CaseView::addRequested, this, [this] { addCurrentToCase(); });
    connect(caseView_, &CaseView::removeRequested, this, [this](int i) { removeCalculation(i); });
    connect(caseView_, &CaseView::renameRequested, this, [this](int i) { renameCalculation(i); });
    connect(caseView_, &CaseView::infoRequested, this, [this] { editCaseInfo(); });
    // Before a modal question or when the user leaves: the edits on disk.
    connect(qApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState state) {
        if (state != Qt::ApplicationActive && document_->isModified()) {
            document_->autosaveNow();
        }
    });
    retranslate();
    undoState();
    updateRecentMenu();
    updateCaseActions();
    resize(1280, 800);
}

MainWindow::~MainWindow() {
    // The document outlives the actions and panels by a moment: it must not
    // call them back (its undo stack announces its own teardown).
    document_->undoStack()->disconnect(this);
    document_->disconnect(this);
}

QAction* MainWindow::action(const QString& name) const {
    const auto it = actions_.find(name);
    return it == actions_.end() ? nullptr : it->second;
}

QWidget* MainWindow::panel(const QString& id) {
    if (const auto it = panels_.find(id); it != panels_.end()) {
        return it->second;
    }
    QWidget* created = nullptr;
    if (Navigator::isAnnexEntry(id)) {
        if (const AnnexTable* table = findAnnexTable(id.mid(6).toStdString())) {
            created = new AnnexPanel(*table, stack_);
        }
    } else if (TeachingEntries::contains(id)) {
        created = TeachingEntries::create(id, stack_);
    } else if (document_->panel(id) != nullptr) {
        // The panel shows the document's state of its form; its edits go
        // through the document's undo stack.
        auto* formPanel = new FormPanel(*document_, id, stack_);
        formPanel->placeInTabChainAfter(navigator_);  // Tab from the navigator: the first input
        connect(formPanel, &FormPanel::evaluated, this, [this] { updateStatus(); });
        connect(formPanel, &FormPanel::addToCaseRequested, this, [this] { addCurrentToCase(); });
        created = formPanel;
    }
    if (created != nullptr) {
        stack_->addWidget(created);
        panels_[id] = created;
        updateBinding(id);
    }
    return created;
}

FormPanel* MainWindow::formPanel(const QString& formId) { return qobject_cast<FormPanel*>(panel(formId)); }

bool MainWindow::showEntry(const QString& id) {
    QWidget* p = panel(id);
    if (p == nullptr) {
        return false;
    }
    stack_->setCurrentWidget(p);
    if (navigator_->currentEntry() != id) {
        navigator_->selectEntry(id);
    }
    updateStatus();
    return true;
}

QString MainWindow::currentEntry() const {
    for (const auto& [id, widget] : panels_) {
        if (widget == stack_->currentWidget()) {
            return id;
        }
    }
    return {};
}

QWidget* MainWindow::currentPanel() const { return stack_->currentWidget(); }

void MainWindow::updateStatus() {
    zoomLabel_->setText(tr("Zoom %1 %").arg(qRound(zoom_.factor() * 100)));
    zoomLabel_->setToolTip(tr("Presentation zoom: Ctrl+Plus, Ctrl+Minus, Ctrl+0"));
    auto* panel = qobject_cast<FormPanel*>(currentPanel());
    const bool isForm = panel != nullptr;
    for (const char* name : {"copy-results", "reset", "add-to-case"}) {
        action(QLatin1String(name))->setEnabled(isForm);
    }
    updateTitle();
    if (!isForm) {
        stateLabel_->clear();
        return;
    }
    const bool ok = panel->model().evaluation().ok();
    stateLabel_->setText(ok ? tr("Results current") : tr("Results not current"));
    stateLabel_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b71c1c; font-weight: bold"));
}

void MainWindow::updateTitle() {
    // "[*]" is where Qt puts the unsaved-changes mark.
    const QString name = document_->displayName();
    auto* panel = qobject_cast<FormPanel*>(currentPanel());
    setWindowTitle(panel != nullptr ? tr("CrashSpeed — %1[*] — %2").arg(name, formTitle(panel->form()))
                                    : tr("CrashSpeed — %1[*]").arg(name));
    setWindowModified(document_->isModified());
    setWindowFilePath(document_->filePath());
}

void MainWindow::updateBinding(const QString& formId) {
    const auto it = panels_.find(formId);
    auto* panel = it == panels_.end() ? nullptr : qobject_cast<FormPanel*>(it->second);
    if (panel == nullptr) {
        return;
    }
    const int index = document_->panelCalculation(formId);
    if (index < 0) {
        panel->setCaseBinding(QString(), false);
        return;
    }
    const QString label = document_->calculation(index).label;
    panel->setCaseBinding(label.isEmpty() ? tr("Calculation %1 of the case: your edits here change it.").arg(index + 1)
                                          : tr("Calculation %1 of the case, “%2”: your edits here change it.").arg(index + 1).arg(label),
                          true);
}

void MainWindow::updateCaseActions() {
    const bool any = document_->calculationCount() > 0;
    for (const char* name : {"open-calculation", "rename-calculation", "remove-calculation"}) {
        action(QLatin1String(name))->setEnabled(any);
    }
}

void MainWindow::undoRedo(bool undo) {
    // Undo in a dialog's text field stays the field's own.
    if (auto* edit = qobject_cast<QLineEdit*>(QApplication::focusWidget()); edit != nullptr && edit->window() != this) {
        undo ? edit->undo() : edit->redo();
        return;
    }
    followChanges_ = true;
    undo ? document_->undoStack()->undo() : document_->undoStack()->redo();
    followChanges_ = false;
}

void MainWindow::editFocused(void (*op)(QLineEdit*)) {
    if (auto* edit = qobject_cast<QLineEdit*>(QApplication::focusWidget())) {
        op(edit);
    }
}

void MainWindow::copyResults() {
    if (auto* panel = qobject_cast<FormPanel*>(currentPanel())) {
        QApplication::clipboard()->setText(panel->resultsText());
        statusBar()->showMessage(tr("Results copied to the clipboard."), 4000);
    }
}

void MainWindow::savePanelImage() {
    QWidget* p = currentPanel();
    if (p == nullptr) {
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Save Panel Image"), currentEntry() + QStringLiteral(".png"),
                                                      tr("PNG images (*.png)"));
    if (file.isEmpty()) {
        return;
    }
    casefile::SafeFile out(file);
    const bool written = out.open() && p->grab().save(out.device(), "PNG") && out.commit();
    if (!written) {
        QMessageBox::warning(this, tr("Save Panel Image"),
                             tr("The image could not be written; any file already there is unchanged.\n\n%1")
                                 .arg(out.errorString().isEmpty() ? QDir::toNativeSeparators(file) : out.errorString()));
        return;
    }
    statusBar()->showMessage(tr("Saved %1").arg(file), 4000);
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About CrashSpeed"), aboutText());
}

void MainWindow::restoreSettings() {
    QSettings settings;
    if (const QByteArray geometry = settings.value(QLatin1String(settings_key::geometry)).toByteArray(); !geometry.isEmpty()) {
        restoreGeometry(geometry);
    } else {
        const QScreen* screen = this->screen();
        resize(firstWindowSize(screen != nullptr ? screen->availableGeometry().size() : QSize(), zoom_.factor()));
    }
    if (const QByteArray state = settings.value(QLatin1String(settings_key::state)).toByteArray(); !state.isEmpty()) {
        restoreState(state);
    }
    if (const QByteArray sizes = settings.value(QLatin1String(settings_key::splitter)).toByteArray(); !sizes.isEmpty()) {
        splitter_->restoreState(sizes);
    }
    const QString last = settings.value(QLatin1String(settings_key::lastEntry)).toString();
    if (last.isEmpty() || !showEntry(last)) {
        const QStringList all = navigator_->entries();
        if (!all.isEmpty()) {
            showEntry(all.front());
        }
    }
}

void MainWindow::saveSettings() const {
    QSettings settings;
    settings.setValue(QLatin1String(settings_key::geometry), saveGeometry());
    settings.setValue(QLatin1String(settings_key::state), saveState());
    settings.setValue(QLatin1String(settings_key::splitter), splitter_->saveState());
    settings.setValue(QLatin1String(settings_key::lastEntry), currentEntry());
    settings.setValue(QLatin1String(settings_key::zoom), zoom_.factor());
    settings.sync();
    if (settings.status() != QSettings::NoError) {
        qWarning("CrashSpeed: the settings could not be written to %s", qPrintable(QDir::toNativeSeparators(settings.fileName())));
    }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    // ShowToParent / HideToParent: the pane's own visibility, sent also while
    // the column is hidden (a Show is not).
    if ((watched == navigator_ || watched == caseView_) &&
        (event->type() == QEvent::ShowToParent || event->type() == QEvent::HideToParent)) {
        leftColumn_->setVisible(!navigator_->isHidden() || !caseView_->isHidden());
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    QMainWindow::closeEvent(event);
}

void MainWindow::updateRecentMenu() {
    if (recentMenu_ == nullptr) {
        return;
    }
    recentMenu_->clear();
    const QStringList files = files_->recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString& file = files[i];
        QAction* a = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(file).fileName()));
        a->setObjectName(QStringLiteral("recent-%1").arg(i));
        a->setToolTip(QDir::toNativeSeparators(file));
        a->setStatusTip(QDir::toNativeSeparators(file));
        connect(a, &QAction::triggered, files_, [this, file] { files_->openCase(file); });
    }
    if (!files.isEmpty()) {
        recentMenu_->addSeparator();
    }
    recentMenu_->addAction(action(QStringLiteral("clear-recent")));
    action(QStringLiteral("clear-recent"))->setEnabled(!files.isEmpty());
}

// ---- The case's file (CaseFileController) -----------------------------------------------------------

bool MainWindow::newCase() { return files_->newCase(); }
bool MainWindow::openCase(const QString& path) { return files_->openCase(path); }
bool MainWindow::saveCase() { return files_->saveCase(); }
bool MainWindow::saveCaseAs(const QString& path) { return files_->saveCaseAs(path); }
bool MainWindow::exportPdf(const QString& path) { return files_->exportPdf(path); }
bool MainWindow::exportCsv(const QString& path) { return files_->exportCsv(path); }
void MainWindow::copyCaseResults() { files_->copyCaseResults(); }
bool MainWindow::maybeSave() { return files_->maybeSave(); }
bool MainWindow::offerRecovery() { return files_->offerRecovery(); }
QStringList MainWindow::recentFiles() const { return files_->recentFiles(); }

// ---- The case's calculations ------------------------------------------------------------------------

int MainWindow::addCurrentToCase() {
    auto* panel = qobject_cast<FormPanel*>(currentPanel());
    if (panel == nullptr) {
        return -1;
    }
    const int index = document_->addToCase(currentEntry());
    if (index < 0) {
        statusBar()->showMessage(tr("The case is full: a case holds at most %1 calculations.").arg(casefile::limits::kMaxCalculations), 8000);
        return -1;
    }
    caseView_->selectCalculation(index);
    statusBar()->showMessage(tr("Added as calculation %1 of the case.").arg(index + 1), 4000);
    return index;
}

bool MainWindow::openCalculation(int index) {
    if (index < 0 || index >= document_->calculationCount()) {
        return false;
    }
    const QString formId = document_->calculation(index).formId;
    document_->openCalculation(index);
    return showEntry(formId);
}

void MainWindow::renameCalculation(int index) {
    if (index < 0 || index >= document_->calculationCount()) {
        return;
    }
    const casefile::Calculation& calc = document_->calculation(index);
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("calculation-dialog"));
    dialog.setWindowTitle(tr("Calculation %1").arg(index + 1));
    auto* label = new QLineEdit(calc.label, &dialog);
    label->setObjectName(QStringLiteral("calculation-label"));
    label->setMaxLength(casefile::limits::kMaxShortText);
    label->setPlaceholderText(tr("e.g. Car A, braking"));
    auto* notes = new QPlainTextEdit(calc.notes, &dialog);
    notes->setObjectName(QStringLiteral("calculation-notes"));
    notes->setTabChangesFocus(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("&Label:"), label);
    form->addRow(tr("&Notes (printed in the report):"), notes);
    form->addRow(buttons);
    dialog.resize(fontMetrics().height() * 30, fontMetrics().height() * 14);
    if (dialog.exec() == QDialog::Accepted) {
        document_->setCalculationText(index, label->text().trimmed(), notes->toPlainText());
    }
}

void MainWindow::removeCalculation(int index) {
    if (index < 0 || index >= document_->calculationCount()) {
        return;
    }
    // No question unless other calculations take inputs from it (Edit ▸
    // Undo brings it back in any case, with its links).
    if (const QString linked = linkedInputsText(document_->caseData(), index); !linked.isEmpty()) {
        QMessageBox box(QMessageBox::Question, tr("Remove Calculation"),
                        tr("Other calculations take inputs from calculation %1:").arg(index + 1),
                        QMessageBox::Yes | QMessageBox::No, this);
        box.setObjectName(QStringLiteral("remove-linked-calculation"));
        box.setInformativeText(linked + QStringLiteral("\n\n") +
                               tr("Remove it? Those inputs then keep their current values (or bands) as typed values."));
        box.setDefaultButton(QMessageBox::No);
        box.button(QMessageBox::Yes)->setText(tr("&Remove"));
        box.button(QMessageBox::No)->setText(tr("&Keep"));
        if (box.exec() != QMessageBox::Yes) {
            return;
        }
    }
    document_->removeCalculation(index);
    statusBar()->showMessage(tr("Calculation %1 removed (Edit ▸ Undo brings it back).").arg(index + 1), 6000);
}

bool MainWindow::editCaseInfo() {
    CaseInfoDialog dialog(document_->caseData().metadata, document_->caseData().attachments, this);
    dialog.setDraftOpinion(report::draftOpinion(document_->caseData(), casefile::interfaceLanguage()));
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    document_->setCaseInfo(dialog.metadata(), dialog.attachments());
    return true;
}

} // namespace crashspeed::ui
