#include "main_window.h"

#include "about.h"
#include "annex_panel.h"
#include "app_setup.h"
#include "core_text.h"
#include "form_model.h"
#include "form_panel.h"
#include "language.h"
#include "navigator.h"
#include "registry.h"
#include "zoom.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>

namespace crashspeed::ui {

MainWindow::MainWindow(Language& language, Zoom& zoom, QWidget* parent)
    : QMainWindow(parent), language_(language), zoom_(zoom), navigator_(new Navigator(this)),
      stack_(new QStackedWidget(this)), splitter_(new QSplitter(Qt::Horizontal, this)),
      zoomLabel_(new QLabel(this)), stateLabel_(new QLabel(this)) {
    setObjectName(QStringLiteral("main-window"));
    splitter_->setObjectName(QStringLiteral("main-splitter"));
    splitter_->addWidget(navigator_);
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
    retranslate();
    resize(1280, 800);
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& name) const {
    const auto it = actions_.find(name);
    return it == actions_.end() ? nullptr : it->second;
}

void MainWindow::createActions() {
    auto make = [this](const QString& name, QKeySequence shortcut = {}, QStyle::StandardPixmap icon = QStyle::SP_CustomBase) {
        auto* a = new QAction(this);
        a->setObjectName(name);
        if (!shortcut.isEmpty()) {
            a->setShortcut(shortcut);
        }
        if (icon != QStyle::SP_CustomBase) {
            a->setIcon(style()->standardIcon(icon));
        }
        addAction(a);
        actions_[name] = a;
        return a;
    };
    connect(make(QStringLiteral("save-image"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), QStyle::SP_DialogSaveButton),
            &QAction::triggered, this, &MainWindow::savePanelImage);
    QAction* quit = make(QStringLiteral("quit"), QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    connect(make(QStringLiteral("undo"), QKeySequence::Undo), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->undo(); }); });
    connect(make(QStringLiteral("redo"), QKeySequence::Redo), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->redo(); }); });
    connect(make(QStringLiteral("cut"), QKeySequence::Cut), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->cut(); }); });
    connect(make(QStringLiteral("copy"), QKeySequence::Copy), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->copy(); }); });
    connect(make(QStringLiteral("paste"), QKeySequence::Paste), &QAction::triggered, this,
            [this] { editFocused([](QLineEdit* e) { e->paste(); }); });
    connect(make(QStringLiteral("copy-results"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C), QStyle::SP_FileDialogDetailedView),
            &QAction::triggered, this, &MainWindow::copyResults);
    connect(make(QStringLiteral("reset"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), QStyle::SP_BrowserReload),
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
    connect(make(QStringLiteral("next-entry"), QKeySequence(Qt::CTRL | Qt::Key_PageDown), QStyle::SP_ArrowDown),
            &QAction::triggered, this, [this] { navigator_->step(1); });
    connect(make(QStringLiteral("previous-entry"), QKeySequence(Qt::CTRL | Qt::Key_PageUp), QStyle::SP_ArrowUp),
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
    viewMenu_ = menuBar()->addMenu(QString());
    viewMenu_->addAction(action(QStringLiteral("show-navigator")));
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
    toolbar_->addAction(action(QStringLiteral("previous-entry")));
    toolbar_->addAction(action(QStringLiteral("next-entry")));
    toolbar_->addSeparator();
    toolbar_->addAction(action(QStringLiteral("reset")));
    toolbar_->addAction(action(QStringLiteral("copy-results")));
    toolbar_->addAction(action(QStringLiteral("save-image")));
    toolbar_->addSeparator();
    toolbar_->addAction(action(QStringLiteral("zoom-out")));
    toolbar_->addAction(action(QStringLiteral("zoom-in")));
    viewMenu_->insertAction(action(QStringLiteral("show-navigator")), toolbar_->toggleViewAction());
}

void MainWindow::retranslate() {
    fileMenu_->setTitle(tr("&File"));
    editMenu_->setTitle(tr("&Edit"));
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
        {"save-image", tr("&Save Panel Image…"), tr("Save the current panel as a PNG image")},
        {"quit", tr("&Quit"), tr("Quit CrashSpeed")},
        {"undo", tr("&Undo"), tr("Undo the last edit in the current field")},
        {"redo", tr("&Redo"), tr("Redo the last undone edit in the current field")},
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
    } else if (const FormSpec* form = findForm(id.toStdString())) {
        auto* formPanel = new FormPanel(*form, stack_);
        connect(formPanel, &FormPanel::evaluated, this, [this] { updateStatus(); });
        created = formPanel;
    }
    if (created != nullptr) {
        stack_->addWidget(created);
        panels_[id] = created;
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
    for (const char* name : {"copy-results", "reset"}) {
        action(QLatin1String(name))->setEnabled(isForm);
    }
    if (!isForm) {
        stateLabel_->clear();
        setWindowTitle(tr("CrashSpeed"));
        return;
    }
    const bool ok = panel->model().evaluation().ok();
    stateLabel_->setText(ok ? tr("Results current") : tr("Results not current"));
    stateLabel_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b71c1c; font-weight: bold"));
    setWindowTitle(tr("%1 — CrashSpeed").arg(formTitle(panel->form())));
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
    saveSettings();
    QMainWindow::closeEvent(event);
}

} // namespace crashspeed::ui
