// Values as an examiner types, reads and keeps them (issue #15), through the
// view-models alone (crashspeed_models, no widgets):
// - ranges in every notation people type (0.45..0.55, 0.45~0.55, 0.45～0.55,
//   0.45–0.55, negative ends), shown as 0.45–0.55 in English and 0.45～0.55 in
//   Chinese (GB/T 33195-2016 Table B.1 prints "0.80~1.00", two decimals),
//   kept as min and max in the case file and the CSV;
// - an Annex B basis that stays, marked modified, when its value is typed
//   over, and comes back with undo;
// - inputs the choices leave unused (y10, y11 of Table A.1 row 1 under
//   Fig. A.2), known to the model with the reason, and checked against
//   evaluate: changing one changes no output;
// - a panel that shows the calculation of an opened case, and a calculation
//   marked not current while its panel holds an invalid input.
// Numbers come from the standard (Table A.1 row 1 written out, Table B.1's
// cells) or are the typed numbers themselves.
#include "casefile/case_export.h"
#include "casefile/case_io.h"
#include "casefile/case_json.h"
#include "casefile/case_text.h"
#include "casefile/input_use.h"
#include "models/case_bridge.h"
#include "models/case_document.h"
#include "models/form_model.h"
#include "models/message_texts.h"
#include "models/number_parse.h"
#include "models/uncertainty_model.h"
#include "derivation.h"
#include "registry.h"
#include "test_support.h"

#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace crashspeed;
using namespace crashspeed::ui;
using casefile::Language;
using crashspeed::testing::columns;

namespace {

const QString kFrontal = QStringLiteral("gbt-frontal");

// Table A.1 row 1 (GB/T 33195-2016), Fig. A.2 (x1 = (x10 + x11)/2), car 2 in
// its own direction ("−"), k1 = k2 = 1, g = 9.8:
// v1 = 105.3·x1 + [m1·√(2φ1 g s1) − m2·√(2φ2 g s2)]/(m1 + m2) × 3.6.
double row1V1(double m1, double m2, double phi1, double phi2, double s1, double s2, double x10, double x11) {
    const double g = 9.8;
    return 105.3 * (x10 + x11) / 2 + (m1 * std::sqrt(2 * phi1 * g * s1) - m2 * std::sqrt(2 * phi2 * g * s2)) / (m1 + m2) * 3.6;
}

int choiceIndex(const InputSpec& spec, const char* id) { return spec.choiceIndex(id); }

double output(const FormModel& model, const char* id) {
    return *model.evaluation().result.nominal.output(model.form().outputIndex(id));
}

} // namespace

class TestValues : public QObject {
    Q_OBJECT

private slots:
    void rangeNotations_data();
    void rangeNotations();
    void rangesRefusedClearly_data();
    void rangesRefusedClearly();
    void aRangeTypedInTheFieldIsARange();
    void rangesShownInTheLanguage();
    void caseFileAndCsvKeepMinAndMax();
    void summaryLeavesOutUnusedAndMarksModified();
    void annexBasisKeptAndMarkedModified();
    void unusedInputsAreKnownWithTheReason();
    void unusedInputsChangeNoOutput();
    void anUnusedInvalidInputHoldsNothingBack();
    void openingACaseShowsItsCalculations();
    void anInvalidInputMarksTheCalculationNotCurrent();
    void referencesInChinese();
};

