#include "widgets/symbol_label.h"

#include "typeset/formula_layout.h"
#include "typeset/plain_text.h"

#include <QEvent>
#include <QPainter>

#include <cmath>

namespace crashspeed::ui {

SymbolLabel::SymbolLabel(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Preferred);
}

SymbolLabel::SymbolLabel(const QString& tex, QWidget* parent) : SymbolLabel(parent) { setTex(tex); }

void SymbolLabel::setTex(const QString& tex) {
    if (tex == tex_) {
        return;
    }
    tex_ = tex;
    text_ = tex.isEmpty() ? QString() : typeset::texToPlainText(tex);
    setAccessibleName(text_);
    layout_.reset();
    updateGeometry();
    update();
}

const typeset::FormulaLayout* SymbolLabel::layout() const {
    if (tex_.isEmpty()) {
        return nullptr;
    }
    if (!layout_) {
        layout_ = typeset::cachedLayout(tex_, font(), typeset::kNoLineBreaking, this);
    }
    return layout_->error ? nullptr : layout_.get();
}

QSize SymbolLabel::sizeHint() const {
    const typeset::FormulaLayout* l = layout();
    if (l == nullptr) {
        // A symbol that does not parse shows its text; none shows nothing.
        return tex_.isEmpty() ? QSize(0, fontMetrics().height())
                              : QSize(fontMetrics().horizontalAdvance(tex_), fontMetrics().height());
    }
    return {static_cast<int>(std::ceil(l->size.width())) + 2,
            std::max(fontMetrics().height(), static_cast<int>(std::ceil(l->size.height())))};
}

void SymbolLabel::paintEvent(QPaintEvent*) {
    if (tex_.isEmpty()) {
        return;
    }
    QPainter painter(this);
    const QColor color = palette().color(isEnabled() ? QPalette::Active : QPalette::Disabled, QPalette::WindowText);
    const typeset::FormulaLayout* l = layout();
    if (l == nullptr) {
        painter.setPen(color);
        painter.drawText(rect(), Qt::AlignLeft | Qt::AlignVCenter, tex_);
        return;
    }
    // The symbol's baseline on the baseline of a line of text centred in
    // the row (where the field's and the unit's text stand).
    const QFontMetricsF metrics(font());
    const qreal baseline = (height() - metrics.height()) / 2.0 + metrics.ascent();
    const qreal top = std::clamp(baseline - l->ascent, 0.0, std::max(0.0, height() - l->size.height()));
    typeset::paintFormula(painter, *l, QPointF(0, std::round(top)), color);
}

void SymbolLabel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::FontChange) {
        layout_.reset();
        updateGeometry();
    }
    QWidget::changeEvent(event);
}

} // namespace crashspeed::ui
