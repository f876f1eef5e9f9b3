// The case checked against the format (docs/case-format.md): what the
// reader's types cannot say (forms, parameters, choices, finite numbers,
// Annex B cells, texts, attachments, limits). Saving refuses an invalid
// case; the reader applies the same checks to what it read.
#include "casefile/case_json.h"

#include "casefile/attachment_rule.h"
#include "casefile/case_chain.h"
#include "casefile/case_check.h"
#include "casefile/case_eval.h"
#include "casefile/case_keys.h"
#include "casefile/case_text.h"

#include "annex_b.h"
#include "registry.h"

#include <QSet>

#include <cmath>

namespace crashspeed::casefile {

using detail::Failure;
using detail::Loc;
using detail::Text;
using detail::checkText;
using detail::numberText;
using detail::qs;
using detail::shortQuote;

namespace {


// What an uncertainty set-up means: numeric inputs of the form, each once, in
// the form's order; parameters that make a distribution; correlations
// between two different listed normal inputs. Whether the parameters suit the
// input's valid range is the Monte Carlo run's to say (like an input value
// out of range, it is not a file error).
void validateUncertainty(const Uncertainty& u, const FormSpec& form, const Loc& loc) {
    if (u.samples < limits::kMinSamples || u.samples > limits::kMaxSamples) {
        loc.field(key::samples).fail(Text::tr("expected a whole number from %1 to %2, found %3").arg(limits::kMinSamples).arg(limits::kMaxSamples).arg(u.samples));
    }
    if (u.seed < 1 || u.seed > limits::kMaxSeed) {
        loc.field(key::seed).fail(Text::tr("expected a whole number from %1 to %2, found %3").arg(1).arg(limits::kMaxSeed).arg(u.seed));
    }
    if (const QString problem = percentilesProblem(u.percentiles); !problem.isEmpty()) {
        loc.field(key::percentiles).fail(problem);
    }
    const Loc inLoc = loc.child(key::inputs, QString());
    int previous = -1;
    for (const auto& in : u.inputs) {
        const Loc l = inLoc.child(in.parameter, Text::tr("input %1").arg(in.parameter.left(40)));
        const int index = form.inputIndex(in.parameter.toStdString());
        if (index < 0) {
            l.fail(Text::tr("unknown parameter %1 of form %2").arg(shortQuote(in.parameter), qs(form.id)));
        }
        const InputSpec& spec = form.inputs[static_cast<std::size_t>(index)];
        if (spec.isChoice() || !spec.used) {
            l.fail(spec.isChoice() ? Text::tr("a choice cannot be uncertain") : Text::tr("this form does not use the input"));
        }
        if (index <= previous) {
            l.fail(Text::tr("the inputs are given twice or out of the form's order"));
        }
        previous = index;
        if (!std::isfinite(in.a) || !std::isfinite(in.b) || !std::isfinite(in.c)) {
            l.fail(Text::tr("expected finite numbers"));
        }
        if (in.kind == Distribution::Kind::Fixed) {
            l.fail(Text::tr("a fixed input is not listed (it keeps its value)"));
        }
        if (const auto problem = shapeProblem(in.distribution(), spec.id)) {
            l.fail(messageText(*problem, &form));
        }
    }
    if (static_cast<int>(u.correlations.size()) > limits::kMaxCorrelations) {
        loc.field(key::correlations).fail(Text::tr("expected at most %1 correlations, found %2").arg(limits::kMaxCorrelations).arg(u.correlations.size()));
    }
    QSet<QString> pairs;
    for (std::size_t k = 0; k < u.correlations.size(); ++k) {
        const UncertainCorrelation& c = u.correlations[k];
        const Loc l = loc.field(key::correlations).item(static_cast<int>(k), Text::tr("%1, correlation %2").arg(loc.where).arg(k + 1));
        for (const QString* id : {&c.first, &c.second}) {
            const UncertainInput* in = u.input(*id);
            if (in == nullptr || in->kind != Distribution::Kind::Normal) {
                l.fail(Text::tr("%1 is not a normal input of the set-up: only normal inputs can be correlated").arg(shortQuote(*id)));
            }
        }
        if (c.first == c.second) {
            l.fail(Text::tr("an input cannot be correlated with itself"));
        }
        if (!std::isfinite(c.r) || c.r <= -1 || c.r >= 1) {
            l.field(key::r).fail(Text::tr("expected a correlation strictly between −1 and 1, found %1").arg(numberText(c.r)));
        }
        const QString pair = c.first < c.second ? c.first + QLatin1Char('/') + c.second : c.second + QLatin1Char('/') + c.first;
        if (pairs.contains(pair)) {
            l.fail(Text::tr("the pair %1, %2 is given twice").arg(c.first, c.second));
        }
        pairs.insert(pair);
    }
}

// One link: to another calculation of the case, to an output it has, of the
// input's unit.
void validateLink(const Case& c, const InputLink& link, const InputSpec& input, const Loc& loc) {
    const int n = static_cast<int>(c.calculations.size());
    if (link.calculation < 0 || link.calculation >= n) {
        loc.field(key::calculation).fail(Text::tr("expected a calculation of this case, 1 to %1, found %2").arg(n).arg(link.calculation + 1));
    }
    const Calculation& from = c.calculations[static_cast<std::size_t>(link.calculation)];
    const FormSpec* form = findForm(from.formId.toStdString());
    if (form == nullptr) {
        return;  // its own unknown form is the error
    }
    const int o = form->outputIndex(link.output.toStdString());
    if (o < 0) {
        QStringList ids;
        for (const auto& out : form->outputs) {
            ids << qs(out.id);
        }
        loc.field(key::output).fail(Text::tr("calculation %1 (%2) has no output %3 (its outputs are: %4)")
                                        .arg(link.calculation + 1).arg(from.formId, shortQuote(link.output), ids.join(QStringLiteral(", "))));
    }
    const OutputSpec& out = form->outputs[static_cast<std::size_t>(o)];
    if (out.unit != input.unit) {
        const auto unit = [](const std::string& u) { return u.empty() ? Text::tr("no unit") : unitText(u); };
        loc.field(key::output).fail(Text::tr("%1 of calculation %2 is in %3 but the input is in %4; a link joins quantities of the same unit")
                                        .arg(link.output).arg(link.calculation + 1).arg(unit(out.unit), unit(input.unit)));
    }
}

} // namespace

CaseError validateCase(const Case& c) {
    try {
        const Loc root;
        const Loc meta = root.child(key::metadata, Text::tr("metadata"));
        const Metadata& m = c.metadata;
        checkText(m.caseNumber, meta.field(key::caseNumber), limits::kMaxShortText);
        checkText(m.commissioningParty, meta.field(key::commissioningParty), limits::kMaxShortText);
        checkText(m.institution, meta.field(key::institution), limits::kMaxShortText);
        for (const auto& [value, name] : {std::pair{&m.summary, key::summary}, {&m.materials, key::materials},
                                          {&m.vehicleData, key::vehicleData}, {&m.damage, key::damage},
                                          {&m.opinion, key::opinion}, {&m.notes, key::notes}}) {
            checkText(*value, meta.field(name), limits::kMaxLongText);
        }
        const Loc exLoc = meta.field(key::examiners);
        if (static_cast<int>(m.examiners.size()) > limits::kMaxExaminers) {
            exLoc.fail(Text::tr("expected at most %1 examiners, found %2").arg(limits::kMaxExaminers).arg(m.examiners.size()));
        }
        for (std::size_t i = 0; i < m.examiners.size(); ++i) {
            const Loc l = exLoc.item(static_cast<int>(i), Text::tr("metadata, examiner %1").arg(i + 1));
            checkText(m.examiners[i].name, l.field(key::name), limits::kMaxShortText);
            checkText(m.examiners[i].certificate, l.field(key::certificate), limits::kMaxShortText);
            if (m.examiners[i].name.trimmed().isEmpty()) {
                l.field(key::name).fail(Text::tr("expected the examiner's name"));
            }
        }

        const Loc calcs = root.child(key::calculations, Text::tr("the list of calculations"));
        if (static_cast<int>(c.calculations.size()) > limits::kMaxCalculations) {
            calcs.fail(Text::tr("expected at most %1 calculations, found %2").arg(limits::kMaxCalculations).arg(c.calculations.size()));
        }
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            const Calculation& calc = c.calculations[i];
            const Loc loc = calcs.item(static_cast<int>(i), Text::tr("calculation %1 (%2)").arg(i + 1).arg(calc.formId.left(40)));
            const FormSpec* form = findForm(calc.formId.toStdString());
            if (form == nullptr) {
                loc.field(key::form).fail(Text::tr("unknown form %1").arg(shortQuote(calc.formId)));
            }
            checkText(calc.label, loc.field(key::label), limits::kMaxShortText);
            checkText(calc.notes, loc.field(key::notes), limits::kMaxLongText);
            const Loc inLoc = loc.child(key::inputs, QString());
            QSet<QString> seen;
            for (const auto& e : calc.inputs) {
                const Loc l = inLoc.child(e.parameter, Text::tr("input %1").arg(e.parameter.left(40)));
                const int index = form->inputIndex(e.parameter.toStdString());
                if (index < 0) {
                    l.fail(Text::tr("unknown parameter %1 of form %2").arg(shortQuote(e.parameter), calc.formId));
                }
                if (seen.contains(e.parameter)) {
                    l.fail(Text::tr("the input is given twice"));
                }
                seen.insert(e.parameter);
                const InputSpec& spec = form->inputs[static_cast<std::size_t>(index)];
                if (spec.isChoice()) {
                    QStringList ids;
                    for (const auto& ch : spec.choices) {
                        ids << qs(ch.id);
                    }
                    if (e.kind != InputEntry::Kind::Choice || e.link) {
                        l.fail(Text::tr("expected a choice {\"choice\": …} (one of %1)").arg(ids.join(QStringLiteral(", "))));
                    }
                    if (spec.choiceIndex(e.choice.toStdString()) < 0) {
                        l.field(key::choice).fail(Text::tr("unknown choice %1 (the choices are: %2)")
                                                                   .arg(shortQuote(e.choice), ids.join(QStringLiteral(", "))));
                    }
                } else if (e.link) {
                    validateLink(c, *e.link, spec, l.child(key::link, Text::tr("link")));
                } else if (e.kind == InputEntry::Kind::Choice) {
                    l.fail(Text::tr("expected a number {\"value\": n} or a range {\"min\": a, \"max\": b}, found a choice"));
                } else if (e.kind == InputEntry::Kind::Value) {
                    if (!std::isfinite(e.value)) {
                        l.field(key::value).fail(Text::tr("expected a finite number"));
                    }
                } else {
                    if (!std::isfinite(e.min) || !std::isfinite(e.max)) {
                        l.fail(Text::tr("expected finite numbers for \"min\" and \"max\""));
                    }
                    if (e.min > e.max) {
                        l.fail(Text::tr("expected min ≤ max, found min %1 > max %2")
                                   .arg(QString::fromLatin1(jsonNumber(e.min)), QString::fromLatin1(jsonNumber(e.max))));
                    }
                }
                const Basis& b = e.basis;
                const Loc bl = l.child(key::basis, Text::tr("basis"));
                checkText(b.text, bl, limits::kMaxLongText);
                if (b.kind == Basis::Kind::Text && b.text.trimmed().isEmpty()) {
                    bl.field(key::text).fail(Text::tr("expected the basis as text (use kind \"none\" for no basis)"));
                }
                if (b.kind == Basis::Kind::Annex) {
                    const AnnexTable* table = findAnnexTable(b.table.toStdString());
                    if (table == nullptr) {
                        bl.field(key::table).fail(Text::tr("unknown Annex B table %1 (the tables are B.1 to B.5)").arg(shortQuote(b.table)));
                    }
                    if (b.row < 0 || b.row >= static_cast<int>(table->rows.size())) {
                        bl.field(key::row).fail(Text::tr("table %1 has rows 0 to %2, found %3").arg(b.table).arg(table->rows.size() - 1).arg(b.row));
                    }
                    if (b.column < 0 || b.column >= static_cast<int>(table->columns.size())) {
                        bl.field(key::column).fail(Text::tr("table %1 has columns 0 to %2, found %3").arg(b.table).arg(table->columns.size() - 1).arg(b.column));
                    }
                    const auto& cells = table->rows[static_cast<std::size_t>(b.row)].cells;
                    if (static_cast<std::size_t>(b.column) >= cells.size() || !cells[static_cast<std::size_t>(b.column)]) {
                        bl.fail(Text::tr("table %1 has no value in row %2, column %3").arg(b.table).arg(b.row).arg(b.column));
                    }
                }
            }
            for (const auto& spec : form->inputs) {
                if (!seen.contains(qs(spec.id))) {
                    inLoc.fail(Text::tr("the input \"%1\" (%2) is missing: a case file gives every input of the form")
                                   .arg(qs(spec.id), QString::fromUtf8(spec.name)));
                }
            }
            if (calc.uncertainty) {
                const Loc ul = loc.child(key::uncertainty, Text::tr("uncertainty set-up"));
                validateUncertainty(*calc.uncertainty, *form, ul);
                for (const auto& in : calc.uncertainty->inputs) {
                    if (const InputEntry* e = calc.input(in.parameter); e != nullptr && e->link) {
                        ul.child(key::inputs, QString()).child(in.parameter, Text::tr("input %1").arg(in.parameter.left(40)))
                            .fail(Text::tr("a linked input cannot be uncertain: each sample takes the upstream calculation's output"));
                    }
                }
            }
        }

        // The links together: no cycle (each link alone is checked above).
        if (const auto problem = linkProblem(c)) {
            calcs.fail(messageText(*problem, nullptr));
        }
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            if (const auto n = upstreamOf(c, static_cast<int>(i)).size(); static_cast<int>(n) > limits::kMaxChain) {
                calcs.item(static_cast<int>(i), Text::tr("calculation %1 (%2)").arg(i + 1).arg(c.calculations[i].formId.left(40)))
                    .fail(Text::tr("takes its inputs through a chain of %1 calculations; at most %2 can be chained").arg(n).arg(limits::kMaxChain));
            }
        }

