// QtTest suite of GB/T 33195-2016 Table A.1 (core/gbt.*, core/forms_gbt.cpp):
// every row through crashspeed::evaluate at hand-derived cases, the ERRATA.md
// worked values, choices, readings, warnings, errors and the INTERFACE.md ids.
//
// Expected numbers are derived independently in the comments (mostly with
// g = 10 m/s² so that the square roots come out exact) or were computed by
// hand with python3 from the formulas of the standard; none is copied from
// the code under test.
#include "errata.h"
#include "form.h"
#include "registry.h"
#include "test_support.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

bool hasWarning(const EvalResult& result, const char* code, const std::string& parameter = "*") {
    for (const auto& w : result.warnings) {
        if (w.code == code && (parameter == "*" || w.parameter == parameter)) {
            return true;
        }
    }
    return false;
}

const QStringList kGbtIds = {
    QStringLiteral("gbt-frontal"),          QStringLiteral("gbt-rear-end"),
    QStringLiteral("gbt-right-angle"),      QStringLiteral("gbt-motorcycle-side"),
    QStringLiteral("gbt-motorcycle-wheelbase"), QStringLiteral("gbt-two-wheeler-centroid"),
    QStringLiteral("gbt-two-wheeler-front-side"), QStringLiteral("gbt-bicycle-rear-end"),
    QStringLiteral("gbt-pedestrian"),       QStringLiteral("gbt-rollover-critical"),
    QStringLiteral("gbt-fall"),             QStringLiteral("gbt-fixed-object"),
    QStringLiteral("gbt-rollover-slide"),   QStringLiteral("gbt-vault")};

QStringList words(const char* text) {
    return QString::fromUtf8(text).split(QLatin1Char(' '), Qt::SkipEmptyParts);
}

QStringList inputIds(const FormSpec& form) {
    QStringList ids;
    for (const auto& input : form.inputs) {
        ids << QString::fromStdString(input.id);
    }
    return ids;
}

QStringList outputIds(const FormSpec& form) {
    QStringList ids;
    for (const auto& output : form.outputs) {
        ids << QString::fromStdString(output.id);
    }
    return ids;
}

} // namespace

class TestGbt : public QObject {
    Q_OBJECT

private slots:
    // ---- registry and INTERFACE.md ------------------------------------------
    void registryHasAllForms();
    void interfaceIds_data();
    void interfaceIds();
    void titles_data();
    void titles();
    void choices();
    void unitsAndAnnexTables();
    void gInput();
    void errataIds();

    // ---- values ------------------------------------------------------------
    void cases_data();
    void cases();
    void defaults_data();
    void defaults();
    void readingAgreement();
    void printedReadingWarns();
    void noGEffectOnEmpiricalRows();

    // ---- warnings and errors --------------------------------------------------
    void warnings_data();
    void warnings();
    void noWarning_data();
    void noWarning();
    void errors_data();
    void errors();
    void boundariesNeverNonFinite();
    void steps();
};

// ---- registry and INTERFACE.md ----------------------------------------------

void TestGbt::registryHasAllForms() {
    // INTERFACE.md: 5 Batista forms + 14 GB/T Table A.1 forms + 2 GB/T 5.2 forms.
    QCOMPARE(forms().size(), std::size_t{21});
    const QStringList batista = {QStringLiteral("throw-analysis"), QStringLiteral("throw-reconstruction"),
                                 QStringLiteral("throw-searle"), QStringLiteral("throw-flight"),
                                 QStringLiteral("throw-flight-searle")};
    for (const QString& id : batista + kGbtIds) {
        QVERIFY2(findForm(id.toStdString()) != nullptr, qPrintable(id));
    }
    // gbtForms() returns the 14 rows in row order.
    const auto gbt = gbtForms();
    QCOMPARE(gbt.size(), std::size_t{14});
    for (std::size_t i = 0; i < gbt.size(); ++i) {
        QCOMPARE(QString::fromStdString(gbt[i].id), kGbtIds[static_cast<int>(i)]);
        QCOMPARE(QString::fromStdString(gbt[i].reference),
                 QStringLiteral("GB/T 33195-2016 Table A.1 row %1").arg(i + 1));
        QCOMPARE(QString::fromStdString(gbt[i].group), QStringLiteral("gbt"));
        QVERIFY(gbt[i].evaluate != nullptr);
        QVERIFY(gbt[i].inputIndex(gbt[i].mainInput) >= 0);
        QVERIFY(std::string(gbt[i].formula).size() > 5);
    }
}

void TestGbt::interfaceIds_data() {
    columns<QString, QStringList, QStringList>("id", "inputs", "outputs");
    // Copied from the INTERFACE.md GB/T table, plus g last (every form has g).
    QTest::newRow("row1") << "gbt-frontal" << words("m1 m2 phi1 phi2 k1 k2 s1 s2 x10 x11 y10 y11 shape car2_after g") << words("x1 v1 v2");
    QTest::newRow("row2") << "gbt-rear-end" << words("m1 m2 phi1 k1 s1 s2 f2 x2 g") << words("v1 v2");
    QTest::newRow("row3") << "gbt-right-angle" << words("m1 m2 phi1 phi2 k1 k2 s1 s2 alpha beta g") << words("v1 v2");
    QTest::newRow("row4") << "gbt-motorcycle-side" << words("m1 m2 mp phi k s theta rider g") << words("v1 v2");
    QTest::newRow("row5") << "gbt-motorcycle-wheelbase" << words("m1 m2 D g") << words("v");
    QTest::newRow("row6") << "gbt-two-wheeler-centroid" << words("m1 m2 mp mu1 s1 theta1 mup sp thetap h phi2 k2 s2 reading g") << words("v1 v2");
    QTest::newRow("row7") << "gbt-two-wheeler-front-side" << words("phi k s theta g") << words("v1 v2");
    QTest::newRow("row8") << "gbt-bicycle-rear-end" << words("m1 m2 mp phi k s1 g") << words("v1");
    QTest::newRow("row9") << "gbt-pedestrian" << words("mup x h g") << words("v");
    QTest::newRow("row10") << "gbt-rollover-critical" << words("C L d h g") << words("r v");
    QTest::newRow("row11") << "gbt-fall" << words("f x h reading g") << words("v");
    QTest::newRow("row12") << "gbt-fixed-object" << words("l g") << words("v");
    QTest::newRow("row13") << "gbt-rollover-slide" << words("mu i s g") << words("v");
    QTest::newRow("row14") << "gbt-vault" << words("s h g") << words("v");
}

void TestGbt::interfaceIds() {
    QFETCH(QString, id);
    QFETCH(QStringList, inputs);
    QFETCH(QStringList, outputs);
    const FormSpec& form = formById(id);
    QCOMPARE(inputIds(form), inputs);
    QCOMPARE(outputIds(form), outputs);
}

