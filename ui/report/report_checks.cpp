#include "report/report_checks.h"

#include "report/report_labels.h"
#include "report/report_language.h"

#include "casefile/input_use.h"
#include "casefile/case_chain.h"
#include "casefile/derivation_text.h"

#include "derivation.h"

namespace crashspeed::report {

ExportCheck exportCheck(const casefile::Case& c, casefile::Language lang) {
    const CoreTextLanguage coreTexts(lang);
    ExportCheck check;
    check.opinionDrafted = c.metadata.opinion.trimmed().isEmpty();
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        const casefile::Calculation& calc = c.calculations[i];
        const casefile::CalculationOutcome out = casefile::evaluateInCase(c, static_cast<int>(i));
        const QString which = calc.label.trimmed().isEmpty()
                                  ? label("check.calculation", lang).arg(i + 1)
                                  : label("check.calculationLabel", lang).arg(QString::number(i + 1), calc.label.trimmed());
        if (out.form == nullptr) {
            continue;  // never for a validated case
        }
        if (!out.ok()) {
            check.notCurrent << which + QStringLiteral(": ") +
                                    label("noResult", lang).arg(casefile::messageText(*out.result.nominal.error, out.form, lang));
        }
        for (const QString& difference : casefile::compareWithRecorded(calc, static_cast<int>(i), out)) {
            check.notCurrent << difference;
        }
        std::vector<double> nominal;
        for (const InputValue& v : out.values) {
            nominal.push_back(v.value);
        }
        const std::vector<casefile::InputUse> use = casefile::inputUse(*out.form, nominal);
        for (std::size_t k = 0; k < out.form->inputs.size(); ++k) {
            const InputSpec& spec = out.form->inputs[k];
            const casefile::InputEntry* e = calc.input(QString::fromStdString(spec.id));
            // A linked input's basis is its link (the calculation and output it is taken from).
            if (e == nullptr || e->link || e->basis.kind != casefile::Basis::Kind::None || !spec.used || !use[k].used) {
                continue;
            }
            const QString symbol = casefile::inputSymbol(spec);
            const QString name = casefile::coreText(spec.name, lang);
            check.inputsWithoutBasis << which + QStringLiteral(": ") +
                                            (symbol.isEmpty() ? name : QStringLiteral("%1 (%2)").arg(symbol, name));
        }
    }
    return check;
}

} // namespace crashspeed::report
