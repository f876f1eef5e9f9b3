#include "report.h"

#include "report_chart.h"
#include "report_labels.h"
#include "report_language.h"

#include "case_eval.h"
#include "case_json.h"
#include "safe_file.h"

#include "errata.h"
#include "registry.h"

#include <QAbstractTextDocumentLayout>
#include <QCryptographicHash>
#include <QDir>
#include <QFont>
#include <QGuiApplication>
#include <QImage>
#include <QLocale>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QScreen>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>

#include <cmath>
#include <vector>

namespace crashspeed::report {

using casefile::Language;

namespace {

QString esc(const QString& s) { return s.toHtmlEscaped(); }
// Free text: escaped, line breaks kept.
QString para(const QString& s) {
    QString t = esc(s);
    t.replace(QLatin1Char('\n'), QStringLiteral("<br/>"));
    return t;
}
QString qs(const std::string& s) { return QString::fromStdString(s); }

struct Builder {
    const casefile::Case& c;
    Language lang;
    QString sha;
    std::vector<casefile::CalculationOutcome> outcomes;
    std::vector<QImage> charts;  // report://chart/i (null: none)
    double bodyWidth = 0;        // layout pixels, for image widths
    std::vector<std::optional<MonteCarloResult>> mc;  // per calculation: its kept uncertainty set-up, run
    std::vector<QImage> mcCharts;                      // report://mc/i (null: none)

    // Runs every kept uncertainty set-up (same digits as the GUI and the CLI
    // for the same N and seed) and draws the chosen output's distribution.
    void runUncertainty(bool draw) {
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            mc.push_back(casefile::runUncertainty(c.calculations[i]));
            QImage image;
            const auto& r = mc.back();
            if (draw && r && !r->error && outcomes[i].form != nullptr) {
                const FormSpec& form = *outcomes[i].form;
                if (const int k = distributionOutput(form, *r); k >= 0) {
                    image = drawDistribution(*r->outputs[static_cast<std::size_t>(k)], form.outputs[static_cast<std::size_t>(k)],
                                             percentileMarks(c.calculations[i].uncertainty->percentiles, *r->outputs[static_cast<std::size_t>(k)]),
                                             lang, QSize(1800, 900));
                }
            }
            mcCharts.push_back(image);
        }
    }

    // The 5th, 50th and 95th percentiles when kept, else all of them.
    static std::vector<std::pair<double, double>> percentileMarks(const std::vector<double>& percents, const OutputStatistics& st) {
        std::vector<std::pair<double, double>> all, main;
        for (std::size_t k = 0; k < percents.size() && k < st.percentiles.size(); ++k) {
            all.emplace_back(percents[k], st.percentiles[k]);
            if (percents[k] == 5 || percents[k] == 50 || percents[k] == 95) {
                main.emplace_back(percents[k], st.percentiles[k]);
            }
        }
        return main.size() == 3 ? main : all;
    }

    QString L(const char* key) const { return label(key, lang); }
    QString orNone(const QString& s) const { return s.trimmed().isEmpty() ? L("none") : para(s); }