void TestGbt::titles_data() {
    columns<QString, QString, QString>("id", "english", "chinese");
    // GLOSSARY.md "Accident forms" (English title with its first letter capitalised).
    QTest::newRow("row1") << "gbt-frontal" << "car-to-car frontal collision" << "轿车与轿车正面碰撞";
    QTest::newRow("row2") << "gbt-rear-end" << "car-to-car rear-end collision" << "轿车与轿车追尾碰撞";
    QTest::newRow("row3") << "gbt-right-angle" << "vehicle-to-vehicle right-angle side collision" << "汽车与汽车直角侧面碰撞";
    QTest::newRow("row4") << "gbt-motorcycle-side" << "motorcycle strikes car side, car's lateral motion changed" << "摩托车碰撞汽车侧面且汽车碰撞后侧向运动状态改变";
    QTest::newRow("row5") << "gbt-motorcycle-wheelbase" << "motorcycle strikes car side, wheelbase reduced" << "摩托车碰撞轿车侧面且轴距减少";
    QTest::newRow("row6") << "gbt-two-wheeler-centroid" << "car strikes a two-wheeler's side at its centre of mass" << "汽车与二轮摩托车或自行车质心侧面碰撞";
    QTest::newRow("row7") << "gbt-two-wheeler-front-side" << "car strikes a two-wheeler's side forward of its centre of mass" << "汽车与二轮摩托车或自行车质心的前侧侧面碰撞";
    QTest::newRow("row8") << "gbt-bicycle-rear-end" << "car rear-ends a bicycle" << "汽车与自行车追尾碰撞";
    QTest::newRow("row9") << "gbt-pedestrian" << "vehicle strikes a pedestrian, pedestrian thrown" << "汽车与行人碰撞且行人碰撞后被抛出";
    QTest::newRow("row10") << "gbt-rollover-critical" << "critical rollover speed on a level road" << "汽车在水平路面侧翻的临界速度";
    QTest::newRow("row11") << "gbt-fall" << "run-off-road fall, first landing at the foot of the slope" << "路外坠车且汽车第一落地点为坡底";
    QTest::newRow("row12") << "gbt-fixed-object" << "car strikes a fixed object" << "轿车撞固定物";
    QTest::newRow("row13") << "gbt-rollover-slide" << "body slides on the road after rollover" << "汽车翻车后车体在路面滑行";
    QTest::newRow("row14") << "gbt-vault" << "rollover or vault after striking an obstacle" << "汽车撞障碍物后翻滚或跳跃";
}

void TestGbt::titles() {
    QFETCH(QString, id);
    QFETCH(QString, english);
    QFETCH(QString, chinese);
    const FormSpec& form = formById(id);
    QCOMPARE(QString::fromStdString(form.titleZh), chinese);
    QCOMPARE(QString::fromUtf8(form.title).toLower(), english.toLower());
    QVERIFY(QString::fromUtf8(form.title).at(0).isUpper());
}

void TestGbt::choices() {
    struct Expect {
        const char* form;
        const char* input;
        QStringList ids;
        int defaultIndex;
    };
    const Expect expected[] = {
        {"gbt-frontal", "shape", words("a1 a2"), 1},
        {"gbt-frontal", "car2_after", words("own-direction with-car1"), 0},
        {"gbt-motorcycle-side", "rider", words("front-of-car over-roof"), 0},
        {"gbt-two-wheeler-centroid", "reading", words("consistent printed"), 0},
        {"gbt-fall", "reading", words("consistent printed"), 0},
    };
    for (const auto& e : expected) {
        const FormSpec& form = formById(QString::fromUtf8(e.form));
        const int index = form.inputIndex(e.input);
        QVERIFY(index >= 0);
        const InputSpec& input = form.inputs[static_cast<std::size_t>(index)];
        QVERIFY(input.isChoice());
        QStringList ids;
        for (const auto& c : input.choices) {
            ids << QString::fromStdString(c.id);
            QVERIFY(std::string(c.label).size() > 3);
        }
        QCOMPARE(ids, e.ids);
        QCOMPARE(input.defaultValue, double(e.defaultIndex));
    }
    // No other GB/T input is a choice.
    for (const QString& id : kGbtIds) {
        for (const auto& input : formById(id).inputs) {
            const bool choice = input.id == "shape" || input.id == "car2_after" || input.id == "rider" ||
                                input.id == "reading";
            QCOMPARE(input.isChoice(), choice);
        }
    }
}

void TestGbt::unitsAndAnnexTables() {
    for (const QString& id : kGbtIds) {
        const FormSpec& form = formById(id);
        for (const auto& input : form.inputs) {
            const std::string& p = input.id;
            QString where = id + QLatin1Char(':') + QString::fromStdString(p);
            if (input.isChoice()) {
                QCOMPARE(QString::fromStdString(input.unit), QString());
                continue;
            }
            QString unit;
            if (p == "g") {
                unit = QStringLiteral("m/s²");
            } else if (p[0] == 'm' && p != "mu" && p != "mu1" && p != "mup") {
                unit = QStringLiteral("kg");
            } else if (p == "alpha" || p == "beta" || p == "theta" || p == "theta1" || p == "thetap") {
                unit = QStringLiteral("deg");
                QCOMPARE(input.min, 0.0);
                QCOMPARE(input.max, 90.0);
            } else if (p == "i") {
                unit = QStringLiteral("%");
                QCOMPARE(input.min, -30.0);
                QCOMPARE(input.max, 30.0);
            } else if (p.rfind("phi", 0) == 0 || p.rfind("mu", 0) == 0 || p[0] == 'k' || p[0] == 'f') {
                unit = QString();
                // Strictly positive, except row 2's f2: no rolling resistance of the struck car is a
                // physical limit the formula keeps (issue #12); a refused 0 says why.
                if (p == "f2") {
                    QVERIFY2(input.min == 0 && !input.minOpen, qPrintable(where));
                } else {
                    QVERIFY2(input.min == 0 && input.minOpen && *input.belowMinimum != '\0', qPrintable(where));
                }
            } else {
                unit = QStringLiteral("m");
            }
            QVERIFY2(QString::fromStdString(input.unit) == unit, qPrintable(where + QStringLiteral(" unit ") + QString::fromStdString(input.unit)));
            QVERIFY2(input.contains(input.defaultValue), qPrintable(where));
            QVERIFY2(input.name != nullptr && std::string(input.name).size() > 2, qPrintable(where));
            // Annex B offers: B.1 for car adhesion, B.2 body friction, B.4 rider/pedestrian, B.5 rolling.
            QString table;
            if (p.rfind("phi", 0) == 0) {
                table = QStringLiteral("B.1");
            } else if (p == "mu" || p == "mu1") {
                table = QStringLiteral("B.2");
            } else if (p == "mup") {
                table = QStringLiteral("B.4");
            } else if (p == "f" || p == "f2") {
                table = QStringLiteral("B.5");
            }
            QVERIFY2(QString::fromStdString(input.annexTable) == table, qPrintable(where));
        }
        for (const auto& output : form.outputs) {
            const QString unit = (output.id == "x1" || output.id == "r") ? QStringLiteral("m") : QStringLiteral("km/h");
            QCOMPARE(QString::fromStdString(output.unit), unit);
        }
    }
}

void TestGbt::gInput() {
    for (const QString& id : kGbtIds) {
        const FormSpec& form = formById(id);
        const InputSpec& g = form.inputs.back();
        QCOMPARE(QString::fromStdString(g.id), QStringLiteral("g"));
        QCOMPARE(g.defaultValue, 9.8);  // INTERFACE.md: 9.8 for the GB/T forms
        QCOMPARE(QString::fromStdString(g.unit), QStringLiteral("m/s²"));
        const bool empirical = id == QStringLiteral("gbt-motorcycle-wheelbase") || id == QStringLiteral("gbt-fixed-object");
        QCOMPARE(g.used, !empirical);
        for (const auto& input : form.inputs) {
            if (input.id != "g") {
                QVERIFY(input.used);
            }
        }
    }
}

void TestGbt::errataIds() {
    // ERRATA.md: G1 row 6, G2 row 11, G3 rows 3 4 7, G4 row 7, G5 row 14, G6 row 5.
    const std::vector<std::vector<std::string>> expected = {
        {}, {}, {"G3"}, {"G3"}, {"G6"}, {"G1"}, {"G3", "G4"}, {}, {}, {}, {"G2"}, {}, {}, {"G5"}};
    for (int row = 0; row < 14; ++row) {
        const FormSpec& form = formById(kGbtIds[row]);
        QVERIFY2(form.errata == expected[static_cast<std::size_t>(row)], qPrintable(kGbtIds[row]));
        for (const auto& id : form.errata) {
            QVERIFY(findErratum(id) != nullptr);
        }
    }
}

// ---- values --------------------------------------------------------------------

