// The report's body as HTML, section by section (GB/T 33195-2016 4.2.6):
// the case, the identification process (every calculation, its inputs,
// results, warnings, errata, chart and Monte Carlo run), the technical
// basis, the opinion, the signatures, the attachments and the hash.
#include "report/report_builder.h"

#include "report/report_labels.h"
#include "report/report_text.h"

#include "errata.h"

#include <QCryptographicHash>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace crashspeed::report::detail {

using casefile::Language;

QString Builder::L(const char* key) const { return label(key, lang); }
QString Builder::orNone(const QString& s) const { return s.trimmed().isEmpty() ? L("none") : para(s); }

QString Builder::html() {
    QString h;
    h += QStringLiteral("<html><body>");
    h += QStringLiteral("<h1 align=\"center\">%1</h1>").arg(esc(L("title")));
    h += QStringLiteral("<p align=\"center\">%1</p>").arg(esc(L("subtitle")));
    h += QStringLiteral("<p align=\"center\"><b>%1: %2</b></p>").arg(esc(L("caseNumber")), orNone(c.metadata.caseNumber));
    caseSection(h);
    processSection(h);
    basisSection(h);
    h += QStringLiteral("<h2>%1</h2><p>%2</p>").arg(esc(L("section.opinion")),
                                                   c.metadata.opinion.trimmed().isEmpty() ? esc(L("opinionEmpty")) : para(c.metadata.opinion));
    signatureSection(h);
    attachmentSection(h);
    integritySection(h);
    h += QStringLiteral("</body></html>");
    return h;
}

void Builder::row(QString& h, const char* key, const QString& valueHtml) const {
    h += QStringLiteral("<tr><td width=\"24%\" bgcolor=\"#eeeeee\"><b>%1</b></td><td>%2</td></tr>").arg(esc(L(key)), valueHtml);
}

QString Builder::examinersHtml() const {
    QStringList list;
    for (const auto& e : c.metadata.examiners) {
        list << (e.certificate.isEmpty() ? para(e.name)
                                         : QStringLiteral("%1（%2 %3）").arg(para(e.name), esc(L("certificate")), para(e.certificate)));
    }
    return list.isEmpty() ? L("none") : list.join(QStringLiteral("<br/>"));
}

void Builder::caseSection(QString& h) const {
    const casefile::Metadata& m = c.metadata;
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.case")));
    h += QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"4\" style=\"border-collapse: collapse\">");
    row(h, "caseNumber", orNone(m.caseNumber));
    row(h, "commissioningParty", orNone(m.commissioningParty));
    row(h, "accepted", m.accepted.isValid() ? m.accepted.toString(Qt::ISODate) : L("none"));
    row(h, "institution", orNone(m.institution));
    row(h, "examiners", examinersHtml());
    row(h, "materials", orNone(m.materials));
    row(h, "summary", orNone(m.summary));
    row(h, "vehicleData", orNone(m.vehicleData));
    row(h, "damage", orNone(m.damage));
    if (!m.notes.trimmed().isEmpty()) {
        row(h, "notes", para(m.notes));
    }
    h += QStringLiteral("</table>");
}

QString Builder::tableStart() const {
    return QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\" style=\"border-collapse: collapse\">");
}
QString Builder::headerRow(const QStringList& cells, const std::vector<int>& widths) const {
    QString r = QStringLiteral("<thead><tr>");
    for (qsizetype i = 0; i < cells.size(); ++i) {
        const QString width = static_cast<std::size_t>(i) < widths.size()
                                  ? QStringLiteral(" width=\"%1%\"").arg(widths[static_cast<std::size_t>(i)])
                                  : QString();
        r += QStringLiteral("<th bgcolor=\"#dddddd\" align=\"left\"%1>%2</th>").arg(width, esc(cells[i]));
    }
    return r + QStringLiteral("</tr></thead>");
}

void Builder::processSection(QString& h) {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.process")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("processIntro")));
    h += QStringLiteral("<p><b>%1:</b> CrashSpeed %2 (commit %3)</p>")
             .arg(esc(L("software")), esc(casefile::softwareVersion()), esc(casefile::softwareCommit()));
    int figure = 0;
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        calculation(h, i, figure);
    }
}

