#include "widgets/action_icons.h"

#include <QApplication>
#include <QGuiApplication>
#include <QIconEngine>
#include <QPainter>
#include <QPainterPath>
#include <QPalette>
#include <QPixmap>
#include <QPixmapCache>
#include <QProxyStyle>

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

constexpr qreal kGrid = 24;     // the icons are drawn on a 24 × 24 grid
constexpr qreal kStroke = 1.75;  // line width, in grid units

QPainterPath folder() {
    QPainterPath p;
    p.moveTo(2.5, 5);
    p.lineTo(9, 5);
    p.lineTo(11, 7.5);
    p.lineTo(21.5, 7.5);
    p.lineTo(21.5, 19.5);
    p.lineTo(2.5, 19.5);
    p.closeSubpath();
    return p;
}

QPainterPath sheet(qreal left, qreal top, qreal right, qreal bottom) {
    QPainterPath p;
    p.addRect(QRectF(QPointF(left, top), QPointF(right, bottom)));
    return p;
}

// An arrowhead at the end of a path, along its tangent there.
void arrowHead(QPainter& painter, const QPainterPath& path) {
    const QPointF tip = path.pointAtPercent(1);
    const qreal back = qDegreesToRadians(path.angleAtPercent(1) + 180);  // counter-clockwise, y up
    const auto barb = [&](qreal turn) {
        return tip + 4.5 * QPointF(std::cos(back + turn), -std::sin(back + turn));
    };
    painter.drawPolyline(QPolygonF{barb(qDegreesToRadians(40.0)), tip, barb(qDegreesToRadians(-40.0))});
}

// An arrow along an arc of a circle, from `start` over `span` degrees
// (counter-clockwise), its head at the end.
void arcArrow(QPainter& painter, const QRectF& circle, qreal start, qreal span) {
    QPainterPath arc;
    arc.arcMoveTo(circle, start);
    arc.arcTo(circle, start, span);
    painter.drawPath(arc);
    arrowHead(painter, arc);
}

// A turning arrow over the top of a circle, from the right end to the left
// one (undo); redo is its mirror image.
void turningArrow(QPainter& painter) { arcArrow(painter, QRectF(5, 8, 14, 14), 0, 180); }

void straightArrow(QPainter& painter) {  // down; up is its mirror image
    painter.drawLine(QPointF(12, 3.5), QPointF(12, 20.5));
    painter.drawPolyline(QPolygonF{{5.5, 14}, {12, 20.5}, {18.5, 14}});
}