void TestGbt::cases_data() {
    columns<QString, QString, QString, double, double>("id", "inputs", "output", "expected",
                                                       "tolerance");

    // -- ERRATA.md worked values (g = 9.8, consistent reading), compared at 0.005.
    // Row 9: sqrt(2·9.8)·0.5·(sqrt(1 + 15/0.5) − 1)·3.6 = 4.427189·0.5·4.567764·3.6 = 36.40
    QTest::newRow("errata-row9") << "gbt-pedestrian" << "mup=0.5 x=15 h=1 g=9.8" << "v" << 36.40 << 0.005;
    // Row 12: 67·0.5 = 33.50
    QTest::newRow("row12-worked") << "gbt-fixed-object" << "l=0.5" << "v" << 33.50 << 0.005;
    // Row 14: 11.27·10/sqrt(10) = 35.64
    QTest::newRow("errata-row14") << "gbt-vault" << "s=10 h=0 g=9.8" << "v" << 35.64 << 0.005;
    // Row 14 with the printed coefficient 11.27 (11.27·sqrt(10) = 35.63887) and the
    // exact 3.6·sqrt(9.8) = 11.269782 (35.63818) agree to 0.001 km/h (erratum G5).
    QTest::newRow("row14-printed-coefficient") << "gbt-vault" << "s=10 h=0" << "v" << 35.63887 << 0.001;

    // -- Row 1. Hand case: g = 10, m1 = m2 = 1000, φ = 0.5, k = 1,
    // s1 = 3.6 → u1 = sqrt(2·10·0.5·3.6) = sqrt(36) = 6 m/s; s2 = 1.6 → u2 = sqrt(16) = 4 m/s.
    // x10 = 0.2, x11 = 0.4: Fig. A.2 x1 = 0.3 m, 105.3·0.3 = 31.59 km/h (m1/m2 = 1).
    const QString r1 = QStringLiteral("g=10 m1=1000 m2=1000 phi1=0.5 phi2=0.5 k1=1 k2=1 s1=3.6 s2=1.6 x10=0.2 x11=0.4 ");
    // own-direction ("−"): (6000 − 4000)/2000 = 1 m/s = 3.6 km/h → v1 = 35.19, v2 = 27.99
    QTest::newRow("row1-hand-a2-own-x1") << "gbt-frontal" << r1 + "shape=a2 car2_after=own-direction" << "x1" << 0.3 << 1e-12;
    QTest::newRow("row1-hand-a2-own-v1") << "gbt-frontal" << r1 + "shape=a2 car2_after=own-direction" << "v1" << 35.19 << 1e-9;
    QTest::newRow("row1-hand-a2-own-v2") << "gbt-frontal" << r1 + "shape=a2 car2_after=own-direction" << "v2" << 27.99 << 1e-9;
    // with-car1 ("+"): (6000 + 4000)/2000 = 5 m/s = 18 km/h → v1 = 49.59, v2 = 13.59
    QTest::newRow("row1-hand-a2-with-v1") << "gbt-frontal" << r1 + "shape=a2 car2_after=with-car1" << "v1" << 49.59 << 1e-9;
    QTest::newRow("row1-hand-a2-with-v2") << "gbt-frontal" << r1 + "shape=a2 car2_after=with-car1" << "v2" << 13.59 << 1e-9;
    // Fig. A.1 with y10 = 1, y11 = 2: x1 = 1/2·0.3 = 0.15, 105.3·0.15 = 15.795
    // → own: v1 = 19.395, v2 = 12.195
    QTest::newRow("row1-hand-a1-x1") << "gbt-frontal" << r1 + "shape=a1 y10=1 y11=2" << "x1" << 0.15 << 1e-12;
    QTest::newRow("row1-hand-a1-v1") << "gbt-frontal" << r1 + "shape=a1 y10=1 y11=2" << "v1" << 19.395 << 1e-9;
    QTest::newRow("row1-hand-a1-v2") << "gbt-frontal" << r1 + "shape=a1 y10=1 y11=2" << "v2" << 12.195 << 1e-9;
    // Unequal masses: m1 = 1500, m2 = 1000 → u as above, own: (9000 − 4000)/2500 = 2 m/s = 7.2 km/h;
    // v1 = 31.59 + 7.2 = 38.79; v2 = 31.59·1.5 − 7.2 = 47.385 − 7.2 = 40.185
    QTest::newRow("row1-hand-masses-v1") << "gbt-frontal" << r1 + "m1=1500" << "v1" << 38.79 << 1e-9;
    QTest::newRow("row1-hand-masses-v2") << "gbt-frontal" << r1 + "m1=1500" << "v2" << 40.185 << 1e-9;
    // y10, y11 do not matter with shape a2.
    QTest::newRow("row1-a2-ignores-y") << "gbt-frontal" << r1 + "shape=a2 y10=3 y11=0" << "v1" << 35.19 << 1e-9;

    // -- Row 2. g = 10, m1 = m2 = 1000, φ1 = 0.5, k1 = 1, s1 = 6, f2 = 0.1, s2 = 6:
    // 2·10·(0.5·1000·6 + 0.1·1000·6)/2000 = 20·3600/2000 = 36 → 6 m/s = 21.6 km/h.
    // x2 = 0.5: Δv1 = 1000·(35.8·0.5/2000 + 4.6/1000) = 8.95 + 4.6 = 13.55 → v1 = 35.15
    //           Δv2 = 35.8·1000·0.5/2000 + 4.6 = 13.55 → v2 = 8.05
    const QString r2 = QStringLiteral("g=10 m1=1000 m2=1000 phi1=0.5 k1=1 s1=6 f2=0.1 s2=6 x2=0.5");
    QTest::newRow("row2-hand-v1") << "gbt-rear-end" << r2 << "v1" << 35.15 << 1e-9;
    QTest::newRow("row2-hand-v2") << "gbt-rear-end" << r2 << "v2" << 8.05 << 1e-9;
    // m2 = 2000 (s1 = 10.8 keeps 0.5·1000·10.8 + 0.1·2000·0 = 5400, 20·5400/3000 = 36 → 21.6 km/h)
    // x2 = 0.3: Δv1 = 2000·(35.8·0.3/3000 + 4.6/1000) = 7.16 + 9.2 = 16.36 → v1 = 37.96
    //           Δv2 = 35.8·1000·0.3/3000 + 4.6 = 3.58 + 4.6 = 8.18 → v2 = 13.42
    const QString r2b = QStringLiteral("g=10 m1=1000 m2=2000 phi1=0.5 k1=1 s1=10.8 f2=0.1 s2=0 x2=0.3");
    QTest::newRow("row2-hand-masses-v1") << "gbt-rear-end" << r2b << "v1" << 37.96 << 1e-9;
    QTest::newRow("row2-hand-masses-v2") << "gbt-rear-end" << r2b << "v2" << 13.42 << 1e-9;

    // f2 = 0, no rolling resistance of the struck car (a physical limit, accepted since issue #12):
    // 2·10·(0.5·1000·6 + 0)/2000 = 30 → √30 m/s = 19.718012070 km/h; Δv as in r2 (13.55 each):
    // v1 = 33.268012070, v2 = 6.168012070.
    const QString r2f0 = QStringLiteral("g=10 m1=1000 m2=1000 phi1=0.5 k1=1 s1=6 f2=0 s2=6 x2=0.5");
    QTest::newRow("row2-hand-f2-zero-v1") << "gbt-rear-end" << r2f0 << "v1" << 33.268012070 << 1e-8;
    QTest::newRow("row2-hand-f2-zero-v2") << "gbt-rear-end" << r2f0 << "v2" << 6.168012070 << 1e-8;
    // ... and with s1 = 0 too, the common speed is 0: v1 = 13.55, v2 = −13.55 (finite, with a warning).
    QTest::newRow("row2-hand-f2-zero-s1-zero-v1") << "gbt-rear-end" << r2f0 + " s1=0" << "v1" << 13.55 << 1e-9;
    QTest::newRow("row2-hand-f2-zero-s1-zero-v2") << "gbt-rear-end" << r2f0 + " s1=0" << "v2" << -13.55 << 1e-9;

    // -- Row 3. g = 10, m1 = 1000, m2 = 2000, φ = 0.5, k = 1, u1 = 6 (s1 = 3.6), u2 = 4 (s2 = 1.6).
    const QString r3 = QStringLiteral("g=10 m1=1000 m2=2000 phi1=0.5 phi2=0.5 k1=1 k2=1 s1=3.6 s2=1.6 ");
    // α = 0, β = 90: v1 = (6 + 2·4)·3.6 = 50.4; v2 = (0.5·6·0 + 4·0)·3.6 = 0, exactly
    // (cos 90° is 0, not 6.1e-17: the angles' trigonometry is exact at multiples of 90°)
    QTest::newRow("row3-hand-0-90-v1") << "gbt-right-angle" << r3 + "alpha=0 beta=90" << "v1" << 50.4 << 1e-9;
    QTest::newRow("row3-hand-0-90-v2") << "gbt-right-angle" << r3 + "alpha=0 beta=90" << "v2" << 0.0 << 0.0;
    // α = 90, β = 0: v1 = 0 exactly; v2 = (0.5·6 + 4)·3.6 = 25.2
    QTest::newRow("row3-hand-90-0-v1") << "gbt-right-angle" << r3 + "alpha=90 beta=0" << "v1" << 0.0 << 0.0;
    QTest::newRow("row3-hand-90-0-v2") << "gbt-right-angle" << r3 + "alpha=90 beta=0" << "v2" << 25.2 << 1e-9;
    // α = 60, β = 30: v1 = (6·0.5 + 2·4·0.5)·3.6 = 25.2; v2 = (3·√3/2 + 4·√3/2)·3.6 = 25.2·0.8660254 = 21.823840
    QTest::newRow("row3-hand-60-30-v1") << "gbt-right-angle" << r3 + "alpha=60 beta=30" << "v1" << 25.2 << 1e-9;
    QTest::newRow("row3-hand-60-30-v2") << "gbt-right-angle" << r3 + "alpha=60 beta=30" << "v2" << 21.823840175 << 1e-8;

    // -- Row 4. g = 10, φ = 0.5, k = 1, s = 3.6 → u = 6 m/s; θ = 30°; m1 = 1000, m2 = 150, mp = 50.
    // v1 = 6·cos30°·3.6 = 21.6·0.8660254 = 18.706149 (either rider case)
    // front of car: v2 = (1 + 1000/200)·6·0.5·3.6 = 6·10.8 = 64.8
    // over the roof: v2 = (1 + 1000/150)·10.8 = 7.6666…·10.8 = 82.8
    const QString r4 = QStringLiteral("g=10 m1=1000 m2=150 mp=50 phi=0.5 k=1 s=3.6 theta=30 ");
    QTest::newRow("row4-hand-front-v1") << "gbt-motorcycle-side" << r4 + "rider=front-of-car" << "v1" << 18.706148722 << 1e-8;
    QTest::newRow("row4-hand-front-v2") << "gbt-motorcycle-side" << r4 + "rider=front-of-car" << "v2" << 64.8 << 1e-9;
    QTest::newRow("row4-hand-roof-v1") << "gbt-motorcycle-side" << r4 + "rider=over-roof" << "v1" << 18.706148722 << 1e-8;
    QTest::newRow("row4-hand-roof-v2") << "gbt-motorcycle-side" << r4 + "rider=over-roof" << "v2" << 82.8 << 1e-9;
    // θ = 90°: the car's v1 = u·cos 90° = 0 exactly; v2 = (1 + 1000/200)·6·3.6 = 129.6.
    // θ = 0: the motorcycle's v2 = 0 exactly, v1 = 21.6.
    QTest::newRow("row4-hand-90-v1") << "gbt-motorcycle-side" << r4 + "theta=90" << "v1" << 0.0 << 0.0;
    QTest::newRow("row4-hand-90-v2") << "gbt-motorcycle-side" << r4 + "theta=90" << "v2" << 129.6 << 1e-9;
    QTest::newRow("row4-hand-0-v2") << "gbt-motorcycle-side" << r4 + "theta=0" << "v2" << 0.0 << 0.0;
    QTest::newRow("row4-hand-0-v1") << "gbt-motorcycle-side" << r4 + "theta=0" << "v1" << 21.6 << 1e-9;
    // Over the roof the rider's mass does not enter.
    QTest::newRow("row4-roof-ignores-mp") << "gbt-motorcycle-side" << r4 + "rider=over-roof mp=120" << "v2" << 82.8 << 1e-9;

    // -- Row 5. m1 = 195, m2 = 1950: (1 + 0.1)/(1 + 0.1) = 1 → v = 150·0.2 + 12 = 42
    QTest::newRow("row5-hand-unit-ratio") << "gbt-motorcycle-wheelbase" << "m1=195 m2=1950 D=0.2" << "v" << 42.0 << 1e-9;
    // m1 = 150, m2 = 1500: 1.1/(1 + 1/13) = 1.1·13/14 = 14.3/14; ·42 = 3·14.3 = 42.9
    QTest::newRow("row5-hand") << "gbt-motorcycle-wheelbase" << "m1=150 m2=1500 D=0.2" << "v" << 42.9 << 1e-9;
    // D = 0: 12 km/h times the mass factor (here 1)
    QTest::newRow("row5-hand-D0") << "gbt-motorcycle-wheelbase" << "m1=195 m2=1950 D=0" << "v" << 12.0 << 1e-9;

    // -- Row 6. g = 10, m1 = 100, mp = 100, m2 = 1000, μ1 = 0.5, s1 = 3.6 → u1 = 6 m/s;
    // h = 0 → rider term √(2g)·μp·√(sp/μp) = √(2gμp·sp): μp = 0.5, sp = 3.6 → 6 m/s;
    // car: φ2 = 0.5, k2 = 1, s2 = 1.6 → u2 = 4 m/s.
    const QString r6 = QStringLiteral("g=10 m1=100 mp=100 m2=1000 mu1=0.5 s1=3.6 mup=0.5 sp=3.6 h=0 phi2=0.5 k2=1 s2=1.6 ");
    // θ1 = θp = 0: v1 = (100·6 + 100·6)/200·3.6 = 21.6; v2 = 1000·4/1000·3.6 = 14.4
    QTest::newRow("row6-hand-0-v1") << "gbt-two-wheeler-centroid" << r6 + "theta1=0 thetap=0" << "v1" << 21.6 << 1e-9;
    QTest::newRow("row6-hand-0-v2") << "gbt-two-wheeler-centroid" << r6 + "theta1=0 thetap=0" << "v2" << 14.4 << 1e-9;
    // θ1 = θp = 90: v1 = 0 exactly; v2 = (600 + 600 + 4000)/1000·3.6 = 18.72
    QTest::newRow("row6-hand-90-v1") << "gbt-two-wheeler-centroid" << r6 + "theta1=90 thetap=90" << "v1" << 0.0 << 0.0;
    QTest::newRow("row6-hand-90-v2") << "gbt-two-wheeler-centroid" << r6 + "theta1=90 thetap=90" << "v2" << 18.72 << 1e-9;
    // Printed reading at h = 0: √(2gμp)·√(sp/μp) = √(2g·sp) = √72 = 8.485281 m/s, independent of μp:
    // v1 = (600 + 100·8.485281)/200·3.6 = (3 + 4.2426407)·3.6 = 26.0735065
    QTest::newRow("row6-printed-h0-v1") << "gbt-two-wheeler-centroid" << r6 + "theta1=0 thetap=0 reading=printed" << "v1" << 26.0735064736 << 1e-8;
    QTest::newRow("row6-printed-h0-mup-free") << "gbt-two-wheeler-centroid" << r6 + "theta1=0 thetap=0 reading=printed mup=0.25" << "v1" << 26.0735064736 << 1e-8;
    // Defaults (g = 9.8, m1 100, m2 1500, mp 70, μ1 0.6, s1 10, θ1 30°, μp 0.5, sp 12, θp 30°, h 1,
    // φ2 0.7, k2 1, s2 8), computed with python3 from the printed row and erratum G1:
    QTest::newRow("row6-defaults-consistent-v1") << "gbt-two-wheeler-centroid" << "" << "v1" << 31.25470567563 << 1e-8;
    QTest::newRow("row6-defaults-consistent-v2") << "gbt-two-wheeler-centroid" << "" << "v2" << 39.76099656868 << 1e-8;
    QTest::newRow("row6-defaults-printed-v1") << "gbt-two-wheeler-centroid" << "reading=printed" << "v1" << 35.96301077096 << 1e-8;
    QTest::newRow("row6-defaults-printed-v2") << "gbt-two-wheeler-centroid" << "reading=printed" << "v2" << 40.06907523962 << 1e-8;

    // -- Row 7. g = 10, φ = 0.5, k = 1, s = 3.6 → 6 m/s = 21.6 km/h; θ = 30°:
    // v1 = 21.6·0.5 = 10.8; v2 = 21.6·0.8660254 = 18.706149
    const QString r7 = QStringLiteral("g=10 phi=0.5 k=1 s=3.6 theta=30");
    QTest::newRow("row7-hand-v1") << "gbt-two-wheeler-front-side" << r7 << "v1" << 10.8 << 1e-9;
    QTest::newRow("row7-hand-v2") << "gbt-two-wheeler-front-side" << r7 << "v2" << 18.706148722 << 1e-8;
    // θ = 90° (issue #12: v2 was 3.6e-15): v1 = 21.6·sin 90° = 21.6, v2 = 21.6·cos 90° = 0 exactly;
    // θ = 0: v1 = 0 exactly, v2 = 21.6.
    QTest::newRow("row7-hand-90-v1") << "gbt-two-wheeler-front-side" << "g=10 phi=0.5 k=1 s=3.6 theta=90" << "v1" << 21.6 << 1e-12;
    QTest::newRow("row7-hand-90-v2") << "gbt-two-wheeler-front-side" << "g=10 phi=0.5 k=1 s=3.6 theta=90" << "v2" << 0.0 << 0.0;
    QTest::newRow("row7-hand-0-v1") << "gbt-two-wheeler-front-side" << "g=10 phi=0.5 k=1 s=3.6 theta=0" << "v1" << 0.0 << 0.0;
    QTest::newRow("row7-hand-0-v2") << "gbt-two-wheeler-front-side" << "g=10 phi=0.5 k=1 s=3.6 theta=0" << "v2" << 21.6 << 1e-12;
    // k = 0.5 halves φk: s = 7.2 gives the same 21.6 km/h slide speed.
    QTest::newRow("row7-hand-k-half") << "gbt-two-wheeler-front-side" << "g=10 phi=0.5 k=0.5 s=7.2 theta=30" << "v1" << 10.8 << 1e-9;

    // -- Row 8. g = 10, φ = 0.5, k = 1, s1 = 3.6 → 21.6 km/h; (20 + 1000 + 80)/1000 = 1.1 → 23.76
    QTest::newRow("row8-hand") << "gbt-bicycle-rear-end" << "g=10 m1=1000 m2=20 mp=80 phi=0.5 k=1 s1=3.6" << "v1" << 23.76 << 1e-9;

    // -- Row 9. Second derivation (forward model): launched horizontally at v = 10 m/s from
    // h = 1.25 m with g = 10, the pedestrian flies t = √(2·1.25/10) = 0.5 s, i.e. 5 m, then
    // slides v²/(2gμp) = 100/(2·10·0.5) = 10 m: x = 15 m. So (μp 0.5, x 15, h 1.25) → 36 km/h.
    QTest::newRow("row9-forward-model") << "gbt-pedestrian" << "g=10 mup=0.5 x=15 h=1.25" << "v" << 36.0 << 1e-9;
    // h = 0: pure slide √(2gμp·x) = √(2·10·0.5·3.6) = 6 m/s = 21.6 km/h
    QTest::newRow("row9-h0-slide") << "gbt-pedestrian" << "g=10 mup=0.5 x=3.6 h=0" << "v" << 21.6 << 1e-9;
    QTest::newRow("row9-x0") << "gbt-pedestrian" << "x=0" << "v" << 0.0 << 0.0;

    // -- Row 10. C = 12, L = 2: r = 144/16 + 1 = 10 m; d = 1.5, h = 0.75 → d/(2h) = 1;
    // g = 10: v = √(10·10·1) = 10 m/s = 36 km/h.
    QTest::newRow("row10-hand-r") << "gbt-rollover-critical" << "g=10 C=12 L=2 d=1.5 h=0.75" << "r" << 10.0 << 1e-12;
    QTest::newRow("row10-hand-v") << "gbt-rollover-critical" << "g=10 C=12 L=2 d=1.5 h=0.75" << "v" << 36.0 << 1e-9;
    // Defaults C 20, L 1: r = 400/8 + 0.5 = 50.5 m; v = √(9.8·50.5·1.5/1.4)·3.6 = 82.897768
    QTest::newRow("row10-defaults-r") << "gbt-rollover-critical" << "" << "r" << 50.5 << 1e-12;
    QTest::newRow("row10-defaults-v") << "gbt-rollover-critical" << "" << "v" << 82.89776836562 << 1e-8;

    // -- Row 11 (consistent reading = row 9 with f): the forward model of row9-forward-model
    // with f = 0.5 gives 36 km/h. Printed: √(2·10·0.5·(√31.25 − √1.25))·3.6 = √(10·4.472136)·3.6 = 24.074651
    QTest::newRow("row11-forward-model") << "gbt-fall" << "g=10 f=0.5 x=15 h=1.25" << "v" << 36.0 << 1e-9;
    QTest::newRow("row11-printed") << "gbt-fall" << "g=10 f=0.5 x=15 h=1.25 reading=printed" << "v" << 24.074650979 << 1e-8;
    // Defaults f 0.2, x 20, h 5 (python3): consistent 25.535297, printed 20.173708
    QTest::newRow("row11-defaults") << "gbt-fall" << "" << "v" << 25.53529676562 << 1e-8;
    QTest::newRow("row11-defaults-printed") << "gbt-fall" << "reading=printed" << "v" << 20.17370765325 << 1e-8;

    // -- Row 12: v = 67·l.
    QTest::newRow("row12-hand") << "gbt-fixed-object" << "l=0.3" << "v" << 20.1 << 1e-12;
    QTest::newRow("row12-zero") << "gbt-fixed-object" << "l=0" << "v" << 0.0 << 0.0;

    // -- Row 13. g = 10, s = 3.6: μ + i = 0.5 → √36 = 6 m/s = 21.6 km/h in all three cases:
    QTest::newRow("row13-level") << "gbt-rollover-slide" << "g=10 mu=0.5 i=0 s=3.6" << "v" << 21.6 << 1e-9;
    QTest::newRow("row13-uphill") << "gbt-rollover-slide" << "g=10 mu=0.4 i=10 s=3.6" << "v" << 21.6 << 1e-9;
    QTest::newRow("row13-downhill") << "gbt-rollover-slide" << "g=10 mu=0.6 i=-10 s=3.6" << "v" << 21.6 << 1e-9;

    // -- Row 14. 45° projectile: v² = g s²/(s + h).
    // g = 10, s = 10, h = 0: v = √10·10/√10 = 10 m/s... ·3.6·√10/√10: 3.6·√10·10/√10 = 36
    QTest::newRow("row14-hand-level") << "gbt-vault" << "g=10 s=10 h=0" << "v" << 36.0 << 1e-9;
    // fall h = 6: 3.6·√10·10/√16 = 9·√10 = 28.460499
    QTest::newRow("row14-hand-fall") << "gbt-vault" << "g=10 s=10 h=6" << "v" << 28.460498942 << 1e-8;
    // rise h = −6: 3.6·√10·10/√4 = 18·√10 = 56.920998
    QTest::newRow("row14-hand-rise") << "gbt-vault" << "g=10 s=10 h=-6" << "v" << 56.920997883 << 1e-8;
}

