// QtTest suite of GB/T 33195-2016 Annex B (core/annex_b.*): the five tables,
// their titles and labels, and cells checked against the standard's printed
// values (reference/gbt-33195-2016.md, Tables B.1-B.5; GLOSSARY.md labels).
#include "annex_b.h"
#include "registry.h"
#include "test_support.h"

#include <QtTest>

using namespace crashspeed;
using crashspeed::testing::columns;

namespace {

const AnnexTable& table(const char* id) {
    const AnnexTable* t = findAnnexTable(id);
    if (t == nullptr) {
        qFatal("table %s missing", id);
    }
    return *t;
}

// The row with this Chinese group and label (group may be empty).
const AnnexRow* findRow(const AnnexTable& t, const QString& groupZh, const QString& labelZh) {
    for (const auto& row : t.rows) {
        if (QString::fromStdString(row.groupZh) == groupZh && QString::fromStdString(row.labelZh) == labelZh) {
            return &row;
        }
    }
    return nullptr;
}

} // namespace

class TestAnnexB : public QObject {
    Q_OBJECT

private slots:
    void tables();
    void titles_data();
    void titles();
    void shape();
    void cells_data();
    void cells();
    void columnsB1();
    void labels();
    void notes();
    void formsOfferExistingTables();
};

void TestAnnexB::tables() {
    QCOMPARE(annexTables().size(), std::size_t{5});
    const char* ids[] = {"B.1", "B.2", "B.3", "B.4", "B.5"};
    for (std::size_t i = 0; i < 5; ++i) {
        QCOMPARE(QString::fromStdString(annexTables()[i].id), QString::fromUtf8(ids[i]));
        QCOMPARE(findAnnexTable(ids[i]), &annexTables()[i]);
    }
    QVERIFY(findAnnexTable("B.6") == nullptr);
    QVERIFY(findAnnexTable("") == nullptr);
}

void TestAnnexB::titles_data() {
    columns<QString, QString, QString, QString, int, int>("id", "title", "titleZh", "quantity",
                                                          "rows", "columns");
    // GLOSSARY.md "Annex B tables" (first letter capitalised); row/column counts as printed.
    QTest::newRow("B.1") << "B.1" << "reference sliding adhesion coefficients of cars" << "汽车滑动附着系数参考值" << "φ" << 11 << 4;
    QTest::newRow("B.2") << "B.2" << "body sliding friction coefficients after rollover" << "翻车时车身滑动摩擦系数参考值" << "μ" << 9 << 1;
    QTest::newRow("B.3") << "B.3" << "motorcycle sliding adhesion coefficients" << "摩托车滑动附着系数参考值" << "φ" << 5 << 2;
    QTest::newRow("B.4") << "B.4" << "friction coefficients between a clothed body and the ground" << "着装人体与地面摩擦系数参考值" << "μ" << 13 << 2;
    QTest::newRow("B.5") << "B.5" << "rolling resistance coefficients of cars" << "汽车滚动阻力系数参考值" << "f" << 9 << 1;
}

void TestAnnexB::titles() {
    QFETCH(QString, id);
    QFETCH(QString, title);
    QFETCH(QString, titleZh);
    QFETCH(QString, quantity);
    QFETCH(int, rows);
    QFETCH(int, columns);
    const AnnexTable& t = table(id.toUtf8().constData());
    QCOMPARE(QString::fromStdString(t.title).toLower(), title);
    QVERIFY(QString::fromStdString(t.title).at(0).isUpper());
    QCOMPARE(QString::fromStdString(t.titleZh), titleZh);
    QCOMPARE(QString::fromStdString(t.quantity), quantity);
    QCOMPARE(int(t.rows.size()), rows);
    QCOMPARE(int(t.columns.size()), columns);
}

void TestAnnexB::shape() {
    for (const auto& t : annexTables()) {
        QVERIFY(!t.columns.empty());
        for (const auto& column : t.columns) {
            QVERIFY(!column.label.empty());
            QVERIFY(!column.labelZh.empty());
        }
        for (const auto& row : t.rows) {
            const QString where = QString::fromStdString(t.id + " " + row.labelZh);
            QVERIFY2(row.cells.size() == t.columns.size(), qPrintable(where));
            QVERIFY2(!row.label.empty() && !row.labelZh.empty(), qPrintable(where));
            QVERIFY2(row.group.empty() == row.groupZh.empty(), qPrintable(where));
            for (const auto& cell : row.cells) {
                QVERIFY2(cell.has_value(), qPrintable(where));  // the standard leaves no cell empty
                QVERIFY2(cell->min <= cell->max, qPrintable(where));
                QVERIFY2(cell->min > 0 && cell->max <= 1.0, qPrintable(where));
            }
        }
    }
}

