#include "report/report_images.h"

#include <QPaintDevice>
#include <QPainter>
#include <QTextFormat>

#include <algorithm>
#include <cmath>
#include <utility>

namespace crashspeed::report {

ReportImageHandler::ReportImageHandler(double scale, Source source, QString unreadable, double maxDpi)
    : scale_(scale), source_(std::move(source)), unreadable_(std::move(unreadable)), maxDpi_(maxDpi) {}

QSizeF ReportImageHandler::intrinsicSize(QTextDocument* /*doc*/, int /*posInDocument*/, const QTextFormat& format) {
    const QTextImageFormat image = format.toImageFormat();
    return {std::max(1.0, image.width()) * scale_, std::max(1.0, image.height()) * scale_};
}

void ReportImageHandler::drawObject(QPainter* painter, const QRectF& rect, QTextDocument* /*doc*/, int /*posInDocument*/,
                                    const QTextFormat& format) {
    const QString name = format.toImageFormat().name();
    if (name != lastName_) {
        last_ = QImage();  // the previous image goes before the next is made
        lastName_ = name;
        const QPaintDevice* device = painter->device();
        const double dpi = device != nullptr ? device->logicalDpiX() : maxDpi_;
        const double factor = dpi > maxDpi_ ? maxDpi_ / dpi : 1.0;
        const QSize pixels(std::max(1, static_cast<int>(std::lround(rect.width() * factor))),
                           std::max(1, static_cast<int>(std::lround(rect.height() * factor))));
        if (source_) {
            last_ = source_(name, pixels);
        }
        if (last_.isNull()) {
            ++failed_;
        } else {
            ++made_;
        }
    }
    if (last_.isNull()) {
        painter->save();
        painter->setPen(QPen(Qt::black, 0));
        painter->drawRect(rect);
        painter->drawText(rect, Qt::AlignCenter | Qt::TextWordWrap, unreadable_);
        painter->restore();
        return;
    }
    painter->drawImage(rect, last_);
}

} // namespace crashspeed::report
