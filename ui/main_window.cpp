#include "main_window.h"

#include "teaching_entries.h"

#include "about.h"
#include "action_icons.h"
#include "annex_panel.h"
#include "app_setup.h"
#include "case_document.h"
#include "case_export.h"
#include "case_info_dialog.h"
#include "case_view.h"
#include "charts/chart_tabs.h"
#include "core_text.h"
#include "form_model.h"
#include "form_panel.h"
#include "language.h"
#include "navigator.h"
#include "registry.h"
#include "safe_file.h"
#include "report.h"
#include "zoom.h"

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
#include <QPrintDialog>
#include <QPrinter>
#include <QPushButton>
#include <QMenuBar>
#include <QMessageBox>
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
namespace {

constexpr int kMaxRecentFiles = 8;

casefile::Language caseLanguage(const Language& language) {
    return language.current() == QLatin1String("zh_CN") ? casefile::Language::Chinese : casefile::Language::English;
}

} // namespace

MainWindow::MainWindow(Language& language, Zoom& zoom, QWidget* parent)
    : QMainWindow(parent), language_(language), zoom_(zoom), document_(new CaseDocument(this)),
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
    splitter_->setSizes({fontMetrics().horizontalAdvance(QLatin1Char('x')) * 42, 1000});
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
    connect(document_, &CaseDocument::panelChanged, this, [this](const QString& formId, int input) {
        if (const auto it = panels_.find(formId); it != panels_.end()) {
            if (auto* p = qobject_cast<FormPanel*>(it->second)) {
                p->refreshFromModel(input);
            }
            if (input < 0) {
                updateBinding(formId);
            }
        }
        if (followChanges_) {
            showEntry(formId);
        }
    });
    connect(document_, &CaseDocument::uncertaintyChanged, this, [this](const QString& formId) {
        if (const auto it = panels_.find(formId); it != panels_.end()) {
            if (auto* p = qobject_cast<FormPanel*>(it->second); p != nullptr && p->charts()->uncertaintyView() != nullptr) {
                p->charts()->uncertaintyView()->reload();
            }
        }
    });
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

