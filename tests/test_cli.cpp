// crashspeed-cli, tested from outside: every check runs the built executable
// (CRASHSPEED_CLI) with QProcess and reads its JSON/CSV output, as a script
// or an acceptance check would (INTERFACE.md "crashspeed-cli").
#include "band.h"
#include "derivation_checks.h"
#include "errata.h"
#include "registry.h"
#include "test_support.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>
#include <set>

#include <csignal>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

// A child that may write files of at most `bytes` (a full disk, as the
// process sees it): a longer write fails with EFBIG instead of killing it.
std::function<void()> fileSizeLimit(rlim_t bytes) {
    return [bytes] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_FSIZE, &limit);
    };
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The names in a folder, hidden ones too (a temporary left behind would show).
QStringList namesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

// A command's output as a JSON array; nullopt when it is not one.
std::optional<QJsonArray> jsonArray(const QByteArray& text) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError || !doc.isArray()) {
        qWarning("not a JSON array (%s): %s", qPrintable(error.errorString()), text.left(400).constData());
        return std::nullopt;
    }
    return doc.array();
}

QJsonObject jsonObject(const QByteArray& text) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        qWarning("not a JSON object: %s", text.left(400).constData());
        return {};
    }
    return doc.object();
}

// No NaN/Infinity spelled as a value, in JSON or CSV.
bool hasNonFinite(const QByteArray& text) {
    static const QRegularExpression bad(QStringLiteral("(^|[:,\\[\\s])[-+]?(nan|inf|infinity)([,\\]\\}\\s]|$)"),
                                        QRegularExpression::CaseInsensitiveOption);
    return bad.match(QString::fromUtf8(text)).hasMatch();
}

// A plain RFC 4180 reader for checking the CLI's output.
QList<QStringList> parseCsv(const QByteArray& bytes) {
    const QString text = QString::fromUtf8(bytes);
    QList<QStringList> rows;
    QStringList row;
    QString field;
    bool quoted = false;
    bool any = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text.at(i);
        if (quoted) {
            if (c == u'"') {
                if (i + 1 < text.size() && text.at(i + 1) == u'"') {
                    field += u'"';
                    ++i;
                } else {
                    quoted = false;
                }
            } else {
                field += c;
            }
            continue;
        }
        if (c == u'"') {
            quoted = true;
            any = true;
        } else if (c == u',') {
            row << field;
            field.clear();
            any = true;
        } else if (c == u'\n') {
            row << field;
            rows << row;
            row.clear();
            field.clear();
            any = false;
        } else if (c != u'\r') {
            field += c;
            any = true;
        }
    }
    if (any) {
        row << field;
        rows << row;
    }
    return rows;
}

// Column index by name; -1 when absent.
int column(const QStringList& header, const QString& name) { return static_cast<int>(header.indexOf(name)); }

bool hasGbt() { return findForm("gbt-pedestrian") != nullptr || findForm("gbt-frontal") != nullptr; }

// The first choice parameter in the registry: form id, parameter id.
std::optional<std::pair<std::string, std::string>> someChoice() {
    for (const auto& f : forms()) {
        for (const auto& in : f.inputs) {
            if (in.isChoice()) {
                return std::make_pair(f.id, in.id);
            }
        }
    }
    return std::nullopt;
}

struct Expected {
    const char* id;
    QStringList inputs;
    QStringList outputs;
};

QStringList words(const char* text) { return QString::fromLatin1(text).split(u' ', Qt::SkipEmptyParts); }

// INTERFACE.md "Forms", as written there.
const std::vector<Expected>& batistaExpected() {
    static const std::vector<Expected> all = {
        {"throw-analysis", words("mc mp vc0 eta t0 s0 h theta p mu g"),
         words("v0 t1 s1 t_ground s_ground vx vy vxp t2 s2 tp sp")},
        {"throw-reconstruction",
         words("mc mp eta s0 h theta p mu sp g cov_h cov_sp cov_s0 cov_p cov_theta cov_mu"),
         words("v0 vc0 vc0_min vc0_max cv sens_h sens_sp sens_s0 sens_p sens_theta sens_mu")},
        {"throw-searle", words("mc mp eta s0 h p mu sp g"),
         words("theta_min theta_crit v0_min vc0_min v0_max vc0_max")},
        {"throw-flight", words("mc mp eta s0 h p mu s_ground sp g"),
         words("s1 theta v0 vc0 theta_alt v0_alt vc0_alt")},
        {"throw-flight-searle", words("mc mp eta s0 h p s_ground sp g"),
         words("s1 mu_min theta_min v0_min vc0_min vc0_max mu_horizontal v0_max_horizontal vc0_max_horizontal")},
    };
    return all;
}

const std::vector<Expected>& gbtExpected() {
    static const std::vector<Expected> all = {
        {"gbt-frontal", words("m1 m2 phi1 phi2 k1 k2 s1 s2 x10 x11 y10 y11 shape car2_after g"), words("x1 v1 v2")},
        {"gbt-rear-end", words("m1 m2 phi1 k1 s1 s2 f2 x2 g"), words("v1 v2")},
        {"gbt-right-angle", words("m1 m2 phi1 phi2 k1 k2 s1 s2 alpha beta g"), words("v1 v2")},
        {"gbt-motorcycle-side", words("m1 m2 mp phi k s theta rider g"), words("v1 v2")},
        {"gbt-motorcycle-wheelbase", words("m1 m2 D"), words("v")},
        {"gbt-two-wheeler-centroid",
         words("m1 m2 mp mu1 s1 theta1 mup sp thetap h phi2 k2 s2 reading g"), words("v1 v2")},
        {"gbt-two-wheeler-front-side", words("phi k s theta g"), words("v1 v2")},
        {"gbt-bicycle-rear-end", words("m1 m2 mp phi k s1 g"), words("v1")},
        {"gbt-pedestrian", words("mup x h g"), words("v")},
        {"gbt-rollover-critical", words("C L d h g"), words("r v")},
        {"gbt-fall", words("f x h reading g"), words("v")},
        {"gbt-fixed-object", words("l"), words("v")},
        {"gbt-rollover-slide", words("mu i s g"), words("v")},
        {"gbt-vault", words("s h"), words("v")},
        {"gbt-braking", words("v_end phi1 k1 s1 phi2 k2 s2 phi3 k3 s3 i g"), words("v0 v1_end v2_end t")},
        {"gbt-time-distance", words("v0 v phi k i t_r g"), words("a t_b s_b s_r t s")},
    };
    return all;
}

const std::map<QString, QStringList>& gbtChoices() {
    static const std::map<QString, QStringList> all = {
        {QStringLiteral("shape"), words("a1 a2")},
        {QStringLiteral("car2_after"), words("own-direction with-car1")},
        {QStringLiteral("rider"), words("front-of-car over-roof")},
        {QStringLiteral("reading"), words("consistent printed")},
    };
    return all;
}

