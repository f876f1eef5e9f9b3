// The panel as an examiner's sheet (issue #15): one line per input that
// fits beside the charts at 1440 × 900 with the case view open and at
// 150 % zoom on 1920 × 1080, in both languages, for every form; rows that
// keep their height when a basis is set; the Tab order, the shortcuts of the
// focused field and Ctrl+Tab; symbols in the source's notation (issue #14
// item 4); accessible texts without tags. Offscreen, through the fixture.
#include "gui_fixture.h"
#include "test_support.h"

#include "annex/annex_picker.h"
#include "models/case_document.h"
#include "models/form_model.h"
#include "case/case_view.h"
#include "panel/chart_tabs.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "panel/result_view.h"
#include "registry.h"
#include "shell/main_window.h"
#include "shell/navigator.h"
#include "widgets/elided_label.h"
#include "widgets/focus_ring.h"
#include "widgets/symbol_label.h"

#include <QAccessible>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QToolButton>
#include <QtTest>

#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::testing::columns;

namespace {

struct Size {
    const char* name;
    int width, height;
    double zoom;
};
// The two sizes of issue #15: a 1440 × 900 screen, and a 1920 × 1080 one at
// 150 % (the presentation zoom scales the application font).
constexpr Size kSizes[] = {{"1440x900", 1440, 900, 1.0}, {"1920x1080@150%", 1920, 1080, 1.5}};

// The x range of a widget in the coordinates of the scroll area's viewport.
std::pair<int, int> spanIn(const QWidget* w, const QWidget* viewport) {
    const int left = w->mapTo(viewport, QPoint(0, 0)).x();
    return {left, left + w->width()};
}

QString where(const QString& form, const char* what, const QString& id) {
    return QStringLiteral("%1: %2 %3").arg(form, QLatin1String(what), id);
}

const QRegularExpression& tag() {
    static const QRegularExpression re(QStringLiteral("<\\s*/?\\s*[a-zA-Z][^>]*>"));
    return re;
}

} // namespace

class TestUiLayout : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void firstStartFitsTheZoomAndTheScreen_data();
    void firstStartFitsTheZoomAndTheScreen();
    void sheetFitsEveryFormAtBothSizes_data();
    void sheetFitsEveryFormAtBothSizes();
    void rowsKeepTheirHeightWhenABasisIsSet();
    void symbolsAreTheSourcesNotation();
    void tabRunsRowByRowLeftToRight();
    void tabFromTheNavigatorReachesTheFirstInput();
    void ctrlTabSwitchesBetweenSheetAndCharts();
    void shortcutsActOnTheFocusedField();
    void focusRingFollowsTheFocus();
    void accessibleTextsArePlainAndEveryControlIsNamed();

private:
    MainWindow& window(int width, int height, double zoom);
};

// Shows a form's panel in the window and lets it lay out; nullptr when the
// form is not there.
FormPanel* openPanel(MainWindow& w, const QString& id) {
    if (!w.showEntry(id)) {
        return nullptr;
    }
    FormPanel* panel = w.formPanel(id);
    QCoreApplication::processEvents();
    return panel;
}

// No window yet: each test opens its own, at its size and zoom (window()).
void TestUiLayout::init() {}

void TestUiLayout::cleanup() {
    window_.reset();
    fixture_->zoom().reset();
    fixture_->language().apply(QStringLiteral("en"));
    fixture_->verifyNoUnexpectedDialog();
}

MainWindow& TestUiLayout::window(int width, int height, double zoom) {
    fixture_->zoom().setFactor(zoom);
    [&] { QVERIFY(fixture_->openWindow(window_, QSize(width, height))); }();
    // Active, as a window manager makes it (xvfb-run has none): the keyboard
    // tests need the focus.
    window_->activateWindow();
    QApplication::setActiveWindow(window_.get());
    (void)QTest::qWaitForWindowActive(window_.get(), 2000);  // offscreen: at once; xcb without a window manager: maybe never
    return *window_;
}

void TestUiLayout::sheetFitsEveryFormAtBothSizes_data() {
    columns<QString, int>("language", "size");
    for (const char* language : {"en", "zh_CN"}) {
        for (int s = 0; s < 2; ++s) {
            QTest::addRow("%s %s", language, kSizes[s].name) << QString::fromLatin1(language) << s;
        }
    }
}