void TestGbt::cases() {
    QFETCH(QString, id);
    QFETCH(QString, inputs);
    QFETCH(QString, output);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const EvalResult result = run(id, inputs);
    QVERIFY2(result.ok(), qPrintable(describe(result)));
    const double actual = outputOf(id, result, output);
    QVERIFY2(std::isfinite(actual), qPrintable(output));
    QVERIFY2(std::abs(actual - expected) <= tolerance,
             qPrintable(QStringLiteral("%1 = %2, expected %3 ± %4")
                            .arg(output).arg(actual, 0, 'g', 12).arg(expected, 0, 'g', 12).arg(tolerance)));
}

void TestGbt::defaults_data() {
    columns<QString, QStringList, QList<double>>("id", "outputs", "expected");
    // Results at the defaults, computed with python3 from the printed formulas (g = 9.8).
    QTest::newRow("row1-defaults") << "gbt-frontal" << words("x1 v1 v2") << QList<double>{0.4, 45.73747609133, 44.98252390867};
    QTest::newRow("row2-defaults") << "gbt-rear-end" << words("v1 v2") << QList<double>{31.11880181973, 11.79213515307};
    QTest::newRow("row3-defaults") << "gbt-right-angle" << words("v1 v2") << QList<double>{43.61383547235, 38.71237100768};
    QTest::newRow("row4-defaults") << "gbt-motorcycle-side" << words("v1 v2") << QList<double>{15.34655861303, 41.13099392898};
    QTest::newRow("row5-defaults") << "gbt-motorcycle-wheelbase" << words("v") << QList<double>{43.17857142857};
    QTest::newRow("row6-defaults") << "gbt-two-wheeler-centroid" << words("v1 v2") << QList<double>{31.25470567563, 39.76099656868};
    QTest::newRow("row7-defaults") << "gbt-two-wheeler-front-side" << words("v1 v2") << QList<double>{18.85795322934, 32.66293311998};
    QTest::newRow("row8-defaults") << "gbt-bicycle-rear-end" << words("v1") << QList<double>{44.87844382329};
    QTest::newRow("row9-defaults") << "gbt-pedestrian" << words("v") << QList<double>{36.40023878776};
    QTest::newRow("row10-defaults") << "gbt-rollover-critical" << words("r v") << QList<double>{50.5, 82.89776836562};
    QTest::newRow("row11-defaults") << "gbt-fall" << words("v") << QList<double>{25.53529676562};
    QTest::newRow("row12-defaults") << "gbt-fixed-object" << words("v") << QList<double>{33.5};
    QTest::newRow("row13-defaults") << "gbt-rollover-slide" << words("v") << QList<double>{45.07913042640};
    QTest::newRow("row14-defaults") << "gbt-vault" << words("v") << QList<double>{35.63818177180};
}

