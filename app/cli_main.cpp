// crashspeed-cli: the headless command-line tool (INTERFACE.md "crashspeed-cli").
#include "cli_case.h"
#include "cli_commands.h"

#include "git_version.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>
#include <string>

namespace {

using namespace crashspeed::cli;

const char* const kOverview =
    "Vehicle speed reconstruction for road traffic accidents, without a GUI.\n"
    "\n"
    "Commands:\n"
    "  list                                   every form, as JSON\n"
    "  tables                                 Annex B tables B.1-B.5, as JSON\n"
    "  eval FORM [NAME=VALUE ...]             one evaluation, JSON on stdout\n"
    "  batch FORM [--in F.csv] [--out F.csv]  CSV in (stdin), CSV out (stdout)\n"
    "  case CASE.json                         every calculation of a case file, as JSON\n"
    "  report CASE.json -o OUT.pdf|OUT.odt [--lang en|zh_CN]\n"
    "                                         the speed identification report (PDF or .odt)\n"
    "  help [COMMAND]                         this text, or a command's options\n"
    "\n"
    "Values: a C-locale number (0.6, -3, 1e3), a range LO..HI (the nominal value\n"
    "is the midpoint; every output then also gets its min and max), or a choice\n"
    "word. Parameters not given take their defaults.\n"
    "\n"
    "Exit status: 0 success; 2 usage (unknown form or parameter, malformed value,\n"
    "unknown choice, unreadable file, bad command line); 3 domain (input outside\n"
    "its valid range, no physical solution; batch: one or more rows failed).";

void print(std::FILE* stream, const QString& text) {
    QByteArray bytes = text.toUtf8();
    const QStringList args = QCoreApplication::arguments();
    if (!args.isEmpty() && bytes.startsWith("Usage: ")) {
        // Usage: crashspeed-cli ..., whatever path the program was started by.
        const QByteArray program = args.first().toUtf8();
        if (bytes.mid(7).startsWith(program)) {
            bytes.replace(7, program.size(), "crashspeed-cli");
        }
    }
    if (!bytes.endsWith('\n')) {
        bytes.append('\n');
    }
    std::fwrite(bytes.constData(), 1, static_cast<std::size_t>(bytes.size()), stream);
    std::fflush(stream);
}

QString versionText() {
    return QStringLiteral("crashspeed-cli %1 (%2)")
        .arg(QStringLiteral(CRASHSPEED_VERSION), QStringLiteral(CRASHSPEED_GIT_COMMIT));
}

QCommandLineOption helpOption() {
    return QCommandLineOption({QStringLiteral("h"), QStringLiteral("help")},
                              QStringLiteral("Show this help."));
}

// A parser for one command; its first positional argument is the command itself.
void setUpCommand(QCommandLineParser& parser, const QString& command, const QString& description) {
    parser.setApplicationDescription(description);
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    parser.addOption(helpOption());
    parser.addPositionalArgument(command, QStringLiteral("The command."), command);
}

int commandLineError(const QString& command, const QString& problem) {
    QString sentence = problem;
    if (sentence.endsWith(QLatin1Char('.'))) {
        sentence.chop(1);
    }
    const std::string text = (sentence + (command.isEmpty() ? QStringLiteral(" (see crashspeed-cli --help)")
                                                  : QStringLiteral(" (see crashspeed-cli %1 --help)").arg(command)))
                                 .toStdString();
    if (command == QLatin1String("eval")) {
        return evalUsageError(QString(), text);
    }
    printError(text);
    return kExitUsage;
}

int runCommand(const QString& program, const QString& command, const QStringList& rest,
               bool helpOnly) {
    if (command == QLatin1String("case") || command == QLatin1String("report")) {
        const QStringList arguments = helpOnly ? QStringList{QStringLiteral("--help")} : rest;
        return command == QLatin1String("case") ? runCaseCommand(arguments) : runReportCommand(arguments);
    }
    QCommandLineParser parser;
    QStringList args{program, command};
    args += rest;
    if (command == QLatin1String("list")) {
        setUpCommand(parser, command, QStringLiteral("Prints every form (inputs with units, defaults and valid ranges; outputs) as a JSON array."));
    } else if (command == QLatin1String("tables")) {
        setUpCommand(parser, command, QStringLiteral("Prints the GB/T 33195-2016 Annex B tables B.1-B.5 as a JSON array."));
    } else if (command == QLatin1String("eval")) {
        setUpCommand(parser, command, QStringLiteral(
            "Evaluates one form and prints the result as JSON on stdout.\n"
            "NAME=VALUE sets a parameter: a number, a range LO..HI, or a choice word;\n"
            "parameters not given take their defaults. On an error, stdout holds\n"
            "{\"form\", \"error\": {\"code\", \"parameter\", \"message\"}} and stderr one sentence."));
        parser.addPositionalArgument(QStringLiteral("FORM"), QStringLiteral("Form id (see crashspeed-cli list)."));
        parser.addPositionalArgument(QStringLiteral("NAME=VALUE"), QStringLiteral("Parameter values."),
                                     QStringLiteral("[NAME=VALUE ...]"));
        parser.addOption(QCommandLineOption(QStringLiteral("steps"),
                                            QStringLiteral("Also print the intermediate quantities (\"steps\").")));
        parser.addOption(QCommandLineOption(QStringLiteral("derivation"),
                                            QStringLiteral("Also print the calculation as cells (\"derivation\"): id, symbol, unit, value,\n"
                                                           "expr over earlier cells, tex, name, source; and the choices taken.")));
        parser.addOption(QCommandLineOption(QStringLiteral("mc"),
                                            QStringLiteral("Monte Carlo with N samples: LO..HI is sampled uniformly, MEAN~SD from a normal\n"
                                                           "distribution truncated to the valid range, tri:MIN,MODE,MAX triangularly;\n"
                                                           "every output then carries \"mc\": n, failed, mean, sd, p05, p50, p95."),
                                            QStringLiteral("N")));
        parser.addOption(QCommandLineOption(QStringLiteral("seed"),
                                            QStringLiteral("Seed of the Monte Carlo generator (default 1): the same N, seed and inputs give the same digits."),
                                            QStringLiteral("S")));
        parser.addOption(QCommandLineOption(QStringLiteral("corr"),
                                            QStringLiteral("Correlation of two normal (MEAN~SD) inputs, e.g. --corr mu,sp=0.5; repeatable."),
                                            QStringLiteral("A,B=R")));
        parser.addOption(QCommandLineOption(QStringLiteral("percentile"),
                                            QStringLiteral("An extra percentile (0-100) for --mc, e.g. --percentile 99; repeatable."),
                                            QStringLiteral("P")));
    } else if (command == QLatin1String("batch")) {
        setUpCommand(parser, command, QStringLiteral(
            "Evaluates one form for every row of a CSV file.\n"
            "Input: a header row of parameter ids (any subset, any order), then one case\n"
            "a row; an empty cell takes the default. Output: the input columns, every\n"
            "output id, then (when any cell holds a range LO..HI) ID_min and ID_max for\n"
            "every output (ID_band_min/ID_band_max where ID_min is itself an output id),\n"
            "and last an error column. Exit 3 when one or more rows failed."));
        parser.addPositionalArgument(QStringLiteral("FORM"), QStringLiteral("Form id (see crashspeed-cli list)."));
        parser.addOption(QCommandLineOption(QStringLiteral("in"),
                                            QStringLiteral("Read the cases from this CSV file (default: standard input)."),
                                            QStringLiteral("F.csv")));
        parser.addOption(QCommandLineOption(QStringLiteral("out"),
                                            QStringLiteral("Write the results to this CSV file (default: standard output)."),
                                            QStringLiteral("F.csv")));
    } else {
        printError("unknown command \"" + command.left(40).toStdString() +
                   "\": the commands are list, tables, eval, batch, case, report (see crashspeed-cli --help)");
        return kExitUsage;
    }
    if (helpOnly) {
        print(stdout, parser.helpText());
        return kExitOk;
    }
    if (!parser.parse(args)) {
        return commandLineError(command, parser.errorText());
    }
    if (parser.isSet(QStringLiteral("help"))) {
        print(stdout, parser.helpText());
        return kExitOk;
    }
    QStringList positional = parser.positionalArguments();
    positional.removeFirst();  // the command

    if (command == QLatin1String("list") || command == QLatin1String("tables")) {
        if (!positional.isEmpty()) {
            return commandLineError(command, QStringLiteral("%1 takes no arguments, got \"%2\"")
                                                 .arg(command, positional.first().left(40)));
        }
        return command == QLatin1String("list") ? runList() : runTables();
    }
    if (command == QLatin1String("eval")) {
        EvalRequest request;
        if (parser.isSet(QStringLiteral("mc"))) {
            bool ok = false;
            const qulonglong n = parser.value(QStringLiteral("mc")).toULongLong(&ok);
            if (!ok || n == 0 || n > 100000000ULL) {
                return evalUsageError(positional.value(0), "--mc takes a number of samples from 1 to 100000000, not \"" +
                                                               parser.value(QStringLiteral("mc")).left(40).toStdString() + "\"");
            }
            request.mc.samples = n;
        }
        if (parser.isSet(QStringLiteral("seed"))) {
            bool ok = false;
            const qulonglong seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
            if (!ok || seed > (1ULL << 53) || request.mc.samples == 0) {
                return evalUsageError(positional.value(0), request.mc.samples == 0
                                                               ? std::string("--seed needs --mc N")
                                                               : "--seed takes a whole number from 0 to 2^53, not \"" +
                                                                     parser.value(QStringLiteral("seed")).left(40).toStdString() + "\"");
            }
            request.mc.seed = seed;
        }
        for (const QString& corr : parser.values(QStringLiteral("corr"))) {
            request.mc.correlations.push_back(corr.toStdString());
        }
        for (const QString& p : parser.values(QStringLiteral("percentile"))) {
            bool ok = false;
            const double value = p.toDouble(&ok);
            if (!ok || !(value >= 0 && value <= 100)) {
                return evalUsageError(positional.value(0), "--percentile takes a number from 0 to 100, not \"" + p.left(40).toStdString() + "\"");
            }
            request.mc.extraPercentiles.push_back(value);
        }
        if (request.mc.samples == 0 && (!request.mc.correlations.empty() || !request.mc.extraPercentiles.empty())) {
            return evalUsageError(positional.value(0), "--corr and --percentile need --mc N");
        }
        request.form = positional.value(0);
        request.assignments = positional.mid(1);
        request.steps = parser.isSet(QStringLiteral("steps"));
        request.derivation = parser.isSet(QStringLiteral("derivation"));
        return runEval(request);
    }
    // batch
    if (positional.isEmpty()) {
        return commandLineError(command, QStringLiteral("batch needs a form id"));
    }
    if (positional.size() > 1) {
        return commandLineError(command, QStringLiteral("batch takes one form id, got also \"%1\"")
                                             .arg(positional.at(1).left(40)));
    }
    const QStringList ins = parser.values(QStringLiteral("in"));
    const QStringList outs = parser.values(QStringLiteral("out"));
    if (ins.size() > 1 || outs.size() > 1) {
        return commandLineError(command, QStringLiteral("--in and --out may each be given once"));
    }
    BatchRequest request;
    request.form = positional.first();
    request.inPath = ins.value(0);
    request.outPath = outs.value(0);
    return runBatch(request);
}

} // namespace