// Every form, with the case view open and a calculation in the case: no
// horizontal scroll bar on the sheet; every unit and name whole (as wide as
// it asks) and inside the viewport, and so are the icon actions and the
// results' names; the window no wider than the screen.
void TestUiLayout::sheetFitsEveryFormAtBothSizes() {
    QFETCH(QString, language);
    QFETCH(int, size);
    const Size& s = kSizes[size];
    QVERIFY(fixture_->language().apply(language));
    MainWindow& w = window(s.width, s.height, s.zoom);
    QVERIFY(w.caseView()->isVisible());
    for (const FormSpec& form : forms()) {
        const QString id = QString::fromStdString(form.id);
        QVERIFY(w.showEntry(id));
        FormPanel* panel = w.formPanel(id);
        QTest::qWait(0);
        QCoreApplication::processEvents();
        QVERIFY2(w.width() <= s.width,
                 qPrintable(QStringLiteral("%1: window %2 px wide; sheet minimum %3, charts minimum %4, left column %5")
                                .arg(id).arg(w.width()).arg(panel->sheetScroll()->minimumSizeHint().width())
                                .arg(panel->charts()->minimumSizeHint().width())
                                .arg(w.navigator()->parentWidget()->minimumSizeHint().width())));
        QScrollArea* scroll = panel->sheetScroll();
        QVERIFY(scroll != nullptr);
        QVERIFY2(!scroll->horizontalScrollBar()->isVisible(),
                 qPrintable(QStringLiteral("%1: horizontal scroll bar, sheet %2 px in %3 px")
                                .arg(id).arg(scroll->widget()->minimumSizeHint().width()).arg(scroll->viewport()->width())));
        QWidget* viewport = scroll->viewport();
        const int right = viewport->width();
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            InputRow* row = panel->row(static_cast<int>(i));
            const QString input = QString::fromStdString(form.inputs[i].id);
            QList<QWidget*> whole{row->nameLabel()};
            if (!form.inputs[i].isChoice()) {
                whole << row->unitLabel() << row->symbolLabel();
            }
            for (QWidget* label : whole) {
                QVERIFY2(label->width() >= label->sizeHint().width(),
                         qPrintable(where(id, "cut", input) + QStringLiteral(": %1 of %2 px").arg(label->width()).arg(label->sizeHint().width())));
                QVERIFY2(spanIn(label, viewport).second <= right, qPrintable(where(id, "outside the sheet", input)));
            }
            for (QWidget* action : row->tabOrder()) {
                if (qobject_cast<QToolButton*>(action) != nullptr) {
                    QVERIFY2(spanIn(action, viewport).second <= right, qPrintable(where(id, "action outside", action->objectName())));
                }
            }
        }
        for (std::size_t o = 0; o < form.outputs.size(); ++o) {
            QLabel* name = panel->results()->nameLabel(static_cast<int>(o));
            QVERIFY2(name->width() >= name->sizeHint().width() && spanIn(name, viewport).second <= right,
                     qPrintable(where(id, "result name cut", QString::fromStdString(form.outputs[o].id))));
        }
    }
}

