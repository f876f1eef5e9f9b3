// MainWindow's actions, menus and their texts (retranslated on a language
// change): what each command is called, its shortcut, icon and tip.
#include "shell/main_window.h"

#include "teaching/teaching_entries.h"

#include "shell/about.h"
#include "help/help_pages.h"
#include "help/help_window.h"
#include "widgets/action_icons.h"
#include "annex/annex_panel.h"
#include "shell/app_setup.h"
#include "models/case_document.h"
#include "shell/case_file_controller.h"
#include "case/case_info_dialog.h"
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
// The platform's key for a standard command, else `fallback`.
QKeySequence platformKey(QKeySequence::StandardKey key, QKeyCombination fallback) {
    return QKeySequence::keyBindings(key).isEmpty() ? QKeySequence(fallback) : QKeySequence(key);
}
} // namespace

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
    connect(make(QStringLiteral("new"), QKeySequence::New, ActionIcon::newCase), &QAction::triggered, files_,
            [this] { files_->newCase(); });
    connect(make(QStringLiteral("open"), QKeySequence::Open, ActionIcon::open), &QAction::triggered, files_,
            &CaseFileController::openDialog);
    connect(make(QStringLiteral("save"), QKeySequence::Save, ActionIcon::save), &QAction::triggered, files_,
            [this] { files_->saveCase(); });
    // Save As: the platform's key (KDE, GNOME, macOS), else Ctrl+Shift+S
    // (Windows and a bare X11 have none).
    connect(make(QStringLiteral("save-as"), platformKey(QKeySequence::SaveAs, Qt::CTRL | Qt::SHIFT | Qt::Key_S)),
            &QAction::triggered, files_, [this] { files_->saveAsDialog(); });
    connect(make(QStringLiteral("export-pdf"), QKeySequence(Qt::CTRL | Qt::Key_E)), &QAction::triggered, files_,
            &CaseFileController::exportPdfDialog);
    connect(make(QStringLiteral("export-csv")), &QAction::triggered, files_, &CaseFileController::exportCsvDialog);
    connect(make(QStringLiteral("print"), QKeySequence::Print), &QAction::triggered, files_, &CaseFileController::printCase);
    connect(make(QStringLiteral("clear-recent")), &QAction::triggered, files_, &CaseFileController::clearRecentFiles);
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
    connect(make(QStringLiteral("copy-case-results")), &QAction::triggered, files_, &CaseFileController::copyCaseResults);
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
    // F1: the user guide at the page of the current form or table.
    connect(make(QStringLiteral("help-guide"), platformKey(QKeySequence::HelpContents, Qt::Key_F1)), &QAction::triggered, this,
            [this] { showHelp(help_url::forEntry(currentEntry())); });
    connect(make(QStringLiteral("help-shortcuts")), &QAction::triggered, this, [this] { showHelp(help_url::shortcuts()); });
    connect(make(QStringLiteral("about")), &QAction::triggered, this, &MainWindow::about);
    action(QStringLiteral("about"))->setMenuRole(QAction::AboutRole);
    QAction* aboutQt = make(QStringLiteral("about-qt"));
    aboutQt->setMenuRole(QAction::AboutQtRole);
    connect(aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
}

// Adds the named actions in order; "|" is a separator.
void MainWindow::addActions(QWidget* to, std::initializer_list<const char*> names) {
    for (const char* name : names) {
        if (qstrcmp(name, "|") == 0) {
            auto* separator = new QAction(to);
            separator->setSeparator(true);
            to->addAction(separator);
        } else {
            to->addAction(action(QLatin1String(name)));
        }
    }
}