void Builder::calculation(QString& h, std::size_t i, int& figure) {
    const casefile::Calculation& calc = c.calculations[i];
    const casefile::CalculationOutcome& out = outcomes[i];
    const FormSpec* form = out.form;
    const QString number = QString::number(i + 1);
    QString title = esc(form != nullptr ? casefile::formTitle(*form, lang) : isolated(calc.formId));
    if (!calc.label.isEmpty()) {
        title += QStringLiteral(" — ") + para(calc.label);
    }
    h += QStringLiteral("<h3>2.%1 %2</h3>").arg(number, title);
    if (form == nullptr) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("noResult").arg(calc.formId)));
        return;
    }
    h += QStringLiteral("<p><b>%1:</b> %2 (<code>%3</code>)<br/><b>%4:</b> %5</p>")
             .arg(esc(L("form")), esc(casefile::formTitle(*form, lang)), esc(calc.formId), esc(L("reference")),
                  esc(casefile::formReference(*form, lang)));
    h += QStringLiteral("<p><b>%1:</b><br/>%2</p>").arg(esc(L("principle")), esc(casefile::coreText(form->formula, lang)));
    if (!form->notes.empty()) {
        h += QStringLiteral("<p><b>%1:</b></p><ul>").arg(esc(L("formNotes")));
        for (const char* note : form->notes) {
            h += QStringLiteral("<li>%1</li>").arg(esc(casefile::coreText(note, lang)));
        }
        h += QStringLiteral("</ul>");
    }
    // Inputs.
    bool anyRange = false;
    h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("inputs")));
    h += tableStart() + headerRow({L("symbol"), L("quantity"), L("value"), L("unit"), L("basis")}, {11, 26, 15, 8, 40});
    for (const auto& spec : form->inputs) {
        const casefile::InputEntry* e = calc.input(qs(spec.id));
        if (e == nullptr) {
            continue;
        }
        anyRange = anyRange || e->kind == casefile::InputEntry::Kind::Range;
        QString name = esc(casefile::coreText(spec.name, lang));
        if (!spec.used) {
            name += QStringLiteral(" <i>%1</i>").arg(esc(L("notUsed")));
        }
        h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td></tr>")
                 .arg(esc(casefile::inputSymbol(spec)), name, esc(casefile::inputValueText(*e, &spec, lang, false)),
                      esc(casefile::unitText(spec.unit)), para(casefile::basisText(e->basis, lang)));
    }
    h += QStringLiteral("</table>");
    if (anyRange) {
        h += QStringLiteral("<p><small>%1</small></p>").arg(esc(L("rangeNote")));
    }
    // Results.
    h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("results")));
    if (!out.ok()) {
        h += QStringLiteral("<p><b>%1</b></p>")
                 .arg(esc(L("noResult").arg(casefile::messageText(*out.result.nominal.error, form, lang))));
    } else {
        const bool bands = out.result.hasBands();
        QStringList head{L("symbol"), L("quantity"), L("result")};
        if (bands) {
            head << L("range");
        }
        head << L("unit");
        h += tableStart() + headerRow(head, bands ? std::vector<int>{11, 44, 13, 22, 10} : std::vector<int>{11, 56, 18, 15});
        for (std::size_t k = 0; k < form->outputs.size(); ++k) {
            const OutputSpec& o = form->outputs[k];
            const auto v = out.result.nominal.output(static_cast<int>(k));
            const bool speed = o.unit == "km/h";
            QString value = v ? casefile::roundedResult(*v, o.unit) : L("none");
            if (speed) {
                value = QStringLiteral("<b>%1</b>").arg(value);
            }
            h += QStringLiteral("<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td>")
                     .arg(esc(qs(o.symbol)), esc(casefile::coreText(o.name, lang)), value);
            if (bands) {
                const auto& b = k < out.result.bands.size() ? out.result.bands[k] : std::nullopt;
                h += QStringLiteral("<td align=\"right\">%1</td>")
                         .arg(b ? casefile::rangeText(casefile::roundedResult(b->min, o.unit), casefile::roundedResult(b->max, o.unit), lang)
                                : L("none"));
            }
            h += QStringLiteral("<td>%1</td></tr>").arg(esc(casefile::unitText(o.unit)));
        }
        h += QStringLiteral("</table>");
    }
    const auto& warnings = out.result.nominal.warnings;
    if (!warnings.empty()) {
        h += QStringLiteral("<p><b>%1:</b></p><ul>").arg(esc(L("warnings")));
        for (const auto& w : warnings) {
            h += QStringLiteral("<li>%1</li>").arg(esc(casefile::messageText(w, form, lang)));
        }
        h += QStringLiteral("</ul>");
    }
    if (!form->errata.empty()) {
        h += QStringLiteral("<p><b>%1:</b></p><ul>").arg(esc(L("errata")));
        for (const auto& id : form->errata) {
            if (const Erratum* e = findErratum(id)) {
                h += QStringLiteral("<li>%1</li>").arg(esc(casefile::erratumText(*e, lang)));
            }
        }
        h += QStringLiteral("</ul>");
    }
    if (!calc.notes.trimmed().isEmpty()) {
        h += QStringLiteral("<p><b>%1:</b> %2</p>").arg(esc(L("calcNotes")), para(calc.notes));
    }
    if (i < charts.size() && charts[i].valid()) {
        ++figure;
        const ChartData& data = charts[i];
        QStringList ys;
        for (const int k : data.outputs) {
            ys << qs(form->outputs[static_cast<std::size_t>(k)].symbol);
        }
        const InputSpec& x = form->inputs[static_cast<std::size_t>(data.input)];
        h += QStringLiteral("<p align=\"center\">%1<br/><small>%2</small></p>")
                 .arg(img(QStringLiteral("report://chart/%1").arg(i), bodyWidth * 0.8, kChartPixels))
                 .arg(esc(L("chart").arg(QString::number(figure), ys.join(QStringLiteral(", ")), qs(x.symbol))));
    }
    if (calc.uncertainty) {
        uncertaintySection(h, i, figure);
    }
}

