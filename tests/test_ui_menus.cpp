// The menus, the toolbar and the keys (issue #15, "Keyboard"): every menu,
// the menu bar and the toolbar have unique accelerators in both languages;
// no two commands share a key sequence; Save As has a key.
#include "gui_fixture.h"
#include "language_rows.h"

#include "help/action_text.h"
#include "panel/chart_tabs.h"
#include "shell/main_window.h"
#include "shell/navigator.h"

#include <QAction>
#include <QAbstractButton>
#include <QFileDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QToolBar>
#include <QToolButton>

#include <map>
#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;

namespace {

// The texts that carry an accelerator in one menu (or the menu bar): each
// letter at most once. Returns the clashes as "letter: text, text".
QStringList clashes(const QString& where, const QList<QAction*>& actions) {
    std::map<QChar, QStringList> byLetter;
    for (const QAction* a : actions) {
        if (a->isSeparator() || !a->isVisible()) {
            continue;
        }
        const QString text = a->menu() != nullptr ? a->menu()->title() : a->text();
        if (const QChar letter = acceleratorOf(text); !letter.isNull()) {
            byLetter[letter] << text;
        }
    }
    QStringList out;
    for (const auto& [letter, texts] : byLetter) {
        if (texts.size() > 1) {
            out << QStringLiteral("%1: %2 share '%3'").arg(where, texts.join(QStringLiteral(", ")), letter);
        }
    }
    return out;
}

} // namespace

class TestUiMenus : public test::WindowSuite {
    Q_OBJECT

private slots:
    void acceleratorsAreUniqueInEveryMenu_data();
    void acceleratorsAreUniqueInEveryMenu();
    void everyMenuEntryHasAnAccelerator_data();
    void everyMenuEntryHasAnAccelerator();
    void toolbarTextsCarryNoAccelerator_data();
    void toolbarTextsCarryNoAccelerator();
    void windowMnemonicsAreUnique_data();
    void windowMnemonicsAreUnique();
    void noTwoCommandsShareAKey();
    void saveAsHasAKey();
    void helpMenuHasTheGuide();
};

void TestUiMenus::acceleratorsAreUniqueInEveryMenu_data() { test::addLanguageRows(); }

void TestUiMenus::acceleratorsAreUniqueInEveryMenu() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QStringList found = clashes(QStringLiteral("menu bar"), window_->menuBar()->actions());
    int menus = 0;
    for (QMenu* menu : window_->menuBar()->findChildren<QMenu*>()) {
        found << clashes(menu->title(), menu->actions());
        ++menus;
    }
    QVERIFY2(menus >= 7, qPrintable(QString::number(menus)));  // File, Recent, Edit, Case, View, Language, Help
    QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
}

void TestUiMenus::everyMenuEntryHasAnAccelerator_data() { test::addLanguageRows(); }

// Every command of the menus can be reached with its letter; the languages
// (each named in itself) are the exception.
void TestUiMenus::everyMenuEntryHasAnAccelerator() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QStringList missing;
    for (QAction* top : window_->menuBar()->actions()) {
        if (acceleratorOf(top->text()).isNull()) {
            missing << top->text();
        }
    }
    for (QMenu* menu : window_->menuBar()->findChildren<QMenu*>()) {
        for (QAction* a : menu->actions()) {
            const bool languageEntry = a->objectName().startsWith(QLatin1String("language-"));
            const QString text = a->menu() != nullptr ? a->menu()->title() : a->text();
            if (!a->isSeparator() && !languageEntry && acceleratorOf(text).isNull()) {
                missing << menu->title() + QStringLiteral(" ▸ ") + text;
            }
        }
    }
    QVERIFY2(missing.isEmpty(), qPrintable(missing.join(QLatin1Char('\n'))));
}

void TestUiMenus::toolbarTextsCarryNoAccelerator_data() { test::addLanguageRows(); }

// A tool button has no accelerator: its text must show none, neither "&"
// nor the Chinese "(V)" that Qt leaves of "(&V)" (issue #15: 上一项(V)).
void TestUiMenus::toolbarTextsCarryNoAccelerator() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    auto* toolbar = window_->findChild<QToolBar*>(QStringLiteral("main-toolbar"));
    QVERIFY(toolbar != nullptr);
    const QRegularExpression leftover(QStringLiteral("[&]|\\([A-Za-z]\\)"));
    int buttons = 0;
    for (QToolButton* button : toolbar->findChildren<QToolButton*>()) {
        if (button->defaultAction() == nullptr) {
            continue;  // the overflow button
        }
        ++buttons;
        QVERIFY2(!button->text().contains(leftover), qPrintable(button->text()));
        QVERIFY2(!button->text().isEmpty(), qPrintable(button->defaultAction()->objectName()));
    }
    QVERIFY(buttons >= 10);
}