void TestValues::rangeNotations_data() {
    columns<QString, double, double>("typed", "lo", "hi");
    QTest::newRow("dots") << QStringLiteral("0.45..0.55") << 0.45 << 0.55;
    QTest::newRow("tilde") << QStringLiteral("0.45~0.55") << 0.45 << 0.55;
    QTest::newRow("full-width tilde") << QStringLiteral("0.45～0.55") << 0.45 << 0.55;
    QTest::newRow("en dash") << QStringLiteral("0.45–0.55") << 0.45 << 0.55;
    QTest::newRow("spaces") << QStringLiteral(" 0.45 .. 0.55 ") << 0.45 << 0.55;
    QTest::newRow("full-width digits") << QStringLiteral("０．４５～０．５５") << 0.45 << 0.55;
    QTest::newRow("decimal comma") << QStringLiteral("0,45..0,55") << 0.45 << 0.55;
    QTest::newRow("negative dots") << QStringLiteral("-3..-1") << -3.0 << -1.0;
    QTest::newRow("negative en dash") << QStringLiteral("-3–-1") << -3.0 << -1.0;
    QTest::newRow("en dash as minus") << QStringLiteral("–3–-1") << -3.0 << -1.0;
    QTest::newRow("minus sign") << QStringLiteral("−3～−1") << -3.0 << -1.0;
    QTest::newRow("exponent") << QStringLiteral("1e–3..2e-3") << 0.001 << 0.002;
    QTest::newRow("hyphen") << QStringLiteral("0.45-0.55") << 0.45 << 0.55;
    QTest::newRow("negative hyphens") << QStringLiteral("-3--1") << -3.0 << -1.0;
    QTest::newRow("exponent hyphen") << QStringLiteral("1e-3-2e-3") << 0.001 << 0.002;
}

void TestValues::rangeNotations() {
    QFETCH(QString, typed);
    QFETCH(double, lo);
    QFETCH(double, hi);
    const ParsedValueText parsed = parseValueText(typed, QLocale::c());
    QCOMPARE(parsed.problem, ParseProblem::none);
    QVERIFY(parsed.range);
    QCOMPARE(*parsed.lo, lo);
    QCOMPARE(*parsed.hi, hi);
    // The same in the panel's model: a range value, no Range button needed.
    FormModel model(*findForm("throw-analysis"));
    const int p = model.indexOf("p");
    const InputState state = model.withText(p, typed);
    QVERIFY2(state.valid(), qPrintable(typed));
    QVERIFY(state.value.ranged());
    QCOMPARE(*state.value.lo, lo);
    QCOMPARE(*state.value.hi, hi);
    // "~" is never a distribution here (the CLI's MEAN~SD is not the GUI's):
    // the Uncertainty tab takes the range as uniform on its ends.
    const UncertaintyModel uncertainty(model.form());
    QCOMPARE(uncertainty.kind(p, state.value), DistributionKind::Uniform);
    const Distribution d = UncertaintyModel::suggested(DistributionKind::Uniform, model.spec(p), state.value);
    QCOMPARE(d.a, lo);
    QCOMPARE(d.b, hi);
}

void TestValues::rangesRefusedClearly_data() {
    columns<QString, int, QString>("typed", "problem", "says");
    QTest::newRow("no upper end") << QStringLiteral("0.45..") << int(InputProblem::incompleteRange) << QStringLiteral("lacks an end");
    QTest::newRow("no lower end") << QStringLiteral("～0.55") << int(InputProblem::incompleteRange) << QStringLiteral("lacks an end");
    QTest::newRow("inverted") << QStringLiteral("0.55..0.45") << int(InputProblem::inverted) << QStringLiteral("must not exceed");
    QTest::newRow("end out of range") << QStringLiteral("0.45..3.5") << int(InputProblem::outOfRange) << QStringLiteral("= 3.5 is outside");
    QTest::newRow("end not a number") << QStringLiteral("0.45..x") << int(InputProblem::notANumber) << QStringLiteral("“x” is not a number");
    QTest::newRow("letters") << QStringLiteral("0.45 bis 0.55") << int(InputProblem::notANumber) << QStringLiteral("LO..HI");
    QTest::newRow("two dots in an end") << QStringLiteral("0.4.5..0.55") << int(InputProblem::twoSeparators) << QStringLiteral("“0.4.5”");
    QTest::newRow("two separators") << QStringLiteral("1.4.6") << int(InputProblem::twoSeparators) << QStringLiteral("more than one separator");
}

