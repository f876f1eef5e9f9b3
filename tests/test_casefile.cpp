// Case files: round trip of every field and digit, canonical content and its
// hash, every kind of damaged or hostile file, atomic saving, the examples,
// CSV and the clipboard summary.
#include "casefile/case_eval.h"
#include "test_support.h"
#include "casefile/case_export.h"
#include "casefile/case_io.h"
#include "casefile/case_json.h"

#include "registry.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>

#include <unistd.h>

using namespace crashspeed;
using namespace crashspeed::casefile;
using crashspeed::testing::columns;

namespace {

const QString kExamples = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples");

QByteArray tinyPng() {
    // A valid 1×1 PNG (signature, IHDR, IDAT, IEND).
    return QByteArray::fromBase64(
        "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==");
}

WriterInfo fixedWriter() {
    WriterInfo w;
    w.version = QStringLiteral("0.1.0");
    w.commit = QStringLiteral("test");
    w.saved = QDateTime(QDate(2024, 1, 2), QTime(3, 4, 5), Qt::UTC);
    return w;
}

// A case that uses every field, every kind of input and basis, and awkward digits.
Case fullCase() {
    Case c;
    Metadata& m = c.metadata;
    m.caseNumber = QStringLiteral("鉴〔2024〕17 号 \"quoted\" \\ /");
    m.commissioningParty = QStringLiteral("某市公安局交通警察支队");
    m.accepted = QDate(2024, 2, 29);
    m.institution = QStringLiteral("某司法鉴定所");
    m.examiners = {{QStringLiteral("张三"), QStringLiteral("3100001")}, {QStringLiteral("李四"), QString()}};
    m.summary = QStringLiteral("line 1\nline 2\ttab \u0001 control, emoji \U0001F697");
    m.materials = QStringLiteral("检材");
    m.vehicleData = QStringLiteral("1500 kg");
    m.damage = QStringLiteral("前部变形");
    m.opinion = QStringLiteral("鉴定意见");
    m.notes = QStringLiteral("notes");

    Calculation a = newCalculation(*findForm("gbt-frontal"));
    a.label = QStringLiteral("car 1");
    a.notes = QStringLiteral("calc notes");
    a.input(QStringLiteral("m1"))->value = 0.1 + 0.2 + 1499.0;  // not a short decimal
    *a.input(QStringLiteral("phi1")) = InputEntry::range(QStringLiteral("phi1"), 0.6, 0.7, Basis::annex(QStringLiteral("B.1"), 4, 1));
    a.input(QStringLiteral("s1"))->value = 3.0000000000000004;
    a.input(QStringLiteral("s1"))->basis = Basis::measured(QStringLiteral("tape, 3 m"));
    a.input(QStringLiteral("s2"))->basis = Basis::measured(QString());
    a.input(QStringLiteral("k1"))->basis = Basis::fromText(QStringLiteral("平直路面"));
    *a.input(QStringLiteral("shape")) = InputEntry::choiceOf(QStringLiteral("shape"), QStringLiteral("a1"), Basis::fromText(QStringLiteral("Fig. A.1")));
    c.calculations.push_back(a);

    Calculation b = newCalculation(*findForm("throw-reconstruction"));
    b.input(QStringLiteral("sp"))->value = 16.000000000000004;
    b.input(QStringLiteral("cov_h"))->value = 1e-7;
    c.calculations.push_back(b);

    Calculation p = newCalculation(*findForm("gbt-pedestrian"));
    p.input(QStringLiteral("x"))->value = 123456.789;  // out of range: kept, the calculation fails
    c.calculations.push_back(p);

    Attachment png;
    png.role = Attachment::Role::SceneDiagram;
    png.name = QStringLiteral("现场图.png");
    png.mimeType = QStringLiteral("image/png");
    png.description = QStringLiteral("scene");
    png.data = tinyPng();
    c.attachments.push_back(png);
    Attachment txt;
    txt.role = Attachment::Role::Supplementary;
    txt.name = QStringLiteral("survey.txt");
    txt.mimeType = QStringLiteral("text/plain");
    txt.data = QStringLiteral("补充勘验\n").toUtf8();
    c.attachments.push_back(txt);
    return c;
}

// A throw-reconstruction set-up with every kind of distribution and a correlation.
Uncertainty fullUncertainty() {
    Uncertainty u;
    u.samples = 5000;
    u.seed = 42;
    u.percentiles = {5, 50, 95};
    u.inputs = {{QStringLiteral("h"), Distribution::Kind::Uniform, 0.9, 1.1, 0},  // in the form's order
                {QStringLiteral("theta"), Distribution::Kind::Triangular, 10, 16, 25},
                {QStringLiteral("mu"), Distribution::Kind::Normal, 0.6, 0.05, 0},
                {QStringLiteral("sp"), Distribution::Kind::Normal, 16.000000000000004, 0.5, 0}};
    u.correlations = {{QStringLiteral("sp"), QStringLiteral("mu"), -0.3}};
    return u;
}

QJsonObject fileObject(const Case& c) {
    return QJsonDocument::fromJson(serializeCase(c, fixedWriter())).object();
}

QByteArray bytesOf(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

class TestCaseFile : public QObject {
    Q_OBJECT

private slots:
    void jsonNumbers_data();
    void jsonNumbers();
    void numbersRoundTrip();
    void roundTripKeepsEverything();
    void canonicalContent();
    void recordedResultsAndWarnings();
    void corrupted_data();
    void corrupted();
    void hostileSizes();
    void newerVersionRefused();
    void validateRefusesBadModels();
    void saveIsAtomic();
    void recoveryFiles();
    void examples_data();
    void examples();
    void csvAndSummary();
    void uncertaintyRoundTrip();
    void uncertaintyRefused_data();
    void uncertaintyRefused();
    void uncertaintyRun();
};

void TestCaseFile::jsonNumbers_data() {
    columns<double, QByteArray>("value", "text");
    // RFC 8785 appendix B / ECMAScript Number::toString.
    QTest::newRow("zero") << 0.0 << QByteArray("0");
    QTest::newRow("minus-zero") << -0.0 << QByteArray("0");
    QTest::newRow("integer") << 1500.0 << QByteArray("1500");
    QTest::newRow("decimal") << 0.1 << QByteArray("0.1");
    QTest::newRow("sum") << 0.1 + 0.2 << QByteArray("0.30000000000000004");
    QTest::newRow("negative") << -3.5 << QByteArray("-3.5");
    QTest::newRow("1e21") << 1e21 << QByteArray("1e+21");
    QTest::newRow("1e20") << 1e20 << QByteArray("100000000000000000000");
    QTest::newRow("1e-7") << 1e-7 << QByteArray("1e-7");
    QTest::newRow("1e-6") << 1e-6 << QByteArray("0.000001");
    QTest::newRow("max") << std::numeric_limits<double>::max() << QByteArray("1.7976931348623157e+308");
    QTest::newRow("denormal") << 5e-324 << QByteArray("5e-324");
    QTest::newRow("2^53+2") << 9007199254740994.0 << QByteArray("9007199254740994");
    QTest::newRow("rfc8785-b") << 333333333.33333329 << QByteArray("333333333.3333333");
}

void TestCaseFile::jsonNumbers() {
    QFETCH(double, value);
    QFETCH(QByteArray, text);
    QCOMPARE(jsonNumber(value), text);
}

void TestCaseFile::numbersRoundTrip() {
    // Every digit survives: written then parsed, the bits are the same.
    const double values[] = {0.1, 0.7, 1.0 / 3.0, 2.0 / 3.0, 9.81, 1e-300, 5e-324, 1.7976931348623157e308,
                             123456.789, 4.35, 0.30000000000000004, 1e22, 1.5e-7, 299792.458};
    Case c;
    Calculation calc = newCalculation(*findForm("gbt-fixed-object"));
    c.calculations.push_back(calc);
    for (const double v : values) {
        c.calculations[0].inputs[0].value = v;
        const ReadResult r = readCase(serializeCase(c, fixedWriter()));
        QVERIFY2(r.ok(), qPrintable(r.error.text()));
        QVERIFY2(sameBits(r.value->calculations[0].inputs[0].value, v), qPrintable(QString::fromLatin1(jsonNumber(v))));
    }
}

void TestCaseFile::roundTripKeepsEverything() {
    const Case original = fullCase();
    QVERIFY2(!validateCase(original).isError(), qPrintable(validateCase(original).text()));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.json"));
    const SaveResult saved = saveCase(original, path, fixedWriter());
    QVERIFY2(saved.ok, qPrintable(saved.error));
    const ReadResult r = loadCase(path);
    QVERIFY2(r.ok(), qPrintable(r.error.text()));
    QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.join(QLatin1Char('\n'))));
    QVERIFY(r.writtenBy.has_value());
    QCOMPARE(*r.writtenBy, fixedWriter());
    QVERIFY(!r.recovery.has_value());

