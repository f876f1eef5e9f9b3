// One table of hostile and malformed inputs, fed to crashspeed-cli and to the
// GUI panel: each gets its documented error, nothing crashes, and in the GUI
// no stale result stays on screen.
#include "gui_fixture.h"
#include "test_support.h"

#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/main_window.h"
#include "models/number_format.h"
#include "panel/result_view.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QtTest>

#include <functional>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;
using namespace crashspeed::testing;

class TestBadInput : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        fixture_ = std::make_unique<test::UiTestFixture>();
        QVERIFY(fixture_->openWindow(window_));
    }
    void cleanup() {
        if (restore_) {
            restore_();
            restore_ = nullptr;
        }
    }
    void cleanupTestCase() {
        window_.reset();
        QVERIFY(fixture_->takeUnexpected().isEmpty());
    }

    // ---- the CLI: INTERFACE.md error codes and exit statuses -----------------

    void cli_data() {
        columns<QString, QString, int, QString, QString>("form", "assignment", "exit", "code",
                                                         "parameter");
        const QString searle = QStringLiteral("throw-searle");
        const QString frontal = QStringLiteral("gbt-frontal");
        auto row = [](const char* name, const QString& form, const QString& assignment, int exit, const char* code,
                      const char* parameter) {
            QTest::newRow(name) << form << assignment << exit << QString::fromLatin1(code) << QString::fromLatin1(parameter);
        };
        row("empty", searle, QStringLiteral("mu="), 2, "invalid-number", "mu");
        row("spaces", searle, QStringLiteral("mu= 0.6"), 2, "invalid-number", "mu");
        row("letters", searle, QStringLiteral("mu=abc"), 2, "invalid-number", "mu");
        row("decimal-comma", searle, QStringLiteral("mu=1,5"), 2, "invalid-number", "mu");
        row("nan", searle, QStringLiteral("mu=nan"), 2, "invalid-number", "mu");
        row("NaN", searle, QStringLiteral("mu=NaN"), 2, "invalid-number", "mu");
        row("inf", searle, QStringLiteral("mu=inf"), 2, "invalid-number", "mu");
        row("-inf", searle, QStringLiteral("p=-inf"), 2, "invalid-number", "p");
        row("1e999", searle, QStringLiteral("sp=1e999"), 2, "invalid-number", "sp");
        row("1e308-distance", searle, QStringLiteral("sp=1e308"), 3, "out-of-range", "sp");
        row("minus-zero-open-minimum", searle, QStringLiteral("mu=-0"), 3, "out-of-range", "mu");
        row("mass-negative", searle, QStringLiteral("mc=-1"), 3, "out-of-range", "mc");
        row("coefficient-too-large", searle, QStringLiteral("mu=4"), 3, "out-of-range", "mu");
        row("grade-too-steep", searle, QStringLiteral("p=50"), 3, "out-of-range", "p");
        row("angle-too-large", QStringLiteral("throw-analysis"), QStringLiteral("theta=95"), 3, "out-of-range", "theta");
        row("speed-zero", QStringLiteral("throw-analysis"), QStringLiteral("vc0=0"), 3, "out-of-range", "vc0");
        row("gravity", searle, QStringLiteral("g=98"), 3, "out-of-range", "g");
        row("inverted-range", searle, QStringLiteral("mu=0.7..0.5"), 2, "invalid-number", "mu");  // malformed (INTERFACE.md)
        row("half-range", searle, QStringLiteral("mu=0.5.."), 2, "invalid-number", "mu");
        row("range-end-out", searle, QStringLiteral("mu=0.5..9"), 3, "out-of-range", "mu");
        row("unknown-choice", frontal, QStringLiteral("shape=a3"), 2, "invalid-choice", "shape");
        row("number-for-choice", frontal, QStringLiteral("shape=1"), 2, "invalid-choice", "shape");
        row("range-for-choice", frontal, QStringLiteral("shape=a1..a2"), 2, "invalid-choice", "shape");
        row("over-long-number", searle, QStringLiteral("mu=") + QString(5000, QLatin1Char('1')), 2, "invalid-number", "mu");
        row("over-long-letters", searle, QStringLiteral("mu=") + QString(100000, QLatin1Char('x')), 2, "invalid-number", "mu");
        row("no-solution", searle, QStringLiteral("sp=2"), 3, "no-solution", "sp");
    }
    void cli() {
        QFETCH(QString, form);
        QFETCH(QString, assignment);
        QFETCH(int, exit);
        QFETCH(QString, code);
        QFETCH(QString, parameter);
        const ProgramRun r = runCli({QStringLiteral("eval"), form, assignment});
        QCOMPARE(r.code, exit);
        const QJsonObject error = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("error")).toObject();
        QCOMPARE(error.value(QStringLiteral("code")).toString(), code);
        QCOMPARE(error.value(QStringLiteral("parameter")).toString(), parameter);
        // One plain sentence on stderr, naming the parameter; never a NaN.
        QCOMPARE(r.err.count('\n'), qsizetype{1});
        QVERIFY(r.err.contains(parameter.toUtf8()));
        QVERIFY(r.err.size() < 2000);
    }

    // ---- the GUI panel: the same kinds of input, as typed ---------------------

    void gui_data() {
        columns<QString, QString, QString, bool>("form", "input", "text", "valid");
        auto row = [](const char* name, const char* form, const char* input, const QString& text, bool valid) {
            QTest::newRow(name) << QString::fromLatin1(form) << QString::fromLatin1(input) << text << valid;
        };
        row("point", "throw-searle", "mu", QStringLiteral("0.6"), true);
        row("comma-locale", "throw-searle", "mu", QStringLiteral("0,6"), true);
        row("full-width", "throw-searle", "mu", QStringLiteral("０．６"), true);
        row("minus-zero-grade", "throw-searle", "p", QStringLiteral("-0"), true);
        row("empty", "throw-searle", "mu", QString(), false);
        row("spaces", "throw-searle", "mu", QStringLiteral("   "), false);
        row("letters", "throw-searle", "mu", QStringLiteral("abc"), false);
        row("thousands-ambiguous", "throw-searle", "mc", QStringLiteral("1,460.5"), false);
        row("nan", "throw-searle", "mu", QStringLiteral("nan"), false);
        row("inf", "throw-searle", "sp", QStringLiteral("inf"), false);
        row("1e308", "throw-searle", "sp", QStringLiteral("1e308"), false);
        row("minus-zero-open-minimum", "throw-searle", "mu", QStringLiteral("-0"), false);
        row("mass-negative", "throw-searle", "mc", QStringLiteral("-1"), false);
        row("angle-too-large", "throw-analysis", "theta", QStringLiteral("95"), false);
        row("grade-too-steep", "gbt-rollover-slide", "i", QStringLiteral("50"), false);
        row("over-long", "throw-searle", "mu", QString(3000, QLatin1Char('9')), false);
    }
    void gui() {
        QFETCH(QString, form);
        QFETCH(QString, input);
        QFETCH(QString, text);
        QFETCH(bool, valid);
        window_->showEntry(form);
        FormPanel* panel = window_->formPanel(form);
        QVERIFY(panel != nullptr);
        QLineEdit* edit = panel->row(input.toLatin1().constData())->valueEdit();
        const QString before = edit->text();
        restore_ = [edit, before] { typeInto(edit, before); };  // also when a check fails
        typeInto(edit, text);
        QCOMPARE(!edit->property("invalid").toBool(), valid);
        QCOMPARE(panel->model().evaluation().current, valid);
        if (!valid) {
            // The field says what is allowed and no result is left on screen.
            QVERIFY(!panel->model().problemMessage(panel->form().inputIndex(input.toStdString())).isEmpty());
            for (std::size_t o = 0; o < panel->form().outputs.size(); ++o) {
                QCOMPARE(panel->results()->valueLabel(static_cast<int>(o))->text(), missingValue());
            }
        }
        for (std::size_t o = 0; o < panel->form().outputs.size(); ++o) {
            const QString shown = panel->results()->valueLabel(static_cast<int>(o))->text();
            QVERIFY2(!shown.contains(QStringLiteral("nan"), Qt::CaseInsensitive) && !shown.contains(QStringLiteral("inf")),
                     qPrintable(shown));
        }
        typeInto(edit, before);  // back to the default case
        QVERIFY(panel->model().evaluation().ok());
    }

    void guiInvertedRange() {
        const QString form = QStringLiteral("throw-searle");
        window_->showEntry(form);
        FormPanel* panel = window_->formPanel(form);
        InputRow* mu = panel->row("mu");
        mu->rangeButton()->click();
        typeInto(mu->lowEdit(), QStringLiteral("0.7"));
        typeInto(mu->highEdit(), QStringLiteral("0.5"));
        QVERIFY(!panel->model().evaluation().current);
        for (std::size_t o = 0; o < panel->form().outputs.size(); ++o) {
            QCOMPARE(panel->results()->valueLabel(static_cast<int>(o))->text(), missingValue());
        }
        typeInto(mu->highEdit(), QStringLiteral("0.8"));
        QVERIFY(panel->model().evaluation().ok());
        mu->rangeButton()->click();
    }

private:
    std::unique_ptr<test::UiTestFixture> fixture_;
    std::unique_ptr<MainWindow> window_;
    std::function<void()> restore_;
};

QTEST_MAIN(TestBadInput)
#include "test_bad_input.moc"