void TestValues::rangesRefusedClearly() {
    QFETCH(QString, typed);
    QFETCH(int, problem);
    QFETCH(QString, says);
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int phi1 = model.indexOf("phi1");
    doc.editInput(kFrontal, phi1, model.withText(phi1, typed), InputEdit::text);
    QCOMPARE(int(model.input(phi1).problem), problem);
    const QString message = model.problemMessage(phi1);
    QVERIFY2(message.contains(says), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("φ₁")), qPrintable(message));  // names the field
    QVERIFY(!model.evaluation().current);  // never a stale result as if current
}

void TestValues::aRangeTypedInTheFieldIsARange() {
    // φ1 typed as 0.6..0.7 in its one field gives the band the Range button
    // gives, and the nominal result at the midpoint is Table A.1 row 1's.
    FormModel typed(*findForm(kFrontal.toStdString()));
    FormModel buttons(typed.form());
    const int phi1 = typed.indexOf("phi1");
    typed.setText(phi1, QStringLiteral("0.6..0.7"));
    buttons.setRanged(phi1, true);
    buttons.setRangeText(phi1, QStringLiteral("0.6"), QStringLiteral("0.7"));
    QVERIFY(typed.evaluation().ok());
    QVERIFY(typed.anyRanged());
    const double v1 = row1V1(1500, 1300, 0.65, 0.7, 3, 2, 0.3, 0.5);
    QVERIFY(std::abs(output(typed, "v1") - v1) < 1e-9 * v1);
    const auto& a = typed.evaluation().result.bands;
    const auto& b = buttons.evaluation().result.bands;
    const int v = typed.form().outputIndex("v1");
    QVERIFY(a[static_cast<std::size_t>(v)] && b[static_cast<std::size_t>(v)]);
    // v1 grows with φ1 (its term is positive): the band's ends are row 1 at φ1 = 0.6 and 0.7.
    QVERIFY(std::abs(a[static_cast<std::size_t>(v)]->min - row1V1(1500, 1300, 0.6, 0.7, 3, 2, 0.3, 0.5)) < 1e-9 * v1);
    QVERIFY(std::abs(a[static_cast<std::size_t>(v)]->max - row1V1(1500, 1300, 0.7, 0.7, 3, 2, 0.3, 0.5)) < 1e-9 * v1);
    QCOMPARE(a[static_cast<std::size_t>(v)]->min, b[static_cast<std::size_t>(v)]->min);
    QCOMPARE(a[static_cast<std::size_t>(v)]->max, b[static_cast<std::size_t>(v)]->max);
    // The case keeps it as a range, and reopening it shows the range.
    const casefile::InputEntry entry = entryFromState(typed.spec(phi1), typed.input(phi1));
    QCOMPARE(entry.kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(entry.min, 0.6);
    QCOMPARE(entry.max, 0.7);
    // The Range button then shows its ends.
    const InputState asRange = typed.withRanged(phi1, true);
    QCOMPARE(asRange.loText, QStringLiteral("0.6"));
    QCOMPARE(asRange.hiText, QStringLiteral("0.7"));
    QVERIFY(asRange.valid());
}

void TestValues::rangesShownInTheLanguage() {
    QCOMPARE(casefile::rangeText(0.45, 0.55, Language::English), QStringLiteral("0.45–0.55"));
    QCOMPARE(casefile::rangeText(0.45, 0.55, Language::Chinese), QStringLiteral("0.45～0.55"));
    QCOMPARE(casefile::rangeText(-3, -1, Language::English), QStringLiteral("-3 – -1"));
    QCOMPARE(casefile::rangeText(-3, -1, Language::Chinese), QStringLiteral("-3 ～ -1"));
    // Table B.1, concrete, new, dry, below 48 km/h: the standard prints 0.80~1.00.
    QCOMPARE(casefile::annexCellText(QStringLiteral("B.1"), 0, 0, Language::Chinese), QStringLiteral("0.80～1.00"));
    QCOMPARE(casefile::annexCellText(QStringLiteral("B.1"), 0, 0, Language::English), QStringLiteral("0.80–1.00"));
    // Table B.3, Honda SL125, rear wheel only: 0.31~0.40; Table B.2 last row: 0.55~0.7; B.4 asphalt, man: 约0.52.
    QCOMPARE(casefile::annexCellText(QStringLiteral("B.3"), 0, 0, Language::Chinese), QStringLiteral("0.31～0.40"));
    QCOMPARE(casefile::annexCellText(QStringLiteral("B.2"), 8, 0, Language::Chinese), QStringLiteral("0.55～0.7"));
    QCOMPARE(casefile::annexCellText(QStringLiteral("B.4"), 0, 0, Language::Chinese), QStringLiteral("约 0.52"));
    // The interface's texts of a cell follow the same rule.
    QCOMPARE(annexCellText(findAnnexTable("B.1")->rows[0].cells[0], "B.1"), QStringLiteral("0.80–1.00"));
    // An input's range, and a band.
    const auto entry = casefile::InputEntry::range(QStringLiteral("phi1"), 0.6, 0.7);
    const InputSpec& phi1 = findForm("gbt-frontal")->inputs[2];
    QCOMPARE(casefile::inputValueText(entry, &phi1, Language::Chinese), QStringLiteral("0.6～0.7"));
    QCOMPARE(casefile::inputValueText(entry, &phi1, Language::English), QStringLiteral("0.6–0.7"));
}

void TestValues::caseFileAndCsvKeepMinAndMax() {
    casefile::Case c;
    casefile::Calculation calc = casefile::newCalculation(*findForm("gbt-frontal"));
    *calc.input(QStringLiteral("phi1")) = casefile::InputEntry::range(QStringLiteral("phi1"), 0.6, 0.7);
    c.calculations.push_back(calc);
    const QByteArray json = casefile::canonicalContent(c);
    QVERIFY2(json.contains("\"phi1\":{\"max\":0.7,\"min\":0.6}"), json.constData());
    for (const Language lang : {Language::English, Language::Chinese}) {
        const QByteArray csv = casefile::exportCsv(c, lang);
        QVERIFY2(csv.contains(",phi1,φ1,") && csv.contains(",0.6,0.7,,"), csv.constData());
        QVERIFY(!csv.contains("～") && !csv.contains("0.6–0.7"));
    }
}

void TestValues::summaryLeavesOutUnusedAndMarksModified() {
    casefile::Case c;
    casefile::Calculation calc = casefile::newCalculation(*findForm("gbt-frontal"));
    // φ1 typed over Table B.1, asphalt, new, dry, above 48 km/h (0.60~0.70).
    *calc.input(QStringLiteral("phi1")) = casefile::InputEntry::number(QStringLiteral("phi1"), 0.62,
                                                                       casefile::Basis::annex(QStringLiteral("B.1"), 3, 1));
    c.calculations.push_back(calc);
    const QString text = casefile::resultsSummary(c, Language::English);
    QVERIFY2(text.contains(QStringLiteral("x10 = ")) && !text.contains(QStringLiteral("y10 = ")) &&
                 !text.contains(QStringLiteral("y11 = ")),
             qPrintable(text));  // Fig. A.2 (the default) reads no y10, y11
    QVERIFY2(text.contains(QStringLiteral("φ1 = 0.62   [modified from GB/T 33195-2016 Table B.1 (")), qPrintable(text));
    const QByteArray csv = casefile::exportCsv(c, Language::Chinese);
    QVERIFY2(csv.contains("\"由 GB/T 33195-2016 表 B.1（") || csv.contains(",由 GB/T 33195-2016 表 B.1（"), csv.constData());
}

void TestValues::annexBasisKeptAndMarkedModified() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int phi1 = model.indexOf("phi1");
    // Table B.1, asphalt, new, dry, above 48 km/h: 0.60~0.70.
    const AnnexChoice cell{"B.1", 3, 1};
    doc.editInput(kFrontal, phi1, *model.withAnnexChoice(phi1, cell), InputEdit::annex);
    QVERIFY(!annexValueModified(cell, model.input(phi1).value));
    const QString taken = inputBasisText(model.input(phi1));
    QVERIFY2(taken.contains(QStringLiteral("0.60–0.70")) && !taken.contains(QStringLiteral("modified")), qPrintable(taken));
    // Typed over (back to one field, then a value): the basis stays, marked
    // modified, in the panel and the case.
    doc.editInput(kFrontal, phi1, model.withRanged(phi1, false), InputEdit::range);
    QVERIFY(annexValueModified(cell, model.input(phi1).value));  // the midpoint alone is not the cell
    doc.editInput(kFrontal, phi1, model.withText(phi1, QStringLiteral("0.62")), InputEdit::text, 1);
    QCOMPARE(model.input(phi1).basis, cell);
    QVERIFY(annexValueModified(cell, model.input(phi1).value));
    const QString modified = inputBasisText(model.input(phi1));
    QVERIFY2(modified.startsWith(QStringLiteral("modified from GB/T 33195-2016 Table B.1")), qPrintable(modified));
    const casefile::InputEntry entry = entryFromState(model.spec(phi1), model.input(phi1));
    QCOMPARE(entry.basis.kind, casefile::Basis::Kind::Annex);
    QCOMPARE(entry.value, 0.62);
    QVERIFY(casefile::annexBasisModified(entry));
    QVERIFY(casefile::basisText(entry, Language::English).startsWith(QStringLiteral("modified from GB/T 33195-2016 Table B.1 (")));
    const QString zh = casefile::basisText(entry, Language::Chinese);
    QVERIFY2(zh.startsWith(QStringLiteral("由 GB/T 33195-2016 表 B.1（")) && zh.endsWith(QStringLiteral("0.60～0.70 修改")), qPrintable(zh));
    // Undo brings back the cell's value, and the basis is the cell's again.
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QVERIFY(model.input(phi1).value.ranged());
    QCOMPARE(*model.input(phi1).value.lo, 0.6);
    QCOMPARE(*model.input(phi1).value.hi, 0.7);
    QCOMPARE(model.input(phi1).basis, cell);
    QVERIFY(!inputBasisText(model.input(phi1)).contains(QStringLiteral("modified")));
    // Typing the cell's range back is the cell again.
    doc.editInput(kFrontal, phi1, model.withText(phi1, QStringLiteral("0.6～0.7")), InputEdit::text, 2);
    QVERIFY(!annexValueModified(cell, model.input(phi1).value));
    // A basis in words replaces it.
    doc.editInput(kFrontal, phi1, model.withBasisNote(phi1, true, QStringLiteral("测试仪")), InputEdit::basis);
    QVERIFY(!model.input(phi1).basis.valid());
}