void TestGbt::defaults() {
    QFETCH(QString, id);
    QFETCH(QStringList, outputs);
    QFETCH(QList<double>, expected);
    const FormSpec& form = formById(id);
    const EvalResult result = evaluate(form, form.defaults(), true);
    QVERIFY2(result.ok(), qPrintable(describe(result)));
    QCOMPARE(outputIds(form), outputs);
    for (int i = 0; i < outputs.size(); ++i) {
        QVERIFY(result.defined(i));
        const double v = result.values[static_cast<std::size_t>(i)];
        QVERIFY(std::isfinite(v));
        QVERIFY2(std::abs(v - expected[i]) <= 1e-8,
                 qPrintable(QStringLiteral("%1 = %2, expected %3").arg(outputs[i]).arg(v, 0, 'g', 14).arg(expected[i], 0, 'g', 14)));
        QVERIFY(v >= 0);
    }
    // Defaults are plausible: no printed-reading or undefined-output warnings; the
    // only warnings at the defaults are the standing caveats of rows 7, 10, 12, 14
    // (see warnings_data), all other rows evaluate their defaults without any.
    QVERIFY(!hasWarning(result, code::printedReading));
    QVERIFY(!hasWarning(result, code::undefinedOutput));
    const bool standingCaveat = id == QStringLiteral("gbt-two-wheeler-front-side") ||
                                id == QStringLiteral("gbt-rollover-critical") ||
                                id == QStringLiteral("gbt-fixed-object") || id == QStringLiteral("gbt-vault");
    if (standingCaveat) {
        QCOMPARE(result.warnings.size(), std::size_t{1});
    } else {
        QVERIFY2(result.warnings.empty(), qPrintable(describe(result)));
    }
}

