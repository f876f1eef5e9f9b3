// The user guide (issue #15, "Help"): a page for every form in both
// languages, with its formulas typeset; the bundled guide in both
// languages with every section the contents name; links that lead
// somewhere; the shortcuts page read from the actions; F1 opens the current
// form's page, and the window follows a change of language.
#include "gui_fixture.h"
#include "language_rows.h"

#include "help/help_browser.h"
#include "help/help_pages.h"
#include "help/help_window.h"
#include "models/core_text.h"
#include "registry.h"
#include "shell/main_window.h"

#include <QAction>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTextBrowser>
#include <QTreeWidget>

#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;

class TestHelp : public test::WindowSuite {
    Q_OBJECT

private slots:
    void everyFormHasAPage_data();
    void everyFormHasAPage();
    void frontalPageFollowsTheStandard();
    void guideHasEverySection_data();
    void guideHasEverySection();
    void linksLeadToPages_data();
    void linksLeadToPages();
    void shortcutsPageListsTheCommands();
    void f1OpensTheCurrentFormsPage();
    void helpFollowsTheLanguage();
};

namespace {

// The help: links of a page.
QStringList helpLinks(const QString& html) {
    static const QRegularExpression href(QStringLiteral("href=\"(help:[^\"]*)\""));
    QStringList out;
    for (auto it = href.globalMatch(html); it.hasNext();) {
        out << it.next().captured(1);
    }
    out.removeDuplicates();
    return out;
}

} // namespace

void TestHelp::everyFormHasAPage_data() { test::addLanguageRows(); }

// Every form of the registry: its title, reference, every used input's symbol
// and every output's symbol on its page, and each formula typesets to an image.
void TestHelp::everyFormHasAPage() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    HelpBrowser browser({});
    browser.resize(800, 600);
    QVERIFY(forms().size() >= 19);
    for (const FormSpec& form : forms()) {
        const QString id = QString::fromStdString(form.id);
        const QString html = HelpPages::formPage(id);
        QVERIFY2(!html.isEmpty(), qPrintable(id));
        QVERIFY2(html.contains(formTitle(form).toHtmlEscaped()), qPrintable(id));
        QVERIFY2(html.contains(formReference(form).toHtmlEscaped()), qPrintable(id));
        for (const InputSpec& input : form.inputs) {
            if (input.used) {
                QVERIFY2(html.contains(inputShortName(input).toHtmlEscaped()), qPrintable(id + QLatin1Char(' ') + QString::fromStdString(input.id)));
            }
        }
        for (const OutputSpec& output : form.outputs) {
            QVERIFY2(html.contains(displaySymbol(output).toHtmlEscaped()), qPrintable(id + QLatin1Char(' ') + QString::fromStdString(output.id)));
        }
        const QList<HelpFormula> formulas = formFormulas(id);
        QVERIFY2(form.derive == nullptr || !formulas.isEmpty(), qPrintable(id));
        for (int i = 0; i < formulas.size(); ++i) {
            QVERIFY2(html.contains(QStringLiteral("formula:%1/%2").arg(id).arg(i)), qPrintable(id));
            const QImage image = browser.formulaImage(id, i);
            QVERIFY2(!image.isNull() && image.width() > 20 && image.height() > 8, qPrintable(id + QLatin1Char(' ') + formulas[i].tex));
        }
        QVERIFY(browser.formulaImage(id, static_cast<int>(formulas.size())).isNull());
    }
    QVERIFY(HelpPages::formPage(QStringLiteral("no-such-form")).isEmpty());
}

// GB/T 33195-2016 Table A.1 row 1 (reference/gbt-33195-2016.md): the title
// "轿车与轿车正面碰撞", the 105.3 km/h per metre of plastic deformation, the
// two deformation shapes of Figs. A.1 and A.2 and the sign rule of note 2.
void TestHelp::frontalPageFollowsTheStandard() {
    const QString en = HelpPages::formPage(QStringLiteral("gbt-frontal"));
    QVERIFY(en.contains(QStringLiteral("Table A.1 row 1")));
    QVERIFY(en.contains(QStringLiteral("105.3")));
    QVERIFY(en.contains(QStringLiteral("Fig. A.1")));
    QVERIFY(en.contains(QStringLiteral("Fig. A.2")));
    QVERIFY(en.contains(QStringLiteral("Note 1")));
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    const QString zh = HelpPages::formPage(QStringLiteral("gbt-frontal"));
    QVERIFY(zh.contains(QStringLiteral("轿车与轿车正面碰撞")));
    QVERIFY(zh.contains(QStringLiteral("表 A.1 序号 1")));
    QVERIFY(zh.contains(QStringLiteral("105.3")));
    QVERIFY(zh.contains(QStringLiteral("注1")) || zh.contains(QStringLiteral("注 1")));
    QVERIFY(zh != en);
}

void TestHelp::guideHasEverySection_data() { test::addLanguageRows(); }

void TestHelp::guideHasEverySection() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    const QString guide = HelpPages::guidePage();
    QVERIFY(guide.size() > 3000);
    for (const HelpSection& section : HelpPages::guideSections()) {
        QVERIFY2(guide.contains(QStringLiteral("<a name=\"%1\">").arg(section.anchor)), qPrintable(section.anchor));
    }
    // In its language: the Chinese guide in the standard's words.
    if (language == QLatin1String("zh_CN")) {
        QVERIFY(guide.contains(QStringLiteral("车速鉴定报告")));
        QVERIFY(guide.contains(QStringLiteral("取值依据")));
        QVERIFY(guide.contains(QStringLiteral("汽车滑动附着系数参考值")));
    } else {
        QVERIFY(guide.contains(QStringLiteral("speed identification report")));
        QVERIFY(!guide.contains(QStringLiteral("车速")));
    }
}