void TestUiMenus::windowMnemonicsAreUnique_data() { test::addLanguageRows(); }

// Alt+letter in the window: the menu bar's titles and the visible buttons and
// labelled fields (case view, chart controls, Uncertainty tab) each take a
// letter once; a clash makes Alt+letter only cycle between them.
void TestUiMenus::windowMnemonicsAreUnique() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QVERIFY(window_->showEntry(QStringLiteral("throw-analysis")));
    QVERIFY(window_->addCurrentToCase() >= 0);  // the case view's buttons enabled
    auto* tabs = window_->currentPanel()->findChild<ChartTabs*>();
    QVERIFY(tabs != nullptr);
    for (ChartTabs::Kind kind : {ChartTabs::Kind::sweep, ChartTabs::Kind::uncertainty}) {
        QVERIFY(tabs->showChart(kind) != nullptr);
        QList<QAction*> fake;  // the texts, as actions for clashes()
        auto add = [&fake, this](const QString& text) {
            auto* a = new QAction(text, window_.get());
            fake << a;
        };
        for (QAction* top : window_->menuBar()->actions()) {
            add(top->text());
        }
        for (QWidget* w : window_->findChildren<QWidget*>()) {
            if (!w->isVisibleTo(window_.get())) {
                continue;
            }
            if (auto* button = qobject_cast<QAbstractButton*>(w)) {
                add(button->text());
            } else if (auto* label = qobject_cast<QLabel*>(w); label != nullptr && label->buddy() != nullptr) {
                add(label->text());
            }
        }
        const QStringList found = clashes(QStringLiteral("window"), fake);
        qDeleteAll(fake);
        QVERIFY2(found.isEmpty(), qPrintable(found.join(QLatin1Char('\n'))));
    }
}

// Every panel built, then every command of the window with its keys: no key
// sequence twice (Qt then does neither, "ambiguous shortcut").
void TestUiMenus::noTwoCommandsShareAKey() {
    for (const QString& entry : window_->navigator()->entries()) {
        QVERIFY2(window_->showEntry(entry), qPrintable(entry));
    }
    std::map<QString, QStringList> byKey;
    for (const QAction* a : window_->findChildren<QAction*>()) {
        for (const QKeySequence& key : a->shortcuts()) {
            byKey[key.toString(QKeySequence::PortableText)] << a->objectName() + QLatin1Char('/') + plainActionText(a->text());
        }
    }
    QVERIFY(byKey.size() > 20);
    QStringList shared;
    for (const auto& [key, names] : byKey) {
        // One panel's field commands appear once per panel: the same name is one command.
        QStringList distinct = names;
        distinct.removeDuplicates();
        if (distinct.size() > 1) {
            shared << key + QStringLiteral(": ") + distinct.join(QStringLiteral(", "));
        }
    }
    QVERIFY2(shared.isEmpty(), qPrintable(shared.join(QLatin1Char('\n'))));
}

// Save As: the platform's key where it has one, else Ctrl+Shift+S; the key
// opens the Save Case As dialog.
void TestUiMenus::saveAsHasAKey() {
    QAction* saveAs = window_->action(QStringLiteral("save-as"));
    QVERIFY(saveAs != nullptr);
    const QList<QKeySequence> platform = QKeySequence::keyBindings(QKeySequence::SaveAs);
    const QKeySequence expected = platform.isEmpty() ? QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S) : platform.front();
    QCOMPARE(saveAs->shortcut(), expected);
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QString title;
    fixture_->expectDialog([&title](QDialog* dialog) {
        title = dialog->windowTitle();
        dialog->reject();
    });
    QTest::keySequence(window_.get(), expected);
    QTRY_VERIFY(fixture_->dialogHandled());
    QCOMPARE(title, QStringLiteral("Save Case As"));
}

void TestUiMenus::helpMenuHasTheGuide() {
    QAction* guide = window_->action(QStringLiteral("help-guide"));
    QVERIFY(guide != nullptr);
    const QList<QKeySequence> platform = QKeySequence::keyBindings(QKeySequence::HelpContents);
    QCOMPARE(guide->shortcut(), platform.isEmpty() ? QKeySequence(Qt::Key_F1) : platform.front());
    bool inHelpMenu = false;
    for (QAction* top : window_->menuBar()->actions()) {
        if (top->menu() != nullptr && top->menu()->actions().contains(guide)) {
            inHelpMenu = plainActionText(top->text()) == QLatin1String("Help");
        }
    }
    QVERIFY(inHelpMenu);
}

QTEST_MAIN(TestUiMenus)
#include "test_ui_menus.moc"