    Case loaded = *r.value;
    QCOMPARE(loaded.metadata, original.metadata);
    QCOMPARE(loaded.attachments, original.attachments);
    QCOMPARE(loaded.calculations.size(), original.calculations.size());
    for (std::size_t i = 0; i < loaded.calculations.size(); ++i) {
        Calculation l = loaded.calculations[i];
        QVERIFY(l.recorded.has_value());  // written fresh by the save
        QCOMPARE(l.recorded->version, QStringLiteral("0.1.0"));
        l.recorded.reset();
        QCOMPARE(l, original.calculations[i]);
        for (std::size_t k = 0; k < l.inputs.size(); ++k) {
            QVERIFY(sameBits(l.inputs[k].value, original.calculations[i].inputs[k].value));
        }
    }
    // The failing calculation records its error.
    QCOMPARE(loaded.calculations[2].recorded->errorCode, QStringLiteral("out-of-range"));
    // Saving what was loaded gives the same bytes.
    QTemporaryDir dir2;
    QVERIFY(saveCase(loaded, dir2.filePath(QStringLiteral("again.json")), fixedWriter()).ok);
    QFile f1(path);
    QFile f2(dir2.filePath(QStringLiteral("again.json")));
    QVERIFY(f1.open(QIODevice::ReadOnly) && f2.open(QIODevice::ReadOnly));
    QCOMPARE(f2.readAll(), f1.readAll());
}

void TestCaseFile::canonicalContent() {
    const Case c = fullCase();
    const QByteArray canonical = casefile::canonicalContent(c);
    // Sorted keys, no whitespace outside texts, no hash-irrelevant fields.
    QVERIFY(canonical.startsWith("{\"attachments\":[{\"data\":\""));
    QVERIFY(!canonical.contains("written_by"));
    QVERIFY(!canonical.contains("recorded"));
    QVERIFY(canonical.contains("\"version\":1}"));
    QVERIFY(canonical.contains("\"m1\":{\"value\":1499.3}"));
    QVERIFY(canonical.contains("\\n") && canonical.contains("\\u0001"));
    QVERIFY(canonical.contains("\xF0\x9F\x9A\x97"));  // non-ASCII text stays UTF-8
    QCOMPARE(canonicalSha256(c),
             QString::fromLatin1(QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex()));
    QCOMPARE(canonicalSha256(c).size(), 64);

    // The hash ignores who saved and when, and the recorded results...
    const ReadResult r1 = readCase(serializeCase(c, fixedWriter()));
    WriterInfo other = fixedWriter();
    other.version = QStringLiteral("9.9.9");
    other.saved = other.saved.addDays(100);
    const ReadResult r2 = readCase(serializeCase(c, other, RecoveryInfo{QStringLiteral("/x.json")}));
    QVERIFY(r1.ok() && r2.ok());
    QCOMPARE(canonicalSha256(*r1.value), canonicalSha256(c));
    QCOMPARE(canonicalSha256(*r2.value), canonicalSha256(c));
    // ... but not a digit, a basis, a text or an attachment byte.
    Case d = c;
    d.calculations[0].input(QStringLiteral("s1"))->value = 3.0;
    QVERIFY(canonicalSha256(d) != canonicalSha256(c));
    d = c;
    d.calculations[0].input(QStringLiteral("k1"))->basis.text += QLatin1Char(' ');
    QVERIFY(canonicalSha256(d) != canonicalSha256(c));
    d = c;
    d.attachments[0].data[20] = static_cast<char>(d.attachments[0].data[20] ^ 1);
    QVERIFY(canonicalSha256(d) != canonicalSha256(c));
    d = c;
    d.metadata.examiners[1].certificate = QStringLiteral("x");
    QVERIFY(canonicalSha256(d) != canonicalSha256(c));
}

