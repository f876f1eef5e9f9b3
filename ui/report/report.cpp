#include "report/report.h"

#include "report/report_chart.h"
#include "report/report_images.h"
#include "report/report_labels.h"
#include "report/report_language.h"

#include "casefile/case_eval.h"
#include "casefile/case_json.h"
#include "casefile/safe_file.h"

#include "errata.h"
#include "registry.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileDevice>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QImageReader>
#include <QLocale>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>

#include <cmath>
#include <mutex>
#include <vector>

namespace crashspeed::report {

using casefile::Language;

namespace {

// The report's own messages (its errors), for the interface's catalogue.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(report)
};

QString esc(const QString& s) { return s.toHtmlEscaped(); }

// The explicit bidirectional embeddings, overrides and isolates (U+202A to
// U+202E, U+2066 to U+2069) of user text, made visible ("[U+202E]"): a
// right-to-left override in a case number would otherwise print its digits
// in the reverse order, the report showing a number the case does not hold.
// Right-to-left letters and the implicit marks (U+200E, U+200F, U+061C) keep
// their meaning.
QString visibleBidiControls(const QString& s) {
    QString out;
    out.reserve(s.size());
    for (const QChar ch : s) {
        const char16_t u = ch.unicode();
        if ((u >= 0x202A && u <= 0x202E) || (u >= 0x2066 && u <= 0x2069)) {
            out += QStringLiteral("[U+%1]").arg(QString::number(u, 16).toUpper());
        } else {
            out += ch;
        }
    }
    return out;
}

// One line of user text as it is printed among the report's own words: its
// bidirectional controls visible, and the whole isolated (U+2068 FIRST
// STRONG ISOLATE … U+2069 POP DIRECTIONAL ISOLATE), so that right-to-left
// text keeps its own order without reordering the label or the digits
// beside it. Not escaped.
QString isolated(const QString& line) {
    if (line.isEmpty()) {
        return line;
    }
    return QChar(0x2068) + visibleBidiControls(line) + QChar(0x2069);
}

// User text in the report's HTML: escaped, isolated line by line, line breaks kept.
QString para(const QString& s) {
    QStringList lines = s.split(QLatin1Char('\n'));
    for (QString& line : lines) {
        line = esc(isolated(line));
    }
    return lines.join(QStringLiteral("<br/>"));
}
QString qs(const std::string& s) { return QString::fromStdString(s); }

// A count as people read it: "1,000,000".
QString count(qint64 n) { return QLocale(QLocale::English).toString(n); }

// How much of a text attachment the report prints: the first lines, up to
// kMaxShownLines of them and about kMaxShownCharacters characters, each line
// cut after kMaxLineCharacters (and marked so). The rest is in the case file,
// and the report says so, with the size and SHA-256 of the whole.
constexpr qsizetype kMaxShownLines = 200;
constexpr qsizetype kMaxShownCharacters = 20000;
constexpr qsizetype kMaxLineCharacters = 2000;

struct TextExcerpt {
    QString html;              // the lines shown, escaped, cut lines marked
    qsizetype lines = 0;       // in the whole text
    qsizetype characters = 0;  // in the whole text (code points)
    qsizetype shownLines = 0;
    qsizetype cutLines = 0;  // shown, but cut after kMaxLineCharacters
    bool partial() const { return shownLines < lines || cutLines > 0; }
};

// Reads the bytes once, converting only the lines it shows (a text
// attachment may hold 16 MiB: a million lines).
TextExcerpt textExcerpt(const QByteArray& data, Language lang) {
    TextExcerpt x;
    const char* bytes = data.constData();
    const qsizetype size = data.size();
    for (qsizetype i = 0; i < size; ++i) {
        const auto b = static_cast<unsigned char>(bytes[i]);
        x.characters += (b & 0xC0U) != 0x80U ? 1 : 0;
        x.lines += b == '\n' ? 1 : 0;
    }
    if (size > 0 && bytes[size - 1] != '\n') {
        ++x.lines;  // the last line has no line end
    }
    QStringList shown;
    qsizetype shownCharacters = 0;
    qsizetype at = 0;
    while (at < size && x.shownLines < kMaxShownLines) {
        qsizetype end = data.indexOf('\n', at);
        if (end < 0) {
            end = size;
        }
        qsizetype lineEnd = end;
        if (lineEnd > at && bytes[lineEnd - 1] == '\r') {
            --lineEnd;
        }
        // At most kMaxLineCharacters + 1 characters are converted (4 bytes each at most).
        const qsizetype take = std::min(lineEnd - at, 4 * (kMaxLineCharacters + 1));
        QString line = QString::fromUtf8(bytes + at, take);
        const qsizetype lineCharacters = line.size();
        if (x.shownLines > 0 && shownCharacters + std::min(lineCharacters, kMaxLineCharacters) > kMaxShownCharacters) {
            break;
        }
        QString marker;
        if (lineCharacters > kMaxLineCharacters || take < lineEnd - at) {
            qsizetype cut = kMaxLineCharacters;
            if (cut < line.size() && line[cut - 1].isHighSurrogate()) {
                --cut;  // never half a character
            }
            cut = std::min(cut, line.size());
            qsizetype rest = 0;  // the characters left out of this line
            for (qsizetype k = at; k < lineEnd; ++k) {
                rest += (static_cast<unsigned char>(bytes[k]) & 0xC0U) != 0x80U ? 1 : 0;
            }
            rest -= QStringView(line).left(cut).toUcs4().size();
            line.truncate(cut);
            marker = QStringLiteral(" <i>%1</i>").arg(esc(label("text.lineCut", lang).arg(count(rest))));
            ++x.cutLines;
        }
        shownCharacters += line.size();
        shown << esc(visibleBidiControls(line)) + marker;
        ++x.shownLines;
        at = end + 1;
    }
    x.html = shown.join(QLatin1Char('\n'));
    return x;
}

// The report's progress and its cancellation (ReportOptions). The work is
// counted in units fixed before it starts (a calculation 1, its chart 0.5, a
// Monte Carlo run its samples over 20,000, the layout and the painting a
// share each), so that the fraction never goes back. Reports may come from
// the Monte Carlo run's threads: they are serialised here.
class Progress {
public:
    explicit Progress(const ReportOptions& options) : callback_(options.progress), cancel_(options.cancel) {}

    bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
    void setTotal(double units) { total_ = std::max(units, 1e-9); }
    // Adds `units` done.
    void step(double units) {
        done_ += units;
        report(done_);
    }
    // The fraction `f` of the next `units`, from any thread; false once cancelled.
    bool part(double units, double f) {
        report(done_ + units * std::clamp(f, 0.0, 1.0));
        return !cancelled();
    }
    void start() { report(0); }
    void finish() { report(total_); }

private:
    void report(double units) {
        if (!callback_) {
            return;
        }
        const double f = std::clamp(units / total_, 0.0, 1.0);
        const std::lock_guard lock(mutex_);
        if (f > last_) {
            last_ = f;
            callback_(f);
        }
    }
    std::function<void(double)> callback_;
    const std::atomic<bool>* cancel_;
    std::mutex mutex_;
    double total_ = 1;
    double done_ = 0;  // only the report's own thread changes it
    double last_ = -1;
};

// The most pages a report may have. Ordinary cases need a few per
// calculation and attachment; only a case whose own texts (bases, notes,
// summary: 100,000 characters each, within a 32 MiB file) run to thousands of
// pages reaches it, and QTextDocument's fixed-point layout ends not far
// beyond (about 11,000 pages at 300 dpi). Past it the report fails, naming
// the count, rather than print a broken document.
constexpr int kMaxPages = 5000;

constexpr double kCalculationUnits = 1.0;
constexpr double kChartUnits = 0.5;
double monteCarloUnits(const casefile::Calculation& calc) {
    return calc.uncertainty ? std::max(0.1, calc.uncertainty->samples / 20000.0) : 0.0;
}

// The pixels the report's charts are drawn at (their width and height on
// the page follow from the body's width).
constexpr QSize kChartPixels(1800, 950);
constexpr QSize kDistributionPixels(1800, 900);

struct Builder {
    const casefile::Case& c;
    Language lang;
    QString sha;
    double bodyWidth = 0;  // layout units, for image widths
    Progress* progress = nullptr;
    std::vector<casefile::CalculationOutcome> outcomes;
    std::vector<ChartData> charts;                    // report://chart/i (invalid: none)
    std::vector<std::optional<MonteCarloResult>> mc;  // per calculation: its kept uncertainty set-up, run
    std::vector<int> mcCharts;                        // report://mc/i: the output drawn (-1: none)
    std::vector<QSize> imageSizes;                    // per attachment: an image's size (invalid: not an image, or unreadable)

    bool cancelled() const { return progress != nullptr && progress->cancelled(); }