void TestGbt::readingAgreement() {
    // Row 11: consistent = √(2g)·f·X, printed = √(2g·f·X), X = √(h + x/f) − √h ≥ 0.
    // They agree exactly when f·X = √(f·X), i.e. f·X = 1 (or X = 0); f = 1 alone is not enough.
    auto both = [](const QString& inputs) {
        const double consistent = outputOf("gbt-fall", run("gbt-fall", inputs + " reading=consistent"), "v");
        const double printed = outputOf("gbt-fall", run("gbt-fall", inputs + " reading=printed"), "v");
        return std::pair{consistent, printed};
    };
    // f = 0.25, h = 4, x = 8: X = √(4 + 32) − 2 = 4, f·X = 1 → both √(2·9.8)·3.6 = 15.937879
    auto [c1, p1] = both("f=0.25 x=8 h=4");
    QVERIFY(std::abs(c1 - 15.937879407) < 1e-8);
    QVERIFY(std::abs(p1 - 15.937879407) < 1e-8);
    // h = 0: f·X = √(f·x); f = 0.1, x = 10 → f·X = 1 → again 15.937879
    auto [c2, p2] = both("f=0.1 x=10 h=0");
    QVERIFY(std::abs(c2 - 15.937879407) < 1e-8);
    QVERIFY(std::abs(p2 - 15.937879407) < 1e-8);
    // x = 0: X = 0, both 0.
    auto [c3, p3] = both("x=0");
    QCOMPARE(c3, 0.0);
    QCOMPARE(p3, 0.0);
    // f = 1, x = 12, h = 4: X = 4 − 2 = 2 → consistent √(19.6)·2·3.6 = 31.875759,
    // printed √(19.6·2)·3.6 = 22.539565: ratio √2, the readings differ.
    auto [c4, p4] = both("f=1 x=12 h=4");
    QVERIFY(std::abs(c4 - 31.875758814) < 1e-8);
    QVERIFY(std::abs(p4 - 22.539565213) < 1e-8);
    QVERIFY(std::abs(c4 / p4 - std::sqrt(2.0)) < 1e-12);

    // Row 6: the rider term is m_p·√(2g)·μp·(…) vs m_p·√(2gμp)·(…): equal iff μp = 1.
    const QString r6 = QStringLiteral("mup=1 sp=12 h=1");
    const auto c6 = run("gbt-two-wheeler-centroid", r6 + " reading=consistent");
    const auto p6 = run("gbt-two-wheeler-centroid", r6 + " reading=printed");
    for (const char* out : {"v1", "v2"}) {
        QVERIFY(std::abs(outputOf("gbt-two-wheeler-centroid", c6, out) - outputOf("gbt-two-wheeler-centroid", p6, out)) < 1e-9);
    }
    // python3: defaults with μp = 1: v1 = 34.696312, v2 = 39.986191
    QVERIFY(std::abs(outputOf("gbt-two-wheeler-centroid", c6, "v1") - 34.696312150) < 1e-8);
    QVERIFY(std::abs(outputOf("gbt-two-wheeler-centroid", c6, "v2") - 39.986191310) < 1e-8);
    // With μp = 0.25 the printed rider term is 1/√0.25 = 2 times the consistent one: with the
    // two-wheeler's own term removed (s1 = 0) and θp = 0, v1 doubles.
    const QString r6b = QStringLiteral("mup=0.25 sp=12 h=1 s1=0 thetap=0");
    const double cv = outputOf("gbt-two-wheeler-centroid", run("gbt-two-wheeler-centroid", r6b), "v1");
    const double pv = outputOf("gbt-two-wheeler-centroid", run("gbt-two-wheeler-centroid", r6b + " reading=printed"), "v1");
    QVERIFY(cv > 0);
    QVERIFY(std::abs(pv / cv - 2.0) < 1e-12);
}

