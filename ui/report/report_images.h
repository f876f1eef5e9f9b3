// The report's images, drawn when the page that holds them is painted: an
// attachment decoded then, once, at the size it is printed, a chart drawn
// then; nothing is kept after its page. QTextDocument's own image handler
// needs every image as a resource, full size, for the document's whole life
// (32 scene photographs of 5600² pixels: 4 GB).
#pragma once

#include <QImage>
#include <QObject>
#include <QSizeF>
#include <QString>
#include <QTextObjectInterface>

#include <functional>

namespace crashspeed::report {

class ReportImageHandler : public QObject, public QTextObjectInterface {
    Q_OBJECT
    Q_INTERFACES(QTextObjectInterface)

public:
    // The image named `name` (the <img> src) at `pixels`; a null image when
    // it cannot be made (the box then says `unreadable`).
    using Source = std::function<QImage(const QString& name, QSize pixels)>;

    // An <img> carries its width and height (both required) in layout units;
    // `scale` turns them into the device's pixels. `maxDpi` bounds the
    // resolution an image is made at, whatever the device's.
    ReportImageHandler(double scale, Source source, QString unreadable, double maxDpi = 300);

    QSizeF intrinsicSize(QTextDocument* doc, int posInDocument, const QTextFormat& format) override;
    void drawObject(QPainter* painter, const QRectF& rect, QTextDocument* doc, int posInDocument,
                    const QTextFormat& format) override;

    // Images made so far (a test of "once each").
    int made() const { return made_; }
    // Images that could not be made (drawn as a box saying so).
    int failed() const { return failed_; }

private:
    double scale_;
    Source source_;
    QString unreadable_;
    double maxDpi_;
    // The last image, for a second call on the same object (a line drawn
    // again at a page's edge).
    QString lastName_;
    QImage last_;
    int made_ = 0;
    int failed_ = 0;
};

} // namespace crashspeed::report