void MainWindow::createMenus() {
    fileMenu_ = menuBar()->addMenu(QString());
    addActions(fileMenu_, {"new", "open"});
    recentMenu_ = fileMenu_->addMenu(QString());
    recentMenu_->setObjectName(QStringLiteral("recent-menu"));
    addActions(fileMenu_, {"save", "save-as", "|", "export-pdf", "export-csv", "print", "|", "save-image", "|", "quit"});
    editMenu_ = menuBar()->addMenu(QString());
    addActions(editMenu_, {"undo", "redo", "|", "cut", "copy", "paste", "|", "copy-results", "reset"});
    caseMenu_ = menuBar()->addMenu(QString());
    addActions(caseMenu_, {"add-to-case", "open-calculation", "rename-calculation", "remove-calculation", "|",
                           "case-info", "copy-case-results"});
    viewMenu_ = menuBar()->addMenu(QString());
    addActions(viewMenu_, {"show-navigator", "show-case", "focus-navigator", "next-entry", "previous-entry", "|",
                           "zoom-in", "zoom-out", "zoom-reset", "full-screen", "|"});
    languageMenu_ = viewMenu_->addMenu(QString());
    for (const QString& code : Language::codes()) {
        languageMenu_->addAction(action(QStringLiteral("language-") + code));
    }
    helpMenu_ = menuBar()->addMenu(QString());
    addActions(helpMenu_, {"help-guide", "help-shortcuts", "|", "about", "about-qt"});

    toolbar_ = addToolBar(QString());
    toolbar_->setObjectName(QStringLiteral("main-toolbar"));
    toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    addActions(toolbar_, {"new", "open", "save", "|", "undo", "redo", "|", "previous-entry", "next-entry", "|", "reset",
                          "copy-results", "|", "zoom-out", "zoom-in"});
    viewMenu_->insertAction(action(QStringLiteral("show-navigator")), toolbar_->toggleViewAction());
    // The icons are vector drawings: the presentation zoom scales them with the text.
    const int iconSide = style()->pixelMetric(QStyle::PM_ToolBarIconSize, nullptr, toolbar_);
    connect(&zoom_, &Zoom::changed, toolbar_, [this, iconSide](double factor) {
        const int side = static_cast<int>(std::lround(iconSide * factor));
        toolbar_->setIconSize(QSize(side, side));
    });
}

void MainWindow::showHelp(const QUrl& page) {
    if (help_ == nullptr) {
        // The shortcuts page lists the window's commands and the current panel's.
        help_ = new HelpWindow([this] { return shortcutGroups(menuBar(), currentPanel()); }, this);
    }
    help_->showPage(page);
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
        {"export-pdf", tr("&Export Report…"), tr("Write the speed identification report of the case as PDF, or as OpenDocument text for a word processor")},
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
        {"copy-results", tr("Copy Re&sults"), tr("Copy the inputs, results, bands and warnings of this panel as text")},
        {"reset", tr("Reset &Inputs"), tr("Set every input of this panel back to its default value")},
        {"show-navigator", tr("&Navigator"), tr("Show or hide the list of forms and tables")},
        {"focus-navigator", tr("&Go to Navigator"), tr("Move the keyboard focus to the navigator")},
        {"next-entry", tr("Ne&xt Form"), tr("Show the next form or table")},
        {"previous-entry", tr("&Previous Form"), tr("Show the previous form or table")},
        {"zoom-in", tr("Zoom &In"), tr("Larger text, fields and charts (for a projector)")},
        {"zoom-out", tr("Zoom &Out"), tr("Smaller text, fields and charts")},
        {"zoom-reset", tr("&Actual Size"), tr("Reset the presentation zoom")},
        {"full-screen", tr("&Full Screen"), tr("Use the whole screen (for a projector)")},
        {"help-guide", tr("&User Guide"), tr("The user guide, at the page of the current form")},
        {"help-shortcuts", tr("&Keyboard Shortcuts"), tr("Every command that has a key")},
        {"about", tr("&About CrashSpeed"), {}},
        {"about-qt", tr("About &Qt"), {}},
    };
    for (const auto& t : texts) {
        if (QAction* a = action(QLatin1String(t.name))) {
            a->setText(t.text);
            // The command's own name, which the shortcuts page lists (undo's text changes with the step).
            a->setProperty(kCommandNameProperty, t.text);
            a->setToolTip(t.tip.isEmpty() ? QString(t.text).remove(QLatin1Char('&')) : t.tip);
            a->setStatusTip(t.tip);
        }
    }
    toolbar_->toggleViewAction()->setText(tr("&Toolbar"));
    // Short toolbar texts, without accelerators: a tool button has none (Qt
    // would show the Chinese "(&V)" as "(V)").
    const Text iconTexts[] = {
        {"new", tr("New"), {}},           {"open", tr("Open"), {}},
        {"save", tr("Save"), {}},         {"add-to-case", tr("Add to Case"), {}},
        {"previous-entry", tr("Previous"), {}}, {"next-entry", tr("Next"), {}},
        {"reset", tr("Reset"), {}},       {"copy-results", tr("Copy Results"), {}},
        {"zoom-in", tr("Zoom In"), {}},   {"zoom-out", tr("Zoom Out"), {}},
    };
    for (const auto& t : iconTexts) {
        action(QLatin1String(t.name))->setIconText(t.text);
    }
    for (const auto& [id, widget] : panels_) {
        updateBinding(id);
    }
    updateRecentMenu();
    updateStatus();
}

} // namespace crashspeed::ui