void TestGbt::printedReadingWarns() {
    for (const char* id : {"gbt-two-wheeler-centroid", "gbt-fall"}) {
        const auto printed = run(id, "reading=printed");
        QVERIFY(printed.ok());
        QVERIFY2(hasWarning(printed, code::printedReading, "reading"), qPrintable(describe(printed)));
        bool citesErratum = false;
        for (const auto& w : printed.warnings) {
            const std::string text = w.english();
            citesErratum = citesErratum || text.find("erratum G1") != std::string::npos ||
                           text.find("erratum G2") != std::string::npos;
        }
        QVERIFY(citesErratum);
        // Even where the readings agree numerically, the printed one warns.
        const auto agree = run(id, std::string(id) == "gbt-fall" ? "f=0.25 x=8 h=4 reading=printed" : "mup=1 reading=printed");
        QVERIFY(hasWarning(agree, code::printedReading));
        QVERIFY(!hasWarning(run(id, "reading=consistent"), code::printedReading));
    }
}

void TestGbt::noGEffectOnEmpiricalRows() {
    for (const char* id : {"gbt-motorcycle-wheelbase", "gbt-fixed-object"}) {
        const double a = outputOf(id, run(id, "g=9.5"), "v");
        const double b = outputOf(id, run(id, "g=10"), "v");
        QCOMPARE(a, b);
    }
    // ... while g does act on the others, e.g. row 14 scales with √g.
    const double a = outputOf("gbt-vault", run("gbt-vault", "g=9.5"), "v");
    const double b = outputOf("gbt-vault", run("gbt-vault", "g=10"), "v");
    QVERIFY(std::abs(b / a - std::sqrt(10.0 / 9.5)) < 1e-12);
}

// ---- warnings and errors --------------------------------------------------------

void TestGbt::warnings_data() {
    // parameter "*": any.
    columns<QString, QString, QString, QString>("id", "inputs", "code", "parameter");
    // Row 1: x10 = x11 = 0 and own-direction: v2 = 0 − (6000 − 4000)/2000·3.6 = −3.6 < 0.
    QTest::newRow("row1-negative-v2") << "gbt-frontal" << "g=10 m1=1000 m2=1000 phi1=0.5 phi2=0.5 s1=3.6 s2=1.6 x10=0 x11=0" << "applicability" << "v2";
    // ... and with u2 > u1 the common speed is negative, v1 = −3.6.
    QTest::newRow("row1-negative-v1") << "gbt-frontal" << "g=10 m1=1000 m2=1000 phi1=0.5 phi2=0.5 s1=1.6 s2=3.6 x10=0 x11=0" << "applicability" << "v1";
    QTest::newRow("row1-a1-y10-exceeds-y11") << "gbt-frontal" << "shape=a1 y10=2 y11=1.6" << "applicability" << "y10";
    // Row 2: x2 = 1 with the row2-hand inputs: Δv2 = 17.9 + 4.6 = 22.5 > 21.6 → v2 = −0.9.
    QTest::newRow("row2-negative-v2") << "gbt-rear-end" << "g=10 m1=1000 m2=1000 phi1=0.5 k1=1 s1=6 f2=0.1 s2=6 x2=1" << "applicability" << "v2";
    QTest::newRow("row5-light-G6") << "gbt-motorcycle-wheelbase" << "m1=80" << "applicability" << "m1";
    QTest::newRow("row5-heavy-G6") << "gbt-motorcycle-wheelbase" << "m1=250" << "applicability" << "m1";
    QTest::newRow("row6-printed-G1") << "gbt-two-wheeler-centroid" << "reading=printed" << "printed-reading" << "reading";
    QTest::newRow("row7-lower-bound-G4") << "gbt-two-wheeler-front-side" << "" << "bound" << "v1";
    QTest::newRow("row10-sliding-condition") << "gbt-rollover-critical" << "" << "applicability" << "*";
    QTest::newRow("row10-more-than-semicircle") << "gbt-rollover-critical" << "C=4 L=3" << "applicability" << "L";
    QTest::newRow("row11-printed-G2") << "gbt-fall" << "reading=printed" << "printed-reading" << "reading";
    QTest::newRow("row12-pole-tests") << "gbt-fixed-object" << "" << "applicability" << "*";
    QTest::newRow("row14-empirical-G5") << "gbt-vault" << "" << "applicability" << "*";
}

void TestGbt::warnings() {
    QFETCH(QString, id);
    QFETCH(QString, inputs);
    QFETCH(QString, code);
    QFETCH(QString, parameter);
    const EvalResult result = run(id, inputs);
    QVERIFY2(result.ok(), qPrintable(describe(result)));
    QVERIFY2(hasWarning(result, code.toStdString().c_str(), parameter.toStdString()), qPrintable(describe(result)));
    for (const auto& w : result.warnings) {
        QVERIFY(!w.english().empty());
    }
}

void TestGbt::noWarning_data() {
    columns<QString, QString, QString>("id", "inputs", "parameter");
    // Row 5's range 90–219 kg is inclusive.
    QTest::newRow("row5-90kg") << "gbt-motorcycle-wheelbase" << "m1=90" << "m1";
    QTest::newRow("row5-219kg") << "gbt-motorcycle-wheelbase" << "m1=219" << "m1";
    // Row 1: y10 > y11 does not matter with Fig. A.2; y10 = y11 is fine with Fig. A.1.
    QTest::newRow("row1-a2-y10-large") << "gbt-frontal" << "shape=a2 y10=3 y11=1" << "y10";
    QTest::newRow("row1-a1-y10-equal") << "gbt-frontal" << "shape=a1 y10=1.6 y11=1.6" << "y10";
    QTest::newRow("row1-defaults") << "gbt-frontal" << "" << "*";
    QTest::newRow("row2-defaults") << "gbt-rear-end" << "" << "*";
    QTest::newRow("row3-defaults") << "gbt-right-angle" << "" << "*";
    QTest::newRow("row4-defaults") << "gbt-motorcycle-side" << "" << "*";
    QTest::newRow("row6-defaults") << "gbt-two-wheeler-centroid" << "" << "*";
    QTest::newRow("row9-defaults") << "gbt-pedestrian" << "" << "*";
    QTest::newRow("row10-semicircle-exact") << "gbt-rollover-critical" << "C=4 L=2" << "L";
    QTest::newRow("row13-defaults") << "gbt-rollover-slide" << "" << "*";
}

void TestGbt::noWarning() {
    QFETCH(QString, id);
    QFETCH(QString, inputs);
    QFETCH(QString, parameter);
    const EvalResult result = run(id, inputs);
    QVERIFY2(result.ok(), qPrintable(describe(result)));
    if (parameter == QStringLiteral("*")) {
        QVERIFY2(result.warnings.empty(), qPrintable(describe(result)));
    }
    for (const auto& w : result.warnings) {
        QVERIFY2(w.parameter != parameter.toStdString(), qPrintable(describe(result)));
    }
}