// Picking μ from Table B.4 (or typing a long basis) changes one line's text:
// the row, and every row below it, stays where it was.
void TestUiLayout::rowsKeepTheirHeightWhenABasisIsSet() {
    MainWindow& w = window(1440, 900, 1.0);
    const QString id = QStringLiteral("throw-analysis");
    FormPanel* panel = openPanel(w, id);
    QVERIFY(panel != nullptr);
    InputRow* mu = panel->row("mu");
    QVERIFY(mu != nullptr && mu->annexButton() != nullptr);
    const FormModel& model = panel->model();
    const int last = static_cast<int>(model.form().inputs.size()) - 1;
    auto geometry = [&] {
        return std::pair{mu->valueEdit()->mapTo(panel, QPoint()).y() + mu->valueEdit()->height(),
                         panel->row(last)->focusWidget()->mapTo(panel, QPoint()).y()};
    };
    const auto before = geometry();
    // An Annex B cell: the first row and column of Table B.4.
    const int index = mu->index();
    fixture_->expectDialog([](QDialog* dialog) {
        auto* picker = qobject_cast<AnnexPicker*>(dialog);
        if (picker != nullptr && picker->selectCell(0, 0)) {
            picker->accept();
        } else {
            dialog->reject();
        }
    });
    QVERIFY(panel->pickFromAnnex(index));
    QVERIFY(fixture_->dialogHandled());
    QCoreApplication::processEvents();
    QVERIFY(mu->basisLabel()->text().contains(QStringLiteral("B.4")));
    QCOMPARE(geometry(), before);
    // A long basis text: elided on its line, whole in the tooltip.
    const QString note = QStringLiteral("measured on the skid marks with a tape, three readings by two examiners, mean taken");
    w.document()->editInput(id, index, model.withBasisNote(index, true, note), InputEdit::basis);
    QCoreApplication::processEvents();
    QVERIFY(mu->basisLabel()->text().contains(note));
    QVERIFY(mu->basisLabel()->toolTip().contains(note));
    QCOMPARE(geometry(), before);
}

// The source's own symbols: Batista's m_P and v_C0, GB/T's m₁ and φ₁
// (issue #14 item 4), typeset from the descriptors' LaTeX.
void TestUiLayout::symbolsAreTheSourcesNotation() {
    MainWindow& w = window(1440, 900, 1.0);
    FormPanel* frontal = w.formPanel(QStringLiteral("gbt-frontal"));
    QCOMPARE(frontal->row("m1")->symbolLabel()->text(), QStringLiteral("m₁"));
    QCOMPARE(frontal->row("phi1")->symbolLabel()->text(), QStringLiteral("φ₁"));
    QCOMPARE(frontal->row("m1")->symbolLabel()->tex(), QString::fromStdString(frontal->form().inputs[frontal->form().inputIndex("m1")].texSymbol()));
    bool sawMp = false;
    bool sawVc0 = false;
    for (const FormSpec& form : forms()) {
        FormPanel* panel = w.formPanel(QString::fromStdString(form.id));
        if (InputRow* mp = panel->row("mp"); mp != nullptr && form.id.rfind("gbt", 0) != 0) {
            QCOMPARE(mp->symbolLabel()->text(), QStringLiteral("m_P"));
            sawMp = true;
        }
        if (const int o = form.outputIndex("vc0"); o >= 0) {
            QCOMPARE(panel->results()->symbolLabel(o)->text(), QStringLiteral("v_C0"));
            sawVc0 = true;
        }
    }
    QVERIFY(sawMp && sawVc0);
}

// value → Range → Basis → Annex table of one row, then the next row.
void TestUiLayout::tabRunsRowByRowLeftToRight() {
    MainWindow& w = window(1440, 900, 1.0);
    const QString id = QStringLiteral("gbt-frontal");
    FormPanel* panel = openPanel(w, id);
    QVERIFY(panel != nullptr);
    const FormSpec& form = panel->form();
    // The expected order, from the descriptor: the rows as the sheet lists
    // them (by section), and in each the controls it has.
    QStringList expected;
    std::vector<std::string> sections;
    for (const auto& in : form.inputs) {
        if (std::string(in.section) == "CONSTANTS" && sections.empty()) {
            sections.emplace_back(in.section);  // the spreadsheets put their constants first
        }
    }
    for (const auto& in : form.inputs) {
        if (std::find(sections.begin(), sections.end(), in.section) == sections.end()) {
            sections.emplace_back(in.section);
        }
    }
    for (const std::string& section : sections) {
        for (const auto& in : form.inputs) {
            // An input the chosen options leave unused is disabled (no Tab stop).
            if (in.section != section || !panel->model().isUsed(form.inputIndex(in.id))) {
                continue;
            }
            const QString i = QString::fromStdString(in.id);
            if (in.isChoice()) {
                expected << QStringLiteral("choice:") + i;
            } else {
                expected << QStringLiteral("value-") + i << QStringLiteral("range-") + i;
            }
            expected << QStringLiteral("basis-") + i;
            if (!in.isChoice() && !in.annexTable.empty()) {
                expected << QStringLiteral("annex-") + i;
            }
        }
    }
    panel->firstInput()->setFocus(Qt::TabFocusReason);
    QStringList seen;
    for (int presses = 0; seen.size() < expected.size() && presses < 4 * expected.size(); ++presses) {
        QWidget* f = QApplication::focusWidget();
        QVERIFY(f != nullptr);
        QString name = f->objectName();
        if (name.startsWith(QLatin1String("choice-"))) {
            // a combo box "choice-ID" or a radio button "choice-ID-CHOICE":
            // one stop for the choice
            const InputRow* row = panel->focusedRow();
            QVERIFY(row != nullptr);
            name = QStringLiteral("choice:") + QString::fromStdString(form.inputs[static_cast<std::size_t>(row->index())].id);
        }
        if (seen.isEmpty() || seen.constLast() != name) {
            seen << name;
        }
        QTest::keyClick(f, Qt::Key_Tab);
    }
    QCOMPARE(seen, expected);
}