void TestAnnexB::cells_data() {
    columns<QString, QString, QString, int, double, double, bool>(
        "table", "groupZh", "labelZh", "column", "min", "max", "approximate");
    // B.1 (columns: dry <48, dry >48, wet <48, wet >48 km/h; erratum G8)
    QTest::newRow("B.1-concrete-new-dry-below48") << "B.1" << "混凝土路面" << "新铺装" << 0 << 0.80 << 1.00 << false;
    QTest::newRow("B.1-concrete-new-dry-above48") << "B.1" << "混凝土路面" << "新铺装" << 1 << 0.70 << 0.85 << false;
    QTest::newRow("B.1-concrete-new-wet-above48") << "B.1" << "混凝土路面" << "新铺装" << 3 << 0.40 << 0.75 << false;
    QTest::newRow("B.1-concrete-heavily-worn-wet-above48") << "B.1" << "混凝土路面" << "路面磨耗较大" << 3 << 0.45 << 0.60 << false;
    QTest::newRow("B.1-asphalt-new-dry-above48") << "B.1" << "沥青路面" << "新铺装" << 1 << 0.60 << 0.70 << false;
    QTest::newRow("B.1-asphalt-lightly-worn-wet-below48") << "B.1" << "沥青路面" << "路面磨耗较小" << 2 << 0.45 << 0.70 << false;
    QTest::newRow("B.1-asphalt-excess-tar-wet-above48") << "B.1" << "沥青路面" << "焦油过多" << 3 << 0.25 << 0.55 << false;
    QTest::newRow("B.1-gravel-wet-below48") << "B.1" << "" << "砂石路面" << 2 << 0.45 << 0.75 << false;
    QTest::newRow("B.1-cinders-wet-above48") << "B.1" << "" << "灰渣路面" << 3 << 0.65 << 0.75 << false;
    QTest::newRow("B.1-ice-dry-above48") << "B.1" << "" << "冰路面" << 1 << 0.07 << 0.20 << false;
    QTest::newRow("B.1-ice-wet-above48") << "B.1" << "" << "冰路面" << 3 << 0.05 << 0.10 << false;
    QTest::newRow("B.1-snow-dry-above48") << "B.1" << "" << "雪路面" << 1 << 0.35 << 0.55 << false;
    // B.2
    QTest::newRow("B.2-truck-side-concrete") << "B.2" << "" << "卡车的侧面车身在混凝土路面上滑行" << 0 << 0.3 << 0.4 << false;
    QTest::newRow("B.2-car-concrete") << "B.2" << "" << "翻车的轿车在混凝土路面上滑行" << 0 << 0.3 << 0.3 << false;
    QTest::newRow("B.2-car-gravel") << "B.2" << "" << "翻车的轿车在石子路面上滑行" << 0 << 0.5 << 0.7 << false;
    QTest::newRow("B.2-panel-dirt") << "B.2" << "" << "车身外板对泥土路面" << 0 << 0.2 << 0.2 << false;
    QTest::newRow("B.2-motorcycle") << "B.2" << "" << "翻倒摩托车的滑行" << 0 << 0.55 << 0.7 << false;
    // B.3 (columns: rear brake only, both brakes)
    QTest::newRow("B.3-honda-rear") << "B.3" << "" << "本田 SL125" << 0 << 0.31 << 0.40 << false;
    QTest::newRow("B.3-toyota-350-both") << "B.3" << "" << "丰田 3.50" << 1 << 0.62 << 0.72 << false;
    QTest::newRow("B.3-toyota-xas00r-rear") << "B.3" << "" << "丰田 XAS00R" << 0 << 0.35 << 0.42 << false;
    QTest::newRow("B.3-bmw-both") << "B.3" << "" << "BMW R900" << 1 << 0.72 << 0.87 << false;
    QTest::newRow("B.3-harley-both") << "B.3" << "" << "Harley DavidsonFLH" << 1 << 0.63 << 0.88 << false;
    // B.4 (columns: male 71 kg, female 44 kg), all "约"
    QTest::newRow("B.4-asphalt-male") << "B.4" << "" << "沥青路面" << 0 << 0.52 << 0.52 << true;
    QTest::newRow("B.4-asphalt-female") << "B.4" << "" << "沥青路面" << 1 << 0.44 << 0.44 << true;
    QTest::newRow("B.4-cement-female") << "B.4" << "" << "水泥路面" << 1 << 0.26 << 0.26 << true;
    QTest::newRow("B.4-stone-paved-female") << "B.4" << "" << "铺石路" << 1 << 0.5 << 0.5 << true;
    QTest::newRow("B.4-short-grass-female") << "B.4" << "" << "较低的草丛" << 1 << 0.65 << 0.65 << true;
    QTest::newRow("B.4-dry-field-male") << "B.4" << "" << "旱田" << 0 << 0.58 << 0.58 << true;
    // B.5
    QTest::newRow("B.5-smooth-asphalt") << "B.5" << "" << "良好的平滑沥青铺装路" << 0 << 0.01 << 0.01 << true;
    QTest::newRow("B.5-smooth-concrete") << "B.5" << "" << "良好的平滑混凝土铺装路" << 0 << 0.011 << 0.011 << true;
    QTest::newRow("B.5-poor-stone-block") << "B.5" << "" << "修正不良的石块铺装路" << 0 << 0.08 << 0.08 << true;
    QTest::newRow("B.5-sand-or-stony") << "B.5" << "" << "砂或石质路" << 0 << 0.16 << 0.16 << true;
    QTest::newRow("B.5-loose-gravel") << "B.5" << "" << "松散的砂石或粘土道路" << 0 << 0.2 << 0.3 << true;
}

