#include "widgets/formula_view.h"

#include "typeset/formula_layout.h"
#include "typeset/plain_text.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QEvent>
#include <QFontMetricsF>
#include <QMenu>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crashspeed::ui {
namespace {

// The widest a formula asks to be before it breaks (its size hint), in em.
constexpr qreal kPreferredWidthEm = 40;

// The widths whose arrangement a view remembers.
constexpr std::size_t kArrangedWidths = 4;

int ceilOf(qreal value) { return static_cast<int>(std::ceil(value - 1e-6)); }

} // namespace

FormulaView::FormulaView(QWidget* parent)
    : QWidget(parent), copyLatex_(new QAction(this)), copyText_(new QAction(this)) {
    QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Preferred);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
    copyLatex_->setObjectName(QStringLiteral("copy-latex"));
    copyText_->setObjectName(QStringLiteral("copy-text"));
    connect(copyLatex_, &QAction::triggered, this, [this] { QApplication::clipboard()->setText(latex(menuFormula_)); });
    connect(copyText_, &QAction::triggered, this, [this] { QApplication::clipboard()->setText(text(menuFormula_)); });
    retranslate();
}

void FormulaView::retranslate() {
    copyLatex_->setText(tr("Copy as LaTeX"));
    copyText_->setText(tr("Copy as text"));
}

// A view scrolled out of sight (a Steps tab's lower rows) keeps the new
// formulas pending and typesets them when it is next painted: a keystroke
// then lays out only the rows one can see.
void FormulaView::setFormulas(const QList<Formula>& formulas) {
    if (isVisible() && isArrangedFor(width()) && visibleRegion().isEmpty()) {
        pending_ = formulas;
        return;
    }
    apply(formulas);
}

void FormulaView::apply(QList<Formula> formulas) {  // a copy: it may be pending_
    pending_.reset();
    const int before = width() > 0 ? heightForWidth(width()) : -1;
    formulas_ = std::move(formulas);
    cacheValid_ = false;
    forgetArrangements();
    menuFormula_ = -1;
    // New numbers in a formula of the same height (a keystroke) need no new
    // layout of the widgets around it, only a new picture.
    if (before < 0 || heightForWidth(width()) != before || !isVisible()) {
        updateGeometry();
    }
    setAccessibleName(text());  // from the trees just laid out for the width
    update();
}

void FormulaView::setFormula(const QString& tex, const QString& label) { setFormulas({{tex, label}}); }

QString FormulaView::latex(int index) const {
    if (index >= 0 && index < formulas().size()) {
        return formulas().at(index).tex;
    }
    QStringList all;
    for (const Formula& formula : formulas()) {
        all << formula.tex;
    }
    return all.join(QLatin1Char('\n'));
}

// The plain text from the tree a layout parsed already (a parse costs what
// the rest of a row's accessible name costs): that of the formulas as
// arranged for some width when there is one (laying a formula out once
// more, unbroken, cost a keystroke on the Steps tab 7 % of its
// instructions); the LaTeX itself when it does not parse
// (typeset::texToPlainText).
QString FormulaView::plainTextOf(int index) const {
    const Formula& formula = formulas().at(index);
    std::shared_ptr<const typeset::FormulaLayout> layout;
    if (!pending_ && !arranged_.empty() && arranged_.back().placed.size() == static_cast<std::size_t>(formulas_.size())) {
        layout = arranged_.back().placed[static_cast<std::size_t>(index)].layout;
    } else {
        layout = layoutOf(formula, typeset::kNoLineBreaking);
    }
    return layout->error ? formula.tex : typeset::plainText(layout->tree);
}

QString FormulaView::text(int index) const {
    const auto one = [this](int i) {
        const Formula& formula = formulas().at(i);
        const QString plain = plainTextOf(i);
        return formula.label.isEmpty() ? plain : plain + QStringLiteral("   ") + formula.label;
    };
    if (index >= 0 && index < formulas().size()) {
        return one(index);
    }
    QStringList all;
    for (int i = 0; i < formulas().size(); ++i) {
        all << one(i);
    }
    return all.join(QLatin1Char('\n'));
}

std::shared_ptr<const typeset::FormulaLayout> FormulaView::layoutOf(const Formula& formula, qreal maxWidth) const {
    return typeset::cachedLayout(formula.tex, font(), maxWidth, this);
}

qreal FormulaView::labelColumn() const {
    const QFontMetricsF fm(font(), this);
    qreal widest = 0;
    for (const Formula& formula : formulas_) {
        widest = std::max(widest, fm.horizontalAdvance(formula.label));
    }
    return widest > 0 ? widest + fm.horizontalAdvance(QStringLiteral("MM")) : 0;
}

// The contents margins and a little more: an italic letter's ink reaches
// beyond its advance, and the first and last ink should not touch the edge.
QMarginsF FormulaView::frame() const {
    const qreal pad = QFontMetricsF(font(), this).height() * 0.12;
    return QMarginsF(contentsMargins()) + QMarginsF(pad, pad, pad, pad);
}