void TestValues::unusedInputsAreKnownWithTheReason() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int y10 = model.indexOf("y10");
    const int y11 = model.indexOf("y11");
    const int shape = model.indexOf("shape");
    // The default is Fig. A.2, x1 = (x10 + x11)/2: no y10, y11 (Table A.1 row 1).
    QCOMPARE(model.input(shape).choice, choiceIndex(model.spec(shape), "a2"));
    for (const int i : {y10, y11}) {
        QVERIFY(!model.isUsed(i));
        QVERIFY2(model.unusedReason(i).contains(QStringLiteral("Fig. A.2")), qPrintable(model.unusedReason(i)));
    }
    for (const char* id : {"m1", "x10", "x11", "phi1", "shape", "car2_after"}) {
        QVERIFY2(model.isUsed(model.indexOf(id)), id);
        QVERIFY(model.unusedReason(model.indexOf(id)).isEmpty());
    }
    QCOMPARE(casefile::unusedReason(model.form(), model.nominalValues(),
                                    casefile::inputUse(model.form(), model.nominalValues())[static_cast<std::size_t>(y10)],
                                    Language::Chinese)
                 .left(3),
             QStringLiteral("选择“"));
    // Fig. A.1, x1 = y10/y11 × (x10 + x11)/2: both used; the change is announced for every row.
    QSignalSpy changed(&model, &FormModel::inputChanged);
    doc.editInput(kFrontal, shape, model.withChoice(shape, choiceIndex(model.spec(shape), "a1")), InputEdit::choice);
    QCOMPARE(changed.size(), 1);
    QCOMPARE(changed.at(0).at(0).toInt(), -1);
    QVERIFY(model.isUsed(y10) && model.isUsed(y11));
    // Undo: unused again.
    doc.undoStack()->undo();
    QVERIFY(!model.isUsed(y10));
}