void TestCaseFile::recordedResultsAndWarnings() {
    Case c;
    c.calculations.push_back(newCalculation(*findForm("gbt-pedestrian")));
    QJsonObject o = fileObject(c);
    QJsonArray calcs = o[QStringLiteral("calculations")].toArray();
    QJsonObject calc = calcs[0].toObject();
    QJsonObject rec = calc[QStringLiteral("recorded")].toObject();
    QJsonObject outs = rec[QStringLiteral("outputs")].toObject();
    const double today = outs[QStringLiteral("v")].toObject()[QStringLiteral("value")].toDouble();
    QVERIFY(today > 10 && today < 100);
    // Unchanged: no warning.
    QVERIFY(readCase(bytesOf(o)).warnings.isEmpty());
    // A file that recorded another speed: it opens, with a warning naming both.
    QJsonObject v;
    v[QStringLiteral("value")] = today + 1.0;
    outs[QStringLiteral("v")] = v;
    rec[QStringLiteral("outputs")] = outs;
    rec[QStringLiteral("version")] = QStringLiteral("0.0.9");
    calc[QStringLiteral("recorded")] = rec;
    calcs[0] = calc;
    o[QStringLiteral("calculations")] = calcs;
    const ReadResult r = readCase(bytesOf(o));
    QVERIFY2(r.ok(), qPrintable(r.error.text()));
    QCOMPARE(r.warnings.size(), 1);
    QVERIFY2(r.warnings[0].contains(QStringLiteral("calculation 1 (gbt-pedestrian)")) &&
                 r.warnings[0].contains(QStringLiteral("0.0.9")) &&
                 r.warnings[0].contains(QString::fromLatin1(jsonNumber(today))),
             qPrintable(r.warnings[0]));
    // A value outside the Annex B cell it cites opens with a warning.
    Case d;
    Calculation p = newCalculation(*findForm("gbt-pedestrian"));
    p.input(QStringLiteral("mup"))->basis = Basis::annex(QStringLiteral("B.4"), 0, 0);  // 0.52
    d.calculations.push_back(p);
    const ReadResult rd = readCase(serializeCase(d, fixedWriter()));
    QVERIFY(rd.ok());
    QCOMPARE(rd.warnings.size(), 1);
    QVERIFY2(rd.warnings[0].contains(QStringLiteral("outside the Annex B cell")), qPrintable(rd.warnings[0]));
}

