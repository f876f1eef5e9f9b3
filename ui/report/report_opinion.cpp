#include "report/report_opinion.h"

#include "report/report_labels.h"
#include "report/report_language.h"

#include "casefile/derivation_text.h"

#include <QStringList>

namespace crashspeed::report {

using casefile::Language;

QString draftOpinion(const casefile::Case& c, const std::vector<casefile::CalculationOutcome>& outcomes, Language lang) {
    const bool zh = lang == Language::Chinese;
    QStringList sentences;
    for (std::size_t i = 0; i < outcomes.size() && i < c.calculations.size(); ++i) {
        const casefile::CalculationOutcome& out = outcomes[i];
        if (!out.ok()) {
            continue;
        }
        // The form's opinion outputs (FormSpec::opinionOutputs): the
        // vehicles' speeds, not the intermediate quantities of the steps.
        QStringList speeds;
        for (const int k : out.form->opinionOutputIndices()) {
            const OutputSpec& o = out.form->outputs[static_cast<std::size_t>(k)];
            const auto v = out.result.nominal.output(k);
            if (!v) {
                continue;
            }
            const auto& band = static_cast<std::size_t>(k) < out.result.bands.size() ? out.result.bands[static_cast<std::size_t>(k)]
                                                                                       : std::nullopt;
            // A band whose ends round alike says no more than the value.
            const bool wide = band && casefile::roundedResult(band->min, o.unit) != casefile::roundedResult(band->max, o.unit);
            QString amount = wide ? casefile::bandText(*band, o.unit, lang) : casefile::roundedResult(*v, o.unit);
            if (!wide && !o.unit.empty()) {
                amount += QLatin1Char(' ') + casefile::unitText(o.unit);
            }
            speeds << label("opinion.speed", lang).arg(casefile::coreText(o.name, lang), amount);
        }
        if (speeds.isEmpty()) {
            continue;
        }
        const QString& name = c.calculations[i].label;
        const QString which = name.trimmed().isEmpty() ? casefile::formTitle(*out.form, lang) : name.trimmed();
        sentences << label("opinion.calculation", lang)
                         .arg(QString::number(i + 1), which, speeds.join(zh ? QStringLiteral("；") : QStringLiteral("; ")));
    }
    return sentences.join(zh ? QString() : QStringLiteral(" "));
}

QString draftOpinion(const casefile::Case& c, Language lang) {
    const CoreTextLanguage coreTexts(lang);  // the outputs' names in the language
    return draftOpinion(c, casefile::evaluateCase(c), lang);
}

QString reportOpinion(const casefile::Case& c, const std::vector<casefile::CalculationOutcome>& outcomes, Language lang) {
    return c.metadata.opinion.trimmed().isEmpty() ? draftOpinion(c, outcomes, lang) : c.metadata.opinion;
}

} // namespace crashspeed::report
