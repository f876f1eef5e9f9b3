// Registry wiring: every input a form marks used reaches its evaluate function.
//
// A form's evaluate reads its inputs by the indices of its `enum In`, which
// must follow the order of its descriptor's `.inputs`; nothing in the
// compiler ties the two together. Here, for every form of the registry and
// every input it marks used, changing that input (within its valid range,
// away from the default; a choice to another choice), with the form's
// choices in every combination (some inputs count only with some choices,
// e.g. y10 only with shape a1), changes some output or step. An enum
// shorter or longer than the inputs, or with an extra or a missing entry,
// leaves an input unread and fails here; so does an input that a form never
// reads. (Two used inputs whose places are swapped are both still read: that
// the values mean what the ids say is the work of each form's own suite.)
// The reverse holds too: an input marked unused changes nothing, and an
// evaluate function reads nothing beyond its inputs.
#include "form.h"
#include "registry.h"
#include "test_support.h"

#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

using namespace crashspeed;
using crashspeed::testing::choiceSettings;
using crashspeed::testing::columns;

namespace {

// Values to try for an input set to `current`: for a choice every other
// choice; for a number points between it and either end of the valid range.
std::vector<double> trialValues(const InputSpec& input, double current) {
    std::vector<double> values;
    if (input.isChoice()) {
        for (std::size_t c = 0; c < input.choices.size(); ++c) {
            if (static_cast<double>(c) != current) {
                values.push_back(static_cast<double>(c));
            }
        }
        return values;
    }
    const double candidates[] = {
        current + 0.1 * (input.max - current),      current - 0.1 * (current - input.min),
        current + 0.5 * (input.max - current),      current - 0.5 * (current - input.min),
        input.min + 0.25 * (input.max - input.min), input.min + 0.75 * (input.max - input.min)};
    for (const double v : candidates) {
        if (v != current && input.contains(v) &&
            std::find(values.begin(), values.end(), v) == values.end()) {
            values.push_back(v);
        }
    }
    return values;
}

// The same number, NaN included (a step may be non-finite before form.cpp drops it).
bool same(double a, double b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

bool sameMessage(const Message& a, const Message& b) {
    return a.code == b.code && a.parameter == b.parameter && std::string(a.text) == b.text &&
           a.args == b.args;
}

// Whether two evaluations differ in an output (defined or not, its value) or a step.
bool outputsOrStepsDiffer(const EvalResult& a, const EvalResult& b) {
    if (a.definedMask != b.definedMask) {
        return true;
    }
    for (int i = 0; i < kMaxOutputs; ++i) {
        if (a.defined(i) &&
            !same(a.values[static_cast<std::size_t>(i)], b.values[static_cast<std::size_t>(i)])) {
            return true;
        }
    }
    if (a.steps.size() != b.steps.size()) {
        return true;
    }
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
        const Step& s = a.steps[k];
        const Step& t = b.steps[k];
        if (s.symbol != t.symbol || std::string(s.name) != t.name || !same(s.value, t.value) ||
            s.unit != t.unit || s.kind != t.kind || !sameMessage(s.status, t.status)) {
            return true;
        }
    }
    return false;
}

// Whether two evaluations are the same in everything: outputs, steps, warnings and error.
bool identical(const EvalResult& a, const EvalResult& b) {
    if (outputsOrStepsDiffer(a, b) || a.warnings.size() != b.warnings.size() || a.ok() != b.ok() ||
        (a.error && !sameMessage(*a.error, *b.error))) {
        return false;
    }
    for (std::size_t k = 0; k < a.warnings.size(); ++k) {
        if (!sameMessage(a.warnings[k], b.warnings[k])) {
            return false;
        }
    }
    return true;
}

QString settingText(const FormSpec& form, const std::vector<double>& values) {
    QStringList parts;
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const InputSpec& input = form.inputs[i];
        if (input.isChoice()) {
            parts << QString::fromStdString(input.id + "=" +
                                            input.choices[static_cast<std::size_t>(values[i])].id);
        }
    }
    return parts.isEmpty() ? QStringLiteral("defaults") : parts.join(QLatin1Char(' '));
}

} // namespace

class TestWiring : public QObject {
    Q_OBJECT

  private slots:
    void descriptorIdsAreUnique() {
        std::set<std::string> forms;
        for (const FormSpec& form : crashspeed::forms()) {
            QVERIFY2(forms.insert(form.id).second, form.id.c_str());
            QVERIFY2(form.evaluate != nullptr, form.id.c_str());
            std::set<std::string> inputs, outputs;
            for (const InputSpec& input : form.inputs) {
                QVERIFY2(!input.id.empty() && inputs.insert(input.id).second,
                         (form.id + "." + input.id).c_str());
                std::set<std::string> choices;
                for (const Choice& choice : input.choices) {
                    QVERIFY2(!choice.id.empty() && choices.insert(choice.id).second,
                             (form.id + "." + input.id + "=" + choice.id).c_str());
                }
            }
            for (const OutputSpec& output : form.outputs) {
                QVERIFY2(!output.id.empty() && outputs.insert(output.id).second,
                         (form.id + "." + output.id).c_str());
            }
            // form.cpp hands evaluate at most 32 inputs; the result holds kMaxOutputs.
            QVERIFY2(form.inputs.size() <= 32, form.id.c_str());
            QVERIFY2(form.outputs.size() <= static_cast<std::size_t>(kMaxOutputs), form.id.c_str());
        }
    }

