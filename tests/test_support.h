// Helpers shared by the test suites: a data table's columns in one statement,
// running a program (crashspeed-cli, pdftotext) and reading what it wrote,
// evaluating a form by parameter ids.
#pragma once

#include "band.h"
#include "form.h"
#include "registry.h"

#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <functional>
#include <limits>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>

namespace crashspeed::testing {

using Overrides = std::map<std::string, double>;

// The sanitizer build runs the same suites about 30 times slower: loops over
// many random cases take fewer there (the dev build runs them all; the
// sanitizers look at memory and undefined behaviour, not at more numbers).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderSanitizer = true;
#else
inline constexpr bool kUnderSanitizer = false;
#endif
// n cases, or a tenth of them (at least 10) under the sanitizers.
constexpr int casesFor(int n) { return kUnderSanitizer ? (n / 10 > 10 ? n / 10 : 10) : n; }

// Declares a data table's columns in one statement, a type for each name in
// order: columns<QString, double>("inputs", "v0") is
// QTest::addColumn<QString>("inputs"); QTest::addColumn<double>("v0");.
template <typename... Types, typename... Names>
void columns(Names... names) {
    static_assert(sizeof...(Types) == sizeof...(Names), "one name for each column type");
    (QTest::addColumn<Types>(names), ...);
}

// Writes a file a test reads or expects to be kept (a damaged case, an older
// report); false when it cannot.
inline bool writeAll(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// What a program did: its exit code (-1 when it did not start, did not
// finish in five minutes, or crashed: a crash is never an answer), what it
// wrote to its standard output and its standard error.
struct ProgramRun {
    int code = -1;
    QByteArray out;
    QByteArray err;
};

// Runs `program` with `args`, `input` on its standard input; `modifier` runs
// in the child before exec (setrlimit, signals).
inline ProgramRun runProgram(const QString& program, const QStringList& args, const QByteArray& input = {},
                             const std::function<void()>& modifier = {}) {
    QProcess process;
    if (modifier) {
        process.setChildProcessModifier(modifier);
    }
    process.start(program, args);
    ProgramRun r;
    if (!process.waitForStarted(30000)) {
        qWarning("%s did not start", qPrintable(program));
        return r;
    }
    if (!input.isEmpty()) {
        process.write(input);
    }
    process.closeWriteChannel();
    if (!process.waitForFinished(300000)) {
        process.kill();
        process.waitForFinished();
        qWarning("%s timed out", qPrintable(program));
        return r;
    }
    r.out = process.readAllStandardOutput();
    r.err = process.readAllStandardError();
    r.code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    return r;
}

// What a tool (pdftotext, pdfimages, unzip) writes to its standard output;
// empty when it fails.
inline QString toolOutput(const QString& program, const QStringList& args) {
    const ProgramRun r = runProgram(program, args);
    return r.code == 0 ? QString::fromUtf8(r.out) : QString();
}

// The text with all white space removed (pdftotext breaks lines and table
// cells).
inline QString squeeze(QString text) {
    static const QRegularExpression space(QStringLiteral("\\s+"));
    return text.remove(space);
}

// pdftotext -raw (text in the order it was painted) of the whole PDF, pages
// separated by form feeds; empty on failure.
inline QString pdfText(const QString& pdf) {
    return toolOutput(QStringLiteral("pdftotext"),
                      {QStringLiteral("-raw"), QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
}

#ifdef CRASHSPEED_CLI
// crashspeed-cli, as a script runs it (the suites that depend on it define
// CRASHSPEED_CLI, its path).
inline ProgramRun runCli(const QStringList& args, const QByteArray& input = {},
                         const std::function<void()>& modifier = {}) {
    return runProgram(QStringLiteral(CRASHSPEED_CLI), args, input, modifier);
}
#endif

inline const FormSpec& formById(const char* id) {
    const FormSpec* form = findForm(id);
    if (form == nullptr) {
        qFatal("form %s missing from the registry", id);
    }
    return *form;
}

// The form's defaults with its choice inputs in every combination of their
// choices (the defaults alone for a form without choices).
inline std::vector<std::vector<double>> choiceSettings(const FormSpec& form) {
    std::vector<std::vector<double>> settings{form.defaults()};
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        if (!form.inputs[i].isChoice()) {
            continue;
        }
        std::vector<std::vector<double>> next;
        for (const auto& setting : settings) {
            for (std::size_t c = 0; c < form.inputs[i].choices.size(); ++c) {
                next.push_back(setting);
                next.back()[i] = static_cast<double>(c);
            }
        }
        settings = std::move(next);
    }
    return settings;
}

// The form's defaults with some inputs replaced (display units).
inline std::vector<double> inputsWith(const FormSpec& form, const Overrides& overrides) {
    std::vector<double> values = form.defaults();
    for (const auto& [id, value] : overrides) {
        const int index = form.inputIndex(id);
        if (index < 0) {
            qFatal("form %s has no input %s", form.id.c_str(), id.c_str());
        }
        values[static_cast<std::size_t>(index)] = value;
    }
    return values;
}

inline EvalResult run(const char* formId, const Overrides& overrides = {}, bool steps = false) {
    const FormSpec& form = formById(formId);
    return evaluate(form, inputsWith(form, overrides), steps);
}

// The value of an output; fails the test when it is undefined.
inline double outputOf(const char* formId, const EvalResult& result, const char* outputId) {
    const int index = formById(formId).outputIndex(outputId);
    if (index < 0) {
        qFatal("form %s has no output %s", formId, outputId);
    }
    const auto value = result.output(index);
    return value ? *value : std::numeric_limits<double>::quiet_NaN();
}

inline const FormSpec& formById(const QString& id) {
    return formById(id.toStdString().c_str());
}

// Values for a form: its defaults, overridden by "id=value id=value ...";
// a choice is given by its choice id ("shape=a1").
inline std::vector<double> inputsFromText(const FormSpec& form, const QString& overrides) {
    std::vector<double> values = form.defaults();
    const QStringList items = overrides.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (const QString& item : items) {
        const QStringList kv = item.split(QLatin1Char('='));
        if (kv.size() != 2) {
            qFatal("bad override %s", qPrintable(item));
        }
        const int index = form.inputIndex(kv[0].toStdString());
        if (index < 0) {
            qFatal("unknown input %s of %s", qPrintable(kv[0]), form.id.c_str());
        }
        const InputSpec& input = form.inputs[static_cast<std::size_t>(index)];
        double& value = values[static_cast<std::size_t>(index)];
        if (input.isChoice()) {
            value = input.choiceIndex(kv[1].toStdString());
            if (value < 0) {
                qFatal("unknown choice %s", qPrintable(item));
            }
        } else {
            bool ok = false;
            value = kv[1].toDouble(&ok);
            if (!ok) {
                qFatal("bad number %s", qPrintable(item));
            }
        }
    }
    return values;
}

inline EvalResult run(const QString& formId, const QString& overrides, bool steps = false) {
    const FormSpec& form = formById(formId);
    return evaluate(form, inputsFromText(form, overrides), steps);
}

inline double outputOf(const QString& formId, const EvalResult& result, const QString& outputId) {
    return outputOf(formId.toStdString().c_str(), result, outputId.toStdString().c_str());
}

// The error and the warnings' codes and parameters, for failure messages.
inline QString describe(const EvalResult& result) {
    QString text;
    if (result.error) {
        text += QStringLiteral("error %1 [%2]: %3; ")
                    .arg(QString::fromStdString(result.error->code), QString::fromStdString(result.error->parameter),
                         QString::fromStdString(result.error->english()));
    }
    for (const auto& w : result.warnings) {
        text += QStringLiteral("warning %1 [%2]; ").arg(QString::fromStdString(w.code), QString::fromStdString(w.parameter));
    }
    return text.isEmpty() ? QStringLiteral("ok") : text;
}

// Eq. (34) of Batista (2008) written out, in km/h, with the defaults of
// throw-searle (mu 0.6, s0 2 m, h 1 m, p 8 %, g 9.81): the minimum launch
// speed v0_min = sqrt(2 g (mu + p)(sp - s0 - mu h) / ((1 + mu²) sqrt(1 + p²))).
inline double searleV0MinKmh(double sp, double mu = 0.6, double s0 = 2, double h = 1, double p = 0.08, double g = 9.81) {
    return 3.6 * std::sqrt(2 * g * (mu + p) * (sp - s0 - mu * h) / ((1 + mu * mu) * std::sqrt(1 + p * p)));
}

// Four standard errors of the sample q-quantile of f(X), X uniform on
// [lo, hi], from n samples, f increasing: sqrt(q (1 − q) / n) × (hi − lo) ×
// f′ at the quantile.
inline double quantileTolerance(const std::function<double(double)>& f, double lo, double hi, double q, double n) {
    const double x = lo + (hi - lo) * q;
    return 4 * std::sqrt(q * (1 - q) / n) * (hi - lo) * (f(x + 1e-4) - f(x - 1e-4)) / 2e-4;
}

} // namespace crashspeed::testing
