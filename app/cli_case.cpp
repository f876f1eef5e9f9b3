#include "cli_case.h"

#include "cli_commands.h"
#include "cli_json.h"
#include "cli_montecarlo.h"

#include "casefile/case_chain.h"
#include "casefile/case_eval.h"
#include "casefile/case_io.h"
#include "casefile/case_json.h"
#include "casefile/case_text.h"
#include "report/report.h"

#include <QDir>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <cstring>

namespace crashspeed::cli {
namespace {

bool isHelp(const QString& a) { return a == QLatin1String("-h") || a == QLatin1String("--help"); }

void printText(const char* text) {
    std::fputs(text, stdout);
    std::fflush(stdout);
}

// Opens the case; on failure prints the problem (stdout JSON, stderr sentence).
std::optional<casefile::ReadResult> openCase(const QString& path, bool jsonError) {
    casefile::ReadResult r = casefile::loadCase(path);
    if (r.ok()) {
        return r;
    }
    if (jsonError) {
        QJsonObject error;
        error[QStringLiteral("code")] = QStringLiteral("invalid-case-file");
        error[QStringLiteral("pointer")] = r.error.pointer;  // RFC 6901; "" is the whole document
        error[QStringLiteral("message")] = qs(oneLine(r.error.text().toStdString()));
        QJsonObject o;
        o[QStringLiteral("file")] = path;
        o[QStringLiteral("error")] = error;
        printJson(QJsonDocument(o));
    }
    printError("cannot open the case file: " + r.error.text().toStdString());
    return std::nullopt;
}

} // namespace

int runCaseCommand(const QStringList& args) {
    if (args.size() == 1 && isHelp(args[0])) {
        printText("Usage: crashspeed-cli case CASE.json\n"
                  "Opens a case file, recomputes every calculation and prints the results as JSON:\n"
                  "{\"file\", \"format\", \"version\", \"case_number\", \"sha256\", \"calculations\": [...], \"warnings\": [...]},\n"
                  "each calculation in the shape of `crashspeed-cli eval` (plus \"index\" and \"label\"); a calculation that keeps\n"
                  "an uncertainty set-up also carries its Monte Carlo run, as `eval --mc` prints it.\n"
                  "Exit status: 0 success; 2 the file is not a valid case file; 3 a calculation has no result.\n");
        return kExitOk;
    }
    if (args.size() != 1 || args[0].startsWith(QLatin1Char('-'))) {
        printError("case takes one case file: crashspeed-cli case CASE.json (see crashspeed-cli case --help)");
        return kExitUsage;
    }
    const auto opened = openCase(args[0], true);
    if (!opened) {
        return kExitUsage;
    }
    const casefile::Case& c = *opened->value;
    QJsonObject o;
    o[QStringLiteral("file")] = args[0];
    o[QStringLiteral("format")] = QString::fromLatin1(casefile::kFormatName);
    o[QStringLiteral("version")] = casefile::formatVersionFor(c);
    o[QStringLiteral("case_number")] = c.metadata.caseNumber;
    o[QStringLiteral("sha256")] = casefile::canonicalSha256(c);
    QJsonArray calculations;
    bool failed = false;
    // In chain order: every calculation after those it takes inputs from.
    for (const int index : casefile::chainOrder(c)) {
        const auto i = static_cast<std::size_t>(index);
        const casefile::Calculation& calc = c.calculations[i];
        const casefile::CalculationOutcome outcome = casefile::evaluateInCase(c, index);
        QJsonObject one;
        if (!outcome.ok()) {
            failed = true;
            one = errorJson(calc.formId.toStdString(), *outcome.result.nominal.error);
        } else {
            one = evalJson(*outcome.form, outcome.values, outcome.result, false);
            // The inputs also carry their basis (取值依据).
            QJsonObject inputs = one[QStringLiteral("inputs")].toObject();
            for (const auto& e : calc.inputs) {
                QJsonObject in = inputs[e.parameter].toObject();
                in[QStringLiteral("basis")] = e.basis.kind == casefile::Basis::Kind::None
                                                  ? QJsonValue(QJsonValue::Null)
                                                  : QJsonValue(casefile::basisText(e.basis, casefile::Language::English));
                if (e.link) {
                    // Its value, min and max are the upstream output's (evalJson).
                    in[QStringLiteral("link")] = QJsonObject{{QStringLiteral("calculation"), e.link->calculation + 1},
                                                             {QStringLiteral("output"), e.link->output}};
                }
                inputs[e.parameter] = in;
            }
            one[QStringLiteral("inputs")] = inputs;
            // A kept uncertainty set-up: its run, in the shape of eval --mc.
            if (calc.uncertainty) {
                // Through its chain: the upstream inputs are drawn with each sample.
                const MonteCarloSetup setup = casefile::monteCarloSetup(*calc.uncertainty, *outcome.form, outcome.values);
                const MonteCarloResult mc = casefile::runUncertainty(c, index).value_or(MonteCarloResult{});
                if (mc.error) {
                    failed = true;
                    one[QStringLiteral("monte_carlo")] = QJsonObject{
                        {QStringLiteral("error"), errorJson(calc.formId.toStdString(), *mc.error)[QStringLiteral("error")]}};
                } else {
                    addMonteCarloResult(*outcome.form, setup, mc, one);
                }
            }
        }
        one[QStringLiteral("index")] = static_cast<int>(i + 1);
        one[QStringLiteral("label")] = calc.label;
        calculations.append(one);
    }
    o[QStringLiteral("calculations")] = calculations;
    QJsonArray warnings;
    for (const auto& w : opened->warnings) {
        warnings.append(qs(oneLine(w.toStdString())));
    }
    o[QStringLiteral("warnings")] = warnings;
    if (!printJson(QJsonDocument(o))) {
        printError("cannot write to standard output");
        return kExitUsage;
    }
    return failed ? kExitDomain : kExitOk;
}

int runReportCommand(const QStringList& args) {
    QString input;
    QString output;
    QString lang = QStringLiteral("en");
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (isHelp(a)) {
            printText("Usage: crashspeed-cli report CASE.json -o OUT.pdf|OUT.odt [--lang en|zh_CN]\n"
                      "Writes the speed identification report (GB/T 33195-2016 4.2.6) of a case file as PDF,\n"
                      "or as an OpenDocument text file for a word processor when OUT ends in .odt.\n"
                      "OUT appears only when the whole report is written (a failure, e.g. a full disk, leaves\n"
                      "what was there before); it must not be the case file, nor a pipe, a device or a folder.\n"
                      "Exit status: 0 success; 2 bad command line, invalid case file or unwritable output.\n");
            return kExitOk;
        }
        if (a == QLatin1String("-o") || a == QLatin1String("--output") || a == QLatin1String("--lang")) {
            if (i + 1 >= args.size()) {
                printError(a.toStdString() + " needs a value (see crashspeed-cli report --help)");
                return kExitUsage;
            }
            (a == QLatin1String("--lang") ? lang : output) = args[++i];
        } else if (a.startsWith(QLatin1String("--lang="))) {
            lang = a.mid(7);
        } else if (a.startsWith(QLatin1String("-o")) && a.size() > 2) {
            output = a.mid(2);
        } else if (a.startsWith(QLatin1Char('-'))) {
            printError("unknown option \"" + a.left(40).toStdString() + "\" (see crashspeed-cli report --help)");
            return kExitUsage;
        } else if (input.isEmpty()) {
            input = a;
        } else {
            printError("report takes one case file, got also \"" + a.left(40).toStdString() + "\"");
            return kExitUsage;
        }
    }
    if (input.isEmpty() || output.isEmpty()) {
        printError("usage: crashspeed-cli report CASE.json -o OUT.pdf|OUT.odt [--lang en|zh_CN]");
        return kExitUsage;
    }
    const auto language = casefile::languageFromCode(lang);
    if (!language) {
        printError("unknown language \"" + lang.left(20).toStdString() + "\": use en or zh_CN");
        return kExitUsage;
    }
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        printError("internal error: the report needs a QGuiApplication (see makeCliApplication)");
        return kExitUsage;
    }
    // The report would replace the case (directly, or through a link to it).
    if (sameFile(output, input)) {
        printError("the output " + output.toStdString() + " is the case file " + input.toStdString() +
                   " itself: writing the report would replace the case; choose another output file");
        return kExitUsage;
    }
    const auto opened = openCase(input, false);
    if (!opened) {
        return kExitUsage;
    }
    for (const auto& w : opened->warnings) {
        printError("warning: " + w.toStdString());
    }
    report::ReportOptions options;
    options.language = *language;
    const report::ReportResult r = report::writeReport(*opened->value, output, options);  // by the suffix
    if (!r.ok) {
        printError("cannot write the report: " + r.error.toStdString());
        return kExitUsage;
    }
    return kExitOk;
}

std::unique_ptr<QCoreApplication> makeCliApplication(int& argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "report") == 0) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
            qputenv("QT_QPA_PLATFORM", "offscreen");
        }
        return std::make_unique<QGuiApplication>(argc, argv);
    }
    return std::make_unique<QCoreApplication>(argc, argv);
}

} // namespace crashspeed::cli