        const Loc atts = root.child(key::attachments, Text::tr("the list of attachments"));
        if (static_cast<int>(c.attachments.size()) > limits::kMaxAttachments) {
            atts.fail(Text::tr("expected at most %1 attachments, found %2").arg(limits::kMaxAttachments).arg(c.attachments.size()));
        }
        for (std::size_t i = 0; i < c.attachments.size(); ++i) {
            const Attachment& a = c.attachments[i];
            const Loc loc = atts.item(static_cast<int>(i), Text::tr("attachment %1 (%2)").arg(i + 1).arg(shortQuote(a.name)));
            // One rule with the dialog that adds attachments (attachment_rule.h).
            if (const QString why = attachmentNameProblem(a.name); !why.isEmpty()) {
                loc.field(key::name).fail(why);
            }
            checkText(a.description, loc.field(key::description), limits::kMaxLongText);
            if (const QString why = attachmentDataProblem(a.data, a.mimeType, a.role); !why.isEmpty()) {
                // The "mime" field is at fault for an unknown type or a scene
                // diagram that is no image; the data for the rest.
                const bool known = QStringList{QStringLiteral("image/png"), QStringLiteral("image/jpeg"), QStringLiteral("text/plain")}.contains(a.mimeType);
                const bool typeAtFault = !a.data.isEmpty() && a.data.size() <= limits::kMaxAttachmentBytes &&
                                         (!known || attachmentDataProblem(a.data, a.mimeType, Attachment::Role::Other).isEmpty());
                loc.field(typeAtFault ? key::mime : key::data).fail(why);
            }
        }
    } catch (const Failure& f) {
        return f.error;
    }
    return {};
}

} // namespace crashspeed::casefile
