// The shortcuts the panel takes for keystroke speed (issue #14, "Speed")
// show what a plain view would show, never something stale: the warnings
// (laid out once into a document of their own) paint the very pixels of a
// selectable rich-text QLabel with the same text; the Steps tab's captions
// (copied from a picture) those of a plain word-wrapped label; and after
// keystrokes that make a formula take a line more or less, a language
// switch, a zoom, an invalid value and back, and another choice, the rows
// show the derivation of the current inputs at the height of their text,
// painted as a new view paints them (a row repaints only right of what
// changed), and the scroll area's range fits the derivation. Offscreen, through the fixture.
#include "gui_fixture.h"

#include "casefile/derivation_text.h"
#include "derivation.h"
#include "panel/chart_tabs.h"
#include "panel/derivation_view.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/main_window.h"
#include "widgets/cached_label.h"
#include "widgets/formula_view.h"
#include "models/message_texts.h"

#include <QAbstractButton>
#include <QButtonGroup>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QtTest>

#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;

namespace {

// A widget's pixels, in one format for comparing.
QImage picture(QWidget* widget) { return widget->grab().toImage().convertToFormat(QImage::Format_RGB32); }

// A new widget's font and colours those of `widget`.
void takeLook(QWidget& reference, const QWidget* widget) {
    reference.setFont(widget->font());
    reference.setPalette(widget->palette());
    reference.setForegroundRole(widget->foregroundRole());
}

// What a plain QLabel with the same text, format, font, colours and size
// paints: the reference the panel's labels must match pixel for pixel.
QImage plainLabelPicture(const QLabel* label) {
    QLabel reference;
    reference.setTextFormat(label->textFormat());
    reference.setWordWrap(label->wordWrap());
    reference.setAlignment(label->alignment());
    takeLook(reference, label);
    reference.setText(label->text());
    reference.resize(label->size());
    return picture(&reference);
}

} // namespace

class TestKeystrokeViews : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void viewsShowTheCurrentInputsAfterEveryChange();
    void rowsKeepTheirHeightWhileOneTypes();

private:
    FormPanel* open(const QString& id);
    void type(FormPanel* panel, const char* input, const QString& text);
    void checkSteps(FormPanel* panel, const QString& when);
    void checkWarnings(FormPanel* panel, const QString& when);

    std::unique_ptr<test::UiTestFixture> fixture_;
    std::unique_ptr<MainWindow> window_;
};