void TestCaseFile::corrupted_data() {
    // expected: a part of the message.
    columns<QByteArray, QString, QString>("bytes", "pointer", "expected");

    const QByteArray good = serializeCase(fullCase(), fixedWriter());
    const QJsonObject base = QJsonDocument::fromJson(good).object();
    const auto edit = [&](auto change) {
        QJsonObject o = base;
        change(o);
        return bytesOf(o);
    };
    // Element i of the array `key` (calculations, attachments), changed.
    const auto editElement = [&](const char* key, int i, auto change) {
        return edit([&](QJsonObject& o) {
            QJsonArray a = o[QString::fromLatin1(key)].toArray();
            QJsonObject element = a[i].toObject();
            change(element);
            a[i] = element;
            o[QString::fromLatin1(key)] = a;
        });
    };
    const auto editCalc = [&](int i, auto change) { return editElement("calculations", i, change); };
    const auto editAttachment = [&](int i, const char* field, const QString& value) {
        return editElement("attachments", i, [&](QJsonObject& at) { at[QString::fromLatin1(field)] = value; });
    };
    const auto editInput = [&](int i, const char* id, auto change) {
        return editCalc(i, [&](QJsonObject& calc) {
            QJsonObject inputs = calc[QStringLiteral("inputs")].toObject();
            QJsonObject in = inputs[QString::fromLatin1(id)].toObject();
            change(in);
            inputs[QString::fromLatin1(id)] = in;
            calc[QStringLiteral("inputs")] = inputs;
        });
    };

    QTest::newRow("empty") << QByteArray() << QString() << "empty";
    QTest::newRow("truncated") << good.left(good.size() / 2) << QString() << "truncated";
    QTest::newRow("truncated-in-number") << QByteArray("{\"format\": \"crashspeed-case\", \"version\": 1") << QString() << "truncated";
    QTest::newRow("not-json") << QByteArray("hello") << QString() << "not a valid JSON document";
    QTest::newRow("array") << QByteArray("[]") << QString() << "expected a CrashSpeed case file";
    QTest::newRow("nan") << QByteArray(good).replace("\"value\": 1", "\"value\": NaN") << QString() << "NaN";
    QTest::newRow("huge-number") << QByteArray(good).replace("\"value\": 1", "\"value\": 1e999") << QString() << "finite number";
    QTest::newRow("infinity") << QByteArray(good).replace("\"value\": 1", "\"value\": Infinity") << QString() << "line";
    QTest::newRow("invalid-utf8") << QByteArray(good).replace("某市", "\xff\xfe") << QString() << "UTF-8";
    QTest::newRow("duplicate-key") << QByteArray(good).replace("\"version\": 1,", "\"version\": 1, \"version\": 1,")
                                   << QString() << "given twice";
    QTest::newRow("other-format") << edit([](QJsonObject& o) { o[QStringLiteral("format")] = QStringLiteral("x"); })
                                  << "/format" << "not a CrashSpeed case file";
    QTest::newRow("version-text") << edit([](QJsonObject& o) { o[QStringLiteral("version")] = QStringLiteral("1"); })
                                  << "/version" << "expected a number, found the text \"1\"";
    QTest::newRow("version-fraction") << edit([](QJsonObject& o) { o[QStringLiteral("version")] = 1.5; })
                                      << "/version" << "whole number";
    QTest::newRow("unknown-top-field") << edit([](QJsonObject& o) { o[QStringLiteral("extra")] = 1; })
                                       << QString() << "unknown field \"extra\"";
    QTest::newRow("missing-metadata") << edit([](QJsonObject& o) { o.remove(QStringLiteral("metadata")); })
                                      << QString() << "\"metadata\" is missing";
    QTest::newRow("missing-case-number") << edit([](QJsonObject& o) {
        QJsonObject m = o[QStringLiteral("metadata")].toObject();
        m.remove(QStringLiteral("case_number"));
        o[QStringLiteral("metadata")] = m;
    }) << "/metadata" << "\"case_number\" is missing";
    QTest::newRow("summary-number") << edit([](QJsonObject& o) {
        QJsonObject m = o[QStringLiteral("metadata")].toObject();
        m[QStringLiteral("summary")] = 3;
        o[QStringLiteral("metadata")] = m;
    }) << "/metadata/summary" << "expected a text";
    QTest::newRow("bad-date") << edit([](QJsonObject& o) {
        QJsonObject m = o[QStringLiteral("metadata")].toObject();
        m[QStringLiteral("accepted")] = QStringLiteral("2023-02-29");
        o[QStringLiteral("metadata")] = m;
    }) << "/metadata/accepted" << "YYYY-MM-DD";
    QTest::newRow("examiners-object") << edit([](QJsonObject& o) {
        QJsonObject m = o[QStringLiteral("metadata")].toObject();
        m[QStringLiteral("examiners")] = QJsonObject();
        o[QStringLiteral("metadata")] = m;
    }) << "/metadata/examiners" << "expected an array";
    QTest::newRow("calculations-object") << edit([](QJsonObject& o) { o[QStringLiteral("calculations")] = QJsonObject(); })
                                         << "/calculations" << "expected an array";
    QTest::newRow("unknown-form") << editCalc(1, [](QJsonObject& calc) { calc[QStringLiteral("form")] = QStringLiteral("gbt-warp"); })
                                  << "/calculations/1/form" << "unknown form \"gbt-warp\"";
    QTest::newRow("form-missing") << editCalc(0, [](QJsonObject& calc) { calc.remove(QStringLiteral("form")); })
                                  << "/calculations/0" << "\"form\" is missing";
    QTest::newRow("unknown-parameter") << editCalc(0, [](QJsonObject& calc) {
        QJsonObject inputs = calc[QStringLiteral("inputs")].toObject();
        QJsonObject v;
        v[QStringLiteral("value")] = 1;
        inputs[QStringLiteral("warp")] = v;
        calc[QStringLiteral("inputs")] = inputs;
    }) << "/calculations/0/inputs" << "unknown parameter \"warp\" of form gbt-frontal";
    QTest::newRow("missing-input") << editCalc(0, [](QJsonObject& calc) {
        QJsonObject inputs = calc[QStringLiteral("inputs")].toObject();
        inputs.remove(QStringLiteral("k2"));
        calc[QStringLiteral("inputs")] = inputs;
    }) << "/calculations/0/inputs" << "the input \"k2\"";
    QTest::newRow("value-text") << editInput(0, "m2", [](QJsonObject& in) { in[QStringLiteral("value")] = QStringLiteral("1300"); })
                                << "/calculations/0/inputs/m2/value" << "expected a number, found the text \"1300\"";
    QTest::newRow("value-null") << editInput(0, "m2", [](QJsonObject& in) { in[QStringLiteral("value")] = QJsonValue(); })
                                << "/calculations/0/inputs/m2/value" << "found null";
    QTest::newRow("value-and-choice") << editInput(0, "m2", [](QJsonObject& in) { in[QStringLiteral("choice")] = QStringLiteral("a"); })
                                      << "/calculations/0/inputs/m2" << "only one of";
    QTest::newRow("range-half") << editInput(0, "phi1", [](QJsonObject& in) { in.remove(QStringLiteral("max")); })
                                << "/calculations/0/inputs/phi1" << "\"max\" is missing";
    QTest::newRow("range-inverted") << editInput(0, "phi1", [](QJsonObject& in) { in[QStringLiteral("min")] = 0.9; })
                                    << "/calculations/0/inputs/phi1" << "min ≤ max";
    QTest::newRow("choice-for-number") << editInput(0, "m2", [](QJsonObject& in) {
        in.remove(QStringLiteral("value"));
        in[QStringLiteral("choice")] = QStringLiteral("a1");
    }) << "/calculations/0/inputs/m2" << "found a choice";
    QTest::newRow("unknown-choice") << editInput(0, "shape", [](QJsonObject& in) { in[QStringLiteral("choice")] = QStringLiteral("a3"); })
                                    << "/calculations/0/inputs/shape/choice" << "unknown choice \"a3\" (the choices are: a1, a2)";
    QTest::newRow("number-for-choice") << editInput(0, "shape", [](QJsonObject& in) {
        in.remove(QStringLiteral("choice"));
        in[QStringLiteral("value")] = 1;
    }) << "/calculations/0/inputs/shape" << "expected a choice";
    QTest::newRow("basis-kind") << editInput(0, "k1", [](QJsonObject& in) {
        QJsonObject b;
        b[QStringLiteral("kind")] = QStringLiteral("guess");
        in[QStringLiteral("basis")] = b;
    }) << "/calculations/0/inputs/k1/basis/kind" << "expected \"text\", \"annex\", \"measured\" or \"none\"";
    QTest::newRow("basis-annex-row") << editInput(0, "phi1", [](QJsonObject& in) {
        QJsonObject b = in[QStringLiteral("basis")].toObject();
        b[QStringLiteral("row")] = 99;
        in[QStringLiteral("basis")] = b;
    }) << "/calculations/0/inputs/phi1/basis/row" << "table B.1 has rows 0 to 10";
    QTest::newRow("basis-annex-table") << editInput(0, "phi1", [](QJsonObject& in) {
        QJsonObject b = in[QStringLiteral("basis")].toObject();
        b[QStringLiteral("table")] = QStringLiteral("B.9");
        in[QStringLiteral("basis")] = b;
    }) << "/calculations/0/inputs/phi1/basis/table" << "unknown Annex B table";
    QTest::newRow("recorded-type") << editCalc(0, [](QJsonObject& calc) { calc[QStringLiteral("recorded")] = QStringLiteral("x"); })
                                   << "/calculations/0/recorded" << "expected an object";
    QTest::newRow("attachment-base64") << editAttachment(0, "data", QStringLiteral("!!not base64!!"))
                                       << "/attachments/0/data" << "base64";
    QTest::newRow("attachment-not-png") << editAttachment(0, "data", QString::fromLatin1(QByteArray("GIF89a....").toBase64()))
                                        << "/attachments/0/data" << "not a PNG image";
    QTest::newRow("attachment-mime") << editAttachment(1, "mime", QStringLiteral("application/x-msdownload"))
                                     << "/attachments/1/mime" << "expected \"image/png\"";
    QTest::newRow("attachment-path-name") << editAttachment(1, "name", QStringLiteral("../../etc/passwd"))
                                          << "/attachments/1/name" << "without /";
    QTest::newRow("lone-surrogate") << QByteArray(good).replace("\"notes\": \"notes\"", "\"notes\": \"\\ud800\"")
                                    << "/metadata/notes" << "not valid Unicode";
}

