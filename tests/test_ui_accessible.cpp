// Accessible names and descriptions (issue #15, "Accessible"), offscreen,
// through Qt's own accessibility interfaces (what AT-SPI is given): every
// control of the window's shell (navigator, case view, toolbar), of every
// Annex B table, teaching view and Uncertainty tab, and of the user guide
// has a name, and no name or description carries HTML, in both languages.
// The form panels' input rows and results are the sheet's (ui/panel); the
// AT-SPI walk on the X server (tests/a11y) checks the whole window.
#include "gui_fixture.h"
#include "language_rows.h"

#include "case/case_view.h"
#include "help/help_pages.h"
#include "help/help_window.h"
#include "panel/chart_tabs.h"
#include "panel/form_panel.h"
#include "registry.h"
#include "shell/main_window.h"
#include "shell/navigator.h"
#include "uncertainty/uncertainty_view.h"

#include <QAccessible>
#include <QRegularExpression>
#include <QTabBar>
#include <QToolBar>

#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;

namespace {

bool isControl(QAccessible::Role role) {
    switch (role) {
    case QAccessible::PushButton:
    case QAccessible::CheckBox:
    case QAccessible::RadioButton:
    case QAccessible::ComboBox:
    case QAccessible::EditableText:
    case QAccessible::SpinBox:
    case QAccessible::PageTab:
    case QAccessible::Table:
    case QAccessible::Tree:
    case QAccessible::List:
    case QAccessible::Slider:
    case QAccessible::ButtonMenu:
    case QAccessible::ButtonDropDown:
    case QAccessible::MenuItem:
        return true;
    default:
        return false;
    }
}

const QRegularExpression& htmlTag() {
    static const QRegularExpression tag(QStringLiteral("<\\s*/?\\s*[A-Za-z][A-Za-z0-9]*(\\s[^<>]*)?/?\\s*>|&(lt|gt|amp|nbsp);"));
    return tag;
}

void checkInterface(QAccessibleInterface* iface, const QString& where, QStringList& failures) {
    if (iface == nullptr || !iface->isValid()) {
        return;
    }
    const QString name = iface->text(QAccessible::Name);
    const QString description = iface->text(QAccessible::Description);
    if (isControl(iface->role()) && name.trimmed().isEmpty()) {
        failures << QStringLiteral("%1: a control (role %2) without a name").arg(where).arg(iface->role());
    }
    for (const QString& text : {name, description}) {
        if (text.contains(htmlTag())) {
            failures << QStringLiteral("%1: HTML in \"%2\"").arg(where, text.left(120));
        }
    }
}

// Every visible widget under `root`, and the tabs of its tab bars.
QStringList problemsUnder(QWidget* root) {
    QStringList failures;
    QList<QWidget*> widgets = root->findChildren<QWidget*>();
    widgets.prepend(root);
    for (QWidget* w : widgets) {
        if (!w->isVisibleTo(root->window())) {
            continue;
        }
        const QString where = QStringLiteral("%1 (%2)").arg(w->objectName(), QString::fromLatin1(w->metaObject()->className()));
        QAccessibleInterface* iface = QAccessible::queryAccessibleInterface(w);
        checkInterface(iface, where, failures);
        if (qobject_cast<QTabBar*>(w) != nullptr && iface != nullptr) {
            for (int i = 0; i < iface->childCount(); ++i) {
                checkInterface(iface->child(i), where + QStringLiteral(" tab %1").arg(i), failures);
            }
        }
    }
    return failures;
}

} // namespace

class TestUiAccessible : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();

    void shellControlsHavePlainNames_data();
    void shellControlsHavePlainNames();
    void uncertaintyTabsHavePlainNames_data();
    void uncertaintyTabsHavePlainNames();
};

void TestUiAccessible::init() {
    QVERIFY(fixture_->language().apply(QStringLiteral("en")));
    QVERIFY(fixture_->openWindow(window_, QSize(1440, 900)));
}

void TestUiAccessible::shellControlsHavePlainNames_data() { test::addLanguageRows(); }

// The navigator, the case view (with a calculation), the toolbar, every
// Annex B table and teaching view, and the user guide's window.
void TestUiAccessible::shellControlsHavePlainNames() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QVERIFY(window_->showEntry(QStringLiteral("gbt-frontal")));
    QVERIFY(window_->addCurrentToCase() >= 0);
    QStringList failures = problemsUnder(window_->navigator());
    failures << problemsUnder(window_->caseView());
    failures << problemsUnder(window_->findChild<QToolBar*>(QStringLiteral("main-toolbar")));
    int views = 0;
    for (const QString& entry : window_->navigator()->entries()) {
        if (findForm(entry.toStdString()) == nullptr) {
            QVERIFY2(window_->showEntry(entry), qPrintable(entry));
            failures << problemsUnder(window_->currentPanel());
            ++views;
        }
    }
    QVERIFY(views >= 7);  // Tables B.1-B.5, the paper verification, the errata
    window_->showHelp(help_url::form(QStringLiteral("gbt-frontal")));
    QVERIFY(window_->helpWindow() != nullptr);
    failures << problemsUnder(window_->helpWindow());
    failures.removeDuplicates();
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

void TestUiAccessible::uncertaintyTabsHavePlainNames_data() { test::addLanguageRows(); }

// The Uncertainty tab of every form: distributions, their parameters (which
// parameter of which input), samples, seed, run, outputs, statistics.
void TestUiAccessible::uncertaintyTabsHavePlainNames() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QStringList failures;
    for (const FormSpec& form : forms()) {
        const QString id = QString::fromStdString(form.id);
        QVERIFY2(window_->showEntry(id), qPrintable(id));
        auto* tabs = window_->currentPanel()->findChild<ChartTabs*>();
        QVERIFY2(tabs != nullptr, qPrintable(id));
        auto* view = qobject_cast<UncertaintyView*>(tabs->showChart(ChartTabs::Kind::uncertainty));
        QVERIFY2(view != nullptr, qPrintable(id));
        QTRY_VERIFY2(view->isVisible(), qPrintable(id));
        failures << problemsUnder(view);
    }
    failures.removeDuplicates();
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join(QLatin1Char('\n'))));
}

QTEST_MAIN(TestUiAccessible)
#include "test_ui_accessible.moc"
