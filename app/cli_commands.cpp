// The commands of crashspeed-cli but batch (cli_batch.cpp): list, tables,
// eval; and what every command shares (exit codes, errors on stderr).
#include "cli_commands.h"

#include "cli_inputs.h"
#include "cli_json.h"

#include "band.h"
#include "derivation.h"
#include "registry.h"

#include <QFile>
#include <QFileInfo>

#include <cstdio>
#include <string_view>

#ifdef Q_OS_UNIX
#include <sys/stat.h>
#endif

namespace crashspeed::cli {

bool sameFile(const QString& a, const QString& b) {
#ifdef Q_OS_UNIX
    struct stat sa {};
    struct stat sb {};
    if (::stat(QFile::encodeName(a).constData(), &sa) == 0 && ::stat(QFile::encodeName(b).constData(), &sb) == 0) {
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    }
#endif
    const QString ca = QFileInfo(a).canonicalFilePath();
    return !ca.isEmpty() && ca == QFileInfo(b).canonicalFilePath();
}

void printError(const std::string& message) {
    const std::string line = oneLine(message) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
    std::fflush(stderr);
}

int exitCodeFor(const std::string& errorCode) {
    if (errorCode == code::unknownForm || errorCode == code::unknownParameter ||
        errorCode == code::invalidNumber || errorCode == code::invalidChoice ||
        errorCode == kUsageCode) {
        return kExitUsage;
    }
    return kExitDomain;  // out-of-range, no-solution, anything else from the core
}

int runList() { return printJson(QJsonDocument(formsJson())) ? kExitOk : kExitUsage; }

int runTables() { return printJson(QJsonDocument(tablesJson())) ? kExitOk : kExitUsage; }

// ---- eval ------------------------------------------------------------------

namespace {

int evalFailure(std::string_view formId, const Message& error) {
    printJson(QJsonDocument(errorJson(formId, error)));
    printError(error.english());
    return exitCodeFor(error.code);
}

} // namespace

int evalUsageError(const QString& form, const std::string& message) {
    return evalFailure(utf8(form), makeMessage(kUsageCode, "", "%1", {message}));
}

int runEval(const EvalRequest& request) {
    if (request.form.isEmpty()) {
        return evalUsageError(
            QString(), "eval needs a form id: crashspeed-cli eval FORM [NAME=VALUE ...] (see crashspeed-cli list)");
    }
    const std::string formId = utf8(request.form);
    const FormSpec* form = findForm(formId);
    if (form == nullptr) {
        return evalFailure(formId, unknownFormMessage(formId));
    }
    std::vector<InputValue> values;
    values.reserve(form->inputs.size());
    for (const auto& input : form->inputs) {
        values.push_back(InputValue::fixed(input.defaultValue));
    }
    const bool monteCarlo = request.mc.samples > 0;
    std::vector<Distribution> distributions;
    for (const auto& input : form->inputs) {
        distributions.push_back(Distribution::fixed(input.defaultValue));
    }
    std::vector<std::string> given(form->inputs.size());
    std::vector<bool> isGiven(form->inputs.size(), false);
    for (const QString& assignment : request.assignments) {
        const std::string text = utf8(assignment);
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0) {
            return evalFailure(formId, makeMessage(kUsageCode, "",
                                                   "\"%1\" is not of the form NAME=VALUE: write for example mu=0.6 or mu=0.55..0.65",
                                                   {excerpt(text)}));
        }
        const std::string name = text.substr(0, eq);
        const std::string_view value = std::string_view(text).substr(eq + 1);
        const int index = form->inputIndex(name);
        if (index < 0) {
            return evalFailure(formId, unknownParameterMessage(*form, name));
        }
        const auto i = static_cast<std::size_t>(index);
        if (isGiven[i]) {
            return evalFailure(formId, makeMessage(kUsageCode, name,
                                                   "%1 is given twice (%1=%2 and %1=%3): give each parameter at most once",
                                                   {name, excerpt(given[i]), excerpt(value)}));
        }
        isGiven[i] = true;
        given[i] = std::string(value);
        if (monteCarlo) {
            McParsed sampled = parseMcValue(form->inputs[i], value);
            if (sampled.error) {
                return evalFailure(formId, *sampled.error);
            }
            distributions[i] = *sampled.distribution;
            values[i] = *sampled.value;
            continue;
        }
        ParsedValue parsed = parseValue(form->inputs[i], value);
        if (parsed.error) {
            return evalFailure(formId, *parsed.error);
        }
        if (!parsed.value) {
            return evalFailure(formId, makeMessage(code::invalidNumber, name, "%1 = \"%2\" could not be read",
                                                   {name, excerpt(value)}));
        }
        values[i] = *parsed.value;
    }
    const BandedResult result = evaluateWithBands(*form, values, request.steps);
    if (!result.nominal.ok()) {
        return evalFailure(formId, *result.nominal.error);
    }
    QJsonObject document = evalJson(*form, values, result, request.steps);
    if (request.derivation) {  // at the nominal values (a range's midpoint)
        std::vector<double> nominal;
        nominal.reserve(values.size());
        for (const auto& value : values) {
            nominal.push_back(value.value);
        }
        addDerivation(*form, derive(*form, nominal), document);
    }
    if (monteCarlo) {
        if (auto problem = addMonteCarlo(*form, distributions, request.mc, document)) {
            return evalFailure(formId, *problem);
        }
    }
    return printJson(QJsonDocument(document)) ? kExitOk : kExitUsage;
}


} // namespace crashspeed::cli
