#include "casefile/case_eval.h"

#include "casefile/case_text.h"
#include "registry.h"

#include <QCoreApplication>

#include <cmath>

namespace crashspeed::casefile {
namespace {
struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};

bool agree(double a, double b) {
    const double scale = std::max(std::abs(a), std::abs(b));
    return std::abs(a - b) <= std::max(1e-12, 1e-9 * scale);
}

QString shown(const std::optional<double>& v, const std::string& unit) {
    if (!v) {
        return Text::tr("undefined");
    }
    return unit.empty() ? exactNumber(*v) : exactNumber(*v) + QLatin1Char(' ') + unitText(unit);
}
} // namespace

std::vector<InputValue> inputValues(const Calculation& calculation, const FormSpec& form) {
    std::vector<InputValue> values;
    values.reserve(form.inputs.size());
    for (const auto& spec : form.inputs) {
        const InputEntry* entry = calculation.input(QString::fromStdString(spec.id));
        if (entry == nullptr) {
            values.push_back(InputValue::fixed(spec.defaultValue));
            continue;
        }
        switch (entry->kind) {
        case InputEntry::Kind::Value: values.push_back(InputValue::fixed(entry->value)); break;
        case InputEntry::Kind::Range: values.push_back(InputValue::range(entry->min, entry->max)); break;
        case InputEntry::Kind::Choice: {
            const int index = spec.choiceIndex(entry->choice.toStdString());
            values.push_back(InputValue::fixed(index >= 0 ? index : spec.defaultValue));
            break;
        }
        }
    }
    return values;
}

CalculationOutcome evaluateCalculation(const Calculation& calculation, bool wantSteps) {
    CalculationOutcome out;
    out.form = findForm(calculation.formId.toStdString());
    if (out.form == nullptr) {
        out.result.nominal.fail(makeMessage(code::unknownForm, "", "unknown form \"%1\"",
                                            {calculation.formId.toStdString()}));
        return out;
    }
    out.values = inputValues(calculation, *out.form);
    out.result = evaluateWithBands(*out.form, out.values, wantSteps);
    return out;
}

MonteCarloSetup monteCarloSetup(const Uncertainty& uncertainty, const FormSpec& form,
                                const std::vector<InputValue>& values, int threads) {
    MonteCarloSetup setup;
    setup.inputs.reserve(form.inputs.size());
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const UncertainInput* in = uncertainty.input(QString::fromStdString(form.inputs[i].id));
        setup.inputs.push_back(in != nullptr ? in->distribution()
                                             : Distribution::fixed(i < values.size() ? values[i].value : form.inputs[i].defaultValue));
    }
    for (const auto& c : uncertainty.correlations) {
        setup.correlations.push_back(
            {form.inputIndex(c.first.toStdString()), form.inputIndex(c.second.toStdString()), c.r});
    }
    setup.samples = static_cast<std::uint64_t>(uncertainty.samples);
    setup.seed = static_cast<std::uint64_t>(uncertainty.seed);
    setup.percentiles = uncertainty.percentiles;
    setup.threads = threads;
    return setup;
}

std::optional<MonteCarloResult> runUncertainty(const Calculation& calculation, int threads,
                                               const std::function<bool(double)>& progress) {
    const FormSpec* form = findForm(calculation.formId.toStdString());
    if (form == nullptr || !calculation.uncertainty) {
        return std::nullopt;
    }
    return runMonteCarlo(*form, monteCarloSetup(*calculation.uncertainty, *form, inputValues(calculation, *form), threads),
                         progress);
}

RecordedResults recordResults(const CalculationOutcome& outcome, const QString& version,
                              const QString& commit) {
    RecordedResults r;
    r.version = version;
    r.commit = commit;
    if (!outcome.ok()) {
        const Message& e = *outcome.result.nominal.error;
        r.errorCode = QString::fromStdString(e.code);
        r.errorMessage = QString::fromStdString(e.english());
        return r;
    }
    const FormSpec& form = *outcome.form;
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        RecordedOutput o;
        o.id = QString::fromStdString(form.outputs[k].id);
        o.value = outcome.result.nominal.output(static_cast<int>(k));
        if (outcome.result.hasBands() && k < outcome.result.bands.size() && outcome.result.bands[k]) {
            o.min = outcome.result.bands[k]->min;
            o.max = outcome.result.bands[k]->max;
        }
        r.outputs.push_back(o);
    }
    return r;
}

