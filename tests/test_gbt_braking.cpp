// QtTest suite of GB/T 33195-2016 5.2 (core/forms_gbt_braking.cpp):
// gbt-braking and gbt-time-distance at hand-derived cases, bands over a range
// of φ, the derivation against evaluate, and the refused cases.
//
// Every expected number is derived in the comment beside it from 5.2.1
// (v = v0 + at, v² − v0² = 2as′) and 5.2.2 (a = φgk, plus the grade i/100 of
// Table A.1 row 13, uphill positive). Most cases use g = 10 m/s² and lengths
// chosen so that the square roots come out exact; the g = 9.8 cases were
// computed by hand (python3 as a calculator) from the same formulas. None is
// copied from the code under test.
#include "band.h"
#include "derivation.h"
#include "derivation_checks.h"
#include "form.h"
#include "registry.h"
#include "test_support.h"

#include <QtTest>

#include <cmath>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

const QString kBraking = QStringLiteral("gbt-braking");
const QString kTimeDistance = QStringLiteral("gbt-time-distance");

bool near(double got, double expected, double tolerance = 1e-12) {
    return std::abs(got - expected) <= tolerance * std::max(1.0, std::abs(expected));
}

QString mismatch(const QString& output, double got, double expected) {
    return QStringLiteral("%1 = %2, expected %3").arg(output).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17);
}

std::vector<InputValue> fixedInputs(const FormSpec& form, const QString& overrides) {
    std::vector<InputValue> values;
    for (const double v : inputsFromText(form, overrides)) {
        values.push_back(InputValue::fixed(v));
    }
    return values;
}

// "id:unit=default ..." of a form's inputs, "id:unit ..." of its outputs.
QString inputsText(const FormSpec& form) {
    QStringList ids;
    for (const auto& input : form.inputs) {
        ids << QString::fromStdString(input.id + ":" + input.unit + "=" + formatNumber(input.defaultValue));
    }
    return ids.join(u' ');
}
QString outputsText(const FormSpec& form) {
    QStringList ids;
    for (const auto& output : form.outputs) {
        ids << QString::fromStdString(output.id + ":" + output.unit);
    }
    return ids.join(u' ');
}

} // namespace

class TestGbtBraking : public QObject {
    Q_OBJECT

private slots:
    void interfaceIds();
    void braking_data();
    void braking();
    void timeDistance_data();
    void timeDistance();
    void unusedSegmentsAreNotChecked();
    void bandOverPhi();
    void derivationAgreesWithEvaluate();
    void refused_data();
    void refused();
    void noBrakingAtEqualSpeeds();
};

// INTERFACE.md "GB/T 33195-2016, 5.2": ids, units and defaults.
void TestGbtBraking::interfaceIds() {
    const FormSpec& braking = formById(kBraking);
    QCOMPARE(inputsText(braking), QStringLiteral("v_end:km/h=0 phi1:=0.7 k1:=1 s1:m=20 phi2:=0.7 k2:=1 s2:m=0 "
                                                 "phi3:=0.7 k3:=1 s3:m=0 i:%=0 g:m/s²=9.8"));
    QCOMPARE(outputsText(braking), QStringLiteral("v0:km/h v1_end:km/h v2_end:km/h t:s"));
    const FormSpec& timeDistance = formById(kTimeDistance);
    QCOMPARE(inputsText(timeDistance), QStringLiteral("v0:km/h=60 v:km/h=0 phi:=0.7 k:=1 i:%=0 t_r:s=1 g:m/s²=9.8"));
    QCOMPARE(outputsText(timeDistance), QStringLiteral("a:m/s² t_b:s s_b:m s_r:m t:s s:m"));
    // The Annex B picker offers Table B.1 for every φ.
    for (const char* phi : {"phi1", "phi2", "phi3"}) {
        QCOMPARE(QString::fromStdString(braking.inputs[static_cast<std::size_t>(braking.inputIndex(phi))].annexTable),
                 QStringLiteral("B.1"));
    }
    QCOMPARE(QString::fromStdString(timeDistance.inputs[2].annexTable), QStringLiteral("B.1"));
}