void TestKeystrokeViews::initTestCase() {
    fixture_ = std::make_unique<test::UiTestFixture>();
    QVERIFY(fixture_->language().apply(QStringLiteral("en")));
    window_ = std::make_unique<MainWindow>(fixture_->language(), fixture_->zoom());
    window_->resize(1440, 900);  // the bench's window: Fig. 7's B_μ row takes one line or two as s_* is typed
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void TestKeystrokeViews::cleanup() { fixture_->language().apply(QStringLiteral("en")); }

FormPanel* TestKeystrokeViews::open(const QString& id) {
    if (!window_->showEntry(id)) {
        return nullptr;
    }
    FormPanel* panel = window_->formPanel(id);
    panel->charts()->showChart(ChartTabs::Kind::steps);
    QCoreApplication::processEvents();
    return panel;
}

// Types `text` at the end of the input's field, key by key ("\b": Backspace).
void TestKeystrokeViews::type(FormPanel* panel, const char* input, const QString& text) {
    QLineEdit* edit = panel->row(panel->form().inputIndex(input))->valueEdit();
    edit->setFocus();
    edit->end(false);
    for (const QChar c : text) {
        if (c == QLatin1Char('\b')) {
            QTest::keyClick(edit, Qt::Key_Backspace);
        } else {
            QTest::keyClicks(edit, QString(c));
        }
        QCoreApplication::processEvents();
    }
}

void TestKeystrokeViews::checkSteps(FormPanel* panel, const QString& when) {
    for (int k = 0; k < 3; ++k) {  // a row typeset when painted may ask for a new layout
        QCoreApplication::processEvents();
    }
    DerivationView* steps = panel->charts()->derivationView();
    const FormModel& model = panel->model();
    const casefile::Language lang = casefile::interfaceLanguage();
    // The rows: the derivation of the current inputs, each as tall as its text.
    std::vector<QString> expected;
    if (model.evaluation().ok()) {
        const Derivation d = derive(model.form(), model.nominalValues());
        for (const DerivationCell& cell : d.cells) {
            if (!cell.isInput()) {
                expected.push_back(casefile::derivationLineTex(
                    model.form(), d, cell, casefile::outputBand(model.form(), cell, model.evaluation().result.bands), lang));
            }
        }
    }
    QCOMPARE(steps->rows().size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
        FormulaView* row = steps->rows()[k];
        QVERIFY2(row->formulas().front().tex == expected[k], qPrintable(when + QStringLiteral(": row ") + QString::number(k)));
        QVERIFY2(row->height() == row->heightForWidth(row->width()),
                 qPrintable(QStringLiteral("%1: row %2 is %3 high, its text %4").arg(when).arg(k).arg(row->height()).arg(row->heightForWidth(row->width()))));
    }
    // A row repainted in part (right of what a keystroke changed) paints
    // what a new view with its formula paints afresh.
    for (std::size_t k = 0; k < steps->rows().size(); ++k) {
        FormulaView* row = steps->rows()[k];
        if (row->visibleRegion().isEmpty()) {
            continue;
        }
        FormulaView fresh;
        takeLook(fresh, row);
        fresh.setFormulas(row->formulas());
        fresh.resize(row->size());
        QVERIFY2(picture(row) == picture(&fresh), qPrintable(when + QStringLiteral(": row ") + QString::number(k) +
                                                             QStringLiteral(" painted differently")));
    }
    // The captions and the inputs' line paint what a plain label paints.
    for (QLabel* label : steps->findChildren<QLabel*>()) {
        if (label->isVisible() && !label->text().isEmpty()) {
            QVERIFY2(picture(label) == plainLabelPicture(label), qPrintable(when + QStringLiteral(": ") + label->text()));
        }
    }
    // The scroll area's range fits the derivation as it is now.
    auto* scroll = qobject_cast<QScrollArea*>(steps->parentWidget()->parentWidget());
    QVERIFY(scroll != nullptr);
    QCOMPARE(scroll->verticalScrollBar()->maximum(), std::max(0, steps->height() - scroll->viewport()->height()));
    QVERIFY2(steps->height() >= steps->heightForWidth(steps->width()), qPrintable(when));
}

void TestKeystrokeViews::checkWarnings(FormPanel* panel, const QString& when) {
    auto* warnings = panel->findChild<QWidget*>(QStringLiteral("warnings"));
    QVERIFY(warnings != nullptr);
    QStringList items;  // the items are the cached labels; headings and bullets are plain ones
    for (QLabel* label : warnings->findChildren<QLabel*>()) {
        if (label->isVisible()) {
            QVERIFY2(picture(label) == plainLabelPicture(label), qPrintable(when + QStringLiteral(": ") + label->text()));
            if (qobject_cast<CachedLabel*>(label) != nullptr) {
                items << label->text();
            }
        }
    }
    // The warnings and bases of the evaluation as it is now, and nothing stale.
    QStringList current = warningTexts(panel->model()) + basisTexts(panel->model());
    items.sort();
    current.sort();
    QCOMPARE(items, current);
}

void TestKeystrokeViews::viewsShowTheCurrentInputsAfterEveryChange() {
    FormPanel* flight = open(QStringLiteral("throw-flight"));
    QVERIFY(flight != nullptr);
    auto* warnings = flight->findChild<QWidget*>(QStringLiteral("warnings"));
    QVERIFY(warnings != nullptr && warnings->isVisible());  // Fig. 7's data: the other root is extraneous (B17)
    const auto check = [&](FormPanel* panel, const QString& when) {
        checkSteps(panel, when);
        checkWarnings(panel, when);
    };
    check(flight, QStringLiteral("opened"));
    // s_* 11.9 → 11.91 → 11.9 → 11.92 …: the B_μ row breaks and joins again.
    type(flight, "s_ground", QStringLiteral("1\b2\b3"));
    check(flight, QStringLiteral("typed"));
    fixture_->language().apply(QStringLiteral("zh_CN"));
    QCoreApplication::processEvents();
    check(flight, QStringLiteral("zh_CN"));
    // Another zoom: every row at the new size, then typed at it.
    fixture_->zoom().setFactor(1.5);
    QCoreApplication::processEvents();
    check(flight, QStringLiteral("zoom 150 %"));
    type(flight, "s_ground", QStringLiteral("4\b5"));
    check(flight, QStringLiteral("typed at 150 %"));
    fixture_->zoom().setFactor(1.0);
    QCoreApplication::processEvents();
    check(flight, QStringLiteral("zoom 100 %"));
    type(flight, "s_ground", QStringLiteral("\b\b\b\b\b\bx"));  // invalid: no derivation
    QVERIFY(!flight->model().evaluation().ok());
    check(flight, QStringLiteral("invalid"));
    type(flight, "s_ground", QStringLiteral("\b11.95"));
    QVERIFY(flight->model().evaluation().ok());
    check(flight, QStringLiteral("valid again"));

    // Another choice selects other cells (Fig. A.1 and A.2).
    FormPanel* frontal = open(QStringLiteral("gbt-frontal"));
    QVERIFY(frontal != nullptr);
    check(frontal, QStringLiteral("frontal"));
    const int shape = frontal->form().inputIndex("shape");
    QVERIFY(shape >= 0);
    InputRow* row = frontal->row(shape);
    if (QComboBox* combo = row->choiceCombo()) {
        combo->setCurrentIndex(1 - combo->currentIndex());
    } else {
        QButtonGroup* group = row->choiceGroup();
        QVERIFY(group != nullptr);
        for (QAbstractButton* button : group->buttons()) {
            if (!button->isChecked()) {
                button->click();
                break;
            }
        }
    }
    QCoreApplication::processEvents();
    check(frontal, QStringLiteral("other choice"));
}

// A row broken onto a second line by a digit keeps that line when the digit
// goes again (the rows below do not jump at every keystroke); a pause in
// the typing fits every row to its formula again.
void TestKeystrokeViews::rowsKeepTheirHeightWhileOneTypes() {
    FormPanel* flight = open(QStringLiteral("throw-flight"));
    QVERIFY(flight != nullptr);
    DerivationView* steps = flight->charts()->derivationView();
    steps->settleRows();
    QCoreApplication::processEvents();
    const auto fitted = [](FormulaView* row) {  // what a new view with its formulas asks
        FormulaView fresh;
        takeLook(fresh, row);
        fresh.setFormulas(row->formulas());
        return fresh.heightForWidth(row->width());
    };
    const auto heights = [&] {
        std::vector<int> h;
        for (FormulaView* row : steps->rows()) {
            h.push_back(row->height());
        }
        return h;
    };
    const std::vector<int> before = heights();
    for (FormulaView* row : steps->rows()) {
        QCOMPARE(row->height(), fitted(row));
    }
    // s_* 11.9 → 11.91: Fig. 7's B_μ row takes a second line.
    type(flight, "s_ground", QStringLiteral("1"));
    checkSteps(flight, QStringLiteral("a digit typed"));
    const std::vector<int> grown = heights();
    std::vector<std::size_t> taller;
    for (std::size_t k = 0; k < grown.size(); ++k) {
        QVERIFY(grown[k] >= before[k]);
        if (grown[k] > before[k]) {
            taller.push_back(k);
        }
    }
    QVERIFY2(!taller.empty(), "no row took another line: the test needs a formula that breaks");
    // 11.91 → 11.9: the row fits in fewer lines again, and keeps its height.
    type(flight, "s_ground", QStringLiteral("\b"));
    checkSteps(flight, QStringLiteral("the digit erased"));
    QCOMPARE(heights(), grown);
    for (const std::size_t k : taller) {
        QVERIFY(fitted(steps->rows()[k]) < grown[k]);
    }
    // The pause: every row as tall as its formula, as before the digit.
    QTRY_VERIFY_WITH_TIMEOUT(heights() == before, 5 * DerivationView::kSettleMs);
    for (FormulaView* row : steps->rows()) {
        QCOMPARE(row->height(), fitted(row));
    }
}

QTEST_MAIN(TestKeystrokeViews)
#include "test_keystroke_views.moc"
