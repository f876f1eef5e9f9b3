// The main window: navigator and case view, one panel per entry (built on
// first use and kept, so that each keeps its values), menus, toolbar, status
// bar, the settings (geometry, language, zoom, last entry, recent files). The
// case's file commands and their questions are CaseFileController's.
#pragma once

#include "widgets/retranslating.h"

#include <QMainWindow>

#include <initializer_list>
#include <map>

class QAction;
class QActionGroup;
class QLabel;
class QLineEdit;
class QMenu;
class QUndoStack;
class QUrl;
class QSplitter;
class QStackedWidget;
class QToolBar;

namespace crashspeed::ui {

class CaseDocument;
class CaseFileController;
class CaseView;
class FormPanel;
class HelpWindow;
class Language;
class Navigator;
class Zoom;

// The size of a first start (no saved geometry): 1280 × 800 at 100 %, and
// as much more as the zoom asks (a projector's 150 % on 1920 × 1080 opened
// at 1369 × 800, its chart pane behind a scroll bar), within 95 % of the
// screen's free area `available`; never below 1280 × 800.
QSize firstWindowSize(const QSize& available, double zoom);

class MainWindow : public Retranslating<QMainWindow> {
    Q_OBJECT

public:
    MainWindow(Language& language, Zoom& zoom, QWidget* parent = nullptr);
    ~MainWindow() override;

    Navigator* navigator() const { return navigator_; }
    // Shows an entry (form id or "annex:B.1"); false when unknown.
    bool showEntry(const QString& id);
    QString currentEntry() const;
    QWidget* currentPanel() const;
    FormPanel* formPanel(const QString& formId);  // built when needed
    QWidget* panel(const QString& id);            // built when needed

    QAction* action(const QString& name) const;  // by object name, for tests
    void restoreSettings();
    void saveSettings() const;

    CaseDocument* document() const { return document_; }
    CaseView* caseView() const { return caseView_; }

    // The case's file commands (the menus' entries, without their file
    // dialogs), as CaseFileController does them.
    CaseFileController* files() const { return files_; }
    bool newCase();
    bool openCase(const QString& path);
    bool saveCase();
    bool saveCaseAs(const QString& path);
    bool exportPdf(const QString& path);
    bool exportCsv(const QString& path);
    void copyCaseResults();
    bool maybeSave();

    // The current panel's values as a new calculation of the case; its index or -1.
    int addCurrentToCase();
    // Shows calculation `index` in its panel, which then edits it.
    bool openCalculation(int index);
    bool editCaseInfo();  // the case information dialog; true when accepted

    bool offerRecovery();

    // The user guide at `page` (help_url); the window is made on first use.
    void showHelp(const QUrl& page);
    HelpWindow* helpWindow() const { return help_; }
    QStringList recentFiles() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void createMenus();
    void addActions(QWidget* to, std::initializer_list<const char*> names);
    void retranslate() override;
    void updateStatus();
    void copyResults();
    void savePanelImage();
    void about();
    void editFocused(void (*op)(QLineEdit*));
    void updateTitle();
    void updateBinding(const QString& formId);
    void updateCaseActions();
    void updateRecentMenu();
    void renameCalculation(int index);
    void removeCalculation(int index);
    void undoRedo(bool undo);

    Language& language_;
    Zoom& zoom_;
    CaseDocument* document_;
    CaseFileController* files_;
    Navigator* navigator_;
    CaseView* caseView_;
    QSplitter* leftColumn_;
    bool followChanges_ = false;  // undo and redo from the menu show the panel they change
    QStackedWidget* stack_;
    QSplitter* splitter_;
    QToolBar* toolbar_ = nullptr;
    std::map<QString, QWidget*> panels_;
    QLabel* zoomLabel_;
    QLabel* stateLabel_;

    QMenu* fileMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* editMenu_ = nullptr;
    QMenu* caseMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* languageMenu_ = nullptr;
    QMenu* helpMenu_ = nullptr;
    QActionGroup* languageGroup_ = nullptr;
    HelpWindow* help_ = nullptr;
    std::map<QString, QAction*> actions_;
};

} // namespace crashspeed::ui