QStringList compareWithRecorded(const Calculation& calculation, int index,
                                const CalculationOutcome& today) {
    QStringList out;
    if (!calculation.recorded || today.form == nullptr) {
        return out;
    }
    const RecordedResults& rec = *calculation.recorded;
    const QString who = Text::tr("CrashSpeed %1 (%2)").arg(rec.version, rec.commit);
    const QString where = Text::tr("calculation %1 (%2)").arg(index + 1).arg(calculation.formId);
    if (!rec.errorCode.isEmpty() || !today.ok()) {
        if (rec.errorCode.isEmpty()) {
            out << Text::tr("%1: %2 computed results when the case was saved; today it fails: %3")
                       .arg(where, who, messageText(*today.result.nominal.error, today.form));
        } else if (today.ok()) {
            out << Text::tr("%1: it failed when the case was saved with %2 (%3); today it computes results")
                       .arg(where, who, rec.errorMessage);
        }
        return out;
    }
    const FormSpec& form = *today.form;
    for (const auto& o : rec.outputs) {
        const int k = form.outputIndex(o.id.toStdString());
        if (k < 0) {
            out << Text::tr("%1: the recorded output \"%2\" is no longer computed").arg(where, o.id);
            continue;
        }
        const OutputSpec& spec = form.outputs[static_cast<std::size_t>(k)];
        const auto now = today.result.nominal.output(k);
        const auto differs = [](const std::optional<double>& a, const std::optional<double>& b) {
            return a.has_value() != b.has_value() || (a && !agree(*a, *b));
        };
        if (differs(o.value, now)) {
            out << Text::tr("%1: %2 was %3 with %4, today it is %5")
                       .arg(where, QString::fromStdString(spec.symbol), shown(o.value, spec.unit), who,
                            shown(now, spec.unit));
        }
        std::optional<double> lo;
        std::optional<double> hi;
        if (today.result.hasBands() && static_cast<std::size_t>(k) < today.result.bands.size() &&
            today.result.bands[static_cast<std::size_t>(k)]) {
            lo = today.result.bands[static_cast<std::size_t>(k)]->min;
            hi = today.result.bands[static_cast<std::size_t>(k)]->max;
        }
        if (differs(o.min, lo) || differs(o.max, hi)) {
            const auto band = [&](const std::optional<double>& a, const std::optional<double>& b) {
                return a && b ? QStringLiteral("[%1, %2]").arg(shown(a, spec.unit), shown(b, spec.unit))
                              : Text::tr("no band");
            };
            out << Text::tr("%1: the band of %2 was %3 with %4, today it is %5")
                       .arg(where, QString::fromStdString(spec.symbol), band(o.min, o.max), who, band(lo, hi));
        }
    }
    for (const OutputSpec& output : form.outputs) {
        const QString id = QString::fromStdString(output.id);
        const bool recorded = std::any_of(rec.outputs.begin(), rec.outputs.end(),
                                          [&](const RecordedOutput& o) { return o.id == id; });
        if (!recorded) {
            out << Text::tr("%1: the output \"%2\" was not recorded by %3").arg(where, id, who);
        }
    }
    return out;
}

QString percentilesProblem(const std::vector<double>& percents) {
    if (percents.empty() || static_cast<int>(percents.size()) > limits::kMaxPercentiles) {
        return Text::tr("expected 1 to %1 percentiles, found %2").arg(limits::kMaxPercentiles).arg(percents.size());
    }
    for (double p : percents) {
        if (const auto problem = percentileProblem(p)) {
            return messageText(*problem, nullptr);
        }
    }
    return {};
}

} // namespace crashspeed::casefile
