#include "report/report_chart.h"

#include "report/report_language.h"
#include "report/report_symbol.h"
#include "report/report_text.h"

#include <QFont>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QTextDocument>

#include <algorithm>
#include <cmath>

namespace crashspeed::report {
namespace {

// The curves drawn: the Searle forms' speed bounds, else the vehicle speed,
// else the first output in km/h; the forward analysis charts the throw distance.
std::vector<int> chartOutputs(const FormSpec& form, const InputSpec& x) {
    std::vector<int> out;
    const int lo = form.outputIndex("vc0_min");
    const int hi = form.outputIndex("vc0_max");
    if (lo >= 0 && hi >= 0 && form.outputIndex("vc0") < 0) {
        return {lo, hi};
    }
    if (x.unit == "km/h" && form.outputIndex("sp") >= 0) {
        return {form.outputIndex("sp")};
    }
    for (const char* id : {"vc0", "v1", "v"}) {
        if (const int i = form.outputIndex(id); i >= 0) {
            return {i};
        }
    }
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        if (form.outputs[k].unit == "km/h") {
            return {static_cast<int>(k)};
        }
    }
    return out;
}

double niceStep(double span, int ticks) {
    const double raw = span / std::max(1, ticks);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (raw <= f * mag) {
            return f * mag;
        }
    }
    return 10 * mag;
}

QString tickText(double v, double step) {
    const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step))), 0, 6);
    return QString::number(std::abs(v) < step / 1e6 ? 0.0 : v, 'f', decimals);
}

// What the report's charts share: antialiasing and a font scaled to the
// image. Returns the font's line height.
int setUpPainter(QPainter& p, QSize size) {
    p.setRenderHint(QPainter::Antialiasing);
    QFont font;
    font.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
    font.setPixelSize(std::max(10, size.height() / 28));
    p.setFont(font);
    return p.fontMetrics().height();
}

// A line of HTML (a typeset symbol, its name and unit) in the painter's font,
// in `rect`, centred or from the left (QTextDocument lays out the <sub>).
void drawHtml(QPainter& p, const QRectF& rect, const QString& html, bool centred = true) {
    QTextDocument doc;
    doc.setDocumentMargin(0);
    doc.setDefaultFont(p.font());
    doc.setTextWidth(rect.width());
    doc.setHtml(centred ? QStringLiteral("<div align=\"center\">%1</div>").arg(html) : html);
    p.save();
    p.translate(rect.topLeft());
    doc.drawContents(&p, QRectF(QPointF(0, 0), rect.size()));
    p.restore();
}

// "v₀ — speed before braking (km/h)": the quantity as an axis title.
template <class Spec>
QString axisTitle(const Spec& spec, casefile::Language lang) {
    const QString unit = spec.unit.empty() ? QString() : QStringLiteral(" (%1)").arg(casefile::unitText(spec.unit));
    return detail::symbolHtml(spec) + QStringLiteral(" — ") + detail::esc(casefile::coreText(spec.name, lang) + unit);
}

} // namespace

bool ChartData::valid() const {
    return input >= 0 && !outputs.empty() &&
           std::any_of(curves.begin(), curves.end(), [](const auto& c) { return c.size() >= 2; });
}