    // Evaluates every calculation and, with `withCharts`, the data of its
    // chart. False when cancelled.
    bool evaluate(bool withCharts) {
        outcomes.reserve(c.calculations.size());
        for (const auto& calculation : c.calculations) {
            if (cancelled()) {
                return false;
            }
            outcomes.push_back(casefile::evaluateCalculation(calculation));
            if (progress != nullptr) {
                progress->step(kCalculationUnits);
            }
            if (withCharts) {
                charts.push_back(chartData(outcomes.back()));
                if (progress != nullptr) {
                    progress->step(kChartUnits);
                }
            }
        }
        return !cancelled();
    }

    // Runs every kept uncertainty set-up (same digits as the GUI and the CLI
    // for the same N and seed) and picks the output whose distribution is
    // drawn. False when cancelled.
    bool runUncertainty() {
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            if (cancelled()) {
                return false;
            }
            const double units = monteCarloUnits(c.calculations[i]);
            std::function<bool(double)> report;
            if (progress != nullptr) {
                report = [this, units](double f) { return progress->part(units, f); };
            }
            mc.push_back(casefile::runUncertainty(c.calculations[i], 0, report));
            if ((mc.back() && mc.back()->cancelled) || cancelled()) {
                return false;
            }
            if (progress != nullptr) {
                progress->step(units);
            }
            const auto& r = mc.back();
            int k = -1;
            if (r && !r->error && outcomes[i].form != nullptr) {
                k = distributionOutput(*outcomes[i].form, *r);
            }
            mcCharts.push_back(k);
        }
        return true;
    }

    // The sizes of the image attachments, from their headers (nothing is
    // decoded here).
    void readImageSizes() {
        for (const auto& a : c.attachments) {
            QSize size;
            if (a.mimeType.startsWith(QLatin1String("image/"))) {
                QBuffer buffer;
                buffer.setData(a.data);
                buffer.open(QIODevice::ReadOnly);
                QImageReader reader(&buffer);
                if (reader.canRead()) {
                    size = reader.size();
                }
            }
            imageSizes.push_back(size.isValid() && !size.isEmpty() ? size : QSize());
        }
    }

