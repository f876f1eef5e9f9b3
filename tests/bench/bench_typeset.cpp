// The typesetter's figures: the time to lay out the longest sample formula
// (afresh and from the cache) and to paint it. With --png DIR it also
// renders every sample at 10 pt and 20 pt, and the first and the sixth
// broken at a narrow width (26 pixels a point), into DIR, to look at
// (nothing is checked). --points N renders at N pt instead, --tex TEX
// renders TEX instead of the samples, --boxes draws the layout's boxes
// behind, --zoom N scales the images up N times pixel by pixel (to look at
// a screen size closely). --pdf FILE writes the samples into a PDF.
#include "typeset/formula_layout.h"

#include "typeset_tests/sample_formulas.h"

#include <QDir>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>

#include <algorithm>
#include <cstdio>

using namespace crashspeed::typeset;

namespace {

QFont formulaFont(qreal points) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(points);
    return font;
}

int zoomFactor = 1;  // --zoom N: the image scaled up N times, pixel by pixel

void writePng(const QString& path, const QString& tex, qreal points, qreal maxWidth, bool boxes) {
    QImage probe(1, 1, QImage::Format_ARGB32);
    const FormulaLayout layout = layoutFormula(tex, formulaFont(points), maxWidth, &probe);
    const int margin = static_cast<int>(points);
    QImage image(static_cast<int>(layout.size.width()) + 2 * margin, static_cast<int>(layout.size.height()) + 2 * margin,
                 QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    if (boxes) {
        painter.setPen(QColor(255, 160, 160));
        for (const Box& box : layout.boxes) {
            painter.drawRect(box.rect.translated(margin, margin));
        }
    }
    paintFormula(painter, layout, QPointF(margin, margin), Qt::black);
    painter.end();
    if (zoomFactor > 1) {
        image = image.scaled(image.size() * zoomFactor, Qt::IgnoreAspectRatio, Qt::FastTransformation);
    }
    image.save(path);
    std::printf("%s  %.0f x %.0f, %d line(s)%s%s\n", qPrintable(path), layout.size.width(), layout.size.height(),
                layout.lineCount, layout.overflow ? ", overflow" : "",
                layout.error ? qPrintable(QStringLiteral(", error: ") + layout.error->message) : "");
}

// Every sample on one A4 page at 10 pt, one under the other, the first also
// broken at 6 cm.
void writePdf(const QString& path) {
    QPdfWriter writer(path);
    QPainter painter(&writer);
    const qreal width = 6 / 2.54 * writer.resolution();
    qreal y = writer.resolution() / 2.0;
    QStringList all = samples::formulas();
    all << all.front();
    for (qsizetype i = 0; i < all.size(); ++i) {
        const qreal maxWidth = i + 1 == all.size() ? width : kNoLineBreaking;
        const FormulaLayout layout = layoutFormula(all.at(i), formulaFont(10), maxWidth, &writer);
        paintFormula(painter, layout, QPointF(writer.resolution() / 2.0, y), Qt::black);
        y += layout.size.height() + writer.resolution() / 4.0;
    }
    std::printf("%s\n", qPrintable(path));
}

double microseconds(const QElapsedTimer& timer, int runs) { return static_cast<double>(timer.nsecsElapsed()) / 1000.0 / runs; }

} // namespace

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    const QString tex = samples::longest();
    const QFont font = formulaFont(10);
    QImage image(800, 200, QImage::Format_ARGB32);

    layoutFormula(tex, font, kNoLineBreaking, &image);  // fonts loaded
    constexpr int runs = 200;
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < runs; ++i) {
        layoutFormula(tex, font, kNoLineBreaking, &image);
    }
    std::printf("layout of the longest formula, afresh:    %8.1f µs\n", microseconds(timer, runs));
    cachedLayout(tex, font, kNoLineBreaking, &image);
    timer.restart();
    for (int i = 0; i < runs; ++i) {
        cachedLayout(tex, font, kNoLineBreaking, &image);
    }
    std::printf("layout of the longest formula, cached:    %8.1f µs\n", microseconds(timer, runs));
    const auto layout = cachedLayout(tex, font, kNoLineBreaking, &image);
    QPainter painter(&image);
    timer.restart();
    for (int i = 0; i < runs; ++i) {
        paintFormula(painter, *layout, QPointF(10, 10), Qt::black);
    }
    painter.end();
    std::printf("painting it into a QImage:                %8.1f µs\n", microseconds(timer, runs));

    const QStringList args = app.arguments();
    if (const qsizetype pdf = args.indexOf(QStringLiteral("--pdf")); pdf > 0 && pdf + 1 < args.size()) {
        writePdf(args.at(pdf + 1));
    }
    const qsizetype png = args.indexOf(QStringLiteral("--png"));
    if (png > 0 && png + 1 < args.size()) {
        const QString dir = args.at(png + 1);
        QDir().mkpath(dir);
        const bool boxes = args.contains(QStringLiteral("--boxes"));
        if (const qsizetype z = args.indexOf(QStringLiteral("--zoom")); z > 0 && z + 1 < args.size()) {
            zoomFactor = std::max(1, args.at(z + 1).toInt());
        }
        QList<int> sizes{10, 20};
        if (const qsizetype p = args.indexOf(QStringLiteral("--points")); p > 0 && p + 1 < args.size()) {
            sizes = {args.at(p + 1).toInt()};
        }
        QStringList all = samples::formulas();
        if (const qsizetype t = args.indexOf(QStringLiteral("--tex")); t > 0 && t + 1 < args.size()) {
            all = {args.at(t + 1)};
        }
        for (qsizetype i = 0; i < all.size(); ++i) {
            for (const int points : sizes) {
                writePng(QStringLiteral("%1/formula-%2-%3pt.png").arg(dir).arg(i + 1).arg(points), all.at(i), points,
                         kNoLineBreaking, boxes);
            }
        }
        if (all.size() == samples::formulas().size()) {
            for (const int points : sizes) {
                for (const int sample : {1, 6}) {
                    writePng(QStringLiteral("%1/formula-%2-%3pt-narrow.png").arg(dir).arg(sample).arg(points),
                             all.at(sample - 1), points, 26.0 * points, boxes);
                }
            }
        }
    }
    return 0;
}