void TestCaseFile::corrupted() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, pointer);
    QFETCH(QString, expected);
    const ReadResult r = readCase(bytes);
    QVERIFY(!r.ok());
    QVERIFY(r.error.isError());
    QVERIFY2(r.error.text().contains(expected), qPrintable(r.error.text()));
    if (!pointer.isEmpty()) {
        QCOMPARE(r.error.pointer, pointer);
        QVERIFY2(!r.error.where.isEmpty(), qPrintable(r.error.text()));
    }
}

void TestCaseFile::hostileSizes() {
    // Deep nesting: refused by the scan before anything recurses.
    for (const int depth : {17, 1000, 1000000}) {
        const QByteArray deep = "{\"format\": \"crashspeed-case\", \"version\": 1, \"metadata\": " +
                                QByteArray(depth, '[') + QByteArray(depth, ']') + "}";
        const ReadResult r = readCase(deep);
        QVERIFY(!r.ok());
        QVERIFY2(r.error.text().contains(QStringLiteral("nested more than 16 levels")), qPrintable(r.error.text()));
        QVERIFY(r.error.text().contains(QStringLiteral("line 1")));
    }
    // An oversized file: refused by its size, without reading it all.
    QTemporaryDir dir;
    const QString big = dir.filePath(QStringLiteral("big.json"));
    {
        QFile f(big);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(limits::kMaxFileBytes + 1));
    }
    ReadResult r = loadCase(big);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.text().contains(QStringLiteral("larger than the 32 MiB")), qPrintable(r.error.text()));
    QVERIFY(readCase(QByteArray(limits::kMaxFileBytes + 1, ' ')).error.text().contains(QStringLiteral("larger than")));
    // Not a regular file, a missing file.
    r = loadCase(dir.path());
    QVERIFY(!r.ok() && r.error.text().contains(QStringLiteral("not a regular file")));
    r = loadCase(dir.filePath(QStringLiteral("missing.json")));
    QVERIFY(!r.ok() && r.error.text().contains(QStringLiteral("does not exist")));
    // A very long text and too many calculations.
    Case c;
    c.metadata.summary = QString(limits::kMaxLongText + 1, QLatin1Char('x'));
    r = readCase(serializeCase(c, fixedWriter()));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.pointer, QStringLiteral("/metadata/summary"));
    QVERIFY(r.error.text().contains(QStringLiteral("at most 100000 characters")));
    Case many;
    many.calculations.assign(limits::kMaxCalculations + 1, newCalculation(*findForm("gbt-vault")));
    QJsonObject o = fileObject(Case{});
    QJsonArray calcs;
    const QJsonObject one = fileObject(Case{{}, {many.calculations[0]}, {}})[QStringLiteral("calculations")].toArray()[0].toObject();
    for (int i = 0; i <= limits::kMaxCalculations; ++i) {
        calcs.append(one);
    }
    o[QStringLiteral("calculations")] = calcs;
    r = readCase(bytesOf(o));
    QVERIFY(!r.ok());
    QVERIFY2(r.error.text().contains(QStringLiteral("at most 100 items")), qPrintable(r.error.text()));
    QVERIFY(!saveCase(many, dir.filePath(QStringLiteral("many.json"))).ok);
}

void TestCaseFile::newerVersionRefused() {
    QJsonObject o = fileObject(fullCase());
    o[QStringLiteral("version")] = kFormatVersion + 1;  // 4: this CrashSpeed reads 1 to 3
    o[QStringLiteral("something_new")] = QJsonObject();
    QJsonObject w = o[QStringLiteral("written_by")].toObject();
    w[QStringLiteral("version")] = QStringLiteral("3.0.0");
    o[QStringLiteral("written_by")] = w;
    const ReadResult r = readCase(bytesOf(o));
    QVERIFY(!r.ok());
    QCOMPARE(r.error.pointer, QStringLiteral("/version"));
    QVERIFY2(r.error.text().contains(QStringLiteral("format version 4 (written by CrashSpeed 3.0.0)")) &&
                 r.error.text().contains(QStringLiteral("reads format version 3")) &&
                 r.error.text().contains(QStringLiteral("newer CrashSpeed")),
             qPrintable(r.error.text()));
    o[QStringLiteral("version")] = 0;
    QVERIFY(readCase(bytesOf(o)).error.text().contains(QStringLiteral("whole number from 1")));
}