void MainWindow::createActions() {
    auto make = [this](const QString& name, QKeySequence shortcut = {}, std::optional<ActionIcon> icon = {}) {
        auto* a = new QAction(this);
        a->setObjectName(name);
        if (!shortcut.isEmpty()) {
            a->setShortcut(shortcut);
        }
        if (icon) {
            a->setIcon(actionIcon(*icon));
        }
        addAction(a);
        actions_[name] = a;
        return a;
    };
    connect(make(QStringLiteral("new"), QKeySequence::New, ActionIcon::newCase), &QAction::triggered, this,
            [this] { newCase(); });
    connect(make(QStringLiteral("open"), QKeySequence::Open, ActionIcon::open), &QAction::triggered, this,
            &MainWindow::openDialog);
    connect(make(QStringLiteral("save"), QKeySequence::Save, ActionIcon::save), &QAction::triggered, this,
            [this] { saveCase(); });
    connect(make(QStringLiteral("save-as"), QKeySequence::SaveAs), &QAction::triggered, this, [this] { saveAsDialog(); });
    connect(make(QStringLiteral("export-pdf"), QKeySequence(Qt::CTRL | Qt::Key_E)), &QAction::triggered, this,
            &MainWindow::exportPdfDialog);
    connect(make(QStringLiteral("export-csv")), &QAction::triggered, this, &MainWindow::exportCsvDialog);
    connect(make(QStringLiteral("print"), QKeySequence::Print), &QAction::triggered, this, &MainWindow::printCase);
    connect(make(QStringLiteral("clear-recent")), &QAction::triggered, this, [this] {
        QSettings().remove(QLatin1String(settings_key::recentFiles));
        updateRecentMenu();
    });
    connect(make(QStringLiteral("add-to-case"), QKeySequence(Qt::CTRL | Qt::Key_D), ActionIcon::addToCase),
            &QAction::triggered, this, [this] { addCurrentToCase(); });
    connect(make(QStringLiteral("open-calculation")), &QAction::triggered, this,
            [this] { openCalculation(caseView_->currentCalculation()); });
    connect(make(QStringLiteral("rename-calculation")), &QAction::triggered, this,
            [this] { renameCalculation(caseView_->currentCalculation()); });
    connect(make(QStringLiteral("remove-calculation")), &QAction::triggered, this,
            [this] { removeCalculation(caseView_->currentCalculation()); });
    connect(make(QStringLiteral("case-info"), QKeySequence(Qt::CTRL | Qt::Key_I), ActionIcon::caseInfo),
            &QAction::triggered, this, [this] { editCaseInfo(); });
    connect(make(QStringLiteral("copy-case-results")), &QAction::triggered, this, &MainWindow::copyCaseResults);
    QAction* showCase = make(QStringLiteral("show-case"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_K));
    showCase->setCheckable(true);
    showCase->setChecked(true);
    connect(showCase, &QAction::toggled, caseView_, &QWidget::setVisible);
    connect(make(QStringLiteral("save-image"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), ActionIcon::saveImage),
            &QAction::triggered, this, &MainWindow::savePanelImage);
    QAction* quit = make(QStringLiteral("quit"), QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    // Undo and redo: the case document's stack, every edit of the panels and
    // of the case.
    connect(make(QStringLiteral("undo"), QKeySequence::Undo, ActionIcon::undo), &QAction::triggered, this,
            [this] { undoRedo(true); });
    connect(make(QStringLiteral("redo"), QKeySequence::Redo, ActionIcon::redo), &QAction::triggered, this,
            [this] { undoRedo(false); });
    connect(make(QStringLiteral("cut"), QKeySequence::Cut), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->cut(); }); });
    connect(make(QStringLiteral("copy"), QKeySequence::Copy), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->copy(); }); });
    connect(make(QStringLiteral("paste"), QKeySequence::Paste), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->paste(); }); });
    connect(make(QStringLiteral("copy-results"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), ActionIcon::copyResults),
            &QAction::triggered, this, &MainWindow::copyResults);
    connect(make(QStringLiteral("reset"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), ActionIcon::reset),
            &QAction::triggered, this, [this] {
                if (auto* panel = qobject_cast<FormPanel*>(currentPanel())) {
                    panel->resetInputs();
                }
            });

    QAction* showNavigator = make(QStringLiteral("show-navigator"), QKeySequence(Qt::CTRL | Qt::Key_B));
    showNavigator->setCheckable(true);
    showNavigator->setChecked(true);
    connect(showNavigator, &QAction::toggled, navigator_, &QWidget::setVisible);
    connect(make(QStringLiteral("focus-navigator"), QKeySequence(Qt::Key_F6)), &QAction::triggered, this, [this] {
        navigator_->setVisible(true);
        action(QStringLiteral("show-navigator"))->setChecked(true);
        navigator_->setFocus();
    });
    connect(make(QStringLiteral("next-entry"), QKeySequence(Qt::CTRL | Qt::Key_PageDown), ActionIcon::next),
            &QAction::triggered, this, [this] { navigator_->step(1); });
    connect(make(QStringLiteral("previous-entry"), QKeySequence(Qt::CTRL | Qt::Key_PageUp), ActionIcon::previous),
            &QAction::triggered, this, [this] { navigator_->step(-1); });
    connect(make(QStringLiteral("zoom-in"), QKeySequence(Qt::CTRL | Qt::Key_Plus)), &QAction::triggered, &zoom_, &Zoom::zoomIn);
    // Ctrl+= as well: on most keyboards Plus needs Shift.
    action(QStringLiteral("zoom-in"))->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Plus), QKeySequence(Qt::CTRL | Qt::Key_Equal)});
    connect(make(QStringLiteral("zoom-out"), QKeySequence(Qt::CTRL | Qt::Key_Minus)), &QAction::triggered, &zoom_, &Zoom::zoomOut);
    connect(make(QStringLiteral("zoom-reset"), QKeySequence(Qt::CTRL | Qt::Key_0)), &QAction::triggered, &zoom_, &Zoom::reset);
    QAction* fullScreen = make(QStringLiteral("full-screen"), QKeySequence::FullScreen);
    fullScreen->setCheckable(true);
    connect(fullScreen, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });

    languageGroup_ = new QActionGroup(this);
    for (const QString& code : Language::codes()) {
        QAction* a = make(QStringLiteral("language-") + code);
        a->setCheckable(true);
        a->setChecked(code == language_.current());
        a->setText(Language::displayName(code));  // each language by its own name
        languageGroup_->addAction(a);
        connect(a, &QAction::triggered, this, [this, code] {
            language_.apply(code);
            QSettings().setValue(QLatin1String(settings_key::language), code);
        });
    }
    connect(make(QStringLiteral("about")), &QAction::triggered, this, &MainWindow::about);
    action(QStringLiteral("about"))->setMenuRole(QAction::AboutRole);
    QAction* aboutQt = make(QStringLiteral("about-qt"));
    aboutQt->setMenuRole(QAction::AboutQtRole);
    connect(aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus() {
    fileMenu_ = menuBar()->addMenu(QString());
    for (const char* name : {"new", "open"}) {
        fileMenu_->addAction(action(QLatin1String(name)));
    }
    recentMenu_ = fileMenu_->addMenu(QString());
    recentMenu_->setObjectName(QStringLiteral("recent-menu"));
    for (const char* name : {"save", "save-as"}) {
        fileMenu_->addAction(action(QLatin1String(name)));
    }
    fileMenu_->addSeparator();
    for (const char* name : {"export-pdf", "export-csv", "print"}) {
        fileMenu_->addAction(action(QLatin1String(name)));
    }
    fileMenu_->addSeparator();
    fileMenu_->addAction(action(QStringLiteral("save-image")));
    fileMenu_->addSeparator();
    fileMenu_->addAction(action(QStringLiteral("quit")));
    editMenu_ = menuBar()->addMenu(QString());
    for (const char* name : {"undo", "redo"}) {
        editMenu_->addAction(action(QLatin1String(name)));
    }
    editMenu_->addSeparator();
    for (const char* name : {"cut", "copy", "paste"}) {
        editMenu_->addAction(action(QLatin1String(name)));
    }
    editMenu_->addSeparator();
    editMenu_->addAction(action(QStringLiteral("copy-results")));
    editMenu_->addAction(action(QStringLiteral("reset")));
    caseMenu_ = menuBar()->addMenu(QString());
    for (const char* name : {"add-to-case", "open-calculation", "rename-calculation", "remove-calculation"}) {
        caseMenu_->addAction(action(QLatin1String(name)));
    }
    caseMenu_->addSeparator();
    caseMenu_->addAction(action(QStringLiteral("case-info")));
    caseMenu_->addAction(action(QStringLiteral("copy-case-results")));
    viewMenu_ = menuBar()->addMenu(QString());
    viewMenu_->addAction(action(QStringLiteral("show-navigator")));
    viewMenu_->addAction(action(QStringLiteral("show-case")));
    viewMenu_->addAction(action(QStringLiteral("focus-navigator")));
    viewMenu_->addAction(action(QStringLiteral("next-entry")));
    viewMenu_->addAction(action(QStringLiteral("previous-entry")));
    viewMenu_->addSeparator();
    for (const char* name : {"zoom-in", "zoom-out", "zoom-reset", "full-screen"}) {
        viewMenu_->addAction(action(QLatin1String(name)));
    }
    viewMenu_->addSeparator();
    languageMenu_ = viewMenu_->addMenu(QString());
    for (const QString& code : Language::codes()) {
        languageMenu_->addAction(action(QStringLiteral("language-") + code));
    }
    helpMenu_ = menuBar()->addMenu(QString());
    helpMenu_->addAction(action(QStringLiteral("about")));
    helpMenu_->addAction(action(QStringLiteral("about-qt")));

    toolbar_ = addToolBar(QString());
    toolbar_->setObjectName(QStringLiteral("main-toolbar"));
    toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    for (const char* name : {"new", "open", "save"}) {
        toolbar_->addAction(action(QLatin1String(name)));
    }
    toolbar_->addSeparator();
    for (const char* name : {"undo", "redo"}) {
        toolbar_->addAction(action(QLatin1String(name)));
    }
    toolbar_->addSeparator();
    toolbar_->addAction(action(QStringLiteral("previous-entry")));
    toolbar_->addAction(action(QStringLiteral("next-entry")));
    toolbar_->addSeparator();
    toolbar_->addAction(action(QStringLiteral("reset")));
    toolbar_->addAction(action(QStringLiteral("copy-results")));
    toolbar_->addSeparator();
    toolbar_->addAction(action(QStringLiteral("zoom-out")));
    toolbar_->addAction(action(QStringLiteral("zoom-in")));
    viewMenu_->insertAction(action(QStringLiteral("show-navigator")), toolbar_->toggleViewAction());
    // The icons are vector drawings: the presentation zoom scales them with the text.
    const int iconSide = style()->pixelMetric(QStyle::PM_ToolBarIconSize, nullptr, toolbar_);
    connect(&zoom_, &Zoom::changed, toolbar_, [this, iconSide](double factor) {
        const int side = static_cast<int>(std::lround(iconSide * factor));
        toolbar_->setIconSize(QSize(side, side));
    });
}

void MainWindow::retranslate() {
    fileMenu_->setTitle(tr("&File"));
    recentMenu_->setTitle(tr("Open &Recent"));
    editMenu_->setTitle(tr("&Edit"));
    caseMenu_->setTitle(tr("&Case"));
    viewMenu_->setTitle(tr("&View"));
    languageMenu_->setTitle(tr("&Language"));
    helpMenu_->setTitle(tr("&Help"));
    toolbar_->setWindowTitle(tr("Toolbar"));
    struct Text {
        const char* name;
        QString text;
        QString tip;
    };
    const Text texts[] = {
        {"new", tr("&New Case"), tr("Start a new, empty case")},
        {"open", tr("&Open Case…"), tr("Open a case file")},
        {"save", tr("&Save"), tr("Save the case")},
        {"save-as", tr("Save &As…"), tr("Save the case under another name")},
        {"export-pdf", tr("Export &Report (PDF)…"), tr("Write the speed identification report of the case as PDF")},
        {"export-csv", tr("Export &CSV…"), tr("Write the inputs and results of every calculation as CSV (Excel, WPS)")},
        {"print", tr("&Print Report…"), tr("Print the speed identification report of the case")},
        {"clear-recent", tr("&Clear List"), {}},
        {"add-to-case", tr("&Add to Case"), tr("Store the current panel's values as a new calculation of the case")},
        {"open-calculation", tr("&Open Calculation"), tr("Show the calculation selected in the case view in its panel")},
        {"rename-calculation", tr("&Label and Notes…"), tr("The label and notes of the selected calculation")},
        {"remove-calculation", tr("&Remove Calculation"), tr("Remove the selected calculation from the case")},
        {"case-info", tr("Case &Information…"), tr("Case number, commissioning party, examiners, facts and the scene diagram")},
        {"copy-case-results", tr("&Copy Case Results"), tr("Copy the results of every calculation of the case as text")},
        {"show-case", tr("&Case View"), tr("Show or hide the case's calculations")},
        {"save-image", tr("Save Panel &Image…"), tr("Save the current panel as a PNG image")},
        {"quit", tr("&Quit"), tr("Quit CrashSpeed")},
        {"undo", tr("&Undo"), tr("Undo the last edit (values, ranges, choices, bases, the case)")},
        {"redo", tr("&Redo"), tr("Redo the last undone edit")},
        {"cut", tr("Cu&t"), {}},
        {"copy", tr("&Copy"), {}},
        {"paste", tr("&Paste"), {}},
        {"copy-results", tr("Copy &Results"), tr("Copy the inputs, results, bands and warnings of this panel as text")},
        {"reset", tr("Reset &Inputs"), tr("Set every input of this panel back to its default value")},
        {"show-navigator", tr("&Navigator"), tr("Show or hide the list of forms and tables")},
        {"focus-navigator", tr("Go to Na&vigator"), tr("Move the keyboard focus to the navigator")},
        {"next-entry", tr("Ne&xt Form"), tr("Show the next form or table")},
        {"previous-entry", tr("Pre&vious Form"), tr("Show the previous form or table")},
        {"zoom-in", tr("Zoom &In"), tr("Larger text, fields and charts (for a projector)")},
        {"zoom-out", tr("Zoom &Out"), tr("Smaller text, fields and charts")},
        {"zoom-reset", tr("&Actual Size"), tr("Reset the presentation zoom")},
        {"full-screen", tr("&Full Screen"), tr("Use the whole screen (for a projector)")},
        {"about", tr("&About CrashSpeed"), {}},
        {"about-qt", tr("About &Qt"), {}},
    };
    for (const auto& t : texts) {
        if (QAction* a = action(QLatin1String(t.name))) {
            a->setText(t.text);
            a->setToolTip(t.tip.isEmpty() ? QString(t.text).remove(QLatin1Char('&')) : t.tip);
            a->setStatusTip(t.tip);
        }
    }
    toolbar_->toggleViewAction()->setText(tr("&Toolbar"));
    // Short toolbar texts.
    action(QStringLiteral("new"))->setIconText(tr("New"));
    action(QStringLiteral("open"))->setIconText(tr("Open"));
    action(QStringLiteral("save"))->setIconText(tr("Save"));
    action(QStringLiteral("add-to-case"))->setIconText(tr("Add to Case"));
    for (const auto& [id, widget] : panels_) {
        updateBinding(id);
    }
    updateRecentMenu();
    updateStatus();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QMainWindow::changeEvent(event);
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
    } else if (CaseDocument::Panel* slot = document_->panel(id)) {
        // The panel shows the document's state of its form; its edits go
        // through the document's undo stack.
        auto* formPanel = new FormPanel(slot->model, stack_);
        FormPanel::Edits edits;
        edits.input = [this, id](int input, const InputState& before, InputEdit kind, int session) {
            document_->inputEdited(id, input, before, kind, session);
        };
        edits.reset = [this, id](const std::vector<InputState>& before) { document_->panelReset(id, before); };
        edits.basis = [this, id](int input, const InputState& after) {
            document_->editInput(id, input, after, InputEdit::basis);
        };
        formPanel->setEdits(std::move(edits), document_->undoStack());
        formPanel->charts()->setUncertainty(&slot->uncertainty, [this, id](const UncertaintyModel::State& before, const QString& what) {
            document_->uncertaintyEdited(id, before, what);
        });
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
    if (!p->grab().save(file, "PNG")) {
        QMessageBox::warning(this, tr("Save Panel Image"), tr("The image could not be written to %1.").arg(file));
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
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    QMainWindow::closeEvent(event);
}

// ---- The case's file --------------------------------------------------------------------------------

bool MainWindow::maybeSave() {
    if (!document_->isModified()) {
        return true;
    }
    document_->autosaveNow();  // whatever the answer, nothing is lost while it is asked
    QMessageBox box(QMessageBox::Warning, tr("Unsaved Changes"),
                    tr("The case “%1” has changes that are not saved.").arg(document_->displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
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

bool MainWindow::newCase() {
    if (!maybeSave()) {
        return false;
    }
    document_->newCase();
    statusBar()->showMessage(tr("New case."), 4000);
    return true;
}

void MainWindow::openDialog() {
    QSettings settings;
    const QString folder = settings.value(QLatin1String(settings_key::lastFolder)).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Case"), folder,
                                                      tr("CrashSpeed cases (*.json);;All files (*)"));
    if (!path.isEmpty()) {
        openCase(path);
    }
}

bool MainWindow::openCase(const QString& path) {
    // Read first: a file that does not open costs the current case nothing.
    casefile::ReadResult r = casefile::loadCase(path);
    if (!r.ok()) {
        QMessageBox::critical(this, tr("Open Case"),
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
        openCalculation(0);
        caseView_->selectCalculation(0);
    }
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(document_->filePath())), 4000);
    if (!r.warnings.isEmpty()) {
        QMessageBox::warning(this, tr("Open Case"),
                             tr("The case is open. Please note:\n\n%1").arg(r.warnings.join(QLatin1Char('\n'))));
    }
    return true;
}

bool MainWindow::saveCase() {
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

std::optional<bool> MainWindow::askOpenLocked(const QString& path, const CaseFileGuard::Holder& holder) {
    QMessageBox box(QMessageBox::Warning, tr("Open Case"),
                    tr("“%1” is open in another CrashSpeed.").arg(QFileInfo(path).fileName()), QMessageBox::NoButton, this);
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

MainWindow::ChangedOnDisk MainWindow::askChangedOnDisk() {
    QMessageBox box(QMessageBox::Warning, tr("Save Case"),
                    tr("“%1” was changed on the disk since you opened or last saved it.").arg(document_->displayName()),
                    QMessageBox::NoButton, this);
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

QString MainWindow::suggestedName(const QString& suffix) const {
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

bool MainWindow::saveAsDialog() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Case As"), suggestedName(QStringLiteral(".json")),
                                                tr("CrashSpeed cases (*.json)"));
    if (path.isEmpty()) {
        return false;
    }
    if (QFileInfo(path).suffix().isEmpty()) {
        path += QStringLiteral(".json");
    }
    return saveCaseAs(path);
}

bool MainWindow::saveCaseAs(const QString& path) {
    const bool ownFile = !document_->filePath().isEmpty() && QFileInfo(path).absoluteFilePath() == document_->filePath();
    if (ownFile && document_->fileChangedOnDisk()) {
        switch (askChangedOnDisk()) {
        case ChangedOnDisk::SaveAs:
            return saveAsDialog();
        case ChangedOnDisk::Reload: {
            casefile::ReadResult reread = casefile::loadCase(path);
            if (!reread.ok()) {
                QMessageBox::critical(this, tr("Open Case"), tr("The case file cannot be opened.\n\n%1").arg(reread.error.text()));
                return false;
            }
            document_->discard();
            document_->setCase(std::move(*reread.value), path, document_->isReadOnly());
            statusBar()->showMessage(tr("Reloaded %1").arg(QDir::toNativeSeparators(path)), 4000);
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
        QMessageBox box(QMessageBox::Critical, tr("Save Case"), tr("The case could not be saved."), QMessageBox::Ok, this);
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
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(document_->filePath())), 4000);
    } else {
        statusBar()->showMessage(tr("Saved %1. Invalid fields kept their last valid value: %2")
                                     .arg(QDir::toNativeSeparators(document_->filePath()), invalid.join(QStringLiteral("; "))),
                                 15000);
    }
    return true;
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value(QLatin1String(settings_key::recentFiles)).toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles) {
        files.removeLast();
    }
    QSettings().setValue(QLatin1String(settings_key::recentFiles), files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    if (recentMenu_ == nullptr) {
        return;
    }
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString& file = files[i];
        QAction* a = recentMenu_->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(file).fileName()));
        a->setObjectName(QStringLiteral("recent-%1").arg(i));
        a->setToolTip(QDir::toNativeSeparators(file));
        a->setStatusTip(QDir::toNativeSeparators(file));
        connect(a, &QAction::triggered, this, [this, file] { openCase(file); });
    }
    if (!files.isEmpty()) {
        recentMenu_->addSeparator();
    }
    recentMenu_->addAction(action(QStringLiteral("clear-recent")));
    action(QStringLiteral("clear-recent"))->setEnabled(!files.isEmpty());
}

bool MainWindow::offerRecovery() {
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
                    QMessageBox::NoButton, this);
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
            QMessageBox::critical(this, tr("Restore Unsaved Case"), error);
            return false;
        }
        if (document_->calculationCount() > 0) {
            openCalculation(0);
        }
        statusBar()->showMessage(tr("The case was restored; save it to keep it."), 8000);
        return true;
    }
    if (box.clickedButton() == discard) {
        CaseDocument::removeRecoveryFile(file);
    }
    return false;
}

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
    // No question: Edit ▸ Undo brings it back.
    document_->removeCalculation(index);
    statusBar()->showMessage(tr("Calculation %1 removed (Edit ▸ Undo brings it back).").arg(index + 1), 6000);
}

