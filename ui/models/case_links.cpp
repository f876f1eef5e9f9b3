#include "models/case_links.h"

#include "casefile/case_chain.h"
#include "casefile/case_text.h"
#include "models/core_text.h"
#include "registry.h"

#include <QCoreApplication>
#include <QStringList>

namespace crashspeed::ui {
namespace {

// The texts' translation context.
struct CaseLinks {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::CaseLinks)
};

const FormSpec* formOf(const casefile::Case& c, int index) {
    if (index < 0 || index >= static_cast<int>(c.calculations.size())) {
        return nullptr;
    }
    return findForm(c.calculations[static_cast<std::size_t>(index)].formId.toStdString());
}

QString outputSymbol(const casefile::Case& c, const casefile::InputLink& link) {
    const FormSpec* form = formOf(c, link.calculation);
    const int o = form != nullptr ? form->outputIndex(link.output.toStdString()) : -1;
    return o >= 0 ? displaySymbol(form->outputs[static_cast<std::size_t>(o)]) : link.output;
}

} // namespace

QString calculationName(const casefile::Case& c, int index) {
    const FormSpec* form = formOf(c, index);
    const casefile::Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    const QString name = !calc.label.isEmpty() ? calc.label : (form != nullptr ? formShortTitle(*form) : calc.formId);
    return CaseLinks::tr("Calculation %1 (%2)").arg(index + 1).arg(name);
}

std::vector<LinkCandidate> linkCandidates(const casefile::Case& c, int downstream, const InputSpec& input) {
    std::vector<LinkCandidate> out;
    if (input.isChoice()) {
        return out;
    }
    for (int k = 0; k < static_cast<int>(c.calculations.size()); ++k) {
        const FormSpec* form = formOf(c, k);
        if (form == nullptr || !casefile::mayLink(c, downstream, k)) {
            continue;
        }
        const casefile::CalculationOutcome outcome = casefile::evaluateInCase(c, k);
        for (std::size_t o = 0; o < form->outputs.size(); ++o) {
            const OutputSpec& spec = form->outputs[o];
            if (spec.unit != input.unit) {
                continue;
            }
            const auto value = outcome.ok() ? outcome.result.nominal.output(static_cast<int>(o)) : std::nullopt;
            const QString unit = unitText(spec.unit);
            const QString shown = value ? QStringLiteral("%1 %2").arg(casefile::roundedResult(*value, spec.unit), unit).trimmed()
                                        : QStringLiteral("—");
            LinkCandidate candidate;
            candidate.link = casefile::InputLink{k, QString::fromStdString(spec.id)};
            candidate.text = QStringLiteral("%1: %2 — %3%4 = %5")
                                 .arg(calculationName(c, k), displaySymbol(spec), coreText(spec.name),
                                      unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(unit), shown);
            out.push_back(std::move(candidate));
        }
    }
    return out;
}

QString linkSourceText(const casefile::Case& c, const casefile::InputLink& link) {
    return CaseLinks::tr("= %1 of calculation %2").arg(outputSymbol(c, link)).arg(link.calculation + 1);
}

QString linkedFieldReason(const casefile::Case& c, const casefile::InputLink& link) {
    return CaseLinks::tr("Follows %1 of calculation %2, with its band; “Unlink” to type a value instead.")
        .arg(outputSymbol(c, link)).arg(link.calculation + 1);
}

std::vector<LinkedInput> inputsLinkedTo(const casefile::Case& c, int index) {
    std::vector<LinkedInput> out;
    for (int k = 0; k < static_cast<int>(c.calculations.size()); ++k) {
        for (const auto& e : c.calculations[static_cast<std::size_t>(k)].inputs) {
            if (e.link && e.link->calculation == index) {
                out.push_back({k, e.parameter});
            }
        }
    }
    return out;
}

QString linkedInputsText(const casefile::Case& c, int index) {
    QStringList lines;
    for (const LinkedInput& in : inputsLinkedTo(c, index)) {
        const FormSpec* form = formOf(c, in.calculation);
        const int i = form != nullptr ? form->inputIndex(in.parameter.toStdString()) : -1;
        const QString symbol = i >= 0 ? inputShortName(form->inputs[static_cast<std::size_t>(i)]) : in.parameter;
        lines << CaseLinks::tr("%1 takes %2 from calculation %3").arg(calculationName(c, in.calculation), symbol).arg(index + 1);
    }
    return lines.join(QLatin1Char('\n'));
}

casefile::InputEntry unlinkedEntry(const casefile::InputEntry& entry) {
    if (!entry.link) {
        return entry;
    }
    if (entry.min != entry.max) {
        return casefile::InputEntry::range(entry.parameter, entry.min, entry.max, entry.basis);
    }
    return casefile::InputEntry::number(entry.parameter, entry.value, entry.basis);
}

std::optional<casefile::InputLink> linkAfterRemoval(const casefile::InputLink& link, int removed) {
    if (link.calculation == removed) {
        return std::nullopt;
    }
    casefile::InputLink after = link;
    if (after.calculation > removed) {
        --after.calculation;
    }
    return after;
}

std::vector<casefile::Calculation> calculationsWithout(const casefile::Case& c, int index) {
    std::vector<casefile::Calculation> out = c.calculations;
    out.erase(out.begin() + index);
    for (auto& calc : out) {
        for (auto& e : calc.inputs) {
            if (!e.link) {
                continue;
            }
            const auto link = linkAfterRemoval(*e.link, index);
            if (link) {
                e.link = link;
            } else {
                e = unlinkedEntry(e);
            }
        }
    }
    return out;
}

} // namespace crashspeed::ui