void TestAnnexB::cells() {
    QFETCH(QString, table);
    QFETCH(QString, groupZh);
    QFETCH(QString, labelZh);
    QFETCH(int, column);
    QFETCH(double, min);
    QFETCH(double, max);
    QFETCH(bool, approximate);
    const AnnexRow* row = findRow(::table(table.toUtf8().constData()), groupZh, labelZh);
    if (row == nullptr) {
        QFAIL(qPrintable(QStringLiteral("no row ") + labelZh));
    } else {
        const std::optional<AnnexValue> cell = row->cells.at(static_cast<std::size_t>(column));
        QVERIFY(cell.has_value());
        const AnnexValue value = cell.value_or(AnnexValue{-1, -1, false});
        QCOMPARE(value.min, min);
        QCOMPARE(value.max, max);
        QCOMPARE(value.approximate, approximate);
    }
}

void TestAnnexB::columnsB1() {
    // Erratum G8: {dry, wet} × {below 48 km/h, above 48 km/h}.
    const AnnexTable& t = table("B.1");
    const QStringList en = {QStringLiteral("dry, below 48 km/h"), QStringLiteral("dry, above 48 km/h"),
                            QStringLiteral("wet, below 48 km/h"), QStringLiteral("wet, above 48 km/h")};
    const QStringList zh = {QStringLiteral("干燥，48 km/h 以下"), QStringLiteral("干燥，48 km/h 以上"),
                            QStringLiteral("潮湿，48 km/h 以下"), QStringLiteral("潮湿，48 km/h 以上")};
    for (int i = 0; i < 4; ++i) {
        QCOMPARE(QString::fromStdString(t.columns[static_cast<std::size_t>(i)].label), en[i]);
        QCOMPARE(QString::fromStdString(t.columns[static_cast<std::size_t>(i)].labelZh), zh[i]);
    }
    // Row order and groups as printed: 3 concrete, 4 asphalt, then gravel, cinders, ice, snow.
    const QStringList groups = {QStringLiteral("混凝土路面"), QStringLiteral("混凝土路面"), QStringLiteral("混凝土路面"),
                                QStringLiteral("沥青路面"), QStringLiteral("沥青路面"), QStringLiteral("沥青路面"),
                                QStringLiteral("沥青路面"), QString(), QString(), QString(), QString()};
    for (int i = 0; i < 11; ++i) {
        QCOMPARE(QString::fromStdString(t.rows[static_cast<std::size_t>(i)].groupZh), groups[i]);
    }
    // No B.1 value is marked approximate (none is printed with 约).
    for (const auto& row : t.rows) {
        for (const auto& cell : row.cells) {
            QVERIFY(!cell->approximate);
        }
    }
}