qreal FormulaView::spacing() const { return QFontMetricsF(font(), this).height() * 0.6; }

// A formula's size; one that does not parse shows its LaTeX on one line.
QSizeF FormulaView::formulaSize(const Placed& placed, const Formula& formula) const {
    if (!placed.layout->error) {
        return placed.layout->size;
    }
    const QFontMetricsF fm(font(), this);
    return {fm.horizontalAdvance(formula.tex), fm.height()};
}

bool FormulaView::isArrangedFor(int width) const {
    return std::any_of(arranged_.begin(), arranged_.end(), [width](const Arrangement& a) { return a.width == width; });
}

// Remembered for the last few widths asked: a layout pass asks the height
// for several widths, and painting asks again.
const std::vector<FormulaView::Placed>& FormulaView::arrange(int width) const {
    const auto found = std::find_if(arranged_.begin(), arranged_.end(), [width](const Arrangement& a) { return a.width == width; });
    if (found != arranged_.end()) {
        return found->placed;
    }
    if (arranged_.size() >= kArrangedWidths) {
        arranged_.erase(arranged_.begin());
    }
    arranged_.push_back({width, arrangeFor(width)});
    return arranged_.back().placed;
}

std::vector<FormulaView::Placed> FormulaView::arrangeFor(int width) const {
    const QMarginsF margins = frame();
    const qreal labels = labelColumn();
    const qreal contentWidth = width - margins.left() - margins.right();
    const qreal maxWidth = std::max<qreal>(1, contentWidth - labels);
    const QFontMetricsF fm(font(), this);
    std::vector<Placed> placed;
    qreal y = margins.top();
    for (const Formula& formula : formulas_) {
        Placed p;
        p.layout = layoutOf(formula, maxWidth);
        const QSizeF size = formulaSize(p, formula);
        p.rect = QRectF(QPointF(margins.left(), y), size);
        // A label on the baseline of a one-line formula, else in the middle.
        const bool oneLine = p.layout->error || p.layout->lineCount <= 1;
        const qreal ascent = p.layout->error ? fm.ascent() : p.layout->ascent;
        p.labelBaseline = oneLine ? y + ascent : y + (size.height() + fm.ascent() - fm.descent()) / 2;
        placed.push_back(p);
        y += size.height() + spacing();
    }
    return placed;
}

void FormulaView::setGrowOnlyHeight(bool on) {
    growOnly_ = on;
    settleHeight();
}

void FormulaView::settleHeight() {
    if (heightFloors_.empty()) {
        return;
    }
    const int before = width() > 0 ? heightForWidth(width()) : -1;
    heightFloors_.clear();
    if (before < 0 || heightForWidth(width()) != before) {
        updateGeometry();
    }
}

int FormulaView::heightForWidth(int width) const {
    const int fitted = fittedHeight(width);
    if (!growOnly_) {
        return fitted;
    }
    const auto floor = std::find_if(heightFloors_.begin(), heightFloors_.end(), [width](const auto& f) { return f.first == width; });
    if (floor != heightFloors_.end()) {
        floor->second = std::max(floor->second, fitted);
        return floor->second;
    }
    if (heightFloors_.size() >= kArrangedWidths) {
        heightFloors_.erase(heightFloors_.begin());
    }
    heightFloors_.emplace_back(width, fitted);
    return fitted;
}

int FormulaView::fittedHeight(int width) const {
    const std::vector<Placed>& placed = arrange(width);
    const QMarginsF margins = frame();
    if (placed.empty()) {
        return ceilOf(margins.top() + margins.bottom());
    }
    return ceilOf(placed.back().rect.bottom() + margins.bottom());
}

QSize FormulaView::sizeHint() const {
    const QMarginsF margins = frame();
    qreal widest = 0;
    for (const Formula& formula : formulas_) {
        Placed p{layoutOf(formula, typeset::kNoLineBreaking)};
        widest = std::max(widest, formulaSize(p, formula).width());
    }
    const qreal em = QFontMetricsF(font(), this).horizontalAdvance(QLatin1Char('M'));
    const int width = ceilOf(std::min(widest, kPreferredWidthEm * em) + labelColumn() + margins.left() + margins.right());
    return {width, heightForWidth(width)};
}

// As narrow as the widest piece no line break can split.
QSize FormulaView::minimumSizeHint() const {
    const QMarginsF margins = frame();
    qreal widest = 0;
    for (const Formula& formula : formulas_) {
        Placed p{layoutOf(formula, 1)};
        widest = std::max(widest, formulaSize(p, formula).width());
    }
    const int width = ceilOf(widest + labelColumn() + margins.left() + margins.right());
    return {width, heightForWidth(sizeHint().width())};
}