    QString html() {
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

    void row(QString& h, const char* key, const QString& valueHtml) const {
        h += QStringLiteral("<tr><td width=\"24%\" bgcolor=\"#eeeeee\"><b>%1</b></td><td>%2</td></tr>").arg(esc(L(key)), valueHtml);
    }

    QString examinersHtml() const {
        QStringList list;
        for (const auto& e : c.metadata.examiners) {
            list << (e.certificate.isEmpty() ? esc(e.name)
                                             : QStringLiteral("%1（%2 %3）").arg(esc(e.name), esc(L("certificate")), esc(e.certificate)));
        }
        return list.isEmpty() ? L("none") : list.join(QStringLiteral("<br/>"));
    }

    void caseSection(QString& h) const {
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

    QString tableStart() const {
        return QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\" style=\"border-collapse: collapse\">");
    }
    QString headerRow(const QStringList& cells, const std::vector<int>& widths = {}) const {
        QString r = QStringLiteral("<thead><tr>");
        for (qsizetype i = 0; i < cells.size(); ++i) {
            const QString width = static_cast<std::size_t>(i) < widths.size()
                                      ? QStringLiteral(" width=\"%1%\"").arg(widths[static_cast<std::size_t>(i)])
                                      : QString();
            r += QStringLiteral("<th bgcolor=\"#dddddd\" align=\"left\"%1>%2</th>").arg(width, esc(cells[i]));
        }
        return r + QStringLiteral("</tr></thead>");
    }

    void processSection(QString& h) {
        h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.process")));
        h += QStringLiteral("<p>%1</p>").arg(esc(L("processIntro")));
        h += QStringLiteral("<p><b>%1:</b> CrashSpeed %2 (commit %3)</p>")
                 .arg(esc(L("software")), esc(casefile::softwareVersion()), esc(casefile::softwareCommit()));
        int figure = 0;
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            calculation(h, i, figure);
        }
    }