bool MainWindow::editCaseInfo() {
    CaseInfoDialog dialog(document_->caseData().metadata, document_->caseData().attachments, this);
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    document_->setCaseInfo(dialog.metadata(), dialog.attachments());
    return true;
}

// ---- Exports ------------------------------------------------------------------------------------

bool MainWindow::caseHasCalculations(const QString& title) {
    if (document_->calculationCount() > 0) {
        return true;
    }
    QMessageBox::information(this, title,
                             tr("The case has no calculations yet. Add the current panel's values with Case ▸ Add to Case."));
    return false;
}

void MainWindow::exportPdfDialog() {
    if (!caseHasCalculations(tr("Export Report"))) {
        return;
    }
    document_->autosaveNow();
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Report"), suggestedName(QStringLiteral(".pdf")),
                                                      tr("PDF documents (*.pdf)"));
    if (!path.isEmpty()) {
        exportPdf(path);
    }
}

bool MainWindow::exportPdf(const QString& path) {
    report::ReportOptions options;
    options.language = caseLanguage(language_);
    const report::ReportResult r = report::writeReportPdf(document_->caseData(), path, options);
    if (!r.ok) {
        QMessageBox::critical(this, tr("Export Report"), tr("The report could not be written.\n\n%1").arg(r.error));
        return false;
    }
    statusBar()->showMessage(tr("Report written to %1 (%n page(s)).", nullptr, r.pages).arg(QDir::toNativeSeparators(path)), 6000);
    return true;
}

