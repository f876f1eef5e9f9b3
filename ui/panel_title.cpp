#include "panel_title.h"

#include "cached_label.h"

#include <QEvent>
#include <QHBoxLayout>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

// A word-wrapped label that asks for the width of its text on one line (a
// QLabel with word wrap asks for a narrow, several-line shape): the title
// and its reference stay on one line while the panel is wide enough, and
// wrap when it is not.
class OneLineFirst : public CachedLabel {
public:
    using CachedLabel::CachedLabel;

    QSize sizeHint() const override {
        if (text() != measured_ || font() != measuredFont_) {
            measured_ = text();
            measuredFont_ = font();
            const QMargins m = contentsMargins();
            width_ = fontMetrics().size(Qt::TextSingleLine, measured_).width() + m.left() + m.right();
        }
        return {width_, heightForWidth(width_)};
    }

private:
    mutable QString measured_;
    mutable QFont measuredFont_;
    mutable int width_ = 0;
};

} // namespace

PanelTitle::PanelTitle(qreal scale, QWidget* parent)
    : QWidget(parent), scale_(scale), title_(new OneLineFirst(this)), reference_(new OneLineFirst(this)) {
    title_->setObjectName(QStringLiteral("title"));
    reference_->setObjectName(QStringLiteral("title-reference"));
    for (CachedLabel* label : {title_, reference_}) {
        label->setTextFormat(Qt::PlainText);
        label->setWordWrap(true);
        label->setSelectableOnHover();
    }
    setTextColor(reference_, QColor(0x55, 0x55, 0x55));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(12);
    layout->addWidget(title_);
    layout->addWidget(reference_, 1, Qt::AlignLeft | Qt::AlignBottom);
    fitFont();
}

void PanelTitle::setTexts(const QString& title, const QString& reference) {
    title_->setTextCached(title);
    reference_->setTextCached(reference);
    reference_->setVisible(!reference.isEmpty());
}

QLabel* PanelTitle::titleLabel() const { return title_; }
QLabel* PanelTitle::referenceLabel() const { return reference_; }

void PanelTitle::changeEvent(QEvent* event) {
    if (event->type() == QEvent::FontChange) {
        fitFont();
    }
    QWidget::changeEvent(event);
}

// The title's font: this widget's (the application's, zoomed), bold and scaled.
void PanelTitle::fitFont() {
    QFont font = this->font();
    font.setBold(true);
    if (font.pointSizeF() > 0) {
        font.setPointSizeF(font.pointSizeF() * scale_);
    } else {
        font.setPixelSize(std::max(1, static_cast<int>(std::lround(font.pixelSize() * scale_))));
    }
    if (title_->font() != font) {
        title_->setFont(font);
    }
}

} // namespace crashspeed::ui