QString header(const FormSpec& f) {
    QStringList ids;
    for (const auto& in : f.inputs) {
        ids << QString::fromStdString(in.id);
    }
    return ids.join(u',');
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private:
    QJsonArray list_;

    QJsonObject listed(const QString& id) {
        for (const auto& v : std::as_const(list_)) {
            if (v.toObject().value(QStringLiteral("id")).toString() == id) {
                return v.toObject();
            }
        }
        return {};
    }

    void checkListedForm(const Expected& e) {
        const QJsonObject f = listed(QString::fromLatin1(e.id));
        QVERIFY2(!f.isEmpty(), e.id);
        for (const char* key : {"id", "title", "title_zh", "reference", "inputs", "outputs"}) {
            QVERIFY2(f.contains(QLatin1String(key)), key);
        }
        QVERIFY(!f.value(QStringLiteral("title")).toString().isEmpty());
        QVERIFY(!f.value(QStringLiteral("reference")).toString().isEmpty());
        QStringList inputs;
        for (const auto& v : f.value(QStringLiteral("inputs")).toArray()) {
            const QJsonObject in = v.toObject();
            inputs << in.value(QStringLiteral("id")).toString();
            for (const char* key : {"id", "symbol", "unit", "default", "min", "max"}) {
                QVERIFY2(in.contains(QLatin1String(key)), key);
            }
            if (in.contains(QStringLiteral("choices"))) {
                QStringList choices;
                for (const auto& c : in.value(QStringLiteral("choices")).toArray()) {
                    choices << c.toString();
                }
                QVERIFY(choices.contains(in.value(QStringLiteral("default")).toString()));
                const auto expected = gbtChoices().find(in.value(QStringLiteral("id")).toString());
                if (expected != gbtChoices().end()) {
                    QCOMPARE(choices, expected->second);
                }
            } else {
                QVERIFY(in.value(QStringLiteral("default")).isDouble());
                QVERIFY(in.value(QStringLiteral("min")).toDouble() <= in.value(QStringLiteral("default")).toDouble());
                QVERIFY(in.value(QStringLiteral("default")).toDouble() <= in.value(QStringLiteral("max")).toDouble());
            }
            if (in.value(QStringLiteral("id")).toString() == u"g") {
                const double g = QString::fromLatin1(e.id).startsWith(u"gbt") ? 9.8 : 9.81;
                QVERIFY(in.value(QStringLiteral("default")).toDouble() == g);
            }
        }
        QStringList outputs;
        for (const auto& v : f.value(QStringLiteral("outputs")).toArray()) {
            const QJsonObject out = v.toObject();
            outputs << out.value(QStringLiteral("id")).toString();
            for (const char* key : {"id", "symbol", "unit"}) {
                QVERIFY2(out.contains(QLatin1String(key)), key);
            }
        }
        for (const auto& id : e.inputs) {
            QVERIFY2(inputs.contains(id), qPrintable(QString::fromLatin1(e.id) + u' ' + id));
        }
        for (const auto& id : e.outputs) {
            QVERIFY2(outputs.contains(id), qPrintable(QString::fromLatin1(e.id) + u' ' + id));
        }
    }

    static QJsonObject evalOk(const QStringList& args) {
        const ProgramRun r = runCli(QStringList{QStringLiteral("eval")} + args);
        if (r.code != 0) {
            qWarning("eval %s: exit %d, %s", qPrintable(args.join(u' ')), r.code, r.err.constData());
            return {};
        }
        return jsonObject(r.out);
    }

    static double out(const QJsonObject& doc, const char* id, const char* key = "value") {
        return doc.value(QStringLiteral("outputs")).toObject().value(QLatin1String(id)).toObject().value(QLatin1String(key)).toDouble(qQNaN());
    }

private slots:
    void initTestCase() {
        QVERIFY2(QFileInfo::exists(QStringLiteral(CRASHSPEED_CLI)), CRASHSPEED_CLI);
        const ProgramRun r = runCli({QStringLiteral("list")});
        QCOMPARE(r.code, 0);
        const auto list = jsonArray(r.out);
        QVERIFY(list);
        list_ = *list;
        for (const auto& entry : std::as_const(list_)) {
            const QJsonObject form = entry.toObject();
            QVERIFY(!form[QStringLiteral("short_title")].toString().isEmpty());
            QVERIFY(!form[QStringLiteral("short_title_zh")].toString().isEmpty());
        }
    }

    // ---- version and help --------------------------------------------------

    void version() {
        const ProgramRun r = runCli({QStringLiteral("--version")});
        QCOMPARE(r.code, 0);
        const QString text = QString::fromUtf8(r.out).trimmed();
        static const QRegularExpression shape(QStringLiteral("^crashspeed-cli \\d+\\.\\d+\\.\\d+ \\(\\S+\\)$"));
        QVERIFY2(shape.match(text).hasMatch(), qPrintable(text));
    }

    void help_data() {
        columns<QStringList, QString>("args", "mentions");
        QTest::newRow("--help") << QStringList{QStringLiteral("--help")} << QStringLiteral("batch");
        QTest::newRow("eval --help") << QStringList{QStringLiteral("eval"), QStringLiteral("--help")} << QStringLiteral("NAME=VALUE");
        QTest::newRow("batch --help") << QStringList{QStringLiteral("batch"), QStringLiteral("--help")} << QStringLiteral("--in");
        QTest::newRow("help batch") << QStringList{QStringLiteral("help"), QStringLiteral("batch")} << QStringLiteral("--out");
        QTest::newRow("list -h") << QStringList{QStringLiteral("list"), QStringLiteral("-h")} << QStringLiteral("list");
    }
    void help() {
        QFETCH(QStringList, args);
        QFETCH(QString, mentions);
        const ProgramRun r = runCli(args);
        QCOMPARE(r.code, 0);
        QVERIFY(QString::fromUtf8(r.out).contains(mentions));
        QVERIFY(r.out.startsWith("Usage: crashspeed-cli"));
    }

    void badCommandLine_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("nothing") << QStringList{};
        QTest::newRow("unknown command") << QStringList{QStringLiteral("frobnicate")};
        QTest::newRow("unknown option") << QStringList{QStringLiteral("--frobnicate")};
        QTest::newRow("list with argument") << QStringList{QStringLiteral("list"), QStringLiteral("x")};
        QTest::newRow("eval unknown option") << QStringList{QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("--bogus")};
        QTest::newRow("eval --mc 0") << QStringList{QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("--mc"), QStringLiteral("0")};
        QTest::newRow("eval --seed without --mc") << QStringList{QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("--seed"), QStringLiteral("3")};
        QTest::newRow("eval --mc bad corr") << QStringList{QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("--mc"), QStringLiteral("10"), QStringLiteral("--corr"), QStringLiteral("mu=0.5")};
        QTest::newRow("batch without form") << QStringList{QStringLiteral("batch")};
        QTest::newRow("batch two forms") << QStringList{QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("throw-flight")};
        QTest::newRow("batch unknown form") << QStringList{QStringLiteral("batch"), QStringLiteral("nope")};
    }
    void badCommandLine() {
        QFETCH(QStringList, args);
        const ProgramRun r = runCli(args);
        QCOMPARE(r.code, 2);
        QVERIFY(!r.err.trimmed().isEmpty());
    }

    // ---- list ----------------------------------------------------------------

    void listHasEveryRegistryForm() {
        QCOMPARE(list_.size(), static_cast<qsizetype>(forms().size()));
        for (const auto& f : forms()) {
            const QJsonObject o = listed(QString::fromStdString(f.id));
            QVERIFY2(!o.isEmpty(), f.id.c_str());
            QCOMPARE(o.value(QStringLiteral("inputs")).toArray().size(), static_cast<qsizetype>(f.inputs.size()));
            QCOMPARE(o.value(QStringLiteral("outputs")).toArray().size(), static_cast<qsizetype>(f.outputs.size()));
            QCOMPARE(o.value(QStringLiteral("title_zh")).toString(), QString::fromStdString(f.titleZh));
            QCOMPARE(o.value(QStringLiteral("reference")).toString(), QString::fromStdString(f.reference));
        }
    }

    void listBatista() {
        for (const auto& e : batistaExpected()) {
            checkListedForm(e);
        }
    }

    void listGbt() {
        if (!hasGbt()) {
            QSKIP("the GB/T forms are not in the registry yet");
        }
        for (const auto& e : gbtExpected()) {
            checkListedForm(e);
        }
    }

    // Each form's errata carry their text in English (issue #12): for every
    // id of the registry's form, an object {id, text, where, printed,
    // applied} whose text is "where: printed …; used: …" of that erratum.
    void listErrataCarryTheirText() {
        int seen = 0;
        for (const auto& f : forms()) {
            const QJsonArray errata = listed(QString::fromStdString(f.id)).value(QStringLiteral("errata")).toArray();
            QCOMPARE(errata.size(), static_cast<qsizetype>(f.errata.size()));
            for (qsizetype k = 0; k < errata.size(); ++k) {
                const QJsonObject e = errata[k].toObject();
                const Erratum* erratum = findErratum(f.errata[static_cast<std::size_t>(k)]);
                QVERIFY(erratum != nullptr);
                QCOMPARE(e.value(QStringLiteral("id")).toString(), QString::fromUtf8(erratum->id));
                QCOMPARE(e.value(QStringLiteral("where")).toString(), QString::fromUtf8(erratum->where));
                QCOMPARE(e.value(QStringLiteral("printed")).toString(), QString::fromUtf8(erratum->printed));
                QCOMPARE(e.value(QStringLiteral("applied")).toString(), QString::fromUtf8(erratum->applied));
                QCOMPARE(e.value(QStringLiteral("text")).toString(),
                         QString::fromUtf8(erratum->where) + QStringLiteral(": printed ") + QString::fromUtf8(erratum->printed) +
                             QStringLiteral("; used: ") + QString::fromUtf8(erratum->applied));
                ++seen;
            }
        }
        QVERIFY(seen > 10);
        // ERRATA.md's B6, on throw-reconstruction: the corrected f_μ with (μ+2p), in English.
        const QJsonArray errata = listed(QStringLiteral("throw-reconstruction")).value(QStringLiteral("errata")).toArray();
        bool b6 = false;
        for (const auto& v : errata) {
            const QJsonObject e = v.toObject();
            if (e.value(QStringLiteral("id")).toString() == u"B6") {
                b6 = true;
                QVERIFY(e.value(QStringLiteral("text")).toString().startsWith(QStringLiteral("Batista (2008) eq. (55): printed ")));
                QVERIFY(e.value(QStringLiteral("text")).toString().contains(QStringLiteral("(μ+2p)")));
            }
        }
        QVERIFY(b6);
    }

    // Row 1 says in which direction a positive v2 is measured (issue #12: a
    // textbook in car 1's frame prints −4.7 m/s where CrashSpeed prints
    // +17.0 km/h): in the notes and in the output's description.
    void listFrontalSaysTheDirectionOfV2() {
        const QJsonObject f = listed(QStringLiteral("gbt-frontal"));
        QString notes;
        for (const auto& v : f.value(QStringLiteral("notes")).toArray()) {
            notes += v.toString() + u'\n';
        }
        QVERIFY2(notes.contains(QStringLiteral("v2 in car 2's own direction, towards car 1")), qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("car 2's velocity is −v2")), qPrintable(notes));
        for (const auto& v : f.value(QStringLiteral("outputs")).toArray()) {
            const QJsonObject o = v.toObject();
            if (o.value(QStringLiteral("id")).toString() == u"v2") {
                QVERIFY(o.value(QStringLiteral("description")).toString().contains(QStringLiteral("positive in car 2's own direction of travel, towards car 1")));
            }
            if (o.value(QStringLiteral("id")).toString() == u"v1") {
                QVERIFY(o.value(QStringLiteral("description")).toString().contains(QStringLiteral("positive in car 1's direction of travel")));
            }
        }
    }

    // Row 7 at θ = 90°: v2 = √(2gφks)·cos 90° = 0 exactly, printed as 0 (issue #12: it was 3.6e-15).
    void evalRow7At90DegreesIsExact() {
        const QJsonObject doc = evalOk({QStringLiteral("gbt-two-wheeler-front-side"), QStringLiteral("theta=90"),
                                        QStringLiteral("g=10"), QStringLiteral("phi=0.5"), QStringLiteral("k=1"), QStringLiteral("s=3.6")});
        QCOMPARE(out(doc, "v2"), 0.0);
        QVERIFY(std::abs(out(doc, "v1") - 21.6) < 1e-12);  // √(2·10·0.5·3.6) = 6 m/s
    }

    // Row 2 takes f2 = 0 (no rolling resistance of the struck car, a physical
    // limit): g = 10, m1 = m2 = 1000, φ1 = 0.5, k1 = 1, s1 = 6, x2 = 0.5:
    // common = √(2·10·0.5·1000·6/2000)·3.6 = √30·3.6; v2 = that − 13.55.
    void evalRow2TakesF2Zero() {
        const QJsonObject doc = evalOk({QStringLiteral("gbt-rear-end"), QStringLiteral("f2=0"), QStringLiteral("g=10"),
                                        QStringLiteral("m1=1000"), QStringLiteral("m2=1000"), QStringLiteral("phi1=0.5"),
                                        QStringLiteral("k1=1"), QStringLiteral("s1=6"), QStringLiteral("s2=6"), QStringLiteral("x2=0.5")});
        QVERIFY(std::abs(out(doc, "v2") - (std::sqrt(30.0) * 3.6 - 13.55)) < 1e-9);
    }

    // ---- tables --------------------------------------------------------------

    void tables() {
        const ProgramRun r = runCli({QStringLiteral("tables")});
        QCOMPARE(r.code, 0);
        const auto tables = jsonArray(r.out);
        QVERIFY(tables);
        if (tables->isEmpty()) {
            QSKIP("the Annex B tables are not in the core yet");
        }
        QStringList ids;
        for (const auto& v : *tables) {
            const QJsonObject t = v.toObject();
            ids << t.value(QStringLiteral("id")).toString();
            for (const char* key : {"id", "title", "title_zh", "quantity", "columns", "rows", "notes", "notes_zh"}) {
                QVERIFY2(t.contains(QLatin1String(key)), key);
            }
            const auto columns = t.value(QStringLiteral("columns")).toArray();
            QVERIFY(!columns.isEmpty());
            for (const auto& c : columns) {
                QVERIFY(c.toObject().contains(QStringLiteral("label")));
                QVERIFY(c.toObject().contains(QStringLiteral("label_zh")));
            }
            const auto rows = t.value(QStringLiteral("rows")).toArray();
            QVERIFY(!rows.isEmpty());
            for (const auto& rowValue : rows) {
                const QJsonObject row = rowValue.toObject();
                for (const char* key : {"group", "group_zh", "label", "label_zh", "cells"}) {
                    QVERIFY2(row.contains(QLatin1String(key)), key);
                }
                const auto cells = row.value(QStringLiteral("cells")).toArray();
                QCOMPARE(cells.size(), columns.size());
                for (const auto& cell : cells) {
                    if (cell.isNull()) {
                        continue;
                    }
                    const QJsonObject c = cell.toObject();
                    QVERIFY(c.value(QStringLiteral("min")).isDouble());
                    QVERIFY(c.value(QStringLiteral("max")).isDouble());
                    QVERIFY(c.value(QStringLiteral("approximate")).isBool());
                    QVERIFY(c.value(QStringLiteral("min")).toDouble() <= c.value(QStringLiteral("max")).toDouble());
                }
            }
        }
        for (const char* id : {"B.1", "B.2", "B.3", "B.4", "B.5"}) {
            QVERIFY2(ids.contains(QLatin1String(id)), id);
        }
    }

    // ---- eval: the paper's figures -------------------------------------------

    void evalSearleFig6() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-searle")});
        QCOMPARE(doc.value(QStringLiteral("form")).toString(), QStringLiteral("throw-searle"));
        const std::pair<const char*, double> printed[] = {
            {"vc0_min", 48.30}, {"vc0_max", 56.32}, {"theta_min", 30.96},
            {"theta_crit", 61.93}, {"v0_min", 41.21}, {"v0_max", 48.06},
        };
        for (const auto& [id, value] : printed) {
            QVERIFY2(std::abs(out(doc, id) - value) <= 0.005, id);
        }
        QCOMPARE(doc.value(QStringLiteral("outputs")).toObject().value(QStringLiteral("vc0_min")).toObject().value(QStringLiteral("unit")).toString(),
                 QStringLiteral("km/h"));
    }

    void evalAnalysisFig2() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-analysis")});
        const std::pair<const char*, double> printed[] = {
            {"v0", 42.66}, {"t1", 0.90}, {"s1", 9.90}, {"vy", -19.79},  // vy: erratum B2
            {"vxp", 26.61}, {"s2", 4.11}, {"sp", 16.00}, {"tp", 2.21},
        };
        for (const auto& [id, value] : printed) {
            QVERIFY2(std::abs(out(doc, id) - value) <= 0.005, id);
        }
    }

    void evalEveryInputShown() {
        for (const auto& f : forms()) {
            const QJsonObject doc = evalOk({QString::fromStdString(f.id)});
            QVERIFY2(!doc.isEmpty(), f.id.c_str());
            const QJsonObject inputs = doc.value(QStringLiteral("inputs")).toObject();
            QCOMPARE(inputs.size(), static_cast<qsizetype>(f.inputs.size()));
            for (const auto& in : f.inputs) {
                const QJsonObject i = inputs.value(QString::fromStdString(in.id)).toObject();
                QVERIFY2(i.contains(QStringLiteral("unit")), in.id.c_str());
                QVERIFY(!i.contains(QStringLiteral("min")));
                if (in.isChoice()) {
                    QCOMPARE(i.value(QStringLiteral("value")).toString(),
                             QString::fromStdString(in.choices[static_cast<std::size_t>(in.defaultValue)].id));
                } else {
                    QVERIFY(i.value(QStringLiteral("value")).toDouble() == in.defaultValue);
                }
            }
            const QJsonObject outputs = doc.value(QStringLiteral("outputs")).toObject();
            QCOMPARE(outputs.size(), static_cast<qsizetype>(f.outputs.size()));
            for (const auto& o : f.outputs) {
                const QJsonObject v = outputs.value(QString::fromStdString(o.id)).toObject();
                QVERIFY(v.contains(QStringLiteral("value")));
                QVERIFY(!v.contains(QStringLiteral("min")));
                QCOMPARE(v.value(QStringLiteral("unit")).toString(), QString::fromStdString(o.unit));
            }
            QVERIFY(doc.value(QStringLiteral("warnings")).isArray());
        }
    }

    void evalGivenValuesAndChoices() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=0.7"), QStringLiteral("p=-3"), QStringLiteral("sp=1e1")});
        const QJsonObject inputs = doc.value(QStringLiteral("inputs")).toObject();
        QVERIFY(inputs.value(QStringLiteral("mu")).toObject().value(QStringLiteral("value")).toDouble() == 0.7);
        QVERIFY(inputs.value(QStringLiteral("p")).toObject().value(QStringLiteral("value")).toDouble() == -3);
        QVERIFY(inputs.value(QStringLiteral("sp")).toObject().value(QStringLiteral("value")).toDouble() == 10);
        const auto choice = someChoice();
        if (!choice) {
            QSKIP("no choice parameter in the registry yet");
        }
        const FormSpec& f = testing::formById(choice->first.c_str());
        const InputSpec& in = f.inputs[static_cast<std::size_t>(f.inputIndex(choice->second))];
        for (const auto& c : in.choices) {
            const ProgramRun r = runCli({QStringLiteral("eval"), QString::fromStdString(f.id),
                               QString::fromStdString(in.id + "=" + c.id)});
            QVERIFY(r.code == 0 || r.code == 3);  // another input may be required by this choice
            if (r.code == 0) {
                QCOMPARE(jsonObject(r.out).value(QStringLiteral("inputs")).toObject().value(QString::fromStdString(in.id)).toObject().value(QStringLiteral("value")).toString(),
                         QString::fromStdString(c.id));
            }
        }
    }

    // ---- eval: ranges ----------------------------------------------------------

    void evalRange() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=0.55..0.65")});
        const QJsonObject mu = doc.value(QStringLiteral("inputs")).toObject().value(QStringLiteral("mu")).toObject();
        QVERIFY(mu.value(QStringLiteral("min")).toDouble() == 0.55);
        QVERIFY(mu.value(QStringLiteral("max")).toDouble() == 0.65);
        QVERIFY(std::abs(mu.value(QStringLiteral("value")).toDouble() - 0.6) < 1e-12);
        QVERIFY(!doc.value(QStringLiteral("inputs")).toObject().value(QStringLiteral("sp")).toObject().contains(QStringLiteral("min")));
        const QJsonObject outputs = doc.value(QStringLiteral("outputs")).toObject();
        QCOMPARE(outputs.size(), qsizetype{6});
        for (auto it = outputs.begin(); it != outputs.end(); ++it) {
            const QJsonObject o = it.value().toObject();
            QVERIFY2(o.value(QStringLiteral("min")).isDouble(), qPrintable(it.key()));
            QVERIFY2(o.value(QStringLiteral("max")).isDouble(), qPrintable(it.key()));
            QVERIFY(o.value(QStringLiteral("min")).toDouble() <= o.value(QStringLiteral("value")).toDouble());
            QVERIFY(o.value(QStringLiteral("value")).toDouble() <= o.value(QStringLiteral("max")).toDouble());
        }
        QVERIFY(out(doc, "vc0_min", "min") < out(doc, "vc0_min"));
        QVERIFY(out(doc, "vc0_min") < out(doc, "vc0_min", "max"));
        // The bands are the core's, to the last digit.
        const FormSpec& f = testing::formById("throw-searle");
        std::vector<InputValue> values;
        for (const auto& in : f.inputs) {
            values.push_back(in.id == "mu" ? InputValue::range(0.55, 0.65) : InputValue::fixed(in.defaultValue));
        }
        const BandedResult expected = evaluateWithBands(f, values);
        QVERIFY(expected.hasBands());
        for (std::size_t k = 0; k < f.outputs.size(); ++k) {
            QVERIFY(out(doc, f.outputs[k].id.c_str(), "min") == expected.bands[k]->min);
            QVERIFY(out(doc, f.outputs[k].id.c_str(), "max") == expected.bands[k]->max);
        }
    }

    void evalDegenerateAndNegativeRange() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-analysis"), QStringLiteral("p=-3..-1"), QStringLiteral("mu=0.6..0.6")});
        QVERIFY(!doc.isEmpty());
        const QJsonObject p = doc.value(QStringLiteral("inputs")).toObject().value(QStringLiteral("p")).toObject();
        QVERIFY(p.value(QStringLiteral("min")).toDouble() == -3);
        QVERIFY(p.value(QStringLiteral("max")).toDouble() == -1);
        QVERIFY(out(doc, "v0", "min") == out(doc, "v0", "max"));  // v0 does not depend on p or mu
    }

    // ---- eval: errors ----------------------------------------------------------

    void evalErrors_data() {
        // parameter empty: null or anything; mentions: the stderr sentence names this.
        columns<QStringList, int, QString, QString, QString>("args", "exitCode", "code",
                                                             "parameter", "mentions");

        auto row = [](const char* name, QStringList args, int exit, const char* code, const char* parameter,
                      const char* mentions) {
            QTest::newRow(name) << args << exit << QString::fromLatin1(code) << QString::fromLatin1(parameter)
                                << QString::fromUtf8(mentions);
        };
        const QString searle = QStringLiteral("throw-searle");
        row("unknown form", {QStringLiteral("no-such-form")}, 2, "unknown-form", "", "no-such-form");
        row("unknown parameter", {searle, QStringLiteral("theta=10")}, 2, "unknown-parameter", "theta", "theta");
        row("decimal comma", {searle, QStringLiteral("mu=1,5")}, 2, "invalid-number", "mu", "1,5");
        row("word", {searle, QStringLiteral("mu=abc")}, 2, "invalid-number", "mu", "abc");
        row("nan", {searle, QStringLiteral("mu=nan")}, 2, "invalid-number", "mu", "nan");
        row("NaN", {searle, QStringLiteral("mu=NaN")}, 2, "invalid-number", "mu", "NaN");
        row("inf", {searle, QStringLiteral("mu=inf")}, 2, "invalid-number", "mu", "inf");
        row("-infinity", {searle, QStringLiteral("mu=-infinity")}, 2, "invalid-number", "mu", "infinity");
        row("overflow", {searle, QStringLiteral("mu=1e999")}, 2, "invalid-number", "mu", "1e999");
        row("hex", {searle, QStringLiteral("mu=0x1p-1")}, 2, "invalid-number", "mu", "0x1p-1");
        row("empty value", {searle, QStringLiteral("mu=")}, 2, "invalid-number", "mu", "mu");
        row("spaces", {searle, QStringLiteral("mu= 0.6")}, 2, "invalid-number", "mu", "mu");
        row("bad range", {searle, QStringLiteral("mu=0.5..x")}, 2, "invalid-number", "mu", "0.5..x");
        row("open range", {searle, QStringLiteral("mu=..0.6")}, 2, "invalid-number", "mu", "..0.6");
        row("mean~sd", {searle, QStringLiteral("mu=0.6~0.05")}, 2, "invalid-number", "mu", "--mc");
        row("out of range", {searle, QStringLiteral("mu=5")}, 3, "out-of-range", "mu", "mu = 5");
        row("out of range (open end)", {searle, QStringLiteral("sp=0")}, 3, "out-of-range", "sp", "sp = 0");
        row("range end out of range", {searle, QStringLiteral("mu=0.5..4")}, 3, "out-of-range", "mu", "4");
        // An inverted range is a malformed range (INTERFACE.md: exit 2), whatever its ends, and
        // the sentence names both ends (issue #12).
        row("inverted range", {searle, QStringLiteral("mu=0.7..0.5")}, 2, "invalid-number", "mu", "0.7..0.5");
        row("inverted range, ends named", {searle, QStringLiteral("mu=0.7..0.5")}, 2, "invalid-number", "mu", "lower end 0.7 exceeds its upper end 0.5");
        row("inverted range, ends out of range", {searle, QStringLiteral("mu=5..3")}, 2, "invalid-number", "mu", "5..3");
        row("inverted range, Monte Carlo", {searle, QStringLiteral("mu=0.7..0.5"), QStringLiteral("--mc"), QStringLiteral("10")}, 2, "invalid-number", "mu", "0.7..0.5");
        row("no solution", {searle, QStringLiteral("sp=2")}, 3, "no-solution", "", "sp = 2");
        row("duplicate", {searle, QStringLiteral("mu=0.5"), QStringLiteral("mu=0.6")}, 2, "", "mu", "twice");
        row("no =", {searle, QStringLiteral("mu")}, 2, "", "", "NAME=VALUE");
        row("no name", {searle, QStringLiteral("=3")}, 2, "", "", "NAME=VALUE");
        row("no form", {}, 2, "", "", "form");
    }
    void evalErrors() {
        QFETCH(QStringList, args);
        QFETCH(int, exitCode);
        QFETCH(QString, code);
        QFETCH(QString, parameter);
        QFETCH(QString, mentions);
        const ProgramRun r = runCli(QStringList{QStringLiteral("eval")} + args);
        QCOMPARE(r.code, exitCode);
        const QJsonObject doc = jsonObject(r.out);
        QVERIFY(doc.contains(QStringLiteral("form")));
        if (!args.isEmpty()) {
            QCOMPARE(doc.value(QStringLiteral("form")).toString(), args.first());
        }
        QVERIFY(!doc.contains(QStringLiteral("outputs")));
        const QJsonObject error = doc.value(QStringLiteral("error")).toObject();
        QVERIFY(error.contains(QStringLiteral("code")));
        QVERIFY(error.contains(QStringLiteral("parameter")));
        QVERIFY(error.value(QStringLiteral("message")).isString());
        if (!code.isEmpty()) {
            QCOMPARE(error.value(QStringLiteral("code")).toString(), code);
        }
        if (!parameter.isEmpty()) {
            QCOMPARE(error.value(QStringLiteral("parameter")).toString(), parameter);
        }
        // stderr: one plain sentence, the same as the JSON message.
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.endsWith(u'\n') && err.count(u'\n') == 1, qPrintable(err));
        QCOMPARE(err.trimmed(), error.value(QStringLiteral("message")).toString());
        QVERIFY2(err.contains(mentions), qPrintable(err));
        if (!parameter.isEmpty()) {
            QVERIFY2(err.contains(parameter), qPrintable(err));
        }
    }

    void evalInvalidChoice() {
        const auto choice = someChoice();
        if (!choice) {
            QSKIP("no choice parameter in the registry yet (GB/T forms)");
        }
        const ProgramRun r = runCli({QStringLiteral("eval"), QString::fromStdString(choice->first),
                           QString::fromStdString(choice->second + "=no-such-choice")});
        QCOMPARE(r.code, 2);
        const QJsonObject error = jsonObject(r.out).value(QStringLiteral("error")).toObject();
        QCOMPARE(error.value(QStringLiteral("code")).toString(), QStringLiteral("invalid-choice"));
        QCOMPARE(error.value(QStringLiteral("parameter")).toString(), QString::fromStdString(choice->second));
        QVERIFY(QString::fromUtf8(r.err).contains(QStringLiteral("no-such-choice")));
        QCOMPARE(r.err.count('\n'), qsizetype{1});
        // A choice cannot be a range either.
        const ProgramRun range = runCli({QStringLiteral("eval"), QString::fromStdString(choice->first),
                               QString::fromStdString(choice->second + "=0..1")});
        QCOMPARE(range.code, 2);
    }

    void evalHostileArguments() {
        const QString huge(100000, u'9');  // under the 128 kB limit of one argument
        const QStringList cases = {
            QStringLiteral("mu=") + huge,
            QStringLiteral("mu=0.5..") + huge,
            huge + QStringLiteral("=1"),
            QStringLiteral("mu=\x01\x02\x7f\u00e9\u4e2d"),
            QStringLiteral("mu=0.6\n0.7"),
            QStringLiteral("mu=1..2..3"),
            QStringLiteral("mu=--1"),
            QStringLiteral("mu=1e-400"),
        };
        for (const QString& arg : cases) {
            const ProgramRun r = runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), arg});
            QVERIFY2(r.code == 2 || r.code == 3, qPrintable(arg.left(60)));
            QCOMPARE(r.err.count('\n'), qsizetype{1});
            QVERIFY(r.err.size() < 2000);  // the value is shown shortened
            QVERIFY(jsonObject(r.out).contains(QStringLiteral("error")));
        }
    }

    // ---- numbers -----------------------------------------------------------------

    // Every printed number reads back to the double the core computed, and a
    // second run prints the same digits.
    void numbersRoundTrip() {
        for (const auto& f : forms()) {
            const ProgramRun first = runCli({QStringLiteral("eval"), QString::fromStdString(f.id)});
            const ProgramRun second = runCli({QStringLiteral("eval"), QString::fromStdString(f.id)});
            QCOMPARE(first.code, 0);
            QCOMPARE(first.out, second.out);
            QVERIFY2(!hasNonFinite(first.out), f.id.c_str());
            const QJsonObject doc = jsonObject(first.out);
            const EvalResult expected = evaluate(f, f.defaults());
            QVERIFY(expected.ok());
            const QJsonObject outputs = doc.value(QStringLiteral("outputs")).toObject();
            for (std::size_t k = 0; k < f.outputs.size(); ++k) {
                const QJsonValue v = outputs.value(QString::fromStdString(f.outputs[k].id)).toObject().value(QStringLiteral("value"));
                if (const auto value = expected.output(static_cast<int>(k))) {
                    QVERIFY2(v.isDouble() && v.toDouble() == *value, f.outputs[k].id.c_str());
                } else {
                    QVERIFY2(v.isNull(), f.outputs[k].id.c_str());
                    bool warned = false;
                    for (const auto& w : doc.value(QStringLiteral("warnings")).toArray()) {
                        warned = warned || w.toObject().value(QStringLiteral("parameter")).toString() == QString::fromStdString(f.outputs[k].id);
                    }
                    QVERIFY2(warned, f.outputs[k].id.c_str());
                }
            }
        }
        // The shortest form: 1460 and 0.9 print as such, not as 1460.0000000000002.
        const ProgramRun r = runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=0.1"), QStringLiteral("mc=1e-300..1460")});
        QVERIFY(r.code == 2 || r.code == 3);  // mc below its minimum
        const ProgramRun ok = runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=0.1")});
        QCOMPARE(ok.code, 0);
        QVERIFY(ok.out.contains("\"value\": 0.1\n"));
        QVERIFY(ok.out.contains("\"value\": 1460\n"));
    }

    void thetaCritNullWhenMuAtLeastOne() {
        const QJsonObject doc = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=1.2"), QStringLiteral("sp=30")});
        QVERIFY(!doc.isEmpty());
        const QJsonObject crit = doc.value(QStringLiteral("outputs")).toObject().value(QStringLiteral("theta_crit")).toObject();
        QVERIFY(crit.value(QStringLiteral("value")).isNull());
        bool warned = false;
        for (const auto& w : doc.value(QStringLiteral("warnings")).toArray()) {
            QVERIFY(w.toObject().value(QStringLiteral("code")).isString());
            QVERIFY(w.toObject().value(QStringLiteral("message")).isString());
            warned = warned || w.toObject().value(QStringLiteral("parameter")).toString() == u"theta_crit";
        }
        QVERIFY(warned);
    }

    // ---- eval --derivation (INTERFACE.md "Derivation") -----------------------------

    // Every cell of gbt-frontal's derivation evaluates from its expr, over the
    // earlier cells only, to its value; the inputs come first (expr null) and
    // every output is a cell with the output's value.
    void evalDerivation_data() {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("gbt-frontal") << QStringList{QStringLiteral("gbt-frontal")};
        QTest::newRow("gbt-frontal-a1-with-car1") << QStringList{QStringLiteral("gbt-frontal"), QStringLiteral("shape=a1"), QStringLiteral("car2_after=with-car1")};
        QTest::newRow("gbt-pedestrian-range") << QStringList{QStringLiteral("gbt-pedestrian"), QStringLiteral("x=10..20")};
        QTest::newRow("gbt-fall-printed") << QStringList{QStringLiteral("gbt-fall"), QStringLiteral("reading=printed")};
    }
    void evalDerivation() {
        QFETCH(QStringList, args);
        const QJsonObject doc = evalOk(QStringList(args) << QStringLiteral("--derivation"));
        QVERIFY(!doc.isEmpty());
        const QJsonArray cells = doc.value(QStringLiteral("derivation")).toArray();
        QVERIFY(!cells.isEmpty());
        const QJsonObject inputs = doc.value(QStringLiteral("inputs")).toObject();
        std::map<std::string, std::optional<double>> earlier;
        bool pastInputs = false;
        for (const auto& item : cells) {
            const QJsonObject cell = item.toObject();
            const std::string id = cell.value(QStringLiteral("id")).toString().toStdString();
            QVERIFY2(earlier.count(id) == 0, id.c_str());
            for (const char* key : {"symbol", "unit", "name", "source"}) {
                QVERIFY2(cell.value(QLatin1String(key)).isString(), key);
            }
            const QJsonValue value = cell.value(QStringLiteral("value"));
            const std::optional<double> v = value.isDouble() ? std::optional<double>(value.toDouble()) : std::nullopt;
            QVERIFY(value.isDouble() || value.isNull());
            if (cell.value(QStringLiteral("expr")).isNull()) {
                QVERIFY2(!pastInputs, id.c_str());
                QCOMPARE(value.toDouble(), inputs.value(QString::fromStdString(id)).toObject().value(QStringLiteral("value")).toDouble());
            } else {
                pastInputs = true;
                QVERIFY(cell.value(QStringLiteral("tex")).isString());
                const std::string problem = testing::exprProblem(cell.value(QStringLiteral("expr")).toString().toStdString(), v, earlier);
                QVERIFY2(problem.empty(), (id + ": " + problem).c_str());
            }
            earlier[id] = v;
        }
        const QJsonObject outputs = doc.value(QStringLiteral("outputs")).toObject();
        for (auto it = outputs.begin(); it != outputs.end(); ++it) {
            const auto cell = earlier.find(it.key().toStdString());
            QVERIFY2(cell != earlier.end(), qPrintable(it.key()));
            const QJsonValue out = it.value().toObject().value(QStringLiteral("value"));
            QCOMPARE(cell->second.has_value(), out.isDouble());
            QVERIFY(!cell->second || testing::closeTo(*cell->second, out.toDouble(), 1e-9));
        }
        QVERIFY(doc.value(QStringLiteral("derivation_choices")).isArray());
    }

    // The choices taken, each with its reason; errors as without --derivation.
    void evalDerivationChoicesAndErrors() {
        const QJsonObject doc = evalOk({QStringLiteral("gbt-frontal"), QStringLiteral("shape=a1"), QStringLiteral("--derivation")});
        const QJsonArray choices = doc.value(QStringLiteral("derivation_choices")).toArray();
        QCOMPARE(choices.size(), 2);
        QCOMPARE(choices.at(0).toObject().value(QStringLiteral("input")).toString(), QStringLiteral("shape"));
        QCOMPARE(choices.at(0).toObject().value(QStringLiteral("choice")).toString(), QStringLiteral("a1"));
        QVERIFY(!choices.at(0).toObject().value(QStringLiteral("reason")).toString().isEmpty());
        const ProgramRun bad = runCli({QStringLiteral("eval"), QStringLiteral("gbt-frontal"), QStringLiteral("m1=50"), QStringLiteral("--derivation")});
        QCOMPARE(bad.code, 3);
        QVERIFY(!jsonObject(bad.out).contains(QStringLiteral("derivation")));
        const ProgramRun plain = runCli({QStringLiteral("eval"), QStringLiteral("gbt-frontal")});
        QVERIFY(!jsonObject(plain.out).contains(QStringLiteral("derivation")));
        // A form with no derive function yet gives "derivation": null.
        for (const FormSpec& form : forms()) {
            const QJsonObject d = evalOk({QString::fromStdString(form.id), QStringLiteral("--derivation")});
            QCOMPARE(d.value(QStringLiteral("derivation")).isNull(), form.derive == nullptr);
        }
    }

    // ---- batch ---------------------------------------------------------------------

    void batchBadRowInTheMiddle() {
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")},
                          "mu,sp\n0.6,16\n0.6,2\n0.7,20\n");
        QCOMPARE(r.code, 3);
        QVERIFY(!r.err.isEmpty());
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{4});
        const QStringList header = rows[0];
        QCOMPARE(header, words("mu sp theta_min theta_crit v0_min vc0_min v0_max vc0_max error"));
        for (const auto& row : rows) {
            QCOMPARE(row.size(), header.size());
        }
        const int err = column(header, QStringLiteral("error"));
        QVERIFY(rows[1][err].isEmpty());
        QVERIFY(rows[2][err].contains(QStringLiteral("sp = 2")));
        QVERIFY(rows[3][err].isEmpty());
        QVERIFY(rows[2][column(header, QStringLiteral("vc0_min"))].isEmpty());
        // The good rows carry exactly what eval prints.
        const QJsonObject first = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=0.6"), QStringLiteral("sp=16")});
        const QJsonObject last = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=0.7"), QStringLiteral("sp=20")});
        for (const char* id : {"theta_min", "theta_crit", "v0_min", "vc0_min", "v0_max", "vc0_max"}) {
            QVERIFY2(rows[1][column(header, QLatin1String(id))].toDouble() == out(first, id), id);
            QVERIFY2(rows[3][column(header, QLatin1String(id))].toDouble() == out(last, id), id);
        }
        QVERIFY(!hasNonFinite(r.out));
    }

    void batchManyRowsKeepTheirOrder() {
        // 20,000 rows are evaluated in chunks on every core: the output keeps
        // the input's order, every row its own values, and the first failure
        // reported is the first in the file (line 12,003), not the first a
        // thread met.
        QByteArray input = "sp,mu\n";
        for (int i = 0; i < 20000; ++i) {
            const bool bad = i == 12001 || i == 17500 || i == 19999;
            input += bad ? QByteArray("1,0.6\n") : QByteArray::number(10 + i / 1000.0, 'f', 3) + ",0.6\n";
        }
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, input);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("3 of 20000 rows failed; the first, on line 12003"), r.err.constData());
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{20001});
        const int err = column(rows[0], QStringLiteral("error"));
        const int v = column(rows[0], QStringLiteral("v0_min"));
        const auto v0min = [](double sp) { return testing::searleV0MinKmh(sp); };  // eq. (34)
        for (int i = 0; i < 20000; ++i) {
            const auto& row = rows[i + 1];
            const bool bad = i == 12001 || i == 17500 || i == 19999;
            QVERIFY2(row[err].isEmpty() != bad, qPrintable(QString::number(i)));
            if (!bad) {
                QCOMPARE(row[0], QString::number(10 + i / 1000.0, 'f', 3));
                QVERIFY2(std::abs(row[v].toDouble() - v0min(10 + i / 1000.0)) < 1e-9, qPrintable(QString::number(i)));
            }
        }
    }

    void batchAllGood() {
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-analysis")}, "vc0\n50\n60\n");
        QCOMPARE(r.code, 0);
        QVERIFY(r.err.isEmpty());
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{3});
        QCOMPARE(rows[0].first(), QStringLiteral("vc0"));
        QCOMPARE(rows[0].last(), QStringLiteral("error"));
        QCOMPARE(rows[0].size(), qsizetype{1 + 12 + 1});
        QVERIFY(std::abs(rows[1][column(rows[0], QStringLiteral("v0"))].toDouble() - 42.66) < 0.005);
    }

    void batchRanges() {
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")},
                          "sp,mu\n16,0.55..0.65\n16,0.6\n2,0.6\n");
        QCOMPARE(r.code, 3);
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{4});
        const QStringList header = rows[0];
        QCOMPARE(header.size(), qsizetype{2 + 6 * 3 + 1});
        const QStringList outs = words("theta_min theta_crit v0_min vc0_min v0_max vc0_max");
        for (const auto& id : outs) {
            QVERIFY(column(header, id) >= 0);
            QVERIFY2(column(header, id + QStringLiteral("_min")) > column(header, outs.last()), qPrintable(id));
            QVERIFY2(column(header, id + QStringLiteral("_max")) > column(header, outs.last()), qPrintable(id));
        }
        QCOMPARE(header.last(), QStringLiteral("error"));
        const QJsonObject ranged = evalOk({QStringLiteral("throw-searle"), QStringLiteral("mu=0.55..0.65")});
        for (const auto& id : outs) {
            const QByteArray key = id.toLatin1();
            QVERIFY(rows[1][column(header, id)].toDouble() == out(ranged, key.constData()));
            QVERIFY(rows[1][column(header, id + QStringLiteral("_min"))].toDouble() == out(ranged, key.constData(), "min"));
            QVERIFY(rows[1][column(header, id + QStringLiteral("_max"))].toDouble() == out(ranged, key.constData(), "max"));
            // An unranged row: the band is the value itself.
            QCOMPARE(rows[2][column(header, id + QStringLiteral("_min"))], rows[2][column(header, id)]);
            QCOMPARE(rows[2][column(header, id + QStringLiteral("_max"))], rows[2][column(header, id)]);
            QVERIFY(rows[3][column(header, id + QStringLiteral("_min"))].isEmpty());
        }
        QVERIFY(rows[1][column(header, QStringLiteral("vc0_min_min"))].toDouble() < rows[1][column(header, QStringLiteral("vc0_min"))].toDouble());
    }

    // throw-reconstruction has outputs vc0, vc0_min and vc0_max: the band columns
    // of vc0 must not duplicate those names.
    void batchBandColumnNamesAreUnique() {
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-reconstruction")}, "mu\n0.55..0.65\n");
        QCOMPARE(r.code, 0);
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{2});
        const QStringList header = rows[0];
        QCOMPARE(QSet<QString>(header.begin(), header.end()).size(), header.size());
        const QJsonObject doc = evalOk({QStringLiteral("throw-reconstruction"), QStringLiteral("mu=0.55..0.65")});
        QVERIFY(rows[1][column(header, QStringLiteral("vc0_min"))].toDouble() == out(doc, "vc0_min"));
        QVERIFY(rows[1][column(header, QStringLiteral("vc0_min_min"))].toDouble() == out(doc, "vc0_min", "min"));
        QVERIFY(rows[1][column(header, QStringLiteral("vc0_band_min"))].toDouble() == out(doc, "vc0", "min"));
        QVERIFY(rows[1][column(header, QStringLiteral("vc0_band_max"))].toDouble() == out(doc, "vc0", "max"));
    }

    void batchEmptyCellTakesDefault() {
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, "mu,sp,h\n,16,\n , ,\n");
        QCOMPARE(r.code, 0);
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{3});
        const QJsonObject defaults = evalOk({QStringLiteral("throw-searle")});
        for (int i : {1, 2}) {
            QVERIFY(rows[i][column(rows[0], QStringLiteral("vc0_min"))].toDouble() == out(defaults, "vc0_min"));
        }
        QCOMPARE(rows[1][0], QString());  // the input cells as given
    }

    void batchQuotingCrlfBomBlankLines() {
        QByteArray input = "\xEF\xBB\xBF\"mu\",sp\r\n\r\n\"0.6\",\"16\"\r\n\"0,6\",16\r\n\"0.6\n\",16\r\n  \r\n\"0.\"\"6\",16\r\n\r\n0.7,20";
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, input);
        QCOMPARE(r.code, 3);
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{6});
        const QStringList header = rows[0];
        QCOMPARE(header.first(), QStringLiteral("mu"));  // no BOM
        const int err = column(header, QStringLiteral("error"));
        QVERIFY(rows[1][err].isEmpty());
        QCOMPARE(rows[2][0], QStringLiteral("0,6"));  // a comma inside quotes, re-quoted on output
        QVERIFY(rows[2][err].contains(QStringLiteral("0,6")));
        QCOMPARE(rows[3][0], QStringLiteral("0.6\n"));  // a newline inside quotes
        QVERIFY(!rows[3][err].isEmpty());
        QCOMPARE(rows[4][0], QStringLiteral("0.\"6"));  // "" is a quote
        QVERIFY(!rows[4][err].isEmpty());
        QVERIFY(rows[5][err].isEmpty());  // the last line has no line end
        QVERIFY(!r.out.contains('\r'));
    }

    void batchFiles() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString in = dir.filePath(QStringLiteral("in.csv"));
        const QString outPath = dir.filePath(QStringLiteral("out dir é.csv"));
        QVERIFY(testing::writeAll(in, "mu,sp\n0.6,16\n0.65,18\n"));
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in,
                           QStringLiteral("--out"), outPath});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.isEmpty());
        QFile result(outPath);
        QVERIFY(result.open(QIODevice::ReadOnly));
        const QByteArray written = result.readAll();
        const ProgramRun piped = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, "mu,sp\n0.6,16\n0.65,18\n");
        QCOMPARE(written, piped.out);
        const ProgramRun fromFile = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in});
        QCOMPARE(fromFile.out, piped.out);
        // The output must never overwrite the input.
        const ProgramRun same = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in,
                              QStringLiteral("--out"), in});
        QCOMPARE(same.code, 2);
        QFile file(in);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), QByteArray("mu,sp\n0.6,16\n0.65,18\n"));
    }

    void batchUsageErrors_data() {
        columns<QStringList, QByteArray>("args", "input");
        const QStringList batch{QStringLiteral("batch"), QStringLiteral("throw-searle")};
        QTest::newRow("unreadable --in") << (batch + QStringList{QStringLiteral("--in"), QStringLiteral("/nonexistent/x.csv")}) << QByteArray();
        QTest::newRow("directory --in") << (batch + QStringList{QStringLiteral("--in"), QDir::tempPath()}) << QByteArray();
        QTest::newRow("unwritable --out") << (batch + QStringList{QStringLiteral("--out"), QStringLiteral("/nonexistent/y.csv")}) << QByteArray("mu\n0.6\n");
        QTest::newRow("unknown header") << batch << QByteArray("mu,theta\n0.6,10\n");
        QTest::newRow("duplicate header") << batch << QByteArray("mu,sp,mu\n0.6,16,0.6\n");
        QTest::newRow("empty header cell") << batch << QByteArray("mu,,sp\n0.6,,16\n");
        QTest::newRow("empty input") << batch << QByteArray();
        QTest::newRow("blank input") << batch << QByteArray("\n\r\n\n");
        QTest::newRow("unknown form") << QStringList{QStringLiteral("batch"), QStringLiteral("nope")} << QByteArray("mu\n0.6\n");
    }
    void batchUsageErrors() {
        QFETCH(QStringList, args);
        QFETCH(QByteArray, input);
        const ProgramRun r = runCli(args, input);
        QCOMPARE(r.code, 2);
        QVERIFY(r.out.isEmpty());  // nothing is written before the header is known good
        QVERIFY(!r.err.isEmpty());
    }

    void batchRowErrors() {
        const QByteArray input = "mu,sp\n0.6\n0.6,16,1\n0.6~0.1,16\nnan,16\n0.6,16\n5,16\n";
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, input);
        QCOMPARE(r.code, 3);
        const auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{7});
        const int err = column(rows[0], QStringLiteral("error"));
        for (int i : {1, 2, 3, 4, 6}) {
            QVERIFY2(!rows[i][err].isEmpty(), qPrintable(QString::number(i)));
            QCOMPARE(rows[i].size(), rows[0].size());
        }
        QVERIFY(rows[3][err].contains(QStringLiteral("--mc")));
        QVERIFY(rows[5][err].isEmpty());
    }

    void batchHostileInput() {
        // A cell over 1 MB: that row fails, the others go on.
        QByteArray input = "mu,sp\n0.6,16\n";
        input += QByteArray(2 * 1024 * 1024, '7') + ",16\n0.6,16\n";
        ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, input);
        QCOMPARE(r.code, 3);
        auto rows = parseCsv(r.out);
        QCOMPARE(rows.size(), qsizetype{4});
        QVERIFY(rows[2].last().contains(QStringLiteral("1 MB")));
        QVERIFY(rows[3].last().isEmpty());
        QVERIFY(r.out.size() < 10000);
        // An unterminated quote swallows the rest of the input into one failing row.
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, "mu\n0.6\n\"0.7\n0.8\n");
        QCOMPARE(r.code, 3);
        QCOMPARE(parseCsv(r.out).size(), qsizetype{3});
        // Binary junk after a good header: never a crash.
        QByteArray junk = "mu,sp\n";
        quint32 state = 12345;
        for (int i = 0; i < 300000; ++i) {
            state = state * 1103515245U + 12345U;
            junk.append(static_cast<char>(state >> 24));
        }
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, junk);
        QVERIFY(r.code == 0 || r.code == 3);
        QVERIFY(!hasNonFinite(r.out));
        // Binary junk as the header.
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, junk.mid(6));
        QCOMPARE(r.code, 2);
        // A header with a huge number of columns.
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, QByteArray(500000, ',') + "\n");
        QCOMPARE(r.code, 2);
    }

    void batchEveryForm() {
        // Header of every input, default values: each form evaluates, as eval does.
        for (const auto& f : forms()) {
            QByteArray input = header(f).toUtf8() + "\n" + QByteArray(static_cast<qsizetype>(f.inputs.size()) - 1, ',') + "\n";
            const ProgramRun r = runCli({QStringLiteral("batch"), QString::fromStdString(f.id)}, input);
            QCOMPARE(r.code, 0);
            const auto rows = parseCsv(r.out);
            QCOMPARE(rows.size(), qsizetype{2});
            QCOMPARE(rows[0].size(), static_cast<qsizetype>(f.inputs.size() + f.outputs.size() + 1));
            const EvalResult expected = evaluate(f, f.defaults());
            for (std::size_t k = 0; k < f.outputs.size(); ++k) {
                const QString cell = rows[1][column(rows[0], QString::fromStdString(f.outputs[k].id))];
                if (const auto value = expected.output(static_cast<int>(k))) {
                    bool ok = false;
                    QVERIFY2(cell.toDouble(&ok) == *value && ok, f.outputs[k].id.c_str());
                } else {
                    QVERIFY(cell.isEmpty());
                }
            }
        }
    }

    void batchManyRows() {
        // 20,000 rows stream through (speed is measured by the benchmark, not here).
        QByteArray input = "mu,sp,h\n";
        for (int i = 0; i < 20000; ++i) {
            input += QByteArray::number(0.4 + (i % 40) * 0.01) + ',' + QByteArray::number(10 + i % 30) + ",1\n";
        }
        const ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, input);
        QCOMPARE(r.code, 0);
        QCOMPARE(r.out.count('\n'), qsizetype{20001});
    }

    // ---- case and report --------------------------------------------------------

    void caseCommand() {
        const QString examples = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/");
        const ProgramRun r = runCli({QStringLiteral("case"), examples + QStringLiteral("batista-fig2.json")});
        QCOMPARE(r.code, 0);
        const QJsonObject doc = jsonObject(r.out);
        QCOMPARE(doc.value(QStringLiteral("format")).toString(), QStringLiteral("crashspeed-case"));
        const QJsonArray calculations = doc.value(QStringLiteral("calculations")).toArray();
        QVERIFY(!calculations.isEmpty());
        // The Fig. 2 case: the analysis form's total throw distance is 16.00 m (paper).
        bool found = false;
        for (const auto& c : calculations) {
            const QJsonObject calc = c.toObject();
            if (calc.value(QStringLiteral("form")).toString() == QLatin1String("throw-analysis")) {
                const double sp = calc.value(QStringLiteral("outputs")).toObject().value(QStringLiteral("sp")).toObject().value(QStringLiteral("value")).toDouble();
                QVERIFY(std::abs(sp - 16.00) <= 0.005);
                found = true;
            }
        }
        QVERIFY(found);
        // A damaged file: exit 2, one sentence on stderr.
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.json"));
        QVERIFY(testing::writeAll(bad, "{\"format\": \"crashspeed-case\", \"version\": 1, \"calculations\": ["));
        const ProgramRun broken = runCli({QStringLiteral("case"), bad});
        QCOMPARE(broken.code, 2);
        QCOMPARE(broken.err.count('\n'), qsizetype{1});
        QCOMPARE(runCli({QStringLiteral("case"), dir.filePath(QStringLiteral("missing.json"))}).code, 2);
    }

    void caseRunsTheKeptUncertainty() {
        // pedestrian.json keeps a Monte Carlo set-up with calculation 2
        // (format version 2): `case` prints its run, the same digits as
        // `eval --mc` with the same distributions, N and seed.
        const QString examples = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/");
        const ProgramRun r = runCli({QStringLiteral("case"), examples + QStringLiteral("pedestrian.json")});
        QCOMPARE(r.code, 0);
        const QJsonObject doc = jsonObject(r.out);
        QCOMPARE(doc.value(QStringLiteral("version")).toInt(), 2);
        const QJsonObject calc = doc.value(QStringLiteral("calculations")).toArray().at(1).toObject();
        QCOMPARE(calc.value(QStringLiteral("monte_carlo")).toObject().value(QStringLiteral("samples")).toInt(), 100000);
        QCOMPARE(calc.value(QStringLiteral("monte_carlo")).toObject().value(QStringLiteral("seed")).toInt(), 2024);
        QCOMPARE(doc.value(QStringLiteral("calculations")).toArray().at(0).toObject().contains(QStringLiteral("monte_carlo")), false);
        const ProgramRun e = runCli({QStringLiteral("eval"), QStringLiteral("throw-reconstruction"), QStringLiteral("mu=0.44..0.6"),
                           QStringLiteral("sp=16~0.3"), QStringLiteral("s0=2~0.3"), QStringLiteral("h=0.95..1.05"),
                           QStringLiteral("theta=tri:10,16,25"), QStringLiteral("p=0"), QStringLiteral("--mc"), QStringLiteral("100000"),
                           QStringLiteral("--seed"), QStringLiteral("2024"), QStringLiteral("--percentile"), QStringLiteral("2.5"),
                           QStringLiteral("--percentile"), QStringLiteral("25"), QStringLiteral("--percentile"), QStringLiteral("75"),
                           QStringLiteral("--percentile"), QStringLiteral("97.5")});
        QCOMPARE(e.code, 0);
        const QJsonObject outputs = jsonObject(e.out).value(QStringLiteral("outputs")).toObject();
        const QJsonObject caseOutputs = calc.value(QStringLiteral("outputs")).toObject();
        for (const char* id : {"v0", "vc0", "vc0_min", "vc0_max", "cv"}) {
            const QJsonObject a = caseOutputs.value(QLatin1String(id)).toObject().value(QStringLiteral("mc")).toObject();
            const QJsonObject b = outputs.value(QLatin1String(id)).toObject().value(QStringLiteral("mc")).toObject();
            QVERIFY2(!a.isEmpty() && a == b, id);
        }
        QCOMPARE(calc.value(QStringLiteral("inputs")).toObject().value(QStringLiteral("theta")).toObject()
                     .value(QStringLiteral("distribution")).toObject().value(QStringLiteral("mode")).toDouble(), 16.0);
    }

    void reportCommand() {
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        const ProgramRun r = runCli({QStringLiteral("report"), QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"),
                           QStringLiteral("-o"), pdf, QStringLiteral("--lang"), QStringLiteral("zh_CN")});
        QCOMPARE(r.code, 0);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(5) == "%PDF-");
        QCOMPARE(runCli({QStringLiteral("report"), QStringLiteral("nope.json"), QStringLiteral("-o"), pdf}).code, 2);
        // OUT.odt: an OpenDocument text file (a zip whose first entry, stored,
        // is its mimetype: ODF 1.2 part 3, 3.3), the same report.
        const QString odt = dir.filePath(QStringLiteral("report.odt"));
        QCOMPARE(runCli({QStringLiteral("report"), QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"),
                      QStringLiteral("-o"), odt, QStringLiteral("--lang"), QStringLiteral("zh_CN")}).code, 0);
        QFile odf(odt);
        QVERIFY(odf.open(QIODevice::ReadOnly));
        const QByteArray head = odf.read(80);
        QVERIFY(head.startsWith("PK"));
        QVERIFY(head.contains("mimetypeapplication/vnd.oasis.opendocument.text"));
        QCOMPARE(runCli({QStringLiteral("report"), QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"),
                      QStringLiteral("-o"), pdf, QStringLiteral("--lang"), QStringLiteral("fr")}).code, 2);
    }

    void reportRefusesItsInput() {
        // report X.json -o X.json replaced the case with a PDF.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString casePath = dir.filePath(QStringLiteral("case.json"));
        QVERIFY(QFile::copy(QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"), casePath));
        const QByteArray original = readAll(casePath);
        QVERIFY(QFile::link(casePath, dir.filePath(QStringLiteral("link.pdf"))));
        QCOMPARE(::link(QFile::encodeName(casePath).constData(), QFile::encodeName(dir.filePath(QStringLiteral("hard.pdf"))).constData()), 0);
        for (const QString& out : {casePath, dir.filePath(QStringLiteral("./case.json")), dir.filePath(QStringLiteral("sub/../case.json")),
                                   dir.filePath(QStringLiteral("link.pdf")), dir.filePath(QStringLiteral("hard.pdf"))}) {
            QDir(dir.path()).mkpath(QStringLiteral("sub"));
            const ProgramRun r = runCli({QStringLiteral("report"), casePath, QStringLiteral("-o"), out});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("is the case file"), r.err.constData());
            QCOMPARE(readAll(casePath), original);
        }
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("link.pdf"))).isSymLink());
        QCOMPARE(namesIn(dir.path()), (QStringList{QStringLiteral("case.json"), QStringLiteral("hard.pdf"), QStringLiteral("link.pdf"),
                                                   QStringLiteral("sub")}));
        // The same through a link for batch: --out a link to --in.
        const QString in = dir.filePath(QStringLiteral("in.csv"));
        QVERIFY(testing::writeAll(in, "mu,sp\n0.6,16\n"));
        QVERIFY(QFile::link(in, dir.filePath(QStringLiteral("in-link.csv"))));
        const ProgramRun b = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in, QStringLiteral("--out"),
                           dir.filePath(QStringLiteral("in-link.csv"))});
        QCOMPARE(b.code, 2);
        QCOMPARE(readAll(in), QByteArray("mu,sp\n0.6,16\n"));
    }

    void reportRefusesPipesAndDevices() {
        // -o naming a FIFO or a device replaced it with a regular file.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString fifo = dir.filePath(QStringLiteral("out.pdf"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        for (const QString& out : {fifo, QStringLiteral("/dev/null"), dir.path()}) {
            const ProgramRun r = runCli({QStringLiteral("report"), QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"),
                               QStringLiteral("-o"), out});
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.startsWith("cannot write the report: cannot write ") &&
                         (r.err.contains("not a regular file") || r.err.contains("folder")),
                     r.err.constData());
            QVERIFY(r.out.isEmpty());
        }
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(fifo).constData(), &st), 0);
        QVERIFY(S_ISFIFO(st.st_mode));
        QCOMPARE(::stat("/dev/null", &st), 0);
        QVERIFY(S_ISCHR(st.st_mode));
        QCOMPARE(namesIn(dir.path()), QStringList{QStringLiteral("out.pdf")});
    }

    void reportOnAFullDiskLeavesNoFile() {
        // The report under a file-size limit of 16 KiB (a full disk to the
        // process): exit 2 with the reason, no output file, no temporary
        // left, and an older report at the same path unchanged.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString example = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json");
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        ProgramRun r = runCli({QStringLiteral("report"), example, QStringLiteral("-o"), pdf}, {}, fileSizeLimit(16 * 1024));
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("File too large") || r.err.contains("space"), r.err.constData());
        QVERIFY(namesIn(dir.path()).isEmpty());
        QVERIFY(testing::writeAll(pdf, "an older report"));
        r = runCli({QStringLiteral("report"), example, QStringLiteral("-o"), pdf}, {}, fileSizeLimit(16 * 1024));
        QCOMPARE(r.code, 2);
        QCOMPARE(readAll(pdf), QByteArray("an older report"));
        QCOMPARE(namesIn(dir.path()), QStringList{QStringLiteral("report.pdf")});
        // Without the limit it is written.
        r = runCli({QStringLiteral("report"), example, QStringLiteral("-o"), pdf});
        QCOMPARE(r.code, 0);
        QVERIFY(readAll(pdf).startsWith("%PDF-"));
        QCOMPARE(namesIn(dir.path()), QStringList{QStringLiteral("report.pdf")});
    }

    void batchOnAFullDiskKeepsTheOldFile() {
        // batch --out streamed into the file it had truncated: a full disk
        // left half a CSV, and the previous one lost.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString in = dir.filePath(QStringLiteral("in.csv"));
        QByteArray rows = "mu,sp\n";
        for (int i = 0; i < 5000; ++i) {
            rows += "0.6," + QByteArray::number(10 + i % 20) + "\n";
        }
        QVERIFY(testing::writeAll(in, rows));
        const QString out = dir.filePath(QStringLiteral("out.csv"));
        QVERIFY(testing::writeAll(out, "the previous results\n"));
        const QStringList args{QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in, QStringLiteral("--out"), out};
        ProgramRun r = runCli(args, {}, fileSizeLimit(64 * 1024));
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("cannot write") && r.err.contains("File too large"), r.err.constData());
        QCOMPARE(readAll(out), QByteArray("the previous results\n"));
        QCOMPARE(namesIn(dir.path()), (QStringList{QStringLiteral("in.csv"), QStringLiteral("out.csv")}));
        // A new file is not left half written either.
        const QString fresh = dir.filePath(QStringLiteral("fresh.csv"));
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in, QStringLiteral("--out"), fresh}, {},
                fileSizeLimit(64 * 1024));
        QCOMPARE(r.code, 2);
        QVERIFY(!QFile::exists(fresh));
        QCOMPARE(namesIn(dir.path()), (QStringList{QStringLiteral("in.csv"), QStringLiteral("out.csv")}));
        // Without the limit: the whole output, as on standard output.
        r = runCli(args);
        QCOMPARE(r.code, 0);
        QCOMPARE(readAll(out), runCli({QStringLiteral("batch"), QStringLiteral("throw-searle")}, rows).out);
        QCOMPARE(namesIn(dir.path()), (QStringList{QStringLiteral("in.csv"), QStringLiteral("out.csv")}));
    }

    void batchToAPipeStreams() {
        // An existing FIFO or device is written as it comes (like standard
        // output), never replaced by a file.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString in = dir.filePath(QStringLiteral("in.csv"));
        QVERIFY(testing::writeAll(in, "mu,sp\n0.6,16\n0.65,18\n"));
        ProgramRun r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in, QStringLiteral("--out"),
                     QStringLiteral("/dev/null")});
        QCOMPARE(r.code, 0);
        const QString fifo = dir.filePath(QStringLiteral("pipe.csv"));
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        QProcess reader;
        reader.start(QStringLiteral("cat"), {fifo});
        QVERIFY(reader.waitForStarted());
        r = runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in, QStringLiteral("--out"), fifo});
        QCOMPARE(r.code, 0);
        QVERIFY(reader.waitForFinished(30000));
        QCOMPARE(reader.readAllStandardOutput(), runCli({QStringLiteral("batch"), QStringLiteral("throw-searle"), QStringLiteral("--in"), in}).out);
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(fifo).constData(), &st), 0);
        QVERIFY(S_ISFIFO(st.st_mode));
    }

    // ---- eval --mc -------------------------------------------------------------

    void monteCarloReproducibleAndRight() {
        // The example: mu and sp uniform, 200,000 samples, seed 1.
        const QStringList args = {QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=0.5..0.7"),
                                  QStringLiteral("sp=15..17"), QStringLiteral("--mc"), QStringLiteral("200000"),
                                  QStringLiteral("--seed"), QStringLiteral("1")};
        const ProgramRun first = runCli(args);
        QCOMPARE(first.code, 0);
        QCOMPARE(runCli(args).out, first.out);  // the same digits on a rerun
        const QJsonObject outputs = jsonObject(first.out).value(QStringLiteral("outputs")).toObject();
        for (const char* id : {"theta_min", "theta_crit", "v0_min", "vc0_min", "v0_max", "vc0_max"}) {
            const QJsonObject mc = outputs.value(QLatin1String(id)).toObject().value(QStringLiteral("mc")).toObject();
            QCOMPARE(mc.value(QStringLiteral("n")).toDouble(), 200000.0);
            QCOMPARE(mc.value(QStringLiteral("failed")).toDouble(), 0.0);
            for (const char* k : {"mean", "sd", "p05", "p50", "p95"}) {
                QVERIFY2(mc.value(QLatin1String(k)).isDouble(), k);
            }
        }
        // Independent: vc0_min of eq. (34), (24) on a 1000 × 1000 grid of the
        // (μ, sP) box gives the distribution; its percentiles must agree within
        // sampling error (≈ 0.02 km/h at n = 200,000; allow 0.1).
        std::vector<double> grid;
        for (int i = 0; i < 1000; ++i) {
            for (int j = 0; j < 1000; ++j) {
                const double mu = 0.5 + 0.2 * (i + 0.5) / 1000, sp = 15 + 2 * (j + 0.5) / 1000;
                const double v0 = std::sqrt(2 * 9.81 * (mu + 0.08) * (sp - 2 - mu) / ((1 + mu * mu) * std::sqrt(1 + 0.0064)));
                grid.push_back(v0 * (1 + 80.0 / 1460) / 0.9 * 3.6);
            }
        }
        std::sort(grid.begin(), grid.end());
        const QJsonObject mc = outputs.value(QStringLiteral("vc0_min")).toObject().value(QStringLiteral("mc")).toObject();
        const std::pair<const char*, double> percentiles[] = {{"p05", 0.05}, {"p50", 0.50}, {"p95", 0.95}};
        for (const auto& [k, q] : percentiles) {
            const double expected = grid[static_cast<std::size_t>(q * static_cast<double>(grid.size() - 1))];
            QVERIFY2(std::abs(mc.value(QLatin1String(k)).toDouble() - expected) < 0.1,
                     qPrintable(QStringLiteral("%1: %2 vs %3").arg(QLatin1String(k)).arg(mc.value(QLatin1String(k)).toDouble()).arg(expected)));
        }
        double mean = 0;
        for (double v : grid) {
            mean += v / static_cast<double>(grid.size());
        }
        QVERIFY(std::abs(mc.value(QStringLiteral("mean")).toDouble() - mean) < 0.05);
    }

    void monteCarloSyntax() {
        // MEAN~SD and tri:, extra percentiles, correlation, a different seed.
        const ProgramRun r = runCli({QStringLiteral("eval"), QStringLiteral("throw-reconstruction"), QStringLiteral("mu=0.6~0.05"),
                           QStringLiteral("sp=16~0.5"), QStringLiteral("theta=tri:10,16,25"), QStringLiteral("--mc"),
                           QStringLiteral("5000"), QStringLiteral("--corr"), QStringLiteral("mu,sp=0.3"),
                           QStringLiteral("--percentile"), QStringLiteral("99")});
        QCOMPARE(r.code, 0);
        const QJsonObject doc = jsonObject(r.out);
        const QJsonObject mu = doc.value(QStringLiteral("inputs")).toObject().value(QStringLiteral("mu")).toObject();
        QCOMPARE(mu.value(QStringLiteral("value")).toDouble(), 0.6);  // the nominal case uses the mean
        QCOMPARE(mu.value(QStringLiteral("distribution")).toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("normal"));
        const QJsonObject mc = doc.value(QStringLiteral("outputs")).toObject().value(QStringLiteral("vc0")).toObject().value(QStringLiteral("mc")).toObject();
        QVERIFY(mc.value(QStringLiteral("p99")).toDouble() > mc.value(QStringLiteral("p95")).toDouble());
        QVERIFY(!hasNonFinite(r.out));
        // Errors: an SD of zero, an inverted triangle, a correlation of a uniform input.
        QCOMPARE(runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=0.6~0"), QStringLiteral("--mc"), QStringLiteral("10")}).code, 3);
        QCOMPARE(runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=tri:0.7,0.6,0.5"), QStringLiteral("--mc"), QStringLiteral("10")}).code, 3);
        QCOMPARE(runCli({QStringLiteral("eval"), QStringLiteral("throw-searle"), QStringLiteral("mu=0.5..0.7"), QStringLiteral("sp=15..17"),
                      QStringLiteral("--mc"), QStringLiteral("10"), QStringLiteral("--corr"), QStringLiteral("mu,sp=0.5")}).code, 2);
    }
};

QTEST_APPLESS_MAIN(TestCli)
#include "test_cli.moc"