void TestCaseFile::validateRefusesBadModels() {
    Case c = fullCase();
    c.calculations[0].input(QStringLiteral("m1"))->value = std::numeric_limits<double>::quiet_NaN();
    CaseError e = validateCase(c);
    QVERIFY(e.isError());
    QCOMPARE(e.pointer, QStringLiteral("/calculations/0/inputs/m1/value"));
    QVERIFY2(e.text().contains(QStringLiteral("calculation 1 (gbt-frontal), input m1")), qPrintable(e.text()));
    QTemporaryDir dir;
    const SaveResult s = saveCase(c, dir.filePath(QStringLiteral("nan.json")));
    QVERIFY(!s.ok);
    QVERIFY(s.error.contains(QStringLiteral("finite")));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("nan.json"))));

    c = fullCase();
    c.calculations[1].inputs.pop_back();
    e = validateCase(c);
    QVERIFY2(e.text().contains(QStringLiteral("is missing")), qPrintable(e.text()));
    c = fullCase();
    c.calculations[1].formId = QStringLiteral("nope");
    QCOMPARE(validateCase(c).pointer, QStringLiteral("/calculations/1/form"));
    c = fullCase();
    c.metadata.examiners.push_back({});
    QCOMPARE(validateCase(c).pointer, QStringLiteral("/metadata/examiners/2/name"));
    c = fullCase();
    c.attachments[0].data = QByteArray(limits::kMaxAttachmentBytes + 1, 'x');
    QVERIFY(validateCase(c).text().contains(QStringLiteral("larger than 16 MiB")));
    c = fullCase();
    c.calculations[0].input(QStringLiteral("k1"))->basis = Basis::fromText(QStringLiteral("  "));
    QCOMPARE(validateCase(c).pointer, QStringLiteral("/calculations/0/inputs/k1/basis/text"));
}

void TestCaseFile::saveIsAtomic() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.json"));
    Case c = fullCase();
    QVERIFY(saveCase(c, path, fixedWriter()).ok);
    const auto contents = [&] {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    };
    const QByteArray before = contents();
    QVERIFY(!before.isEmpty());
    c.metadata.caseNumber = QStringLiteral("changed");

    // An unwritable folder (not for root, who may write anyway): the save
    // fails, says why, and the old file is intact.
    if (::geteuid() != 0) {
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        const SaveResult s = saveCase(c, path, fixedWriter());
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
        QVERIFY(!s.ok);
        QVERIFY2(s.error.contains(QStringLiteral("cannot write")) && s.error.contains(path), qPrintable(s.error));
        QCOMPARE(contents(), before);
    }
    // A folder that cannot exist (under a regular file) fails for every user.
    SaveResult s = saveCase(c, path + QStringLiteral("/sub/case.json"), fixedWriter());
    QVERIFY(!s.ok);
    QVERIFY2(s.error.contains(QStringLiteral("cannot write")), qPrintable(s.error));
    QCOMPARE(contents(), before);
    // The target is a folder: refused, the folder untouched.
    QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("adir")));
    s = saveCase(c, dir.filePath(QStringLiteral("adir")), fixedWriter());
    QVERIFY(!s.ok);
    QVERIFY(QFileInfo(dir.filePath(QStringLiteral("adir"))).isDir());
    // An invalid case is not written at all.
    Case bad = c;
    bad.calculations[0].inputs[0].value = std::numeric_limits<double>::infinity();
    QVERIFY(!saveCase(bad, path, fixedWriter()).ok);
    QCOMPARE(contents(), before);
    // No temporary files are left behind.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("case.json")});
    // And a good save replaces the file completely.
    QVERIFY(saveCase(c, path, fixedWriter()).ok);
    const ReadResult r = readCase(contents());
    QVERIFY(r.ok());
    QCOMPARE(r.value->metadata.caseNumber, QStringLiteral("changed"));
}

void TestCaseFile::recoveryFiles() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.json.recovery"));
    const Case c = fullCase();
    QVERIFY(saveRecovery(c, path, RecoveryInfo{QStringLiteral("/home/x/案件.json")}, fixedWriter()).ok);
    const ReadResult r = loadRecovery(path);
    QVERIFY2(r.ok(), qPrintable(r.error.text()));
    QVERIFY(r.recovery.has_value());
    QCOMPARE(r.recovery->originalPath, QStringLiteral("/home/x/案件.json"));
    QCOMPARE(canonicalSha256(*r.value), canonicalSha256(c));
    QVERIFY(saveRecovery(c, path, RecoveryInfo{}, fixedWriter()).ok);
    QCOMPARE(loadRecovery(path).recovery->originalPath, QString());
}

void TestCaseFile::examples_data() {
    columns<QString, QStringList>("file", "forms");
    QTest::newRow("batista-fig2") << "batista-fig2.json" << QStringList{QStringLiteral("throw-analysis"), QStringLiteral("throw-reconstruction")};
    QTest::newRow("gbt-frontal") << "gbt-frontal.json" << QStringList{QStringLiteral("gbt-frontal")};
    QTest::newRow("pedestrian") << "pedestrian.json"
                                << QStringList{QStringLiteral("gbt-pedestrian"), QStringLiteral("throw-reconstruction"), QStringLiteral("throw-searle")};
}

void TestCaseFile::examples() {
    QFETCH(QString, file);
    QFETCH(QStringList, forms);
    const ReadResult r = loadCase(kExamples + QLatin1Char('/') + file);
    QVERIFY2(r.ok(), qPrintable(r.error.text()));
    QVERIFY2(r.warnings.isEmpty(), qPrintable(r.warnings.join(QLatin1Char('\n'))));
    QStringList got;
    for (const auto& calc : r.value->calculations) {
        got << calc.formId;
        QVERIFY(evaluateCalculation(calc).ok());
    }
    QCOMPARE(got, forms);
    if (file != QLatin1String("batista-fig2.json")) {
        QVERIFY(!r.value->attachments.empty());
        QCOMPARE(r.value->attachments[0].role, Attachment::Role::SceneDiagram);
    } else {
        // Fig. 2: the forward model's total throw distance (paper: 16 m).
        const auto outcome = evaluateCalculation(r.value->calculations[0]);
        const auto sp = outcome.result.nominal.output(outcome.form->outputIndex("sp"));
        QVERIFY(sp && std::abs(*sp - 16.0) < 0.5);
    }
}