void TestValues::unusedInputsChangeNoOutput() {
    // For every form and every option of its choices, an input the rule
    // calls unused changes no output of evaluate() (the forms' own code,
    // not the derivation the rule reads) when moved across its valid range.
    int unused = 0;
    for (const FormSpec& form : forms()) {
        for (const auto& values : testing::choiceSettings(form)) {
            const auto use = casefile::inputUse(form, values);
            QCOMPARE(use.size(), form.inputs.size());
            const EvalResult base = evaluate(form, values);
            for (std::size_t i = 0; i < form.inputs.size(); ++i) {
                if (use[i].used || form.inputs[i].isChoice()) {
                    continue;
                }
                ++unused;
                for (const double f : {0.1, 0.37, 0.9}) {
                    std::vector<double> moved = values;
                    moved[i] = form.inputs[i].min + f * (form.inputs[i].max - form.inputs[i].min);
                    if (!form.inputs[i].contains(moved[i])) {
                        continue;
                    }
                    const EvalResult r = evaluate(form, moved);
                    QCOMPARE(r.ok(), base.ok());
                    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
                        QVERIFY2(r.output(static_cast<int>(o)) == base.output(static_cast<int>(o)),
                                 qPrintable(QStringLiteral("%1 %2").arg(QString::fromStdString(form.id), QString::fromStdString(form.inputs[i].id))));
                    }
                }
            }
        }
    }
    QVERIFY(unused >= 2);  // at least y10 and y11 of gbt-frontal under Fig. A.2
}