void TestGbt::errors_data() {
    columns<QString, QString, QString, QString>("id", "inputs", "code", "parameter");
    QTest::newRow("row1-x10-above-x11") << "gbt-frontal" << "x10=0.6 x11=0.5" << "out-of-range" << "x10";
    QTest::newRow("row1-a1-y11-zero") << "gbt-frontal" << "shape=a1 y11=0" << "no-solution" << "y11";
    QTest::newRow("row1-a1-y11-tiny") << "gbt-frontal" << "shape=a1 y11=1e-320" << "no-solution" << "y11";
    QTest::newRow("row1-mass-zero") << "gbt-frontal" << "m2=0" << "out-of-range" << "m2";
    QTest::newRow("row1-phi-zero") << "gbt-frontal" << "phi1=0" << "out-of-range" << "phi1";
    QTest::newRow("row1-k-above-1") << "gbt-frontal" << "k2=1.2" << "out-of-range" << "k2";
    QTest::newRow("row1-negative-slide") << "gbt-frontal" << "s1=-1" << "out-of-range" << "s1";
    QTest::newRow("row3-angle-above-90") << "gbt-right-angle" << "alpha=91" << "out-of-range" << "alpha";
    QTest::newRow("row3-angle-negative") << "gbt-right-angle" << "beta=-1" << "out-of-range" << "beta";
    QTest::newRow("row4-theta-above-90") << "gbt-motorcycle-side" << "theta=95" << "out-of-range" << "theta";
    QTest::newRow("row6-mup-zero") << "gbt-two-wheeler-centroid" << "mup=0" << "out-of-range" << "mup";
    QTest::newRow("row6-mu1-zero") << "gbt-two-wheeler-centroid" << "mu1=0" << "out-of-range" << "mu1";
    QTest::newRow("row9-mup-zero") << "gbt-pedestrian" << "mup=0" << "out-of-range" << "mup";
    QTest::newRow("row9-h-negative") << "gbt-pedestrian" << "h=-0.1" << "out-of-range" << "h";
    QTest::newRow("row10-L-zero") << "gbt-rollover-critical" << "L=0" << "out-of-range" << "L";
    QTest::newRow("row10-h-zero") << "gbt-rollover-critical" << "h=0" << "out-of-range" << "h";
    QTest::newRow("row10-L-tiny") << "gbt-rollover-critical" << "L=1e-320" << "no-solution" << "L";
    QTest::newRow("row10-h-tiny") << "gbt-rollover-critical" << "h=1e-320" << "no-solution" << "h";
    QTest::newRow("row11-f-zero") << "gbt-fall" << "f=0" << "out-of-range" << "f";
    QTest::newRow("row13-downhill-too-steep") << "gbt-rollover-slide" << "mu=0.2 i=-20" << "no-solution" << "i";
    QTest::newRow("row13-downhill-steeper") << "gbt-rollover-slide" << "mu=0.2 i=-25" << "no-solution" << "i";
    QTest::newRow("row13-grade-above-30") << "gbt-rollover-slide" << "i=31" << "out-of-range" << "i";
    QTest::newRow("row14-rise-equals-s") << "gbt-vault" << "s=5 h=-5" << "no-solution" << "h";
    QTest::newRow("row14-rise-exceeds-s") << "gbt-vault" << "s=5 h=-6" << "no-solution" << "h";
    QTest::newRow("row14-s-zero") << "gbt-vault" << "s=0" << "out-of-range" << "s";
    QTest::newRow("g-out-of-range") << "gbt-pedestrian" << "g=0" << "out-of-range" << "g";
}

void TestGbt::errors() {
    QFETCH(QString, id);
    QFETCH(QString, inputs);
    QFETCH(QString, code);
    QFETCH(QString, parameter);
    const EvalResult result = run(id, inputs);
    QVERIFY2(!result.ok(), qPrintable(id + QStringLiteral(" ") + inputs));
    QCOMPARE(QString::fromStdString(result.error->code), code);
    QCOMPARE(QString::fromStdString(result.error->parameter), parameter);
    QCOMPARE(result.definedMask, 0U);
    // The sentence names the parameter.
    QVERIFY2(QString::fromStdString(result.error->english()).contains(parameter), qPrintable(describe(result)));
    // ... and quotes a grade as entered, in percent (not −20.000000000000004).
    if (QString::fromUtf8(QTest::currentDataTag()) == QStringLiteral("row13-downhill-too-steep")) {
        QVERIFY2(QString::fromStdString(result.error->english()).startsWith(QStringLiteral("i = -20 %")), qPrintable(describe(result)));
    }
}

void TestGbt::boundariesNeverNonFinite() {
    // Each input at its extremes (just inside an open bound), the others at their
    // defaults, every choice combination of a form: either finite outputs or an
    // error that names a parameter. Never NaN, never a nameless failure.
    for (const QString& id : kGbtIds) {
        const FormSpec& form = formById(id);
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            const InputSpec& input = form.inputs[i];
            if (input.isChoice()) {
                continue;
            }
            const double lo = input.minOpen ? std::nextafter(input.min, input.max) : input.min;
            const double hi = input.maxOpen ? std::nextafter(input.max, input.min) : input.max;
            for (double value : {lo, hi}) {
                // all choice combinations (at most 2 choice inputs of 2 each)
                for (int combo = 0; combo < 4; ++combo) {
                    std::vector<double> values = form.defaults();
                    int bit = 0;
                    for (std::size_t j = 0; j < form.inputs.size(); ++j) {
                        if (form.inputs[j].isChoice()) {
                            values[j] = (combo >> bit++) & 1;
                        }
                    }
                    values[i] = value;
                    const EvalResult result = evaluate(form, values, true);
                    const QString where = QStringLiteral("%1 %2=%3 combo %4: %5")
                                              .arg(id, QString::fromStdString(input.id))
                                              .arg(value, 0, 'g', 17)
                                              .arg(combo)
                                              .arg(describe(result));
                    if (!result.ok()) {
                        QVERIFY2(!result.error->parameter.empty(), qPrintable(where));
                        continue;
                    }
                    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
                        QVERIFY2(result.defined(static_cast<int>(k)) && std::isfinite(result.values[k]), qPrintable(where));
                    }
                    for (const auto& step : result.steps) {
                        QVERIFY2(std::isfinite(step.value), qPrintable(where + QString::fromStdString(step.symbol)));
                    }
                }
            }
        }
    }
}

void TestGbt::steps() {
    for (const QString& id : kGbtIds) {
        const FormSpec& form = formById(id);
        const EvalResult result = evaluate(form, form.defaults(), true);
        QVERIFY(result.ok());
        QVERIFY2(!result.steps.empty(), qPrintable(id));
        for (const auto& step : result.steps) {
            QVERIFY(!step.symbol.empty());
            QVERIFY(step.name != nullptr && std::string(step.name).size() > 3);
            QVERIFY(std::isfinite(step.value));
        }
        // Without wantSteps, no steps.
        QVERIFY(evaluate(form, form.defaults(), false).steps.empty());
    }
    // Row 1 steps carry the terms: x1 = 0.4 m and √(2φ1gs1k1) = √(2·0.7·9.8·3)·3.6 = √41.16·3.6 = 23.096182 km/h.
    const EvalResult r1 = run("gbt-frontal", "", true);
    bool sawX1 = false;
    bool sawU1 = false;
    for (const auto& step : r1.steps) {
        sawX1 = sawX1 || (step.symbol == "x1" && std::abs(step.value - 0.4) < 1e-12 && step.unit == "m");
        sawU1 = sawU1 || (step.unit == "km/h" && std::abs(step.value - 23.0961815026) < 1e-8);
    }
    QVERIFY(sawX1);
    QVERIFY(sawU1);
    // Row 9 steps decompose x: flight + slide = x (x = 15 at the defaults).
    const EvalResult r9 = run("gbt-pedestrian", "", true);
    double flight = -1;
    double slide = -1;
    for (const auto& step : r9.steps) {
        if (step.symbol == "v·t") {
            flight = step.value;
        } else if (step.symbol == "x − v·t") {
            slide = step.value;
        }
    }
    QVERIFY(flight > 0 && slide > 0);
    QVERIFY(std::abs(flight + slide - 15.0) < 1e-12);
    // ... and the slide obeys v²/(2gμp): v = 36.400239 km/h = 10.111177 m/s → 10.111177²/(2·9.8·0.5)
    const double vms = 36.40023878776 / 3.6;
    QVERIFY(std::abs(slide - vms * vms / (2 * 9.8 * 0.5)) < 1e-8);
    // Row 10 steps include r (m) and the threshold d/(2h) = 1.5/1.4.
    const EvalResult r10 = run("gbt-rollover-critical", "", true);
    bool sawThreshold = false;
    for (const auto& step : r10.steps) {
        sawThreshold = sawThreshold || std::abs(step.value - 1.5 / 1.4) < 1e-12;
    }
    QVERIFY(sawThreshold);
}

QTEST_APPLESS_MAIN(TestGbt)
#include "test_gbt.moc"