QString Builder::number(double v) const { return casefile::exactNumber(v); }

QString Builder::img(const QString& name, double width, QSize pixels) {
    const double height = width * pixels.height() / std::max(1, pixels.width());
    return QStringLiteral("<img src=\"%1\" width=\"%2\" height=\"%3\"/>")
        .arg(name)
        .arg(std::max(1, static_cast<int>(std::lround(width))))
        .arg(std::max(1, static_cast<int>(std::lround(height))));
}

void Builder::uncertaintySection(QString& h, std::size_t i, int& figure) const {
    const casefile::Uncertainty& u = *c.calculations[i].uncertainty;
    const FormSpec& form = *outcomes[i].form;
    h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("mc.title")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("mc.intro").arg(QLocale(lang == Language::Chinese ? QLocale::Chinese : QLocale::English).toString(u.samples),
                                                           QString::number(u.seed))));
    if (u.inputs.empty()) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("mc.noInputs")));
    } else {
        h += tableStart() + headerRow({L("symbol"), L("quantity"), L("mc.distribution"), L("mc.parameters"), L("unit")}, {11, 30, 24, 27, 8});
        for (const auto& in : u.inputs) {
            const int index = form.inputIndex(in.parameter.toStdString());
            const InputSpec& spec = form.inputs[static_cast<std::size_t>(index)];
            QString kind, params;
            switch (in.kind) {
            case Distribution::Kind::Fixed: break;
            case Distribution::Kind::Uniform:
                kind = L("mc.uniform");
                params = L("mc.uniformParams").arg(number(in.a), number(in.b));
                break;
            case Distribution::Kind::Normal:
                kind = L("mc.normal");
                params = L("mc.normalParams").arg(number(in.a), number(in.b));
                break;
            case Distribution::Kind::Triangular:
                kind = L("mc.triangular");
                params = L("mc.triangularParams").arg(number(in.a), number(in.b), number(in.c));
                break;
            }
            h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td></tr>")
                     .arg(esc(qs(spec.symbol)), esc(casefile::coreText(spec.name, lang)), esc(kind), esc(params),
                          esc(casefile::unitText(spec.unit)));
        }
        h += QStringLiteral("</table>");
    }
    if (!u.correlations.empty()) {
        QStringList pairs;
        for (const auto& cor : u.correlations) {
            const auto symbol = [&](const QString& id) {
                return qs(form.inputs[static_cast<std::size_t>(form.inputIndex(id.toStdString()))].symbol);
            };
            pairs << QStringLiteral("r(%1, %2) = %3").arg(symbol(cor.first), symbol(cor.second), number(cor.r));
        }
        h += QStringLiteral("<p><b>%1:</b> %2</p>").arg(esc(L("mc.correlations")), esc(pairs.join(QStringLiteral("; "))));
    }
    const auto& r = mc[i];
    if (!r) {
        return;
    }
    if (r->error) {
        h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("mc.error").arg(casefile::messageText(*r->error, &form, lang))));
        return;
    }
    h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("mc.statistics")));
    QStringList head{L("symbol"), L("mc.mean"), L("mc.sd")};
    for (double p : u.percentiles) {
        head << L("mc.percentile").arg(QLocale::c().toString(p, 'g', 6));
    }
    head << L("unit");
    h += tableStart() + headerRow(head);
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        const OutputSpec& o = form.outputs[k];
        h += QStringLiteral("<tr><td>%1</td>").arg(esc(qs(o.symbol)));
        const auto& st = k < r->outputs.size() ? r->outputs[k] : std::nullopt;
        if (!st) {
            h += QStringLiteral("<td colspan=\"%1\">%2</td>").arg(static_cast<int>(u.percentiles.size()) + 2).arg(esc(L("mc.noValue")));
        } else {
            const auto cell = [&](double v) {
                const QString text = casefile::roundedResult(v, o.unit);
                return QStringLiteral("<td align=\"right\">%1</td>").arg(o.unit == "km/h" ? QStringLiteral("<b>%1</b>").arg(text) : text);
            };
            h += cell(st->mean) + cell(st->sd);
            for (const double v : st->percentiles) {
                h += cell(v);
            }
        }
        h += QStringLiteral("<td>%1</td></tr>").arg(esc(casefile::unitText(o.unit)));
    }
    h += QStringLiteral("</table>");
    h += QStringLiteral("<p><small>%1</small></p>")
             .arg(esc(r->failedSamples == 0 ? L("mc.allOk")
                                            : L("mc.failed").arg(QString::number(r->failedSamples), QString::number(r->samples))));
    if (i < mcCharts.size() && mcCharts[i] >= 0) {
        ++figure;
        const int k = mcCharts[i];
        const auto marks = percentileMarks(u.percentiles, *r->outputs[static_cast<std::size_t>(k)]);
        QStringList names;
        for (const auto& m : marks) {
            names << QLocale::c().toString(m.first, 'g', 6);
        }
        h += QStringLiteral("<p align=\"center\">%1<br/><small>%2</small></p>")
                 .arg(img(QStringLiteral("report://mc/%1").arg(i), bodyWidth * 0.8, kDistributionPixels))
                 .arg(esc(L("mc.chart").arg(QString::number(figure), qs(form.outputs[static_cast<std::size_t>(k)].symbol),
                                            names.join(QStringLiteral(", ")))));
    }
}