void TestGbtBraking::braking_data() {
    columns<QString, double, double, double, double, double>("inputs", "v0", "v1_end", "v2_end",
                                                             "t", "tolerance");
    // One segment, the defaults: a = 0.7 × 9.8 × 1 = 6.86 m/s²;
    // v0 = √(2 × 6.86 × 20) = √274.4 = 16.56502339 m/s = 59.63408421 km/h;
    // t = 16.56502339 / 6.86 = 2.41472644 s. Segments 2 and 3 unused:
    // v1_end = v2_end = v_end = 0.
    QTest::newRow("one segment, g 9.8") << QString() << 59.63408421 << 0.0 << 0.0 << 2.41472644 << 1e-8;
    // Asphalt onto gravel, g 9.8: segment 1 (asphalt) φ 0.7, s 12 m,
    // a1 = 6.86; segment 2 (gravel) φ 0.5, s 8 m, a2 = 4.9 m/s².
    // End of segment 1: v1 = √(2 × 4.9 × 8) = √78.4 = 8.85437745 m/s = 31.87575881 km/h;
    // v0 = √(78.4 + 2 × 6.86 × 12) = √243.04 = 15.58974021 m/s = 56.12306478 km/h;
    // t = 8.85437745/4.9 + (15.58974021 − 8.85437745)/6.86 = 1.80701581 + 0.98183130 = 2.78884711 s.
    QTest::newRow("asphalt onto gravel") << QStringLiteral("phi1=0.7 s1=12 phi2=0.5 s2=8")
                                         << 56.12306478 << 31.87575881 << 0.0 << 2.78884711 << 1e-8;
    // The same with g = 10 and exact roots: a1 = 8, a2 = 5; v1 = √(2·5·10) = 10 m/s = 36 km/h;
    // v0 = √(100 + 2·8·18.75) = √400 = 20 m/s = 72 km/h; t = 10/5 + (20 − 10)/8 = 3.25 s.
    QTest::newRow("two segments, g 10") << QStringLiteral("phi1=0.8 s1=18.75 phi2=0.5 s2=10 g=10")
                                        << 72.0 << 36.0 << 0.0 << 3.25 << 1e-12;
    // Three segments ending at v_end = 18 km/h = 5 m/s, g = 10:
    // segment 3: a3 = 10 × 0.6 = 6, v2 = √(25 + 2·6·6.25) = √100 = 10 m/s = 36 km/h;
    // segment 2: a2 = 10 × 0.5 × 0.6 = 3, v1 = √(100 + 2·3·26) = √256 = 16 m/s = 57.6 km/h;
    // segment 1: a1 = 8, v0 = √(256 + 2·8·9) = √400 = 20 m/s = 72 km/h;
    // t = (10 − 5)/6 + (16 − 10)/3 + (20 − 16)/8 = 5/6 + 2 + 1/2 = 10/3 s.
    QTest::newRow("three segments, v_end 18")
        << QStringLiteral("v_end=18 phi1=0.8 s1=9 phi2=0.5 k2=0.6 s2=26 phi3=0.6 s3=6.25 g=10")
        << 72.0 << 57.6 << 36.0 << 10.0 / 3.0 << 1e-12;
    // Uphill 10 %: a = 10 × (0.7 + 0.1) = 8; v0 = √(2·8·25) = 20 m/s = 72 km/h; t = 20/8 = 2.5 s.
    QTest::newRow("uphill 10 %") << QStringLiteral("i=10 s1=25 g=10") << 72.0 << 0.0 << 0.0 << 2.5 << 1e-12;
    // Downhill 10 %: a = 10 × (0.7 − 0.1) = 6; v0 = √(2·6·12) = 12 m/s = 43.2 km/h; t = 12/6 = 2 s.
    QTest::newRow("downhill 10 %") << QStringLiteral("i=-10 s1=12 g=10") << 43.2 << 0.0 << 0.0 << 2.0 << 1e-12;
    // k = 0.5 (one front and one rear wheel braking, 7.5.2): a = 10 × 0.8 × 0.5 = 4;
    // v0 = √(2·4·50) = 20 m/s = 72 km/h; t = 5 s.
    QTest::newRow("k 0.5") << QStringLiteral("phi1=0.8 k1=0.5 s1=50 g=10") << 72.0 << 0.0 << 0.0 << 5.0 << 1e-12;
    // Segment 2 skipped (s2 = 0), segment 3 used: v2_end = v_end = 0 would be wrong;
    // v2 is the speed at the start of segment 3: a3 = 5, v2 = √(2·5·10) = 10 m/s = 36 km/h,
    // and v1 = v2 (segment 2 has no length); a1 = 8: v0 = √(100 + 2·8·18.75) = 20 m/s; t = 2 + 1.25.
    QTest::newRow("segment 2 empty") << QStringLiteral("phi1=0.8 s1=18.75 phi3=0.5 s3=10 g=10")
                                     << 72.0 << 36.0 << 36.0 << 3.25 << 1e-12;
}