void TestCaseFile::csvAndSummary() {
    const Case c = fullCase();
    const QByteArray csv = exportCsv(c, Language::English, false);
    const QList<QByteArray> lines = csv.split('\n');
    QVERIFY(lines[0].startsWith("calculation,form,label,kind,parameter,symbol,value,min,max,unit,basis\r"));
    QVERIFY(csv.contains("1,gbt-frontal,car 1,input,m1,m1,1499.3,,,kg,\r\n"));
    // A range's value is its nominal midpoint, (0.6 + 0.7)/2 = 0.65 (the
    // core's InputValue::rangeMidpoint, not the double 0.6499999999999999).
    QVERIFY(csv.contains("1,gbt-frontal,car 1,input,phi1,φ1,0.65,0.6,0.7,,"));
    QVERIFY(csv.contains("1,gbt-frontal,car 1,input,s1,s1,3.0000000000000004,,,m,\"measured: tape, 3 m\"\r\n"));
    QVERIFY(csv.contains(",output,v1,v1,"));
    QVERIFY(csv.contains("3,gbt-pedestrian,,error,x"));
    QVERIFY(exportCsv(c, Language::Chinese, true).startsWith("\xEF\xBB\xBF" "calculation,"));
    QVERIFY(exportCsv(c, Language::Chinese, true).contains("实测：tape"));

    const QString text = resultsSummary(c, Language::English);
    QVERIFY2(text.contains(QStringLiteral("1. Car-to-car frontal collision — car 1 (GB/T 33195-2016 Table A.1 row 1)")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("v1 = ")) && text.contains(QStringLiteral(" km/h  [")));
    QVERIFY(text.contains(QStringLiteral("no result: ")));
    QVERIFY(text.contains(canonicalSha256(c)));
    const QString zh = resultsSummary(c, Language::Chinese);
    QVERIFY(zh.contains(QStringLiteral("轿车与轿车正面碰撞")));
    QVERIFY(zh.contains(QStringLiteral("表 A.1 序号 1")));
    QVERIFY(zh.contains(QStringLiteral("GB/T 33195-2016 表 B.1（汽车滑动附着系数参考值）")));
}


void TestCaseFile::uncertaintyRoundTrip() {
    Case c = fullCase();
    const QByteArray v1 = serializeCase(c, fixedWriter());
    QCOMPARE(QJsonDocument::fromJson(v1).object().value(QStringLiteral("version")).toInt(), 1);
    const QString hashWithout = canonicalSha256(c);
    c.calculations[1].uncertainty = fullUncertainty();
    const QByteArray v2 = serializeCase(c, fixedWriter());
    const QJsonObject o = QJsonDocument::fromJson(v2).object();
    QCOMPARE(o.value(QStringLiteral("version")).toInt(), 2);  // a set-up needs format version 2
    const QJsonObject u = o[QStringLiteral("calculations")].toArray()[1].toObject()[QStringLiteral("uncertainty")].toObject();
    QCOMPARE(u[QStringLiteral("samples")].toInt(), 5000);
    QCOMPARE(u[QStringLiteral("inputs")].toObject()[QStringLiteral("theta")].toObject()[QStringLiteral("mode")].toDouble(), 16.0);
    QCOMPARE(u[QStringLiteral("inputs")].toObject()[QStringLiteral("sp")].toObject()[QStringLiteral("distribution")].toString(),
             QStringLiteral("normal"));
    // Written in a readable order: the set-up after the inputs, N first.
    QVERIFY(v2.indexOf("\"uncertainty\"") > v2.indexOf("\"inputs\""));
    QVERIFY(v2.indexOf("\"samples\"", v2.indexOf("\"uncertainty\"")) < v2.indexOf("\"correlations\""));
    const ReadResult r = readCase(v2);
    QVERIFY2(r.ok(), qPrintable(r.error.text()));
    QVERIFY(r.value->calculations[1].uncertainty.has_value());
    QCOMPARE(*r.value->calculations[1].uncertainty, fullUncertainty());  // every digit, in the form's order
    QVERIFY(sameBits(r.value->calculations[1].uncertainty->inputs[3].a, 16.000000000000004));
    QCOMPARE(serializeCase(*r.value, fixedWriter()), v2);
    QVERIFY(canonicalSha256(c) != hashWithout);  // the set-up is content: the report prints it
    QCOMPARE(canonicalSha256(*r.value), canonicalSha256(c));
}