void TestUiLayout::tabFromTheNavigatorReachesTheFirstInput() {
    MainWindow& w = window(1440, 900, 1.0);
    QVERIFY(w.showEntry(QStringLiteral("gbt-frontal")));
    FormPanel* panel = w.formPanel(QStringLiteral("gbt-frontal"));
    QCoreApplication::processEvents();
    w.navigator()->setFocus(Qt::TabFocusReason);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(w.navigator()));
    QTest::keyClick(w.navigator(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), panel->firstInput());
}

void TestUiLayout::ctrlTabSwitchesBetweenSheetAndCharts() {
    MainWindow& w = window(1440, 900, 1.0);
    const QString id = QStringLiteral("gbt-frontal");
    FormPanel* panel = openPanel(w, id);
    QVERIFY(panel != nullptr);
    QLineEdit* m2 = panel->row("m2")->valueEdit();
    m2->setFocus();
    QTest::keyClick(m2, Qt::Key_Tab, Qt::ControlModifier);
    QWidget* inCharts = QApplication::focusWidget();
    QVERIFY(inCharts != nullptr);
    QVERIFY2(panel->charts()->isAncestorOf(inCharts), qPrintable(inCharts->objectName()));
    QTest::keyClick(inCharts, Qt::Key_Tab, Qt::ControlModifier);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(m2));  // back where the sheet was left
}

// Ctrl+R, Ctrl+Shift+B and Ctrl+T act on the row of the focused field.
void TestUiLayout::shortcutsActOnTheFocusedField() {
    MainWindow& w = window(1440, 900, 1.0);
    const QString id = QStringLiteral("throw-analysis");
    FormPanel* panel = openPanel(w, id);
    QVERIFY(panel != nullptr);
    InputRow* mu = panel->row("mu");
    const int index = mu->index();
    mu->valueEdit()->setFocus();
    QVERIFY(!panel->model().input(index).ranged);
    QTest::keySequence(mu->valueEdit(), InputRow::rangeShortcut());
    QVERIFY(panel->model().input(index).ranged);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(mu->lowEdit()));
    QTest::keySequence(mu->lowEdit(), InputRow::rangeShortcut());
    QVERIFY(!panel->model().input(index).ranged);

    QString opened;
    fixture_->expectDialog([&](QDialog* dialog) {
        opened = dialog->objectName();
        dialog->reject();
    });
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(mu->valueEdit()));
    QCOMPARE(panel->focusedRow(), mu);
    QTest::keySequence(mu->valueEdit(), InputRow::basisShortcut());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(opened, QStringLiteral("basis-dialog"));
    // The window active again, as a window manager makes it once the dialog has gone.
    QApplication::setActiveWindow(&w);
    QVERIFY(QTest::qWaitForWindowActive(&w));
    mu->valueEdit()->setFocus();

    fixture_->expectDialog([&](QDialog* dialog) {
        opened = dialog->objectName();
        dialog->reject();
    });
    QTest::keySequence(mu->valueEdit(), InputRow::annexShortcut());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(opened, QStringLiteral("annex-picker"));
    // The keys are named in the buttons' tooltips.
    QVERIFY(mu->rangeButton()->toolTip().contains(InputRow::rangeShortcut().toString(QKeySequence::NativeText)));
}