void TestGbtBraking::braking() {
    QFETCH(QString, inputs);
    QFETCH(double, v0);
    QFETCH(double, v1_end);
    QFETCH(double, v2_end);
    QFETCH(double, t);
    QFETCH(double, tolerance);
    const EvalResult r = run(kBraking, inputs);
    QVERIFY2(r.ok(), qPrintable(describe(r)));
    for (const auto& [id, expected] : {std::pair{"v0", v0}, {"v1_end", v1_end}, {"v2_end", v2_end}, {"t", t}}) {
        const double got = outputOf(kBraking, r, QString::fromLatin1(id));
        QVERIFY2(near(got, expected, tolerance), qPrintable(mismatch(QString::fromLatin1(id), got, expected)));
    }
}

void TestGbtBraking::timeDistance_data() {
    // expected: a t_b s_b s_r t s.
    columns<QString, QList<double>, double>("inputs", "expected", "tolerance");
    // A stop from 72 km/h = 20 m/s, g = 10, φ 0.8: a = 8 m/s²; t_b = 20/8 = 2.5 s;
    // s_b = 20²/(2·8) = 25 m; s_r = 20 × 1 = 20 m; t = 3.5 s; s = 45 m.
    QTest::newRow("stop from 72") << QStringLiteral("v0=72 phi=0.8 g=10")
                                  << QList<double>{8, 2.5, 25, 20, 3.5, 45} << 1e-12;
    // From 72 to 36 km/h (20 → 10 m/s), reaction 1.5 s: t_b = 10/8 = 1.25 s;
    // s_b = (400 − 100)/16 = 18.75 m; s_r = 30 m; t = 2.75 s; s = 48.75 m.
    QTest::newRow("72 to 36, t_r 1.5") << QStringLiteral("v0=72 v=36 phi=0.8 t_r=1.5 g=10")
                                       << QList<double>{8, 1.25, 18.75, 30, 2.75, 48.75} << 1e-12;
    // The defaults, g 9.8: v0 = 60/3.6 = 16.66666667 m/s; a = 6.86; t_b = 16.66666667/6.86 = 2.42954325 s;
    // s_b = 16.66666667²/13.72 = 20.24619372 m; s_r = 16.66666667 m; t = 3.42954325 s; s = 36.91286038 m.
    QTest::newRow("defaults") << QString()
                              << QList<double>{6.86, 2.42954325, 20.24619372, 16.66666667, 3.42954325, 36.91286038} << 1e-8;
    // Downhill 20 %, φ 0.7, k 1, g 10: a = 10 × (0.7 − 0.2) = 5; from 36 km/h = 10 m/s:
    // t_b = 2 s, s_b = 100/10 = 10 m; no reaction time: s_r = 0, t = 2 s, s = 10 m.
    QTest::newRow("downhill 20 %, no reaction") << QStringLiteral("v0=36 i=-20 t_r=0 g=10")
                                                << QList<double>{5, 2, 10, 0, 2, 10} << 1e-12;
}

void TestGbtBraking::timeDistance() {
    QFETCH(QString, inputs);
    QFETCH(QList<double>, expected);
    QFETCH(double, tolerance);
    const EvalResult r = run(kTimeDistance, inputs);
    QVERIFY2(r.ok(), qPrintable(describe(r)));
    const QStringList ids = {QStringLiteral("a"), QStringLiteral("t_b"), QStringLiteral("s_b"),
                             QStringLiteral("s_r"), QStringLiteral("t"), QStringLiteral("s")};
    for (qsizetype k = 0; k < ids.size(); ++k) {
        const double got = outputOf(kTimeDistance, r, ids[k]);
        QVERIFY2(near(got, expected[k], tolerance), qPrintable(mismatch(ids[k], got, expected[k])));
    }
}

// A segment of length 0 is not braked: a steep downhill that would give it
// no deceleration (φ2·k2 + i/100 = 0.1 − 0.15 < 0) is no error, and its φ
// does not change the results; its step says it is not used.
void TestGbtBraking::unusedSegmentsAreNotChecked() {
    const EvalResult r = run(kBraking, QStringLiteral("phi1=0.8 phi2=0.1 i=-15 s1=20 g=10"), true);
    QVERIFY2(r.ok(), qPrintable(describe(r)));
    // a1 = 10 × (0.8 − 0.15) = 6.5; v0 = √(2·6.5·20) = √260 m/s.
    QVERIFY(near(outputOf(kBraking, r, QStringLiteral("v0")), std::sqrt(260.0) * 3.6));
    const EvalResult other = run(kBraking, QStringLiteral("phi1=0.8 phi2=0.4 i=-15 s1=20 g=10"));
    QCOMPARE(other.values, r.values);
    bool saysUnused = false;
    for (const auto& step : r.steps) {
        saysUnused = saysUnused || (step.symbol == "a₂" && std::string(step.name).find("not used") != std::string::npos);
    }
    QVERIFY(saysUnused);
}