    void calculation(QString& h, std::size_t i, int& figure) {
        const casefile::Calculation& calc = c.calculations[i];
        const casefile::CalculationOutcome& out = outcomes[i];
        const FormSpec* form = out.form;
        const QString number = QString::number(i + 1);
        QString title = form != nullptr ? casefile::formTitle(*form, lang) : calc.formId;
        if (!calc.label.isEmpty()) {
            title += QStringLiteral(" — ") + calc.label;
        }
        h += QStringLiteral("<h3>2.%1 %2</h3>").arg(number, esc(title));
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
                             .arg(b ? casefile::roundedResult(b->min, o.unit) + QStringLiteral(" – ") + casefile::roundedResult(b->max, o.unit)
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
        if (i < charts.size() && !charts[i].isNull()) {
            ++figure;
            const ChartData data = chartData(out);
            QStringList ys;
            for (const int k : data.outputs) {
                ys << qs(form->outputs[static_cast<std::size_t>(k)].symbol);
            }
            const InputSpec& x = form->inputs[static_cast<std::size_t>(data.input)];
            h += QStringLiteral("<p align=\"center\"><img src=\"report://chart/%1\" width=\"%2\"/><br/><small>%3</small></p>")
                     .arg(i)
                     .arg(static_cast<int>(bodyWidth * 0.8))
                     .arg(esc(L("chart").arg(QString::number(figure), ys.join(QStringLiteral(", ")), qs(x.symbol))));
        }
        if (calc.uncertainty) {
            uncertaintySection(h, i, figure);
        }
    }

    QString number(double v) const { return casefile::exactNumber(v); }

    // The kept Monte Carlo set-up (distributions, correlations, N, seed) and
    // its statistics for every output, with the main output's distribution.
    void uncertaintySection(QString& h, std::size_t i, int& figure) const {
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
        if (i < mcCharts.size() && !mcCharts[i].isNull()) {
            ++figure;
            const int k = distributionOutput(form, *r);
            const auto marks = percentileMarks(u.percentiles, *r->outputs[static_cast<std::size_t>(k)]);
            QStringList names;
            for (const auto& m : marks) {
                names << QLocale::c().toString(m.first, 'g', 6);
            }
            h += QStringLiteral("<p align=\"center\"><img src=\"report://mc/%1\" width=\"%2\"/><br/><small>%3</small></p>")
                     .arg(i)
                     .arg(static_cast<int>(bodyWidth * 0.8))
                     .arg(esc(L("mc.chart").arg(QString::number(figure), qs(form.outputs[static_cast<std::size_t>(k)].symbol),
                                                names.join(QStringLiteral(", ")))));
        }
    }

    void basisSection(QString& h) const {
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

    void signatureSection(QString& h) const {
        h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.signature")));
        h += QStringLiteral("<table width=\"100%\" border=\"1\" cellspacing=\"0\" cellpadding=\"10\" style=\"border-collapse: collapse\">");
        const auto& ex = c.metadata.examiners;
        const std::size_t rows = std::max<std::size_t>(ex.size(), 2);
        for (std::size_t i = 0; i < rows; ++i) {
            const QString name = i < ex.size() ? esc(ex[i].name) : QString();
            const QString cert = i < ex.size() && !ex[i].certificate.isEmpty()
                                     ? QStringLiteral("<br/><small>%1 %2</small>").arg(esc(L("certificate")), esc(ex[i].certificate))
                                     : QString();
            h += QStringLiteral("<tr><td width=\"30%\" bgcolor=\"#eeeeee\">%1</td><td width=\"30%\">%2%3</td>"
                                "<td width=\"40%\"><br/><br/>%4: </td></tr>")
                     .arg(esc(L("examinerSignature")), name, cert, esc(L("date")));
        }
        h += QStringLiteral("<tr><td bgcolor=\"#eeeeee\">%1</td><td>%2</td><td><br/><br/><br/><br/>%3: </td></tr>")
                 .arg(esc(L("institutionSeal")), orNone(c.metadata.institution), esc(L("date")));
        h += QStringLiteral("</table>");
    }

    void attachmentSection(QString& h) const {
        h += QStringLiteral("<h2 style=\"page-break-before: always\">%1</h2>").arg(esc(L("section.attachments")));
        if (c.attachments.empty()) {
            h += QStringLiteral("<p>%1</p>").arg(esc(L("noAttachments")));
        }
        for (std::size_t i = 0; i < c.attachments.size(); ++i) {
            const casefile::Attachment& a = c.attachments[i];
            const QByteArray roleKey = "role." + casefile::roleId(a.role).toLatin1();
            h += QStringLiteral("<h3>%1 %2: %3</h3>")
                     .arg(esc(L("attachment").arg(i + 1)), esc(L(roleKey.constData())), esc(a.name));
            if (!a.description.isEmpty()) {
                h += QStringLiteral("<p>%1</p>").arg(para(a.description));
            }
            if (a.mimeType.startsWith(QLatin1String("image/"))) {
                const QImage image = QImage::fromData(a.data);
                if (image.isNull()) {
                    h += QStringLiteral("<p>%1</p>").arg(esc(L("imageUnreadable")));
                } else {
                    // Fit the page width, and at most 60 % of a page's height.
                    const double w = std::min(bodyWidth, bodyWidth * 1.414 * 0.6 * image.width() / std::max(1, image.height()));
                    h += QStringLiteral("<p align=\"center\"><img src=\"report://attachment/%1\" width=\"%2\"/></p>")
                             .arg(i)
                             .arg(static_cast<int>(w));
                }
            } else {
                h += QStringLiteral("<pre>%1</pre>").arg(esc(QString::fromUtf8(a.data)));
            }
            h += QStringLiteral("<p><small>%1</small></p>")
                     .arg(esc(L("bytes").arg(a.data.size()).arg(QString::fromLatin1(
                         QCryptographicHash::hash(a.data, QCryptographicHash::Sha256).toHex()))));
        }
    }

    void integritySection(QString& h) const {
        h += QStringLiteral("<h2>%1</h2>").arg(esc(L("section.integrity")));
        h += QStringLiteral("<p>%1</p>").arg(esc(L("hashIntro")));
        h += QStringLiteral("<p><b>SHA-256:</b> <code>%1</code></p>").arg(sha);
        h += QStringLiteral("<p align=\"center\">— %1 —</p>").arg(esc(L("endOfReport")));
    }
};

QFont reportFont(Language lang) {
    QFont font;
    if (lang == Language::Chinese) {
        font.setFamilies({QStringLiteral("WenQuanYi Micro Hei"), QStringLiteral("DejaVu Sans")});
    } else {
        font.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
    }
    font.setPointSizeF(9.5);
    // A non-zero letter spacing turns ligatures off, so that the PDF's text
    // reads "fi", not "ﬁ" (copy and paste, search, pdftotext).
    font.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return font;
}

const char* kStyle =
    "h1 { font-size: 18pt; } h2 { font-size: 13pt; margin-top: 14px; } h3 { font-size: 11pt; margin-top: 12px; }"
    " th { font-weight: bold; } code { font-family: 'DejaVu Sans Mono'; font-size: 8pt; }"
    " pre { font-family: 'DejaVu Sans Mono', 'WenQuanYi Micro Hei'; font-size: 8.5pt; }";

// Lays the whole document out again. After a change of one block's format,
// QTextDocumentLayout relays out incrementally and may leave the blocks below
// where they were and the document's size stale: the pages after would come
// out blank. setPageSize() starts a full layout; pageCount() finishes it.
void relayout(QTextDocument& doc) {
    doc.setPageSize(doc.pageSize());
    doc.pageCount();
}

// A heading left at the bottom of a page, its text on the next, moves to the
// next page too (QTextDocument has no "keep with next").
void keepHeadingsWithNext(QTextDocument& doc, double pageHeight) {
    for (int pass = 0; pass < 8; ++pass) {
        bool moved = false;
        for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
            const QTextBlock next = block.next();
            if (block.blockFormat().headingLevel() == 0 || !next.isValid() ||
                block.blockFormat().pageBreakPolicy() == QTextFormat::PageBreak_AlwaysBefore) {
                continue;
            }
            const QRectF here = doc.documentLayout()->blockBoundingRect(block);
            const QRectF after = doc.documentLayout()->blockBoundingRect(next);
            if (std::floor(here.top() / pageHeight) != std::floor(after.bottom() / pageHeight) &&
                here.top() > pageHeight * 0.5 + std::floor(here.top() / pageHeight) * pageHeight) {
                QTextCursor cursor(block);
                QTextBlockFormat format = block.blockFormat();
                format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
                cursor.setBlockFormat(format);
                relayout(doc);
                moved = true;
                break;  // the layout below has changed
            }
        }
        if (!moved) {
            return;
        }
    }
}

} // namespace

QString reportHtml(const casefile::Case& c, const ReportOptions& options) {
    const CoreTextLanguage coreTexts(options.language);
    Builder b{c, options.language, casefile::canonicalSha256(c), casefile::evaluateCase(c), {}, 600};
    b.runUncertainty(false);
    return b.html();
}

ReportResult paintReport(const casefile::Case& c, QPagedPaintDevice& device, const ReportOptions& options) {
    ReportResult result;
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        result.error = QStringLiteral("the report needs a QGuiApplication (fonts)");
        return result;
    }
    if (const auto e = casefile::validateCase(c); e.isError()) {
        result.error = e.text();
        return result;
    }
    const Language lang = options.language;
    const CoreTextLanguage coreTexts(lang);
    device.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    const double dpm = device.logicalDpiX() / 25.4;  // device pixels per millimetre
    const QRectF page(0, 0, device.width(), device.height());
    const QRectF body(20 * dpm, 22 * dpm, page.width() - 40 * dpm, page.height() - 22 * dpm - 20 * dpm);

