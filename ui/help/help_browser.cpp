#include "help/help_browser.h"

#include "typeset/formula_layout.h"

#include <QImage>
#include <QPainter>

#include <cmath>

namespace crashspeed::ui {

HelpBrowser::HelpBrowser(ShortcutSource shortcuts, QWidget* parent)
    : QTextBrowser(parent), shortcuts_(std::move(shortcuts)) {
    setObjectName(QStringLiteral("help-browser"));
    setOpenExternalLinks(true);
}

QVariant HelpBrowser::loadResource(int type, const QUrl& url) {
    if (url.scheme() == QLatin1String(help_url::formulaScheme)) {
        const QString path = url.path();
        const qsizetype slash = path.lastIndexOf(QLatin1Char('/'));
        bool ok = false;
        const int index = path.mid(slash + 1).toInt(&ok);
        const QImage image = ok && slash > 0 ? formulaImage(path.left(slash), index) : QImage();
        return image.isNull() ? QVariant() : QVariant(image);
    }
    if (url.scheme() == QLatin1String(help_url::scheme) && type != QTextDocument::ImageResource) {
        const QString html = HelpPages::page(url, shortcuts_ ? shortcuts_() : QList<ShortcutGroup>());
        return html.isEmpty() ? QVariant() : QVariant(html);
    }
    return QTextBrowser::loadResource(type, url);
}

QImage HelpBrowser::formulaImage(const QString& formId, int index) const {
    const QList<HelpFormula> formulas = formFormulas(formId);
    if (index < 0 || index >= formulas.size()) {
        return {};
    }
    QFont formulaFont = font();
    formulaFont.setPointSizeF(formulaFont.pointSizeF() * 1.15);
    // Broken into lines at the page's width, less the label's column.
    const qreal width = std::max(200.0, viewport()->width() * 0.8);
    const auto layout = typeset::cachedLayout(formulas[index].tex, formulaFont, width, this);
    if (layout->error) {
        return {};
    }
    const qreal ratio = devicePixelRatioF();
    QImage image((layout->size * ratio).toSize() + QSize(2, 2), QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(ratio);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    typeset::paintFormula(painter, *layout, QPointF(0, 0), palette().color(QPalette::Text));
    return image;
}

} // namespace crashspeed::ui