// A range on φ1: v0 rises with φ, so its band is v0 at the ends of the range
// (g 10, s1 20): √(2·10·0.6·20) = √240, √(2·10·0.8·20) = √320 m/s; t = v0/a
// = √(40/a) falls as a rises: √(40/6) at φ 0.6, √(40/8) = √5 at φ 0.8.
// gbt-time-distance: s_b = v0²/(2a) at v0 = 20 m/s falls with φ: 400/12 at
// φ 0.6, 400/16 = 25 m at φ 0.8.
void TestGbtBraking::bandOverPhi() {
    const FormSpec& braking = formById(kBraking);
    std::vector<InputValue> values = fixedInputs(braking, QStringLiteral("g=10"));
    values[static_cast<std::size_t>(braking.inputIndex("phi1"))] = InputValue::range(0.6, 0.8);
    const BandedResult banded = evaluateWithBands(braking, values);
    QVERIFY(banded.hasBands());
    const auto& v0 = banded.bands[static_cast<std::size_t>(braking.outputIndex("v0"))];
    QVERIFY(v0.has_value());
    QVERIFY2(near(v0->min, std::sqrt(240.0) * 3.6, 1e-9), qPrintable(mismatch("v0 min", v0->min, std::sqrt(240.0) * 3.6)));
    QVERIFY2(near(v0->max, std::sqrt(320.0) * 3.6, 1e-9), qPrintable(mismatch("v0 max", v0->max, std::sqrt(320.0) * 3.6)));
    const auto& t = banded.bands[static_cast<std::size_t>(braking.outputIndex("t"))];
    QVERIFY(near(t->min, std::sqrt(5.0), 1e-9) && near(t->max, std::sqrt(40.0 / 6.0), 1e-9));

    const FormSpec& timeDistance = formById(kTimeDistance);
    values = fixedInputs(timeDistance, QStringLiteral("v0=72 g=10"));
    values[2] = InputValue::range(0.6, 0.8);
    const BandedResult stop = evaluateWithBands(timeDistance, values);
    const auto& sb = stop.bands[static_cast<std::size_t>(timeDistance.outputIndex("s_b"))];
    QVERIFY(sb.has_value());
    QVERIFY2(near(sb->min, 25.0, 1e-9) && near(sb->max, 400.0 / 12.0, 1e-9),
             qPrintable(mismatch("s_b min", sb->min, 25.0) + QStringLiteral("; max %1").arg(sb->max, 0, 'g', 17)));
}

// The derivation of both forms (what test_derivation checks for every form of
// the registry, here at the hand-derived cases too): every cell evaluates to
// its value, every output cell equals evaluate; and hand values of the cells.
void TestGbtBraking::derivationAgreesWithEvaluate() {
    for (const auto& [form, inputs] :
         {std::pair{kBraking, QString()}, {kBraking, QStringLiteral("phi1=0.7 s1=12 phi2=0.5 s2=8")},
          {kBraking, QStringLiteral("v_end=18 phi1=0.8 s1=9 phi2=0.5 k2=0.6 s2=26 phi3=0.6 s3=6.25 g=10")},
          {kBraking, QStringLiteral("phi1=0.8 s1=18.75 phi3=0.5 s3=10 g=10")},
          {kTimeDistance, QString()}, {kTimeDistance, QStringLiteral("v0=72 v=36 phi=0.8 t_r=1.5 g=10")},
          {kTimeDistance, QStringLiteral("v0=50 v=50")}}) {
        const FormSpec& spec = formById(form);
        const std::vector<double> values = inputsFromText(spec, inputs);
        const std::string problem = derivationProblem(spec, values);
        QVERIFY2(problem.empty(), qPrintable(form + QLatin1Char(' ') + inputs + QStringLiteral(": ") + QString::fromStdString(problem)));
    }
    // The three-segment case: a3 = 6, a2 = 3, a1 = 8 m/s²; t2 = 2 s (above).
    const FormSpec& spec = formById(kBraking);
    const Derivation d = derive(spec, inputsFromText(spec, QStringLiteral("v_end=18 phi1=0.8 s1=9 phi2=0.5 k2=0.6 s2=26 phi3=0.6 s3=6.25 g=10")));
    QVERIFY(near(*d.value("a3"), 6.0) && near(*d.value("a2"), 3.0) && near(*d.value("a1"), 8.0));
    QVERIFY(near(*d.value("t2"), 2.0) && near(*d.value("v1_end"), 57.6));
    // Unused segments have no cells.
    const Derivation one = derive(spec, spec.defaults());
    QVERIFY(one.find("a1") != nullptr && one.find("a2") == nullptr && one.find("t3") == nullptr);
}

