// The main window: navigator, one panel per entry (built on first use and
// kept, so that each keeps its values), menus, toolbar, status bar, and the
// settings (geometry, language, zoom, last entry).
#pragma once

#include <QMainWindow>

#include <map>

class QAction;
class QActionGroup;
class QLabel;
class QLineEdit;
class QMenu;
class QSplitter;
class QStackedWidget;
class QToolBar;

namespace crashspeed::ui {

class FormPanel;
class Language;
class Navigator;
class Zoom;

class MainWindow : public QMainWindow {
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

protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void createActions();
    void createMenus();
    void retranslate();
    void updateStatus();
    void copyResults();
    void savePanelImage();
    void about();
    void editFocused(void (*op)(QLineEdit*));

    Language& language_;
    Zoom& zoom_;
    Navigator* navigator_;
    QStackedWidget* stack_;
    QSplitter* splitter_;
    QToolBar* toolbar_ = nullptr;
    std::map<QString, QWidget*> panels_;
    QLabel* zoomLabel_;
    QLabel* stateLabel_;

    QMenu* fileMenu_ = nullptr;
    QMenu* editMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* languageMenu_ = nullptr;
    QMenu* helpMenu_ = nullptr;
    QActionGroup* languageGroup_ = nullptr;
    std::map<QString, QAction*> actions_;
};

} // namespace crashspeed::ui