void draw(QPainter& painter, ActionIcon which, const QColor& ink) {
    QPen pen(ink, kStroke, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    switch (which) {
    case ActionIcon::newCase:
        painter.drawPolygon(QPolygonF{{5, 2.5}, {14, 2.5}, {19, 7.5}, {19, 21.5}, {5, 21.5}});
        painter.drawPolyline(QPolygonF{{14, 2.5}, {14, 7.5}, {19, 7.5}});
        break;
    case ActionIcon::open:
        painter.drawPath(folder());
        break;
    case ActionIcon::save:
        painter.drawPolygon(QPolygonF{{3, 3}, {18, 3}, {21, 6}, {21, 21}, {3, 21}});
        painter.drawPolyline(QPolygonF{{7, 3}, {7, 8.5}, {16, 8.5}, {16, 3}});
        painter.drawRect(QRectF(6.5, 13, 11, 8));
        break;
    case ActionIcon::addToCase:
        painter.drawPath(folder());
        painter.drawLine(QPointF(12, 10.5), QPointF(12, 16.5));
        painter.drawLine(QPointF(9, 13.5), QPointF(15, 13.5));
        break;
    case ActionIcon::caseInfo:
        painter.drawEllipse(QPointF(12, 12), 9.5, 9.5);
        painter.drawLine(QPointF(12, 11), QPointF(12, 17));
        painter.setBrush(ink);
        painter.setPen(Qt::NoPen);
        painter.drawEllipse(QPointF(12, 7.5), 1.3, 1.3);
        break;
    case ActionIcon::saveImage:
        painter.drawRect(QRectF(2.5, 4.5, 19, 15));
        painter.drawPolyline(QPolygonF{{5, 17}, {10, 11}, {13.5, 15}, {16, 12.5}, {19, 17}});
        painter.drawEllipse(QPointF(16, 8.5), 1.4, 1.4);
        break;
    case ActionIcon::undo:
        turningArrow(painter);
        break;
    case ActionIcon::redo:
        painter.translate(kGrid, 0);
        painter.scale(-1, 1);
        turningArrow(painter);
        break;
    case ActionIcon::copyResults:
        painter.drawPolyline(QPolygonF{{8.5, 7}, {8.5, 2.5}, {20.5, 2.5}, {20.5, 16.5}, {16, 16.5}});
        painter.drawPath(sheet(3.5, 7, 16, 21.5));
        painter.drawLine(QPointF(6.5, 12), QPointF(13, 12));
        painter.drawLine(QPointF(6.5, 16), QPointF(13, 16));
        break;
    case ActionIcon::reset:
        arcArrow(painter, QRectF(4, 4, 16, 16), 90, 290);
        break;
    case ActionIcon::next:
        straightArrow(painter);
        break;
    case ActionIcon::previous:
        painter.translate(0, kGrid);
        painter.scale(1, -1);
        straightArrow(painter);
        break;
    case ActionIcon::moreRight:
        painter.drawPolyline(QPolygonF{{6, 6}, {12, 12}, {6, 18}});
        painter.drawPolyline(QPolygonF{{12, 6}, {18, 12}, {12, 18}});
        break;
    case ActionIcon::moreDown:
        painter.drawPolyline(QPolygonF{{6, 6}, {12, 12}, {18, 6}});
        painter.drawPolyline(QPolygonF{{6, 12}, {12, 18}, {18, 12}});
        break;
    case ActionIcon::range:
        painter.drawLine(QPointF(3.5, 5), QPointF(3.5, 19));
        painter.drawLine(QPointF(20.5, 5), QPointF(20.5, 19));
        painter.drawLine(QPointF(7, 12), QPointF(17, 12));
        painter.drawPolyline(QPolygonF{{10, 9}, {7, 12}, {10, 15}});
        painter.drawPolyline(QPolygonF{{14, 9}, {17, 12}, {14, 15}});
        break;
    case ActionIcon::basis:
        painter.drawPolygon(QPolygonF{{2.5, 12}, {8, 5.5}, {21.5, 5.5}, {21.5, 18.5}, {8, 18.5}});
        painter.drawEllipse(QPointF(8.5, 12), 1.5, 1.5);
        painter.drawLine(QPointF(12.5, 10), QPointF(18.5, 10));
        painter.drawLine(QPointF(12.5, 14), QPointF(17, 14));
        break;
    case ActionIcon::annexTable:
        painter.drawRect(QRectF(2.5, 4, 19, 16));
        painter.drawLine(QPointF(2.5, 9), QPointF(21.5, 9));
        painter.drawLine(QPointF(2.5, 14.5), QPointF(21.5, 14.5));
        painter.drawLine(QPointF(9, 4), QPointF(9, 20));
        painter.drawLine(QPointF(15, 4), QPointF(15, 20));
        break;
    case ActionIcon::warning: {
        const QPolygonF triangle{{12, 2}, {22.5, 21}, {1.5, 21}};
        painter.setPen(QPen(QColor(0x8d, 0x5a, 0x00), 1.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        painter.setBrush(QColor(0xf9, 0xa8, 0x25));
        painter.drawPolygon(triangle);
        pen.setColor(Qt::black);
        pen.setWidthF(2.2);
        painter.setPen(pen);
        painter.drawLine(QPointF(12, 8.5), QPointF(12, 14.5));
        painter.drawPoint(QPointF(12, 18));
        break;
    }
    }
}

// The ink of a mode: the palette's button text, its disabled colour, or the
// highlighted text for a selected item.
QColor ink(QIcon::Mode mode) {
    const QPalette palette = QGuiApplication::palette();
    switch (mode) {
    case QIcon::Disabled:
        return palette.color(QPalette::Disabled, QPalette::ButtonText);
    case QIcon::Selected:
        return palette.color(QPalette::Active, QPalette::HighlightedText);
    default:
        return palette.color(QPalette::Active, QPalette::ButtonText);
    }
}

class VectorIconEngine : public QIconEngine {
public:
    explicit VectorIconEngine(ActionIcon which) : which_(which) {}

    void paint(QPainter* painter, const QRect& rect, QIcon::Mode mode, QIcon::State) override {
        const qreal side = std::min(rect.width(), rect.height());
        painter->save();
        painter->setRenderHint(QPainter::Antialiasing);
        painter->translate(rect.x() + (rect.width() - side) / 2.0, rect.y() + (rect.height() - side) / 2.0);
        painter->scale(side / kGrid, side / kGrid);
        draw(*painter, which_, ink(mode));
        painter->restore();
    }

    QPixmap pixmap(const QSize& size, QIcon::Mode mode, QIcon::State state) override {
        return scaledPixmap(size, mode, state, 1.0);
    }

    // Drawn once per size, ratio, mode and colour (toolbars ask on every paint).
    QPixmap scaledPixmap(const QSize& size, QIcon::Mode mode, QIcon::State state, qreal scale) override {
        const QSize pixels = (QSizeF(size) * scale).toSize();
        const QString key = QStringLiteral("crashspeed-icon-%1-%2x%3@%4-%5-%6")
                                .arg(static_cast<int>(which_))
                                .arg(pixels.width())
                                .arg(pixels.height())
                                .arg(scale)
                                .arg(static_cast<int>(mode))
                                .arg(ink(mode).rgba());
        QPixmap pixmap;
        if (!QPixmapCache::find(key, &pixmap)) {
            pixmap = QPixmap(pixels);
            pixmap.fill(Qt::transparent);
            QPainter painter(&pixmap);
            paint(&painter, QRect(QPoint(), pixels), mode, state);
            painter.end();
            pixmap.setDevicePixelRatio(scale);
            QPixmapCache::insert(key, pixmap);
        }
        return pixmap;
    }

    QSize actualSize(const QSize& size, QIcon::Mode, QIcon::State) override { return size; }
    QIconEngine* clone() const override { return new VectorIconEngine(which_); }
    QString key() const override { return QStringLiteral("crashspeed-vector"); }

private:
    ActionIcon which_;
};

class ApplicationStyle : public QProxyStyle {
public:
    QIcon standardIcon(StandardPixmap which, const QStyleOption* option, const QWidget* widget) const override {
        switch (which) {
        case SP_ToolBarHorizontalExtensionButton:
            return actionIcon(ActionIcon::moreRight);
        case SP_ToolBarVerticalExtensionButton:
            return actionIcon(ActionIcon::moreDown);
        case SP_MessageBoxWarning:
            return actionIcon(ActionIcon::warning);
        default:
            return QProxyStyle::standardIcon(which, option, widget);
        }
    }
};

} // namespace

QIcon actionIcon(ActionIcon which) { return QIcon(new VectorIconEngine(which)); }

void installApplicationStyle() {
    QApplication::setStyle(new ApplicationStyle);  // the application owns it
}

} // namespace crashspeed::ui
