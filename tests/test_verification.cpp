// The verification tables reproduce the paper (Batista 2008, Tables 1, 2, 6,
// 7, 8) with the corrections of ERRATA.md B9-B13.
#include "verification.h"

#include <QtTest>

#include <cmath>

using namespace crashspeed;

class TestVerification : public QObject {
    Q_OBJECT

private slots:
    void everyPrintedValueReproduced() {
        QCOMPARE(paperTables().size(), std::size_t(5));
        int compared = 0;
        for (const auto& table : paperTables()) {
            for (const auto& row : table.rows) {
                const ComputedRow c = computePaperRow(table, row);
                QVERIFY2(c.error.empty(), c.error.c_str());
                for (std::size_t k = 0; k < table.columns.size(); ++k) {
                    QVERIFY(c.values[k].has_value());
                    if (!row.printed[k]) {
                        continue;
                    }
                    const double diff = std::abs(*c.values[k] - *row.printed[k]);
                    // Table 8 row 1 is the one misprint (erratum B13): 0.359, 22.68, 24.10.
                    if (table.id == "table8" && row.label == "30") {
                        const double corrected[3] = {0.359, 22.68, 24.10};
                        QVERIFY(std::abs(*c.values[k] - corrected[k]) <= (k == 0 ? 0.0005 : 0.005));
                        QVERIFY(diff > 0.005);
                        continue;
                    }
                    QVERIFY2(diff <= 0.005 + 1e-9, qPrintable(QStringLiteral("%1 row %2 column %3: %4 vs printed %5")
                                                              .arg(QString::fromStdString(table.id), QString::fromStdString(row.label))
                                                              .arg(k).arg(*c.values[k]).arg(*row.printed[k])));
                    ++compared;
                }
                QVERIFY(c.mean.has_value() && c.errorPercent.has_value());
            }
        }
        QCOMPARE(compared, 5 * 2 + 6 * 4 + 5 * 2 + 5 * 1 + 4 * 3);
    }

    void errorColumnAsPrinted() {
        // Table 6 prints Err for 30 km/h as 6.02 %: (30 − 28.195)/30.
        const auto& t6 = paperTables()[2];
        const ComputedRow c = computePaperRow(t6, t6.rows[0]);
        QVERIFY(std::abs(*c.errorPercent - 6.02) < 0.01);
        // Table 1, test 68: 0.70 % printed (0.69 from unrounded speeds).
        const auto& t1 = paperTables()[0];
        QVERIFY(std::abs(*computePaperRow(t1, t1.rows[2]).errorPercent - 0.70) < 0.015);
    }
};

QTEST_APPLESS_MAIN(TestVerification)
#include "test_verification.moc"