ChartData chartData(const casefile::CalculationOutcome& outcome, int samples) {
    ChartData d;
    if (!outcome.ok() || outcome.form->mainInput.empty()) {
        return d;
    }
    const FormSpec& form = *outcome.form;
    const int xi = form.inputIndex(outcome.form->mainInput);
    if (xi < 0 || form.inputs[static_cast<std::size_t>(xi)].isChoice()) {
        return d;
    }
    const InputSpec& x = form.inputs[static_cast<std::size_t>(xi)];
    d.outputs = chartOutputs(form, x);
    if (d.outputs.empty()) {
        return d;
    }
    std::vector<double> values;
    for (const auto& v : outcome.values) {
        values.push_back(v.value);
    }
    const double current = values[static_cast<std::size_t>(xi)];
    // From a quarter to twice the value, inside the valid range.
    const double margin = (x.max - x.min) * 1e-9;
    d.lo = std::max(current > 0 ? current / 4 : current - 1, x.min + (x.minOpen ? margin : 0.0));
    d.hi = std::min(current > 0 ? current * 2 : current + 1, x.max - (x.maxOpen ? margin : 0.0));
    if (!(d.hi > d.lo)) {
        return d;
    }
    d.input = xi;
    d.currentX = current;
    d.curves.resize(d.outputs.size());
    for (int s = 0; s <= samples; ++s) {
        values[static_cast<std::size_t>(xi)] = d.lo + (d.hi - d.lo) * s / samples;
        const EvalResult r = evaluate(form, values);
        if (!r.ok()) {
            continue;
        }
        for (std::size_t k = 0; k < d.outputs.size(); ++k) {
            if (const auto y = r.output(d.outputs[k]); y && std::isfinite(*y)) {
                d.curves[k].push_back({values[static_cast<std::size_t>(xi)], *y});
            }
        }
    }
    for (const int k : d.outputs) {
        d.currentY.push_back(outcome.result.nominal.output(k));
    }
    return d;
}