void TestCaseFile::uncertaintyRefused_data() {
    columns<QByteArray, QString, QString>("bytes", "pointer", "expected");
    Case c = fullCase();
    c.calculations[1].uncertainty = fullUncertainty();
    const QJsonObject base = fileObject(c);
    const auto edit = [&](auto change, int version = 2) {
        QJsonObject o = base;
        QJsonArray a = o[QStringLiteral("calculations")].toArray();
        QJsonObject calc = a[1].toObject();
        QJsonObject u = calc[QStringLiteral("uncertainty")].toObject();
        change(u);
        calc[QStringLiteral("uncertainty")] = u;
        a[1] = calc;
        o[QStringLiteral("calculations")] = a;
        o[QStringLiteral("version")] = version;
        return bytesOf(o);
    };
    const auto editInput = [&](const char* id, auto change) {
        return edit([&](QJsonObject& u) {
            QJsonObject inputs = u[QStringLiteral("inputs")].toObject();
            QJsonObject in = inputs[QString::fromLatin1(id)].toObject();
            change(in);
            inputs[QString::fromLatin1(id)] = in;
            u[QStringLiteral("inputs")] = inputs;
        });
    };
    const QString at = QStringLiteral("/calculations/1/uncertainty");
    QTest::newRow("version-1") << edit([](QJsonObject&) {}, 1) << at << "needs format version 2";
    QTest::newRow("samples-low") << edit([](QJsonObject& u) { u[QStringLiteral("samples")] = 99; }) << at + "/samples"
                                 << "whole number from 100 to 1000000";
    QTest::newRow("seed-fraction") << edit([](QJsonObject& u) { u[QStringLiteral("seed")] = 1.5; }) << at + "/seed"
                                   << "whole number from 1";
    QTest::newRow("no-percentiles") << edit([](QJsonObject& u) { u[QStringLiteral("percentiles")] = QJsonArray(); })
                                    << at + "/percentiles" << "1 to 20 percentiles";
    QTest::newRow("percentile-101") << edit([](QJsonObject& u) { u[QStringLiteral("percentiles")] = QJsonArray{5, 101}; })
                                    << at + "/percentiles" << "0 to 100, not 101";
    QTest::newRow("unknown-field") << edit([](QJsonObject& u) { u[QStringLiteral("threads")] = 2; }) << at
                                   << "unknown field \"threads\"";
    QTest::newRow("unknown-input") << editInput("zz", [](QJsonObject& in) {
        in[QStringLiteral("distribution")] = QStringLiteral("uniform");
        in[QStringLiteral("min")] = 1;
        in[QStringLiteral("max")] = 2;
    }) << at + "/inputs/zz" << "unknown parameter \"zz\"";
    QTest::newRow("fixed-listed") << editInput("s0", [](QJsonObject& in) {
        in[QStringLiteral("distribution")] = QStringLiteral("fixed");
        in[QStringLiteral("value")] = 2;
    }) << at + "/inputs/s0/distribution" << "an input that is not listed is fixed";
    QTest::newRow("sd-zero") << editInput("mu", [](QJsonObject& in) { in[QStringLiteral("sd")] = 0; })
                             << at + "/inputs/mu" << "positive standard deviation";
    QTest::newRow("uniform-reversed") << editInput("h", [](QJsonObject& in) { in[QStringLiteral("min")] = 2; })
                                      << at + "/inputs/h" << "its lower end 2 exceeds its upper end 1.1";  // the one rule, core invertedRange
    QTest::newRow("triangular-mode-outside") << editInput("theta", [](QJsonObject& in) { in[QStringLiteral("mode")] = 30; })
                                             << at + "/inputs/theta" << "min ≤ mode ≤ max and min < max";
    QTest::newRow("normal-with-mode") << editInput("mu", [](QJsonObject& in) { in[QStringLiteral("mode")] = 1; })
                                      << at + "/inputs/mu" << "unknown field \"mode\"";
    QTest::newRow("correlated-uniform") << edit([](QJsonObject& u) {
        u[QStringLiteral("correlations")] = QJsonArray{QJsonObject{{"first", "h"}, {"second", "mu"}, {"r", 0.2}}};
    }) << at + "/correlations/0" << "only normal inputs can be correlated";
    QTest::newRow("r-one") << edit([](QJsonObject& u) {
        u[QStringLiteral("correlations")] = QJsonArray{QJsonObject{{"first", "sp"}, {"second", "mu"}, {"r", 1}}};
    }) << at + "/correlations/0/r" << "strictly between −1 and 1";
    QTest::newRow("pair-twice") << edit([](QJsonObject& u) {
        u[QStringLiteral("correlations")] = QJsonArray{QJsonObject{{"first", "sp"}, {"second", "mu"}, {"r", 0.1}},
                                                       QJsonObject{{"first", "mu"}, {"second", "sp"}, {"r", 0.2}}};
    }) << at + "/correlations/1" << "given twice";
}

void TestCaseFile::uncertaintyRefused() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, pointer);
    QFETCH(QString, expected);
    const ReadResult r = readCase(bytes);
    QVERIFY(!r.ok());
    QVERIFY2(r.error.text().contains(expected), qPrintable(r.error.text()));
    QCOMPARE(r.error.pointer, pointer);
    QVERIFY2(r.error.where.contains(QStringLiteral("calculation 2")), qPrintable(r.error.text()));
}

void TestCaseFile::uncertaintyRun() {
    // throw-searle with only sp uncertain: v0_min is increasing in sp, so its
    // percentiles are eq. (34) at sp's percentiles (testing::searleV0MinKmh).
    Calculation calc = newCalculation(*findForm("throw-searle"));
    calc.input(QStringLiteral("mu"))->value = 0.6;
    Uncertainty u;
    u.samples = 200000;
    u.seed = 7;
    u.percentiles = {10, 50, 90};
    u.inputs = {{QStringLiteral("sp"), Distribution::Kind::Uniform, 14, 18, 0}};
    calc.uncertainty = u;
    const auto one = runUncertainty(calc, 1);
    const auto two = runUncertainty(calc, 2);
    QVERIFY(one && two && !one->error);
    const FormSpec& form = *findForm("throw-searle");
    const int out = form.outputIndex("v0_min");
    QVERIFY(out >= 0 && one->outputs[static_cast<std::size_t>(out)]);
    const OutputStatistics& st = *one->outputs[static_cast<std::size_t>(out)];
    QCOMPARE(st.mean, two->outputs[static_cast<std::size_t>(out)]->mean);  // the same digits on any thread count
    for (const auto& [k, q] : {std::pair{0, 0.1}, {1, 0.5}, {2, 0.9}}) {
        const double expected = testing::searleV0MinKmh(14 + 4 * q);
        const double got = st.percentiles[static_cast<std::size_t>(k)];
        QVERIFY2(std::abs(got - expected) < testing::quantileTolerance([](double sp) { return testing::searleV0MinKmh(sp); }, 14, 18, q, 200000),
                 qPrintable(QStringLiteral("%1 vs %2").arg(got).arg(expected)));
    }
    QCOMPARE(st.failed, std::uint64_t(0));
    calc.uncertainty.reset();
    QVERIFY(!runUncertainty(calc));
}

QTEST_GUILESS_MAIN(TestCaseFile)
#include "test_casefile.moc"