void TestUiLayout::focusRingFollowsTheFocus() {
    MainWindow& w = window(1440, 900, 1.0);
    const QString id = QStringLiteral("gbt-frontal");
    FormPanel* panel = openPanel(w, id);
    QVERIFY(panel != nullptr);
    auto* ring = panel->findChild<FocusRing*>();
    QVERIFY(ring != nullptr);
    QLineEdit* m1 = panel->row("m1")->valueEdit();
    m1->setFocus();
    QCoreApplication::processEvents();
    QVERIFY(ring->isVisible());
    QCOMPARE(ring->target(), static_cast<QWidget*>(m1));
    const QRect field(m1->mapTo(ring->parentWidget(), QPoint()), m1->size());
    QVERIFY(ring->geometry().contains(field));
    QCOMPARE(ring->geometry(), field.adjusted(-2, -2, 2, 2));
    w.navigator()->setFocus();
    QCoreApplication::processEvents();
    QVERIFY(!ring->isVisible());
}

// Through the accessibility interfaces a screen reader uses: no name or
// description of the sheet carries a tag, and every control has a name.
void TestUiLayout::accessibleTextsArePlainAndEveryControlIsNamed() {
    MainWindow& w = window(1440, 900, 1.0);
    for (const FormSpec& form : forms()) {
        const QString id = QString::fromStdString(form.id);
        QVERIFY(w.showEntry(id));
        FormPanel* panel = w.formPanel(id);
        QCoreApplication::processEvents();
        // An invalid field too: its description leads with the problem.
        if (InputRow* first = panel->row(0); first->valueEdit() != nullptr) {
            test::typeInto(first->valueEdit(), QStringLiteral("-1e9"));
        }
        for (QWidget* widget : panel->sheetScroll()->widget()->findChildren<QWidget*>()) {
            QAccessibleInterface* a = QAccessible::queryAccessibleInterface(widget);
            if (a == nullptr) {
                continue;
            }
            for (QAccessible::Text kind : {QAccessible::Name, QAccessible::Description}) {
                const QString text = a->text(kind);
                QVERIFY2(!tag().match(text).hasMatch(),
                         qPrintable(QStringLiteral("%1 %2: %3").arg(id, widget->objectName(), text)));
            }
            const bool control = (widget->focusPolicy() & Qt::TabFocus) != 0 && widget->isVisibleTo(panel);
            if (control) {
                QVERIFY2(!a->text(QAccessible::Name).trimmed().isEmpty(),
                         qPrintable(QStringLiteral("%1: %2 (%3) has no name").arg(id, widget->objectName(), QLatin1String(widget->metaObject()->className()))));
            }
        }
    }
}

// A first start at 150 % on a projector's 1920 × 1080 opens 1.5 × 1280 × 800,
// held to 95 % of the free area (1824 × 1026 of 1920 × 1080); at 100 %, and
// on a screen smaller than that, 1280 × 800 as before.
void TestUiLayout::firstStartFitsTheZoomAndTheScreen_data() {
    columns<QSize, double, QSize>("available", "zoom", "expected");
    QTest::newRow("1440x900 at 100 %") << QSize(1440, 900) << 1.0 << QSize(1280, 800);
    QTest::newRow("1920x1080 at 150 %") << QSize(1920, 1080) << 1.5 << QSize(1824, 1026);
    QTest::newRow("2560x1440 at 150 %") << QSize(2560, 1440) << 1.5 << QSize(1920, 1200);
    QTest::newRow("1920x1080 at 125 %") << QSize(1920, 1080) << 1.25 << QSize(1600, 1000);
    QTest::newRow("1366x768 at 100 %") << QSize(1366, 768) << 1.0 << QSize(1280, 800);
    QTest::newRow("no screen") << QSize() << 1.5 << QSize(1280, 800);
}

void TestUiLayout::firstStartFitsTheZoomAndTheScreen() {
    QFETCH(QSize, available);
    QFETCH(double, zoom);
    QFETCH(QSize, expected);
    QCOMPARE(firstWindowSize(available, zoom), expected);
}

QTEST_MAIN(TestUiLayout)
#include "test_ui_layout.moc"
