#include "typeset/formula_layout.h"

#include <QCache>
#include <QMutex>
#include <QMutexLocker>
#include <QPaintDevice>

#include <cmath>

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

// The formula, the font and the resolution; the width is appended.
QString keyOf(const QString& tex, const QFont& font, const QPaintDevice* device) {
    const QString resolution = device == nullptr ? QStringLiteral("screen")
                                                 : QStringLiteral("%1x%2").arg(device->logicalDpiX()).arg(device->logicalDpiY());
    return tex + QLatin1Char('\x1f') + font.toString() + QLatin1Char('\x1f') + font.families().join(QLatin1Char(',')) +
           QLatin1Char('\x1f') + resolution + QLatin1Char('\x1f');
}

QString widthKey(qreal maxWidth) { return QString::number(maxWidth, 'g', 10); }

std::shared_ptr<const FormulaLayout> find(Cache& c, const QString& key) {
    const QMutexLocker lock(&c.mutex);
    if (const auto* found = c.layouts.object(key)) {
        return *found;
    }
    return nullptr;
}

void insert(Cache& c, const QString& key, const std::shared_ptr<const FormulaLayout>& layout) {
    const qsizetype cost = 1 + static_cast<qsizetype>(layout->boxes.size() + layout->glyphs.size() + layout->paths.size());
    const QMutexLocker lock(&c.mutex);
    c.layouts.insert(key, new std::shared_ptr<const FormulaLayout>(layout), cost);
}

std::shared_ptr<const FormulaLayout> findOrLayOut(Cache& c, const QString& key, const QString& tex, const QFont& font,
                                                  qreal maxWidth, const QPaintDevice* device) {
    if (auto found = find(c, key)) {
        return found;
    }
    auto layout = std::make_shared<const FormulaLayout>(layoutFormula(tex, font, maxWidth, device));
    insert(c, key, layout);
    return layout;
}

// A margin below which the line breaker, summing the same widths in
// another order, could not find an unbroken formula wider than the width.
constexpr qreal kFitTolerance = 1e-3;

} // namespace

// A formula that fits unbroken is laid out alike at every width it fits: the
// unbroken layout serves them all (a view is asked its height for several
// widths, and a keystroke's new numbers need one layout, not one a width).
std::shared_ptr<const FormulaLayout> cachedLayout(const QString& tex, const QFont& font, qreal maxWidth,
                                                  const QPaintDevice* device) {
    if (std::isnan(maxWidth)) {
        maxWidth = kNoLineBreaking;
    }
    Cache& c = cache();
    const QString base = keyOf(tex, font, device);
    const QString unbrokenKey = base + widthKey(kNoLineBreaking);
    if (maxWidth == kNoLineBreaking) {
        return findOrLayOut(c, unbrokenKey, tex, font, kNoLineBreaking, device);
    }
    const QString key = base + widthKey(maxWidth);
    if (auto found = find(c, key)) {
        return found;
    }
    auto unbroken = findOrLayOut(c, unbrokenKey, tex, font, kNoLineBreaking, device);
    if (unbroken->error || unbroken->size.width() <= maxWidth - kFitTolerance) {
        insert(c, key, unbroken);
        return unbroken;
    }
    return findOrLayOut(c, key, tex, font, maxWidth, device);
}

void clearLayoutCache() {
    Cache& c = cache();
    const QMutexLocker lock(&c.mutex);
    c.layouts.clear();
}

} // namespace crashspeed::typeset