void MainWindow::exportCsvDialog() {
    if (!caseHasCalculations(tr("Export CSV"))) {
        return;
    }
    document_->autosaveNow();
    const QString path = QFileDialog::getSaveFileName(this, tr("Export CSV"), suggestedName(QStringLiteral(".csv")),
                                                      tr("CSV files (*.csv)"));
    if (!path.isEmpty()) {
        exportCsv(path);
    }
}

bool MainWindow::exportCsv(const QString& path) {
    // With a byte-order mark: Excel and WPS then read the Chinese texts right.
    const QByteArray bytes = casefile::exportCsv(document_->caseData(), caseLanguage(language_), true);
    if (const QString error = casefile::writeFileSafely(path, bytes); !error.isEmpty()) {
        QMessageBox::critical(this, tr("Export CSV"),
                              tr("The CSV file could not be written; any file already there is unchanged.\n\n%1").arg(error));
        return false;
    }
    statusBar()->showMessage(tr("CSV written to %1").arg(QDir::toNativeSeparators(path)), 6000);
    return true;
}

void MainWindow::copyCaseResults() {
    QApplication::clipboard()->setText(casefile::resultsSummary(document_->caseData(), caseLanguage(language_)));
    statusBar()->showMessage(tr("The case's results were copied to the clipboard."), 4000);
}

void MainWindow::printCase() {
    if (!caseHasCalculations(tr("Print Report"))) {
        return;
    }
    document_->autosaveNow();
    QPrinter printer(QPrinter::HighResolution);
    printer.setDocName(suggestedName(QString()));
    QPrintDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print Report"));
    if (dialog.exec() != QDialog::Accepted) {
        return;
    }
    report::ReportOptions options;
    options.language = caseLanguage(language_);
    const report::ReportResult r = report::paintReport(document_->caseData(), printer, options);
    if (!r.ok) {
        QMessageBox::critical(this, tr("Print Report"), tr("The report could not be printed.\n\n%1").arg(r.error));
        return;
    }
    statusBar()->showMessage(tr("Report sent to the printer (%n page(s)).", nullptr, r.pages), 6000);
}

} // namespace crashspeed::ui