void Builder::basisSection(QString& h) const {
    h += QStringLiteral("<h2>%1</h2><ul>").arg(esc(L("section.basis")));
    h += QStringLiteral("<li>%1</li>").arg(esc(L("technicalBasis1")));
    const bool batista = std::any_of(outcomes.begin(), outcomes.end(), [](const auto& o) {
        return o.form != nullptr && o.form->group == "batista";
    });
    if (batista) {
        h += QStringLiteral("<li>%1</li>").arg(esc(L("technicalBasis2")));
    }
    h += QStringLiteral("<li>%1: CrashSpeed %2 (commit %3)</li></ul>")
             .arg(esc(L("software")), esc(casefile::softwareVersion()), esc(casefile::softwareCommit()));
}

void Builder::signatureSection(QString& h) const {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.signature")));
    h += QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"10\" style=\"border-collapse: collapse\">");
    const auto& ex = c.metadata.examiners;
    const std::size_t rows = std::max<std::size_t>(ex.size(), 2);
    for (std::size_t i = 0; i < rows; ++i) {
        const QString name = i < ex.size() ? para(ex[i].name) : QString();
        const QString cert = i < ex.size() && !ex[i].certificate.isEmpty()
                                 ? QStringLiteral("<br/><small>%1 %2</small>").arg(esc(L("certificate")), para(ex[i].certificate))
                                 : QString();
        h += QStringLiteral("<tr><td width=\"30%\" bgcolor=\"#eeeeee\">%1</td><td width=\"30%\">%2%3</td>"
                            "<td width=\"40%\"><br/><br/>%4: </td></tr>")
                 .arg(esc(L("examinerSignature")), name, cert, esc(L("date")));
    }
    h += QStringLiteral("<tr><td bgcolor=\"#eeeeee\">%1</td><td>%2</td><td><br/><br/><br/><br/>%3: </td></tr>")
             .arg(esc(L("institutionSeal")), orNone(c.metadata.institution), esc(L("date")));
    h += QStringLiteral("</table>");
}