    void usedInputChangesTheResults_data() {
        columns<QString, int>("form", "input");
        for (const FormSpec& form : crashspeed::forms()) {
            for (std::size_t i = 0; i < form.inputs.size(); ++i) {
                if (form.inputs[i].used) {
                    QTest::addRow("%s/%s", form.id.c_str(), form.inputs[i].id.c_str())
                        << QString::fromStdString(form.id) << static_cast<int>(i);
                }
            }
        }
    }
    void usedInputChangesTheResults() {
        QFETCH(QString, form);
        QFETCH(int, input);
        const FormSpec& spec = *findForm(form.toStdString());
        const auto i = static_cast<std::size_t>(input);
        const InputSpec& changed = spec.inputs[i];
        QStringList tried, without;
        bool reached = false;
        for (const auto& setting : choiceSettings(spec)) {
            const EvalResult base = evaluate(spec, setting, true);
            if (!base.ok()) {
                tried << settingText(spec, setting) + QStringLiteral(": no result at the defaults");
                continue;
            }
            bool here = false;
            for (const double value : trialValues(changed, setting[i])) {
                std::vector<double> values = setting;
                values[i] = value;
                const EvalResult r = evaluate(spec, values, true);
                if (r.ok() && outputsOrStepsDiffer(base, r)) {
                    here = true;
                    break;
                }
                tried << QStringLiteral("%1, %2 = %3: %4")
                             .arg(settingText(spec, setting), QString::fromStdString(changed.id))
                             .arg(value, 0, 'g', 17)
                             .arg(r.ok() ? QStringLiteral("the same outputs and steps")
                                         : QString::fromStdString(r.error->english()));
            }
            reached = reached || here;
            if (!here) {
                without << settingText(spec, setting);
            }
        }
        QVERIFY2(reached,
                 qPrintable(QStringLiteral("%1: the used input %2 changes no output or step (%3)")
                                .arg(form, QString::fromStdString(changed.id),
                                     tried.join(QStringLiteral("; ")))));
        if (!without.isEmpty()) {
            // Counts only with some choices (e.g. y10 only with shape a1): said, not failed.
            qInfo("%s: %s has no effect with %s", qPrintable(form), changed.id.c_str(),
                  qPrintable(without.join(QStringLiteral(", "))));
        }
    }

    void unusedInputChangesNothing() {
        int unused = 0;
        for (const FormSpec& form : crashspeed::forms()) {
            for (std::size_t i = 0; i < form.inputs.size(); ++i) {
                if (form.inputs[i].used) {
                    continue;
                }
                ++unused;
                for (const auto& setting : choiceSettings(form)) {
                    const EvalResult base = evaluate(form, setting, true);
                    for (const double value : trialValues(form.inputs[i], setting[i])) {
                        std::vector<double> values = setting;
                        values[i] = value;
                        QVERIFY2(
                            identical(base, evaluate(form, values, true)),
                            qPrintable(QStringLiteral(
                                           "%1: the unused input %2 = %3 changes the result (%4)")
                                           .arg(QString::fromStdString(form.id),
                                                QString::fromStdString(form.inputs[i].id))
                                           .arg(value)
                                           .arg(settingText(form, setting))));
                    }
                }
            }
        }
        QVERIFY(unused > 0); // rows 5 and 12 keep g for a uniform interface
    }

    void evaluateReadsNothingBeyondItsInputs() {
        // form.cpp hands evaluate an array of 32 values of which only the
        // first inputs.size() are set: an `enum In` longer than the inputs
        // would read the rest. Filled here with three different values.
        for (const FormSpec& form : crashspeed::forms()) {
            for (const auto& setting : choiceSettings(form)) {
                std::vector<EvalResult> results;
                for (const double fill : {1.0, -1e6, std::numeric_limits<double>::quiet_NaN()}) {
                    std::array<double, 32> si;
                    si.fill(fill);
                    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
                        si[i] = setting[i] * form.inputs[i].toEvaluation();
                    }
                    EvalResult r;
                    form.evaluate(si.data(), r, true);
                    results.push_back(std::move(r));
                }
                for (std::size_t k = 1; k < results.size(); ++k) {
                    QVERIFY2(identical(results[0], results[k]),
                             qPrintable(QStringLiteral("%1 (%2) reads beyond its %3 inputs")
                                            .arg(QString::fromStdString(form.id),
                                                 settingText(form, setting))
                                            .arg(form.inputs.size())));
                }
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestWiring)
#include "test_wiring.moc"
