// The legend of a chart: its entries laid out in as many lines as the width
// needs, each entry whole (a swatch in the series' colour and line style,
// then its name, rich text). Qt Charts' own legend is one row that cuts its
// entries short ("μ…", "curr…", bare squares at 150 %: issue #15).
#pragma once

#include <QLabel>
#include <QStringList>

class QAbstractSeries;
class QChart;

namespace crashspeed::ui {

class ChartLegend : public QLabel {
    Q_OBJECT

public:
    explicit ChartLegend(QWidget* parent = nullptr);

    // The entries of the chart's series that have a name and whose Qt legend
    // marker is visible (the charts hide empty series that way).
    static QStringList entriesOf(const QChart& chart);
    // One entry: the swatch of `series` and its name.
    static QString entryHtml(const QAbstractSeries& series);

    void setEntries(const QStringList& entries);
    const QStringList& entries() const { return entries_; }
    // Lays the entries out for `width` pixels (greedy, whole entries per
    // line) and returns the height they take; 0 without entries.
    int layOut(int width);
    // The widest entry, in pixels: what one line must hold.
    int widestEntry() const;

private:
    int entryWidth(const QString& html) const;

    QStringList entries_;
    int laidOutWidth_ = -1;
};

} // namespace crashspeed::ui