void TestHelp::linksLeadToPages_data() { test::addLanguageRows(); }

// From the contents, every page and every link on it: each help: address is
// a page, each anchor is in its page.
void TestHelp::linksLeadToPages() {
    QFETCH(QString, language);
    QVERIFY(fixture_->language().apply(language));
    QStringList queue{help_url::contents().toString()};
    QStringList seen;
    while (!queue.isEmpty()) {
        const QUrl url(queue.takeFirst());
        const QString html = HelpPages::page(url, {});
        QVERIFY2(!html.isEmpty(), qPrintable(url.toString()));
        if (url.hasFragment()) {
            QVERIFY2(html.contains(QStringLiteral("<a name=\"%1\">").arg(url.fragment())), qPrintable(url.toString()));
        }
        seen << url.toString();
        for (const QString& link : helpLinks(html)) {
            if (!seen.contains(link) && !queue.contains(link)) {
                queue << link;
            }
        }
    }
    QVERIFY2(seen.size() >= static_cast<int>(forms().size()) + 10, qPrintable(seen.join(QLatin1Char(' '))));
    for (const FormSpec& form : forms()) {
        QVERIFY(seen.contains(help_url::form(QString::fromStdString(form.id)).toString()));
    }
}

// The shortcuts page is the actions' own keys: Save As is Ctrl+Shift+S here
// (the brief of issue #15), the guide F1, and every menu command with a key.
void TestHelp::shortcutsPageListsTheCommands() {
    const QList<ShortcutGroup> groups = shortcutGroups(window_->menuBar(), window_->currentPanel());
    const QString html = HelpPages::shortcutsPage(groups);
    QVERIFY(html.contains(QStringLiteral("Save As…")));
    QVERIFY(html.contains(QStringLiteral("Ctrl+Shift+S")));
    QVERIFY(html.contains(QStringLiteral("User Guide")));
    QVERIFY(html.contains(QStringLiteral("<b>F1</b>")));
    for (QMenu* menu : window_->menuBar()->findChildren<QMenu*>()) {
        for (QAction* a : menu->actions()) {
            if (!a->shortcut().isEmpty()) {
                QVERIFY2(html.contains(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped()), qPrintable(a->objectName()));
            }
        }
    }
    QVERIFY(!html.contains(QLatin1Char('&') + QStringLiteral("Save")));  // accelerators removed

    // Undo is listed by its name, not by the step it would undo now.
    QVERIFY(window_->showEntry(QStringLiteral("gbt-frontal")));
    auto* field = window_->currentPanel()->findChild<QLineEdit*>();
    QVERIFY(field != nullptr);
    QTest::keyClicks(field, QStringLiteral("5"));
    QVERIFY(window_->action(QStringLiteral("undo"))->text() != QLatin1String("&Undo"));
    const QString after = HelpPages::shortcutsPage(shortcutGroups(window_->menuBar(), window_->currentPanel()));
    QVERIFY(after.contains(QStringLiteral(">Undo</td>")));
}

// F1 in a field of a form's panel opens that form's page; on an Annex B
// table the guide's section on the tables.
void TestHelp::f1OpensTheCurrentFormsPage() {
    QVERIFY(window_->showEntry(QStringLiteral("gbt-frontal")));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    auto* field = window_->currentPanel()->findChild<QLineEdit*>();
    QVERIFY(field != nullptr);
    field->setFocus();
    QTest::keyClick(field, Qt::Key_F1);
    HelpWindow* help = window_->helpWindow();
    QVERIFY(help != nullptr);
    QTRY_VERIFY(help->isVisible());
    QCOMPARE(help->currentPage(), help_url::form(QStringLiteral("gbt-frontal")));
    QVERIFY(help->browser()->toPlainText().contains(QStringLiteral("Car-to-car frontal collision")));
    QVERIFY(help->browser()->toPlainText().contains(QStringLiteral("105.3")));
    QCOMPARE(help->contents()->currentItem()->text(0), QStringLiteral("Car-to-car frontal collision"));

    QVERIFY(window_->showEntry(QStringLiteral("annex:B.1")));
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_F1);
    QCOMPARE(help->currentPage(), help_url::guide(QStringLiteral("annex")));
}

// The open guide follows a change of language: the page is generated again.
void TestHelp::helpFollowsTheLanguage() {
    QVERIFY(window_->showEntry(QStringLiteral("gbt-frontal")));
    window_->showHelp(help_url::forEntry(window_->currentEntry()));
    HelpWindow* help = window_->helpWindow();
    QVERIFY(help != nullptr);
    QVERIFY(help->browser()->toPlainText().contains(QStringLiteral("Car-to-car frontal collision")));
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    QTRY_VERIFY(help->browser()->toPlainText().contains(QStringLiteral("轿车与轿车正面碰撞")));
    QCOMPARE(help->currentPage(), help_url::form(QStringLiteral("gbt-frontal")));
    window_->showHelp(help_url::guide(QStringLiteral("bases")));
    QVERIFY(help->browser()->toPlainText().contains(QStringLiteral("附录 B 的取值依据")));
}

QTEST_MAIN(TestHelp)
#include "test_help.moc"