int main(int argc, char* argv[]) {
    const auto app = makeCliApplication(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("crashspeed-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CRASHSPEED_VERSION));

    const QStringList args = QCoreApplication::arguments();
    QCommandLineParser parser;
    parser.setApplicationDescription(QString::fromUtf8(kOverview));
    parser.setOptionsAfterPositionalArgumentsMode(QCommandLineParser::ParseAsPositionalArguments);
    parser.addOption(helpOption());
    const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                     QStringLiteral("Show the version and the git commit."));
    parser.addOption(version);
    parser.addPositionalArgument(QStringLiteral("command"),
                                 QStringLiteral("list, tables, eval, batch, case, report or help."),
                                 QStringLiteral("COMMAND [ARGS ...]"));
    if (!parser.parse(args)) {
        return commandLineError(QString(), parser.errorText());
    }
    if (parser.isSet(version)) {
        print(stdout, versionText());
        return kExitOk;
    }
    const QStringList positional = parser.positionalArguments();
    const QString program = args.value(0, QStringLiteral("crashspeed-cli"));
    if (parser.isSet(QStringLiteral("help"))) {
        if (positional.isEmpty()) {
            print(stdout, parser.helpText());
            return kExitOk;
        }
        return runCommand(program, positional.first(), {}, true);
    }
    if (positional.isEmpty()) {
        print(stderr, parser.helpText());
        return kExitUsage;
    }
    const QString& command = positional.first();
    if (command == QLatin1String("help")) {
        if (positional.size() < 2) {
            print(stdout, parser.helpText());
            return kExitOk;
        }
        return runCommand(program, positional.at(1), {}, true);
    }
    return runCommand(program, command, positional.mid(1), false);
}