QImage drawChart(const ChartData& data, const FormSpec& form, casefile::Language lang, QSize size) {
    const CoreTextLanguage coreTexts(lang);
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    if (!data.valid()) {
        return image;
    }
    double ymin = 1e300;
    double ymax = -1e300;
    for (const auto& c : data.curves) {
        for (const auto& p : c) {
            ymin = std::min(ymin, p.second);
            ymax = std::max(ymax, p.second);
        }
    }
    if (ymax - ymin < 1e-9) {
        ymin -= 1;
        ymax += 1;
    }
    const double ystep = niceStep(ymax - ymin, 6);
    ymin = std::floor(ymin / ystep) * ystep;
    ymax = std::ceil(ymax / ystep) * ystep;
    const double xstep = niceStep(data.hi - data.lo, 8);

    QPainter p(&image);
    const int fh = setUpPainter(p, size);
    const QRectF plot(fh * 5.0, fh * 1.5, size.width() - fh * 6.5, size.height() - fh * 5.0);
    const auto px = [&](double x) { return plot.left() + (x - data.lo) / (data.hi - data.lo) * plot.width(); };
    const auto py = [&](double y) { return plot.bottom() - (y - ymin) / (ymax - ymin) * plot.height(); };

    p.setPen(QPen(QColor(220, 220, 220), 1));
    for (double y = ymin; y <= ymax + ystep / 2; y += ystep) {
        p.drawLine(QPointF(plot.left(), py(y)), QPointF(plot.right(), py(y)));
    }
    const double x0 = std::ceil(data.lo / xstep) * xstep;
    for (double x = x0; x <= data.hi + xstep / 1e6; x += xstep) {
        p.drawLine(QPointF(px(x), plot.top()), QPointF(px(x), plot.bottom()));
    }
    p.setPen(QPen(Qt::black, 2));
    p.drawRect(plot);
    for (double y = ymin; y <= ymax + ystep / 2; y += ystep) {
        p.drawText(QRectF(0, py(y) - fh, plot.left() - fh * 0.4, 2.0 * fh), Qt::AlignRight | Qt::AlignVCenter, tickText(y, ystep));
    }
    for (double x = x0; x <= data.hi + xstep / 1e6; x += xstep) {
        p.drawText(QRectF(px(x) - fh * 3, plot.bottom() + fh * 0.2, fh * 6, fh * 1.2), Qt::AlignHCenter | Qt::AlignTop, tickText(x, xstep));
    }
    drawHtml(p, QRectF(plot.left(), plot.bottom() + fh * 1.6, plot.width(), fh * 1.6),
             axisTitle(form.inputs[static_cast<std::size_t>(data.input)], lang));
    QStringList names;
    for (const int k : data.outputs) {
        names << detail::symbolHtml(form.outputs[static_cast<std::size_t>(k)]);
    }
    const auto& firstOut = form.outputs[static_cast<std::size_t>(data.outputs[0])];
    p.save();
    p.translate(fh * 1.2, plot.center().y());
    p.rotate(-90);
    drawHtml(p, QRectF(-plot.height() / 2, -fh, plot.height(), fh * 1.6),
             names.join(QStringLiteral(", ")) +
                 (firstOut.unit.empty() ? QString() : QStringLiteral(" (%1)").arg(detail::esc(casefile::unitText(firstOut.unit)))));
    p.restore();

    const QColor colors[] = {QColor(0, 90, 170), QColor(200, 80, 0), QColor(0, 140, 60)};
    p.setClipRect(plot.adjusted(-4, -4, 4, 4));
    for (std::size_t k = 0; k < data.curves.size(); ++k) {
        const QColor color = colors[k % 3];
        QPainterPath path;
        bool first = true;
        for (const auto& pt : data.curves[k]) {
            const QPointF q(px(pt.first), py(pt.second));
            if (first) {
                path.moveTo(q);
                first = false;
            } else {
                path.lineTo(q);
            }
        }
        p.setPen(QPen(color, std::max(2, size.height() / 200), k == 0 ? Qt::SolidLine : Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        if (k < data.currentY.size() && data.currentY[k]) {
            p.setBrush(color);
            p.setPen(QPen(Qt::black, 1));
            const double r = fh * 0.35;
            p.drawEllipse(QPointF(px(data.currentX), py(*data.currentY[k])), r, r);
        }
    }
    p.setClipping(false);
    // Legend.
    double ly = plot.top() + fh * 0.4;
    for (std::size_t k = 0; k < data.outputs.size() && data.outputs.size() > 1; ++k) {
        p.setPen(QPen(colors[k % 3], 3, k == 0 ? Qt::SolidLine : Qt::DashLine));
        p.drawLine(QPointF(plot.right() - fh * 6, ly + fh * 0.5), QPointF(plot.right() - fh * 4.5, ly + fh * 0.5));
        p.setPen(Qt::black);
        drawHtml(p, QRectF(plot.right() - fh * 4.2, ly, fh * 4.2, fh * 1.4), names[static_cast<qsizetype>(k)], false);
        ly += fh * 1.2;
    }
    p.end();
    return image;
}

int distributionOutput(const FormSpec& form, const MonteCarloResult& result) {
    const auto has = [&](int k) {
        return k >= 0 && static_cast<std::size_t>(k) < result.outputs.size() && result.outputs[static_cast<std::size_t>(k)];
    };
    if (const int x = form.mainInput.empty() ? -1 : form.inputIndex(form.mainInput); x >= 0) {
        for (const int k : chartOutputs(form, form.inputs[static_cast<std::size_t>(x)])) {
            if (has(k)) {
                return k;
            }
        }
    }
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        if (has(static_cast<int>(k))) {
            return static_cast<int>(k);
        }
    }
    return -1;
}

QImage drawDistribution(const OutputStatistics& st, const OutputSpec& out,
                        const std::vector<std::pair<double, double>>& percentiles, casefile::Language lang, QSize size) {
    const CoreTextLanguage coreTexts(lang);
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    const Histogram& hist = st.histogram;
    const std::size_t bins = hist.counts.size();
    std::uint64_t total = 0;
    std::uint64_t highest = 0;
    for (const auto n : hist.counts) {
        total += n;
        highest = std::max(highest, n);
    }
    if (bins == 0 || total == 0) {
        return image;
    }
    double lo = hist.low;
    double hi = hist.high;
    if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(lo)))) {
        lo -= 0.5;
        hi += 0.5;
    }
    const double ytop = static_cast<double>(highest) / static_cast<double>(total) * 1.1;
    const double ystep = niceStep(ytop, 5);
    const double ymax = std::ceil(ytop / ystep) * ystep;
    const double xstep = niceStep(hi - lo, 8);

    QPainter p(&image);
    const int fh = setUpPainter(p, size);
    const QRectF plot(fh * 5.0, fh * 1.5, size.width() - fh * 9.0, size.height() - fh * 5.0);
    const auto px = [&](double x) { return plot.left() + (x - lo) / (hi - lo) * plot.width(); };
    const auto py = [&](double share) { return plot.bottom() - share / ymax * plot.height(); };
    const auto pc = [&](double cumulative) { return plot.bottom() - cumulative * plot.height(); };

    p.setPen(QPen(QColor(220, 220, 220), 1));
    for (double y = 0; y <= ymax + ystep / 2; y += ystep) {
        p.drawLine(QPointF(plot.left(), py(y)), QPointF(plot.right(), py(y)));
    }
    // Bars.
    const double width = (hist.high - hist.low) / static_cast<double>(bins);
    p.setPen(QPen(QColor(0, 60, 120), 1));
    p.setBrush(QColor(120, 170, 220));
    for (std::size_t b = 0; b < bins; ++b) {
        const double share = static_cast<double>(hist.counts[b]) / static_cast<double>(total);
        const double x0 = hist.low + width * static_cast<double>(b);
        const double x1 = bins == 1 ? hi : x0 + width;
        p.drawRect(QRectF(QPointF(px(bins == 1 ? lo : x0), py(share)), QPointF(px(x1), plot.bottom())));
    }
    // The cumulative distribution at the bins' edges.
    QPainterPath cdf;
    cdf.moveTo(px(bins == 1 ? lo : hist.low), pc(0));
    std::uint64_t running = 0;
    for (std::size_t b = 0; b < bins; ++b) {
        running += hist.counts[b];
        const double x1 = bins == 1 ? hi : hist.low + width * static_cast<double>(b + 1);
        cdf.lineTo(px(x1), pc(static_cast<double>(running) / static_cast<double>(total)));
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(200, 80, 0), std::max(2, size.height() / 200)));
    p.drawPath(cdf);
    // Percentiles.
    for (const auto& [percent, value] : percentiles) {
        if (value < lo || value > hi) {
            continue;
        }
        p.setPen(QPen(QColor(60, 60, 60), 2, Qt::DashLine));
        p.drawLine(QPointF(px(value), plot.top()), QPointF(px(value), plot.bottom()));
        p.setPen(Qt::black);
        p.drawText(QRectF(px(value) - fh * 3, plot.top() - fh * 1.4, fh * 6, fh * 1.3), Qt::AlignHCenter | Qt::AlignBottom,
                   QStringLiteral("P%1").arg(QLocale::c().toString(percent, 'g', 4)));
    }
    // Frame, ticks, labels.
    p.setPen(QPen(Qt::black, 2));
    p.setBrush(Qt::NoBrush);
    p.drawRect(plot);
    for (double y = 0; y <= ymax + ystep / 2; y += ystep) {
        p.drawText(QRectF(0, py(y) - fh, plot.left() - fh * 0.4, 2.0 * fh), Qt::AlignRight | Qt::AlignVCenter,
                   QStringLiteral("%1 %").arg(tickText(y * 100, ystep * 100)));
    }
    for (int k = 0; k <= 4; ++k) {
        p.drawText(QRectF(plot.right() + fh * 0.4, pc(k / 4.0) - fh, fh * 3.5, 2.0 * fh), Qt::AlignLeft | Qt::AlignVCenter,
                   QString::number(k / 4.0, 'f', 2));
    }
    const double x0 = std::ceil(lo / xstep) * xstep;
    for (double x = x0; x <= hi + xstep / 1e6; x += xstep) {
        p.drawText(QRectF(px(x) - fh * 3, plot.bottom() + fh * 0.2, fh * 6, fh * 1.2), Qt::AlignHCenter | Qt::AlignTop, tickText(x, xstep));
    }
    drawHtml(p, QRectF(plot.left(), plot.bottom() + fh * 1.6, plot.width(), fh * 1.6), axisTitle(out, lang));
    p.end();
    return image;
}

} // namespace crashspeed::report