void TestValues::anUnusedInvalidInputHoldsNothingBack() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int y11 = model.indexOf("y11");
    doc.editInput(kFrontal, y11, model.withText(y11, QStringLiteral("abc")), InputEdit::text);
    QVERIFY(!model.input(y11).valid());
    QVERIFY(model.evaluation().ok());  // Fig. A.2 does not read y11
    QCOMPARE(model.firstInvalid(), -1);
    const double v1 = row1V1(1500, 1300, 0.7, 0.7, 3, 2, 0.3, 0.5);
    QVERIFY(std::abs(output(model, "v1") - v1) < 1e-9 * v1);
    const int shape = model.indexOf("shape");
    doc.editInput(kFrontal, shape, model.withChoice(shape, choiceIndex(model.spec(shape), "a1")), InputEdit::choice);
    QVERIFY(!model.evaluation().current);  // Fig. A.1 does
    QCOMPARE(model.firstInvalid(), y11);
}

void TestValues::openingACaseShowsItsCalculations() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    const int m1 = model.indexOf("m1");
    // A scratch value in the panel before the case is opened.
    doc.editInput(kFrontal, m1, model.withText(m1, QStringLiteral("999")), InputEdit::text);
    const casefile::ReadResult r = casefile::loadCase(QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"));
    QVERIFY(r.ok());
    doc.setCase(*r.value, QString());
    // The panel shows the case's calculation 1 and edits it.
    QCOMPARE(doc.panelCalculation(kFrontal), 0);
    QCOMPARE(model.input(m1).text, QStringLiteral("1520"));
    QVERIFY(model.input(model.indexOf("phi1")).value.ranged());
    QVERIFY(!doc.isModified());
    QVERIFY(!doc.undoStack()->canUndo());
    // The example's v1 at the ranges' midpoints, Table A.1 row 1: 42.69 km/h.
    const double v1 = row1V1(1520, 1310, 0.65, 0.65, 3.2, 2.1, 0.28, 0.46);
    QVERIFY(std::abs(output(model, "v1") - v1) < 1e-9 * v1);
    QVERIFY(std::abs(v1 - 42.69) < 0.005);
    // A new case binds nothing; the panel keeps what it shows, as scratch.
    doc.newCase();
    QCOMPARE(doc.panelCalculation(kFrontal), -1);
    QCOMPARE(model.input(m1).text, QStringLiteral("1520"));
}