int FormulaView::formulaAt(const QPoint& position) const {
    const std::vector<Placed>& placed = arrange(width());
    const qreal half = spacing() / 2;
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const QRectF row(0, placed[i].rect.top() - half, width(), placed[i].rect.height() + 2 * half);
        if (row.contains(position)) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

// The formulas are drawn once into a pixmap of the widget's size and then
// copied: a keystroke repaints the panel around an unchanged formula box,
// and drawing a formula's glyphs and paths afresh cost about 1 ms.
void FormulaView::paintEvent(QPaintEvent*) {
    if (pending_) {
        apply(*pending_);
    }
    const qreal ratio = devicePixelRatioF();
    const QSize pixels = (QSizeF(size()) * ratio).toSize();
    if (cache_.size() != pixels || cache_.devicePixelRatio() != ratio) {
        cache_ = QPixmap(pixels);
        cache_.setDevicePixelRatio(ratio);
        cacheValid_ = false;
        painted_.reset();
    }
    if (!cacheValid_) {
        paintCache();
        cacheValid_ = true;
    }
    QPainter painter(this);
    painter.drawPixmap(0, 0, cache_);
}

FormulaView::Painted FormulaView::toPaint() const {
    Painted now{arrange(width()), {}, palette().color(foregroundRole())};
    for (const Formula& formula : formulas_) {
        now.labels << formula.label;
    }
    return now;
}

// The pixels left of the column returned are the same for the arrangement
// `now` as in the cache (nullopt: none is known to be). Each formula at the
// same place with the same label, unchanged left of its leftmost change
// (typeset::leftmostDifference), less an em for the ink left of a glyph's
// origin; at one device pixel a logical one, so that the column is whole
// device pixels.
std::optional<int> FormulaView::unchangedUpTo(const Painted& now) const {
    if (!painted_ || painted_->placed.size() != now.placed.size() || painted_->labels != now.labels ||
        painted_->color != now.color || devicePixelRatioF() != 1.0) {
        return std::nullopt;
    }
    qreal leftmost = std::numeric_limits<qreal>::infinity();
    for (std::size_t i = 0; i < now.placed.size(); ++i) {
        const Placed& before = painted_->placed[i];
        const Placed& after = now.placed[i];
        if (before.layout == after.layout && before.rect == after.rect) {
            continue;
        }
        if (before.layout->error || after.layout->error || before.rect.topLeft() != after.rect.topLeft() ||
            before.labelBaseline != after.labelBaseline) {
            return std::nullopt;
        }
        leftmost = std::min(leftmost, std::round(after.rect.left()) +
                                          typeset::leftmostDifference(*before.layout, *after.layout));
    }
    if (std::isinf(leftmost)) {
        return width();
    }
    const qreal em = QFontMetricsF(font(), this).height();
    return std::clamp(static_cast<int>(std::floor(leftmost - em)) - 1, 0, width());
}

// The whole cache, or the part right of what did not change.
void FormulaView::paintCache() {
    Painted now = toPaint();
    const std::optional<int> kept = unchangedUpTo(now);
    if (!kept || *kept == 0) {
        cache_.fill(Qt::transparent);
        QPainter painter(&cache_);
        paintFormulas(painter);
    } else if (*kept < width()) {
        QPainter painter(&cache_);
        const QRect changed(*kept, 0, width() - *kept, height());
        painter.setCompositionMode(QPainter::CompositionMode_Source);
        painter.fillRect(changed, Qt::transparent);
        painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
        painter.setClipRect(changed);
        paintFormulas(painter);
    }
    painted_ = std::move(now);
}

void FormulaView::paintFormulas(QPainter& painter) const {
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    const QColor color = palette().color(foregroundRole());
    const std::vector<Placed>& placed = arrange(width());
    const QMarginsF margins = frame();
    const qreal labelRight = width() - margins.right();
    const QFontMetricsF fm(font(), this);
    painter.setFont(font());
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const Placed& p = placed[i];
        const Formula& formula = formulas_.at(static_cast<qsizetype>(i));
        if (p.layout->error) {
            painter.setPen(color);
            painter.drawText(QPointF(p.rect.left(), p.rect.top() + fm.ascent()), formula.tex);
        } else {
            // Whole pixels, so that the bars fall on whole pixels too.
            typeset::paintFormula(painter, *p.layout, QPointF(std::round(p.rect.left()), std::round(p.rect.top())), color);
        }
        if (!formula.label.isEmpty()) {
            painter.setPen(color);
            painter.setFont(font());
            painter.drawText(QPointF(labelRight - fm.horizontalAdvance(formula.label), p.labelBaseline), formula.label);
        }
    }
}

void FormulaView::changeEvent(QEvent* event) {
    switch (event->type()) {
    case QEvent::FontChange:
        cacheValid_ = false;
        painted_.reset();
        forgetArrangements();
        heightFloors_.clear();
        updateGeometry();
        update();
        break;
    case QEvent::PaletteChange:
        cacheValid_ = false;
        painted_.reset();
        update();
        break;
    case QEvent::LanguageChange: retranslate(); break;
    default: break;
    }
    QWidget::changeEvent(event);
}

void FormulaView::contextMenuEvent(QContextMenuEvent* event) {
    menuFormula_ = formulaAt(event->pos());
    QMenu menu(this);
    menu.addAction(copyLatex_);
    menu.addAction(copyText_);
    menu.exec(event->globalPos());
    menuFormula_ = -1;
}

} // namespace crashspeed::ui
