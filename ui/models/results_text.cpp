#include "models/results_text.h"

#include "models/core_text.h"
#include "models/message_texts.h"
#include "models/number_format.h"

#include <QCoreApplication>

namespace crashspeed::ui {
namespace {

struct ResultsText {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::ResultsText)
};

} // namespace

QString resultsText(const FormModel& model) {
    const FormSpec& form = model.form();
    QStringList lines;
    lines << formTitle(form) << formReference(form) << QString();
    lines << ResultsText::tr("Inputs");
    for (int i = 0; i < model.inputCount(); ++i) {
        const InputSpec& spec = model.spec(i);
        const InputState& state = model.input(i);
        if (!model.isUsed(i)) {
            continue;  // as the report: what the choices leave unused is left out
        }
        QString value;
        if (spec.isChoice()) {
            value = coreText(spec.choices[static_cast<std::size_t>(state.choice)].label);
        } else if (!state.valid()) {
            value = ResultsText::tr("invalid: %1").arg(model.problemMessage(i));
        } else if (state.value.ranged()) {
            value = QStringLiteral("%1 %2").arg(rangeText(formatInput(*state.value.lo), formatInput(*state.value.hi)), unitText(spec.unit));
        } else {
            value = QStringLiteral("%1 %2").arg(formatInput(state.value.value), unitText(spec.unit));
        }
        lines << QStringLiteral("  %1\t%2\t%3").arg(displaySymbol(spec), value.trimmed(), coreText(spec.name));
    }
    lines << QString() << ResultsText::tr("Results");
    const auto& evaluation = model.evaluation();
    if (!evaluation.ok()) {
        lines << QStringLiteral("  ") + model.evaluationProblem();
    } else {
        const auto& r = evaluation.result;
        for (std::size_t o = 0; o < form.outputs.size(); ++o) {
            const OutputSpec& out = form.outputs[o];
            QString line = QStringLiteral("  %1\t%2 %3").arg(displaySymbol(out), formatResult(r.nominal.output(static_cast<int>(o)), out.unit), unitText(out.unit));
            if (r.hasBands() && r.bands[o]) {
                line += QStringLiteral("\t[%1]").arg(rangeText(formatResult(r.bands[o]->min, out.unit), formatResult(r.bands[o]->max, out.unit)));
            }
            lines << line.trimmed().prepend(QStringLiteral("  ")) + QStringLiteral("\t") + coreText(out.name);
        }
    }
    for (const auto& [title, items] : {std::pair{ResultsText::tr("Basis of the coefficients"), basisTexts(model)},
                                       std::pair{ResultsText::tr("Warnings"), warningTexts(model)}}) {
        if (!items.isEmpty()) {
            lines << QString() << title;
            for (const auto& item : items) {
                lines << QStringLiteral("  - ") + item;
            }
        }
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

} // namespace crashspeed::ui