void TestValues::anInvalidInputMarksTheCalculationNotCurrent() {
    CaseDocument doc;
    FormModel& model = doc.panel(kFrontal)->model;
    QCOMPARE(doc.addToCase(kFrontal), 0);
    QVERIFY(doc.calculationProblem(0).isEmpty());
    const int m1 = model.indexOf("m1");
    doc.editInput(kFrontal, m1, model.withText(m1, QStringLiteral("15x")), InputEdit::text, 3);
    const QString problem = doc.calculationProblem(0);
    QVERIFY2(problem.contains(QStringLiteral("m₁")) && problem.contains(QStringLiteral("15x")), qPrintable(problem));
    // The case keeps the last valid value meanwhile.
    QCOMPARE(doc.calculation(0).input(QStringLiteral("m1"))->value, 1500.0);
    doc.editInput(kFrontal, m1, model.withText(m1, QStringLiteral("1520")), InputEdit::text, 3);
    QVERIFY(doc.calculationProblem(0).isEmpty());
    QVERIFY(doc.calculationProblem(5).isEmpty());  // no such calculation
}

void TestValues::referencesInChinese() {
    // The standard's own words: 6.1.4 "表 A.1 中序号 1", formulas as "式 (n)".
    const auto zh = [](const char* reference) { return casefile::referenceText(reference, Language::Chinese); };
    QCOMPARE(zh("GB/T 33195-2016 Table A.1 row 1"), QStringLiteral("GB/T 33195-2016 表 A.1 序号 1"));
    QCOMPARE(zh("Batista (2008) eq. (1)"), QStringLiteral("Batista (2008) 式 (1)"));
    QCOMPARE(zh("eq. (7), ERRATA B2"), QStringLiteral("式 (7)，勘误 B2"));
    QCOMPARE(zh("Batista (2008) Fig. 2, eqs. (3)-(20)"), QStringLiteral("Batista (2008) 图 2，式 (3)-(20)"));
    QCOMPARE(zh("GB/T 33195-2016, Annex A"), QStringLiteral("GB/T 33195-2016，附录 A"));
    QCOMPARE(zh("GB/T 33195-2016 Table A.1 row 1, note 2"), QStringLiteral("GB/T 33195-2016 表 A.1 序号 1，注 2"));
    QCOMPARE(casefile::referenceText("eq. (1)", Language::English), QStringLiteral("eq. (1)"));
    // Every reference and source of the registry reads without these English words in Chinese.
    static const QRegularExpression english(QStringLiteral("\\b(Table|row|eqs?\\.|Fig\\.|note|ERRATA|Annex|App\\.)\\b"));
    for (const FormSpec& form : forms()) {
        QVERIFY2(!casefile::formReference(form, Language::Chinese).contains(english), form.reference.c_str());
        for (const InputSpec& input : form.inputs) {
            QVERIFY2(!zh(input.source.c_str()).contains(english), input.source.c_str());
        }
        // The derivation's cells, at the defaults and at every option of each choice.
        std::vector<std::vector<double>> cases{form.defaults()};
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            for (std::size_t option = 1; option < form.inputs[i].choices.size(); ++option) {
                cases.push_back(form.defaults());
                cases.back()[i] = static_cast<double>(option);
            }
        }
        for (const std::vector<double>& values : cases) {
            for (const DerivationCell& cell : derive(form, values).cells) {
                // No English word but the sources' names.
                const QString source = zh(cell.source.c_str());
                const QString words = QString(source).remove(QRegularExpression(QStringLiteral("\\b(Batista|Searle|Wood|Appel)\\b")));
                QVERIFY2(!source.contains(english) && !words.contains(QRegularExpression(QStringLiteral("[a-z]{4,}"))),
                         qPrintable(form.id.c_str() + QStringLiteral(": ") + source));
            }
        }
    }
}

QTEST_GUILESS_MAIN(TestValues)
#include "test_values.moc"