void TestGbtBraking::refused_data() {
    columns<QString, QString, QString, QString, QStringList>("form", "inputs", "code", "parameter",
                                                             "says");
    // Segment 1 on a 25 % downhill with φ 0.2: 0.2 × 1 − 0.25 = −0.05 ≤ 0.
    QTest::newRow("segment 1 downhill") << kBraking << QStringLiteral("phi1=0.2 i=-25") << "no-solution" << "i"
                                        << QStringList{QStringLiteral("Segment 1"), QStringLiteral("0.2 × 1 + (-25)/100 = -0.05"),
                                                       QStringLiteral("must be > 0")};
    // Segment 2 used (s2 = 5) with φ2 0.1 on a 15 % downhill: 0.1 − 0.15 = −0.05; segment 1 fine (0.55).
    QTest::newRow("segment 2 downhill") << kBraking << QStringLiteral("phi2=0.1 s2=5 i=-15") << "no-solution" << "i"
                                        << QStringList{QStringLiteral("Segment 2"), QStringLiteral("φ2·k2 + i/100"),
                                                       QStringLiteral("0.1 × 1 + (-15)/100 = -0.05")};
    // Segment 1 has to be braked.
    QTest::newRow("s1 zero") << kBraking << QStringLiteral("s1=0") << "out-of-range" << "s1" << QStringList{QStringLiteral("s1")};
    // v > v0 in gbt-time-distance.
    QTest::newRow("v above v0") << kTimeDistance << QStringLiteral("v0=60 v=70") << "out-of-range" << "v"
                                << QStringList{QStringLiteral("v = 70 km/h"), QStringLiteral("v0 = 60 km/h"),
                                               QStringLiteral("v must be ≤ v0")};
    // φk + i/100 = 0.2 − 0.2 = 0: no deceleration, braking from 60 to 0 refused.
    QTest::newRow("no deceleration") << kTimeDistance << QStringLiteral("phi=0.2 i=-20") << "no-solution" << "i"
                                     << QStringList{QStringLiteral("0.2 × 1 + (-20)/100 = 0 ≤ 0"), QStringLiteral("must be > 0")};
}

void TestGbtBraking::refused() {
    QFETCH(QString, form);
    QFETCH(QString, inputs);
    QFETCH(QString, code);
    QFETCH(QString, parameter);
    QFETCH(QStringList, says);
    const EvalResult r = run(form, inputs);
    QVERIFY2(!r.ok(), qPrintable(describe(r)));
    QCOMPARE(QString::fromStdString(r.error->code), code);
    QCOMPARE(QString::fromStdString(r.error->parameter), parameter);
    const QString text = QString::fromStdString(r.error->english());
    for (const QString& part : says) {
        QVERIFY2(text.contains(part), qPrintable(text + QStringLiteral(" lacks ") + part));
    }
    // The derivation gives the same error and no cells.
    const FormSpec& spec = formById(form);
    const Derivation d = derive(spec, inputsFromText(spec, inputs));
    QVERIFY(d.error.has_value() && d.cells.empty());
    QCOMPARE(QString::fromStdString(d.error->english()), text);
}

// v = v0: nothing to brake, t_b = s_b = 0 exactly, even where the grade would
// allow no braking (φk + i/100 = 0.2 − 0.3 < 0), which is then a warning.
void TestGbtBraking::noBrakingAtEqualSpeeds() {
    // s_r = 50/3.6 × 1 m; a = 10 × (0.2 − 0.3) = −1 m/s².
    const EvalResult r = run(kTimeDistance, QStringLiteral("v0=50 v=50 phi=0.2 i=-30 g=10"));
    QVERIFY2(r.ok(), qPrintable(describe(r)));
    QCOMPARE(outputOf(kTimeDistance, r, QStringLiteral("t_b")), 0.0);
    QCOMPARE(outputOf(kTimeDistance, r, QStringLiteral("s_b")), 0.0);
    QVERIFY(near(outputOf(kTimeDistance, r, QStringLiteral("s")), 50.0 / 3.6));
    QVERIFY(near(outputOf(kTimeDistance, r, QStringLiteral("a")), -1.0));
    QCOMPARE(r.warnings.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(r.warnings[0].code), QStringLiteral("applicability"));
}

QTEST_APPLESS_MAIN(TestGbtBraking)
#include "test_gbt_braking.moc"
