#include "report/report_formula.h"

#include "typeset/formula_layout.h"

#include <QAbstractTextDocumentLayout>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>

#include <cmath>
#include <functional>

namespace crashspeed::report {
namespace {

const QString kPrefix = QStringLiteral("report://formula/");

// Calls `f(cursor over the image, its format, formula index)` for every
// formula image of the document, in order (including those in tables).
void forEachFormulaImage(QTextDocument& doc, const std::function<void(QTextCursor&, QTextImageFormat, qsizetype)>& f) {
    for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            if (!fragment.isValid() || !fragment.charFormat().isImageFormat()) {
                continue;
            }
            const QTextImageFormat image = fragment.charFormat().toImageFormat();
            const qsizetype index = formulaIndex(image.name());
            if (index < 0) {
                continue;
            }
            // One image a character: a fragment may hold several alike.
            for (int k = 0; k < fragment.length(); ++k) {
                QTextCursor cursor(&doc);
                cursor.setPosition(fragment.position() + k);
                cursor.setPosition(fragment.position() + k + 1, QTextCursor::KeepAnchor);
                f(cursor, image, index);
            }
        }
    }
}

} // namespace

QString formulaImageName(qsizetype index) { return kPrefix + QString::number(index); }

qsizetype formulaIndex(const QString& imageName) {
    if (!imageName.startsWith(kPrefix)) {
        return -1;
    }
    bool ok = false;
    const qsizetype i = imageName.mid(kPrefix.size()).toLongLong(&ok);
    return ok && i >= 0 ? i : -1;
}

QFont formulaFont() {
    QFont font;
    font.setFamilies({QStringLiteral("DejaVu Serif"), QStringLiteral("AR PL UMing CN"), QStringLiteral("Noto Serif CJK SC")});
    font.setPointSizeF(10);
    return font;
}

namespace {
// What no line break can narrow enough (a long radicand) is shrunk to the width.
double fitScale(const typeset::FormulaLayout& layout, double maxWidth) {
    return layout.size.width() > maxWidth && layout.size.width() > 0 ? maxWidth / layout.size.width() : 1.0;
}

// Room above and below a formula: a denominator's subscript reaches a
// little below the layout's box (m₂ of Table A.1 row 1 lost its foot in
// the .odt's pictures).
double padding(const QPaintDevice* device) { return QFontMetricsF(formulaFont(), device).height() * 0.15; }
} // namespace

QSizeF FormulaObjectHandler::intrinsicSize(QTextDocument* doc, int /*posInDocument*/, const QTextFormat& format) {
    const QString tex = format.property(kFormulaTexProperty).toString();
    const QPaintDevice* device = doc != nullptr ? doc->documentLayout()->paintDevice() : nullptr;
    const auto layout = typeset::cachedLayout(tex, formulaFont(), maxWidth_, device);
    if (layout->error) {
        return {1, 1};
    }
    return layout->size * fitScale(*layout, maxWidth_) + QSizeF(0, 2 * padding(device));
}

void FormulaObjectHandler::drawObject(QPainter* painter, const QRectF& rect, QTextDocument* doc, int /*posInDocument*/,
                                      const QTextFormat& format) {
    const QString tex = format.property(kFormulaTexProperty).toString();
    const QPaintDevice* device = doc != nullptr ? doc->documentLayout()->paintDevice() : painter->device();
    const auto layout = typeset::cachedLayout(tex, formulaFont(), maxWidth_, device);
    if (layout->error) {
        return;
    }
    painter->save();
    painter->translate(rect.topLeft() + QPointF(0, padding(device)));
    const double scale = fitScale(*layout, maxWidth_);
    painter->scale(scale, scale);
    typeset::paintFormula(*painter, *layout, QPointF(0, 0), Qt::black);
    painter->restore();
}

void embedFormulas(QTextDocument& doc, const QStringList& formulas) {
    forEachFormulaImage(doc, [&formulas](QTextCursor& cursor, QTextImageFormat image, qsizetype index) {
        QTextCharFormat format = image;
        format.setObjectType(kFormulaObject);
        format.setProperty(kFormulaTexProperty, index < formulas.size() ? formulas[index] : QString());
        cursor.setCharFormat(format);
    });
}

void formulaPictures(QTextDocument& doc, const QStringList& formulas, double maxWidth, double dpi) {
    const double scale = dpi / 96.0;
    forEachFormulaImage(doc, [&](QTextCursor& cursor, QTextImageFormat image, qsizetype index) {
        QImage probe(1, 1, QImage::Format_ARGB32);
        probe.setDotsPerMeterX(static_cast<int>(std::lround(dpi / 0.0254)));
        probe.setDotsPerMeterY(probe.dotsPerMeterX());
        const QString tex = index < formulas.size() ? formulas[index] : QString();
        const auto layout = typeset::cachedLayout(tex, formulaFont(), maxWidth * scale, &probe);
        if (layout->error || layout->size.isEmpty()) {
            return;
        }
        const double pad = padding(&probe);
        QImage picture(std::max(1, static_cast<int>(std::ceil(layout->size.width()))),
                       std::max(1, static_cast<int>(std::ceil(layout->size.height() + 2 * pad))), QImage::Format_ARGB32);
        picture.setDotsPerMeterX(probe.dotsPerMeterX());
        picture.setDotsPerMeterY(probe.dotsPerMeterY());
        picture.fill(Qt::white);
        QPainter painter(&picture);
        typeset::paintFormula(painter, *layout, QPointF(0, pad), Qt::black);
        painter.end();
        doc.addResource(QTextDocument::ImageResource, QUrl(image.name()), picture);
        const double fit = fitScale(*layout, maxWidth * scale);
        image.setWidth(picture.width() / scale * fit);
        image.setHeight(picture.height() / scale * fit);
        cursor.setCharFormat(image);
    });
}

} // namespace crashspeed::report
