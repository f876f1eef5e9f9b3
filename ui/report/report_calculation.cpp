// One calculation of the report's analysis (分析说明): its principle and
// formulas, the inputs it uses with their bases, the derivation (推论过程)
// with the case's numbers put in, the results with their bands, the
// warnings and errata, its chart and its Monte Carlo run.
#include "report/report_builder.h"

#include "report/report_formula.h"
#include "report/report_labels.h"
#include "report/report_symbol.h"
#include "report/report_text.h"

#include "casefile/input_use.h"
#include "casefile/derivation_text.h"

#include "errata.h"

#include <QLocale>

#include <algorithm>
#include <set>

namespace crashspeed::report::detail {

using casefile::Language;

namespace {

// "一" … "九十九", for the parts of the analysis: （一）, （二）, …
QString chineseNumber(int n) {
    static const QString digits = QStringLiteral("〇一二三四五六七八九");
    if (n < 10) {
        return digits.mid(n, 1);
    }
    const QString tens = n / 10 == 1 ? QString() : digits.mid(n / 10, 1);
    return tens + QStringLiteral("十") + (n % 10 == 0 ? QString() : digits.mid(n % 10, 1));
}

} // namespace

QString Builder::partHeading(int part, const QString& title) const {
    const QString number = lang == Language::Chinese ? QStringLiteral("（%1）").arg(chineseNumber(part))
                                                     : QStringLiteral("4.%1 ").arg(part);
    return QStringLiteral("<h3>%1%2</h3>").arg(number, title);
}

bool Builder::inputShown(std::size_t i, const InputSpec& spec) const {
    // The panel's rule (casefile/input_use.h): an input the chosen options leave out is not printed.
    const int k = outcomes[i].form->inputIndex(spec.id);
    return spec.used && (k < 0 || casefile::inputUse(c.calculations[i], *outcomes[i].form)[static_cast<std::size_t>(k)].used);
}

void Builder::calculation(QString& h, std::size_t i, int& figure) {
    const casefile::Calculation& calc = c.calculations[i];
    const casefile::CalculationOutcome& out = outcomes[i];
    const FormSpec* form = out.form;
    QString title = esc(L("calculation").arg(QString::number(i + 1),
                                             form != nullptr ? casefile::formTitle(*form, lang) : isolated(calc.formId)));
    if (!calc.label.isEmpty()) {
        title += QStringLiteral(" — ") + para(calc.label);
    }
    h += partHeading(static_cast<int>(i) + 2, title);
    if (form == nullptr) {
        return;
    }
    chainLine(h, i);
    // The principle in a sentence, and the formulas in the source's notation.
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L("principle")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("principleSentence").arg(casefile::formReference(*form, lang), casefile::formTitle(*form, lang))));
    chainPrinciple(h, i);
    if (i < derivations.size() && derivations[i].ok()) {
        for (const DerivationCell* cell : casefile::formulaBoxCells(*form, derivations[i])) {
            h += QStringLiteral("<p align=\"center\">%1</p>").arg(formula(casefile::formulaBoxTex(derivations[i], *cell)));
        }
    }
    if (!form->notes.empty()) {
        h += QStringLiteral("<ul>");
        for (const char* note : form->notes) {
            h += QStringLiteral("<li>%1</li>").arg(esc(casefile::coreText(note, lang)));
        }
        h += QStringLiteral("</ul>");
    }
    inputsTable(h, i);
    if (!out.ok()) {
        h += QStringLiteral("<p><b>%1</b></p>")
                 .arg(esc(L("noResult").arg(casefile::messageText(*out.result.nominal.error, form, lang))));
    } else {
        derivationPart(h, i);
        resultsTable(h, i);
    }
    warningsAndErrata(h, i);
    if (!calc.notes.trimmed().isEmpty()) {
        h += QStringLiteral("<p><b>%1:</b> %2</p>").arg(esc(L("calcNotes")), para(calc.notes));
    }
    if (i < charts.size() && charts[i].valid()) {
        ++figure;
        const ChartData& data = charts[i];
        QStringList ys;
        for (const int k : data.outputs) {
            ys << symbolHtml(form->outputs[static_cast<std::size_t>(k)]);
        }
        const InputSpec& x = form->inputs[static_cast<std::size_t>(data.input)];
        h += QStringLiteral("<p align=\"center\">%1<br/><small>%2</small></p>")
                 .arg(img(QStringLiteral("report://chart/%1").arg(i), bodyWidth * 0.8, kChartPixels))
                 .arg(esc(L("chart")).arg(QString::number(figure), ys.join(QStringLiteral(", ")), symbolHtml(x)));
    }
    if (calc.uncertainty) {
        uncertaintySection(h, i, figure);
    }
}