    // The image named `name` at `pixels`, made now (ReportImageHandler).
    QImage image(const QString& name, QSize pixels) const {
        const QString prefix = QStringLiteral("report://");
        if (!name.startsWith(prefix)) {
            return {};
        }
        const QStringList parts = name.mid(prefix.size()).split(QLatin1Char('/'));
        bool ok = false;
        const qsizetype i = parts.size() == 2 ? parts[1].toLongLong(&ok) : -1;
        if (!ok || i < 0) {
            return {};
        }
        const auto at = static_cast<std::size_t>(i);
        if (parts[0] == QLatin1String("attachment") && at < c.attachments.size()) {
            QBuffer buffer;
            buffer.setData(c.attachments[at].data);
            buffer.open(QIODevice::ReadOnly);
            QImageReader reader(&buffer);
            const QSize full = reader.size();
            // Decoded once, at the size printed (never larger than the image).
            if (full.isValid() && (pixels.width() < full.width() || pixels.height() < full.height())) {
                reader.setScaledSize(full.scaled(pixels, Qt::KeepAspectRatio));
            }
            return reader.read();
        }
        if (parts[0] == QLatin1String("chart") && at < charts.size() && charts[at].valid()) {
            return drawChart(charts[at], *outcomes[at].form, lang, kChartPixels);
        }
        if (parts[0] == QLatin1String("mc") && at < mcCharts.size() && mcCharts[at] >= 0 && mc[at]) {
            const FormSpec& form = *outcomes[at].form;
            const auto k = static_cast<std::size_t>(mcCharts[at]);
            const OutputStatistics& st = *mc[at]->outputs[k];
            return drawDistribution(st, form.outputs[k], percentileMarks(c.calculations[at].uncertainty->percentiles, st), lang,
                                    kDistributionPixels);
        }
        return {};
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
            list << (e.certificate.isEmpty() ? para(e.name)
                                             : QStringLiteral("%1（%2 %3）").arg(para(e.name), esc(L("certificate")), para(e.certificate)));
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

    QString number(double v) const { return casefile::exactNumber(v); }

    // An image of `pixels`' proportions, `width` layout units wide: width
    // and height both given, so that the layout needs no image.
    static QString img(const QString& name, double width, QSize pixels) {
        const double height = width * pixels.height() / std::max(1, pixels.width());
        return QStringLiteral("<img src=\"%1\" width=\"%2\" height=\"%3\"/>")
            .arg(name)
            .arg(std::max(1, static_cast<int>(std::lround(width))))
            .arg(std::max(1, static_cast<int>(std::lround(height))));
    }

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

    void attachmentSection(QString& h) const {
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

// Whether the laid-out document is one the pages can show: every block of
// the body laid out, in order, inside the pages counted, and the last on the
// last page. Empty when it is; else what is wrong. (QTextDocument's layout
// has no error: past its fixed-point range, a million-line text came out as
// one blank page.)
QString layoutProblem(QTextDocument& doc, double pageHeight, int pages) {
    if (pages < 1) {
        return Text::tr("the report's layout has no page");
    }
    if (pages > kMaxPages) {
        return Text::tr("the report would have %1 pages, more than the %2 a report may have").arg(pages).arg(kMaxPages);
    }
    const double height = doc.documentLayout()->documentSize().height();
    // QFixed (26.6 fixed point in an int) holds about 3.3e7: stay well inside.
    if (!std::isfinite(height) || height > 1.6e7 || height > pages * pageHeight + 1) {
        return Text::tr("the report's layout is %1 pixels long, which %2 pages cannot hold").arg(height).arg(pages);
    }
    const QTextFrame* root = doc.rootFrame();
    double lastTop = -1;
    QTextBlock last;
    for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
        const QRectF r = doc.documentLayout()->blockBoundingRect(block);
        if (!std::isfinite(r.top()) || !std::isfinite(r.bottom()) || r.top() < -1 || r.bottom() > pages * pageHeight + 1) {
            return Text::tr("block %1 of the report is laid out outside its %2 pages").arg(block.blockNumber()).arg(pages);
        }
        if (!block.text().isEmpty() && (block.layout() == nullptr || block.layout()->lineCount() == 0)) {
            return Text::tr("block %1 of the report is not laid out").arg(block.blockNumber());
        }
        if (QTextCursor(block).currentFrame() == root) {
            if (r.top() < lastTop - 1) {
                return Text::tr("block %1 of the report is laid out above the one before it").arg(block.blockNumber());
            }
            lastTop = r.top();
            if (!block.text().trimmed().isEmpty()) {
                last = block;
            }
        }
    }
    if (!last.isValid()) {
        return Text::tr("the report's layout is empty");
    }
    const QRectF end = doc.documentLayout()->blockBoundingRect(last);
    if (static_cast<int>(std::floor(end.top() / pageHeight)) != pages - 1) {
        return Text::tr("the end of the report is laid out on page %1, not on the last (%2)")
            .arg(static_cast<int>(std::floor(end.top() / pageHeight)) + 1)
            .arg(pages);
    }
    return {};
}

// User text for one line of the page header: isolated, and elided to `width`
// (device pixels) in the metrics given.
QString headerText(const QString& text, const QFontMetricsF& metrics, double width) {
    const QString shown = visibleBidiControls(text);
    return isolated(metrics.elidedText(shown, Qt::ElideRight, std::max(0.0, width)));
}

ReportResult cancelledResult() {
    ReportResult r;
    r.cancelled = true;
    r.error = Text::tr("the report was cancelled");
    return r;
}

} // namespace

QString reportHtml(const casefile::Case& c, const ReportOptions& options) {
    const CoreTextLanguage coreTexts(options.language);
    Builder b{c, options.language, casefile::canonicalSha256(c), 600};
    b.evaluate(true);
    b.runUncertainty();
    b.readImageSizes();
    return b.html();
}

ReportResult paintReport(const casefile::Case& c, QPagedPaintDevice& device, const ReportOptions& options) {
    ReportResult result;
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        result.error = Text::tr("the report needs a QGuiApplication (fonts)");
        return result;
    }
    Progress progress(options);
    progress.start();
    if (progress.cancelled()) {
        return cancelledResult();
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

    // The work to come, in Progress units.
    int images = 0;
    for (const auto& a : c.attachments) {
        images += a.mimeType.startsWith(QLatin1String("image/")) ? 1 : 0;
    }
    const auto calculations = static_cast<double>(c.calculations.size());
    double monteCarlo = 0;
    for (const auto& calc : c.calculations) {
        monteCarlo += monteCarloUnits(calc);
    }
    const double layoutUnits = 0.1 * (2 * calculations + static_cast<double>(c.attachments.size()) + 4);
    const double paintUnits = layoutUnits + 0.5 * images + 0.1 * calculations;
    progress.setTotal(calculations * (kCalculationUnits + kChartUnits) + monteCarlo + layoutUnits + paintUnits);

    // Images are sized in layout units of 1/96 inch (as QTextDocument's
    // own handler assumes), whatever the screen: the same pages everywhere.
    const double imageScale = device.logicalDpiY() / 96.0;
    Builder b{c, lang, casefile::canonicalSha256(c), body.width() / imageScale, &progress};
    if (!b.evaluate(true) || !b.runUncertainty()) {
        return cancelledResult();
    }
    b.readImageSizes();

    ReportImageHandler imageHandler(imageScale, [&b](const QString& name, QSize pixels) { return b.image(name, pixels); },
                               label("imageUnreadable", lang));
    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&device);
    doc.documentLayout()->registerHandler(QTextFormat::ImageObject, &imageHandler);
    doc.setDefaultFont(reportFont(lang));
    doc.setDefaultStyleSheet(QString::fromLatin1(kStyle));
    doc.setDocumentMargin(0);
    doc.setPageSize(body.size());
    doc.setHtml(b.html());
    if (progress.cancelled()) {
        return cancelledResult();
    }
    relayout(doc);
    keepHeadingsWithNext(doc, body.height());
    const int pages = doc.pageCount();
    if (const QString problem = layoutProblem(doc, body.height(), pages); !problem.isEmpty()) {
        result.error = problem;
        return result;
    }
    progress.step(layoutUnits);
    if (progress.cancelled()) {
        return cancelledResult();
    }

