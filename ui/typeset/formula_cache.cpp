#include "typeset/formula_layout.h"

#include <QCache>
#include <QMutex>
#include <QMutexLocker>
#include <QPaintDevice>

namespace crashspeed::typeset {
namespace {

// About a few megabytes: the cost of an entry is its number of items.
constexpr qsizetype kCacheCost = 200000;

struct Cache {
    QMutex mutex;
    QCache<QString, std::shared_ptr<const FormulaLayout>> layouts{kCacheCost};
};

Cache& cache() {
    static Cache instance;
    return instance;
}

QString keyOf(const QString& tex, const QFont& font, qreal maxWidth, const QPaintDevice* device) {
    const QString resolution = device == nullptr ? QStringLiteral("screen")
                                                 : QStringLiteral("%1x%2").arg(device->logicalDpiX()).arg(device->logicalDpiY());
    return tex + QLatin1Char('\x1f') + font.toString() + QLatin1Char('\x1f') + font.families().join(QLatin1Char(',')) +
           QLatin1Char('\x1f') + QString::number(maxWidth, 'g', 10) + QLatin1Char('\x1f') + resolution;
}

} // namespace

std::shared_ptr<const FormulaLayout> cachedLayout(const QString& tex, const QFont& font, qreal maxWidth,
                                                  const QPaintDevice* device) {
    const QString key = keyOf(tex, font, maxWidth, device);
    Cache& c = cache();
    {
        const QMutexLocker lock(&c.mutex);
        if (const auto* found = c.layouts.object(key)) {
            return *found;
        }
    }
    auto layout = std::make_shared<const FormulaLayout>(layoutFormula(tex, font, maxWidth, device));
    const qsizetype cost = 1 + static_cast<qsizetype>(layout->boxes.size() + layout->glyphs.size() + layout->paths.size());
    const QMutexLocker lock(&c.mutex);
    c.layouts.insert(key, new std::shared_ptr<const FormulaLayout>(layout), cost);
    return layout;
}

void clearLayoutCache() {
    Cache& c = cache();
    const QMutexLocker lock(&c.mutex);
    c.layouts.clear();
}

} // namespace crashspeed::typeset