void Builder::inputsTable(QString& h, std::size_t i) const {
    const casefile::Calculation& calc = c.calculations[i];
    const FormSpec& form = *outcomes[i].form;
    bool anyRange = false;
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L("inputs")));
    h += tableStart() + headerRow({L("symbol"), L("quantity"), L("value"), L("unit"), L("basis")}, {10, 27, 16, 8, 39});
    for (const auto& spec : form.inputs) {
        const casefile::InputEntry* e = calc.input(qs(spec.id));
        if (e == nullptr || !inputShown(i, spec)) {
            continue;
        }
        anyRange = anyRange || e->kind == casefile::InputEntry::Kind::Range;
        QString value, basis;
        if (e->link) {
            // Its link is its basis; its value the upstream output's.
            value = linkedValue(*e);
            basis = linkedBasis(*e);
        } else {
            basis = para(casefile::basisText(*e, lang));
            if (e->kind == casefile::InputEntry::Kind::Choice) {
                // The option in words, not its id.
                const int k = spec.choiceIndex(e->choice.toStdString());
                value = esc(k >= 0 ? casefile::coreText(spec.choices[static_cast<std::size_t>(k)].label, lang) : isolated(e->choice));
            } else {
                value = esc(casefile::inputValueText(*e, &spec, lang, false));
            }
        }
        h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td></tr>")
                 .arg(symbolHtml(spec), esc(casefile::coreText(spec.name, lang)), value, esc(casefile::unitText(spec.unit)), basis);
    }
    h += QStringLiteral("</table>");
    if (anyRange) {
        h += QStringLiteral("<p><small>%1</small></p>").arg(esc(L("rangeNote")));
    }
}

void Builder::derivationPart(QString& h, std::size_t i) {
    const FormSpec& form = *outcomes[i].form;
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L("derivation")));
    if (i >= derivations.size() || !derivations[i].ok() || !derivations[i].defects.empty()) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("noDerivation")));
        return;
    }
    const Derivation& d = derivations[i];
    for (const QString& choice : casefile::derivationChoicesText(d, lang)) {
        h += QStringLiteral("<p>%1</p>").arg(esc(choice));
    }
    int step = 0;
    chainSteps(h, i, step);
    for (const DerivationCell& cell : d.cells) {
        if (cell.isInput()) {
            continue;
        }
        const auto band = casefile::outputBand(form, cell, outcomes[i].result.bands);
        // The name and the source, once (a name may cite its equation), and
        // the sources' "ERRATA B1" as a reader writes it.
        const QString name = casefile::coreText(cell.name, lang);
        const QString source = casefile::referenceText(cell.source, lang);
        QString caption = source.isEmpty() || name.contains(source) ? name : casefile::derivationCaption(cell, lang);
        caption.replace(QLatin1String("ERRATA "), lang == Language::Chinese ? QStringLiteral("勘误 ") : QStringLiteral("erratum "));
        h += QStringLiteral("<p class=\"step\">%1. %2</p>").arg(++step).arg(esc(caption));
        h += QStringLiteral("<p class=\"formula\">%1</p>").arg(formula(casefile::derivationLineTex(form, d, cell, band, lang)));
    }
}

void Builder::resultsTable(QString& h, std::size_t i) const {
    const FormSpec& form = *outcomes[i].form;
    const BandedResult& result = outcomes[i].result;
    const bool bands = result.hasBands();
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L("results")));
    QStringList head{L("symbol"), L("quantity"), L("result")};
    if (bands) {
        head << L("range");
    }
    h += tableStart() + headerRow(head, bands ? std::vector<int>{10, 45, 20, 25} : std::vector<int>{10, 60, 30});
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        const OutputSpec& o = form.outputs[k];
        const auto v = result.nominal.output(static_cast<int>(k));
        const QString unit = o.unit.empty() ? QString() : QStringLiteral(" ") + esc(casefile::unitText(o.unit));
        QString value = v ? casefile::roundedResult(*v, o.unit) + unit : L("none");
        if (o.unit == "km/h") {
            value = QStringLiteral("<b>%1</b>").arg(value);
        }
        h += QStringLiteral("<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td>")
                 .arg(symbolHtml(o), esc(casefile::coreText(o.name, lang)), value);
        if (bands) {
            const auto& b = k < result.bands.size() ? result.bands[k] : std::nullopt;
            // A band whose ends round alike is the value itself.
            const bool wide = b && casefile::roundedResult(b->min, o.unit) != casefile::roundedResult(b->max, o.unit);
            h += QStringLiteral("<td align=\"right\">%1</td>").arg(wide ? esc(casefile::bandText(*b, o.unit, lang)) : value);
        }
        h += QStringLiteral("</tr>");
    }
    h += QStringLiteral("</table>");
}

void Builder::warningsAndErrata(QString& h, std::size_t i) const {
    const FormSpec& form = *outcomes[i].form;
    const auto& warnings = outcomes[i].result.nominal.warnings;
    if (!warnings.empty()) {
        h += QStringLiteral("<h4>%1</h4><ul>").arg(esc(L("warnings")));
        for (const auto& w : warnings) {
            h += QStringLiteral("<li>%1</li>").arg(esc(casefile::messageText(w, &form, lang)));
        }
        h += QStringLiteral("</ul>");
    }
    if (!form.errata.empty()) {
        h += QStringLiteral("<h4>%1</h4><ul>").arg(esc(L("errata")));
        for (const auto& id : form.errata) {
            if (const Erratum* e = findErratum(id)) {
                // In the reader's notation: √(…), not the program's sqrt(…).
                QString text = casefile::erratumText(*e, lang);
                text.replace(QLatin1String("sqrt("), QStringLiteral("√("));
                h += QStringLiteral("<li>%1</li>").arg(esc(text));
            }
        }
        h += QStringLiteral("</ul>");
    }
}

} // namespace crashspeed::report::detail
