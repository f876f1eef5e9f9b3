#include "charts/chart_legend.h"

#include <QAbstractSeries>
#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QScatterSeries>
#include <QTextDocument>
#include <QXYSeries>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

constexpr auto kEntryGap = "&nbsp;&nbsp;&nbsp;&nbsp;";

// The swatch as characters in the series' colour: a line ━━ (dashed ╍╍,
// dotted ┅┅), a dot ● for points, a square ■ for areas.
QString swatch(const QAbstractSeries& series) {
    QColor color;
    QString glyphs;
    if (const auto* area = qobject_cast<const QAreaSeries*>(&series)) {
        color = area->brush().color();
        color.setAlpha(255);
        glyphs = QStringLiteral("■");
    } else if (const auto* points = qobject_cast<const QScatterSeries*>(&series)) {
        color = points->color();
        glyphs = QStringLiteral("●");
    } else if (const auto* line = qobject_cast<const QXYSeries*>(&series)) {
        color = line->pen().color();
        color.setAlpha(255);
        const Qt::PenStyle style = line->pen().style();
        glyphs = style == Qt::DashLine ? QStringLiteral("╍╍") : style == Qt::SolidLine ? QStringLiteral("━━")
                                                                                       : QStringLiteral("┅┅");
    }
    return QStringLiteral("<span style=\"color:%1\"><b>%2</b></span>").arg(color.name(), glyphs);
}

} // namespace

ChartLegend::ChartLegend(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("chart-legend"));
    setTextFormat(Qt::RichText);
    setWordWrap(false);
    setAlignment(Qt::AlignHCenter | Qt::AlignTop);
    setAttribute(Qt::WA_TransparentForMouseEvents);
}

QString ChartLegend::entryHtml(const QAbstractSeries& series) {
    return QStringLiteral("%1&nbsp;%2").arg(swatch(series), series.name());
}

QStringList ChartLegend::entriesOf(const QChart& chart) {
    QStringList out;
    const auto markers = chart.legend()->markers();
    for (QLegendMarker* marker : markers) {
        const QAbstractSeries* series = marker->series();
        if (series != nullptr && marker->isVisible() && series->isVisible() && !series->name().isEmpty()) {
            out << entryHtml(*series);
        }
    }
    return out;
}

void ChartLegend::setEntries(const QStringList& entries) {
    if (entries != entries_) {
        entries_ = entries;
        laidOutWidth_ = -1;
    }
}

int ChartLegend::entryWidth(const QString& html) const {
    QTextDocument doc;
    doc.setDefaultFont(font());
    doc.setDocumentMargin(0);
    doc.setHtml(html);
    return static_cast<int>(std::ceil(doc.idealWidth()));
}

int ChartLegend::widestEntry() const {
    int widest = 0;
    for (const QString& e : entries_) {
        widest = std::max(widest, entryWidth(e));
    }
    return widest;
}

int ChartLegend::layOut(int width) {
    if (entries_.isEmpty()) {
        setText(QString());
        laidOutWidth_ = width;
        return 0;
    }
    if (width != laidOutWidth_) {
        const int gap = entryWidth(QString::fromLatin1(kEntryGap));
        QStringList lines;
        QString line;
        int used = 0;
        for (const QString& e : entries_) {
            const int w = entryWidth(e);
            if (!line.isEmpty() && used + gap + w > width) {
                lines << line;
                line.clear();
                used = 0;
            }
            line += (line.isEmpty() ? QString() : QString::fromLatin1(kEntryGap)) + e;
            used += (used == 0 ? 0 : gap) + w;
        }
        lines << line;
        setText(lines.join(QStringLiteral("<br>")));
        laidOutWidth_ = width;
    }
    return sizeHint().height();
}

} // namespace crashspeed::ui