void Builder::attachmentSection(QString& h) const {
    h += QStringLiteral("<h2 style=\"page-break-before: always\">%1</h2>").arg(esc(L("section.attachments")));
    if (c.attachments.empty()) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("noAttachments")));
    }
    for (std::size_t i = 0; i < c.attachments.size(); ++i) {
        const casefile::Attachment& a = c.attachments[i];
        const QByteArray roleKey = "role." + casefile::roleId(a.role).toLatin1();
        h += QStringLiteral("<h3>%1 %2: %3</h3>")
                 .arg(esc(L("attachment").arg(i + 1)), esc(L(roleKey.constData())), para(a.name));
        if (!a.description.isEmpty()) {
            h += QStringLiteral("<p>%1</p>").arg(para(a.description));
        }
        const QString sha256 = QString::fromLatin1(QCryptographicHash::hash(a.data, QCryptographicHash::Sha256).toHex());
        if (a.mimeType.startsWith(QLatin1String("image/"))) {
            const QSize size = i < imageSizes.size() ? imageSizes[i] : QSize();
            if (!size.isValid()) {
                h += QStringLiteral("<p>%1</p>").arg(esc(L("imageUnreadable")));
            } else {
                // Fit the page width, and at most 60 % of a page's height.
                const double w = std::min(bodyWidth, bodyWidth * 1.414 * 0.6 * size.width() / size.height());
                h += QStringLiteral("<p align=\"center\">%1</p>").arg(img(QStringLiteral("report://attachment/%1").arg(i), w, size));
            }
        } else {
            const TextExcerpt x = textExcerpt(a.data, lang);
            if (x.partial()) {
                QString note = x.shownLines < x.lines
                                   ? L("text.partial").arg(count(x.lines), count(x.characters), count(x.shownLines))
                                   : L("text.whole").arg(count(x.lines), count(x.characters));
                if (x.cutLines > 0) {
                    note += QLatin1Char(' ') + L("text.cutLines").arg(count(x.cutLines), count(kMaxLineCharacters));
                }
                note += QLatin1Char(' ') + L("text.fullInCase");
                h += QStringLiteral("<p><b>%1</b></p>").arg(esc(note));
            }
            // Wrapped at the page's edge, never cut there.
            h += QStringLiteral("<pre style=\"white-space: pre-wrap\">%1</pre>").arg(x.html);
        }
        h += QStringLiteral("<p><small>%1</small></p>").arg(esc(L("bytes").arg(count(a.data.size()), sha256)));
    }
}

void Builder::integritySection(QString& h) const {
    h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.integrity")));
    h += QStringLiteral("<p>%1</p>").arg(esc(L("hashIntro")));
    h += QStringLiteral("<p><b>SHA-256:</b> <code>%1</code></p>").arg(sha);
    h += QStringLiteral("<p align=\"center\">— %1 —</p>").arg(esc(L("endOfReport")));
}

} // namespace crashspeed::report::detail