    QPainter painter;
    if (!painter.begin(&device)) {
        result.error = Text::tr("cannot paint on the output device");
        return result;
    }
    QFont small = reportFont(lang);
    small.setPointSizeF(7.5);
    const QFontMetricsF smallMetrics(small, &device);
    const QString header = label("header", lang).arg(QStringLiteral("CrashSpeed"), casefile::softwareVersion(), casefile::softwareCommit());
    // The case number takes what the header's left part leaves, less a gap;
    // a longer one is elided (the first page's table holds all of it).
    const QString caseLabel = label("caseShort", lang);
    const double caseWidth = body.width() - smallMetrics.horizontalAdvance(header) - 8 * dpm -
                             smallMetrics.horizontalAdvance(caseLabel.arg(QString()));
    const QString caseText =
        caseLabel.arg(c.metadata.caseNumber.isEmpty() ? label("none", lang) : headerText(c.metadata.caseNumber, smallMetrics, caseWidth));
    for (int i = 0; i < pages; ++i) {
        if (progress.cancelled()) {
            painter.end();
            return cancelledResult();
        }
        if (i > 0 && !device.newPage()) {
            painter.end();
            result.error = Text::tr("cannot start page %1 of %2 on the output device").arg(i + 1).arg(pages);
            return result;
        }
        // Header and footer.
        painter.setFont(small);
        painter.setPen(QPen(Qt::black, 0.25 * dpm));
        const QRectF head(body.left(), 10 * dpm, body.width(), 8 * dpm);
        painter.drawText(head, Qt::AlignLeft | Qt::AlignBottom, header);
        painter.drawText(head, Qt::AlignRight | Qt::AlignBottom, caseText);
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
        progress.part(paintUnits, static_cast<double>(i + 1) / pages);
    }
    if (!painter.end()) {
        result.error = Text::tr("cannot finish painting the report on the output device");
        return result;
    }
    result.ok = true;
    result.pages = pages;
    result.sha256 = b.sha;
    result.images = imageHandler.made();
    result.unreadableImages = imageHandler.failed();
    progress.finish();
    return result;
}

ReportResult writeReportPdf(const casefile::Case& c, const QString& pdfPath, const ReportOptions& options) {
    ReportResult result;
    if (options.cancel != nullptr && options.cancel->load()) {
        return cancelledResult();
    }
    casefile::SafeFile file(pdfPath);
    if (!file.open()) {
        result.error = file.errorString();
        return result;
    }
    {
        QPdfWriter writer(file.device());
        writer.setResolution(300);
        writer.setCreator(QStringLiteral("CrashSpeed %1 (%2)").arg(casefile::softwareVersion(), casefile::softwareCommit()));
        writer.setTitle(label("title", options.language) + QStringLiteral(" ") + visibleBidiControls(c.metadata.caseNumber));
        result = paintReport(c, writer, options);
    }
    if (!result.ok) {
        // A write that failed (a full disk) is the reason, not what it then
        // made the painter say ("cannot start page 3").
        const auto* written = qobject_cast<const QFileDevice*>(file.device());
        if (!result.cancelled && written != nullptr && written->error() != QFileDevice::NoError) {
            result.error = Text::tr("cannot write %1: %2").arg(QDir::toNativeSeparators(pdfPath), written->errorString());
        }
        file.cancel();
        return result;
    }
    // Cancelled after the last page: still nothing written.
    if (options.cancel != nullptr && options.cancel->load()) {
        file.cancel();
        return cancelledResult();
    }
    if (!file.commit()) {
        result.ok = false;
        result.error = file.errorString();
    }
    return result;
}

} // namespace crashspeed::report