void TestAnnexB::labels() {
    // GLOSSARY.md labels.
    const AnnexTable& b1 = table("B.1");
    QCOMPARE(QString::fromStdString(b1.rows[0].group), QStringLiteral("concrete"));
    QCOMPARE(QString::fromStdString(b1.rows[0].label), QStringLiteral("new"));
    QCOMPARE(QString::fromStdString(b1.rows[1].label), QStringLiteral("lightly worn"));
    QCOMPARE(QString::fromStdString(b1.rows[2].label), QStringLiteral("heavily worn"));
    QCOMPARE(QString::fromStdString(b1.rows[3].group), QStringLiteral("asphalt"));
    QCOMPARE(QString::fromStdString(b1.rows[6].label), QStringLiteral("excess tar"));
    QCOMPARE(QString::fromStdString(b1.rows[9].label), QStringLiteral("ice"));
    const AnnexTable& b3 = table("B.3");
    QCOMPARE(QString::fromStdString(b3.columns[0].label), QStringLiteral("rear brake only"));
    QCOMPARE(QString::fromStdString(b3.columns[1].labelZh), QStringLiteral("前后轮都制动"));
    const AnnexTable& b4 = table("B.4");
    QCOMPARE(QString::fromStdString(b4.columns[0].label), QStringLiteral("male (71 kg)"));
    QCOMPARE(QString::fromStdString(b4.columns[1].label), QStringLiteral("female (44 kg)"));
    QCOMPARE(QString::fromStdString(b4.columns[0].labelZh), QStringLiteral("男（体重71Kg）"));
    QCOMPARE(QString::fromStdString(b4.rows[2].label), QStringLiteral("cement road"));
    QCOMPARE(QString::fromStdString(b4.rows[8].label), QStringLiteral("mown lawn"));
    QCOMPARE(QString::fromStdString(b4.rows[12].label), QStringLiteral("dry field"));
    const AnnexTable& b5 = table("B.5");
    QCOMPARE(QString::fromStdString(b5.rows[0].label), QStringLiteral("good smooth asphalt"));
    QCOMPARE(QString::fromStdString(b5.rows[4].label), QStringLiteral("well-kept level unpaved road"));
    QCOMPARE(QString::fromStdString(b5.rows[8].label), QStringLiteral("loose gravel or clay road"));
    // Every B.4 and B.5 value is printed with 约; no B.2 or B.3 value is.
    for (const char* id : {"B.4", "B.5"}) {
        for (const auto& row : table(id).rows) {
            for (const auto& cell : row.cells) {
                QVERIFY(cell->approximate);
            }
        }
    }
    for (const char* id : {"B.2", "B.3"}) {
        for (const auto& row : table(id).rows) {
            for (const auto& cell : row.cells) {
                QVERIFY(!cell->approximate);
            }
        }
    }
}

void TestAnnexB::notes() {
    // G8 on B.1, G9 on B.3 (English and Chinese); "丰田" kept as printed.
    const AnnexTable& b1 = table("B.1");
    QCOMPARE(b1.notes.size(), b1.notesZh.size());
    QVERIFY(!b1.notes.empty());
    QVERIFY(QString::fromStdString(b1.notes[0]).contains(QStringLiteral("G8")));
    QVERIFY(QString::fromStdString(b1.notesZh[0]).contains(QStringLiteral("G8")));
    const AnnexTable& b3 = table("B.3");
    QCOMPARE(b3.notes.size(), b3.notesZh.size());
    QVERIFY(!b3.notes.empty());
    QVERIFY(QString::fromStdString(b3.notes[0]).contains(QStringLiteral("G9")));
    QVERIFY(QString::fromStdString(b3.notesZh[0]).contains(QStringLiteral("G9")));
    int toyota = 0;
    for (const auto& row : b3.rows) {
        toyota += QString::fromStdString(row.labelZh).startsWith(QStringLiteral("丰田")) ? 1 : 0;
    }
    QCOMPARE(toyota, 2);
    for (const char* id : {"B.2", "B.4", "B.5"}) {
        QCOMPARE(table(id).notes.size(), table(id).notesZh.size());
    }
}

void TestAnnexB::formsOfferExistingTables() {
    // Every annexTable a form's input names exists.
    for (const auto& form : forms()) {
        for (const auto& input : form.inputs) {
            if (!input.annexTable.empty()) {
                QVERIFY2(findAnnexTable(input.annexTable) != nullptr, qPrintable(QString::fromStdString(form.id + ":" + input.id)));
            }
        }
    }
}

QTEST_APPLESS_MAIN(TestAnnexB)
#include "test_annex_b.moc"