    // QTextDocument reads an image's width in screen pixels and scales it by
    // the device's resolution over the screen's (QTextImageHandler).
    const QScreen* screen = QGuiApplication::primaryScreen();
    const double screenDpi = screen != nullptr ? std::round(screen->logicalDotsPerInchY()) : 96.0;
    const double imageScale = screenDpi / device.logicalDpiY();
    Builder b{c, lang, casefile::canonicalSha256(c), casefile::evaluateCase(c), {}, body.width() * imageScale};
    for (const auto& outcome : b.outcomes) {
        const ChartData data = chartData(outcome);
        b.charts.push_back(data.valid() ? drawChart(data, *outcome.form, lang, QSize(1800, 950)) : QImage());
    }
    b.runUncertainty(true);

    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&device);
    doc.setDefaultFont(reportFont(lang));
    doc.setDefaultStyleSheet(QString::fromLatin1(kStyle));
    doc.setDocumentMargin(0);
    doc.setPageSize(body.size());
    for (std::size_t i = 0; i < b.charts.size(); ++i) {
        if (!b.charts[i].isNull()) {
            doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("report://chart/%1").arg(i)), b.charts[i]);
        }
    }
    for (std::size_t i = 0; i < b.mcCharts.size(); ++i) {
        if (!b.mcCharts[i].isNull()) {
            doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("report://mc/%1").arg(i)), b.mcCharts[i]);
        }
    }
    for (std::size_t i = 0; i < c.attachments.size(); ++i) {
        if (c.attachments[i].mimeType.startsWith(QLatin1String("image/"))) {
            doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("report://attachment/%1").arg(i)),
                            QImage::fromData(c.attachments[i].data));
        }
    }
    doc.setHtml(b.html());
    relayout(doc);
    keepHeadingsWithNext(doc, body.height());
    const int pages = doc.pageCount();

    QPainter painter;
    if (!painter.begin(&device)) {
        result.error = QStringLiteral("cannot paint on the output device");
        return result;
    }
    QFont small = reportFont(lang);
    small.setPointSizeF(7.5);
    const QString caseNumber = c.metadata.caseNumber.isEmpty() ? label("none", lang) : c.metadata.caseNumber;
    const QString header = label("header", lang).arg(QStringLiteral("CrashSpeed"), casefile::softwareVersion(), casefile::softwareCommit());
    for (int i = 0; i < pages; ++i) {
        if (i > 0) {
            device.newPage();
        }
        // Header and footer.
        painter.setFont(small);
        painter.setPen(QPen(Qt::black, 0.25 * dpm));
        const QRectF head(body.left(), 10 * dpm, body.width(), 8 * dpm);
        painter.drawText(head, Qt::AlignLeft | Qt::AlignBottom, header);
        painter.drawText(head, Qt::AlignRight | Qt::AlignBottom, label("caseShort", lang).arg(caseNumber));
        painter.drawLine(QPointF(body.left(), 19 * dpm), QPointF(body.right(), 19 * dpm));
        const QRectF foot(body.left(), page.height() - 16 * dpm, body.width(), 8 * dpm);
        painter.drawLine(QPointF(body.left(), foot.top()), QPointF(body.right(), foot.top()));
        painter.drawText(foot, Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("SHA-256 ") + b.sha.left(16) + QStringLiteral("…"));
        painter.drawText(foot, Qt::AlignRight | Qt::AlignVCenter, label("page", lang).arg(i + 1).arg(pages));
        // The body: the document's page i.
        painter.save();
        painter.translate(body.topLeft());
        const QRectF clip(0, i * body.height(), body.width(), body.height());
        painter.translate(0, -clip.top());
        painter.setClipRect(clip);
        QAbstractTextDocumentLayout::PaintContext context;
        context.clip = clip;
        context.palette.setColor(QPalette::Text, Qt::black);
        doc.documentLayout()->draw(&painter, context);
        painter.restore();
    }
    painter.end();
    result.ok = true;
    result.pages = pages;
    result.sha256 = b.sha;
    return result;
}

ReportResult writeReportPdf(const casefile::Case& c, const QString& pdfPath, const ReportOptions& options) {
    ReportResult result;
    casefile::SafeFile file(pdfPath);
    if (!file.open()) {
        result.error = file.errorString();
        return result;
    }
    {
        QPdfWriter writer(file.device());
        writer.setResolution(300);
        writer.setCreator(QStringLiteral("CrashSpeed %1 (%2)").arg(casefile::softwareVersion(), casefile::softwareCommit()));
        writer.setTitle(label("title", options.language) + QStringLiteral(" ") + c.metadata.caseNumber);
        result = paintReport(c, writer, options);
    }
    if (!result.ok) {
        file.cancel();
        return result;
    }
    if (!file.commit()) {
        result.ok = false;
        result.error = file.errorString();
    }
    return result;
}

} // namespace crashspeed::report
