#include "widgets/panel_title.h"

#include "widgets/cached_label.h"

#include <QEvent>
#include <QHBoxLayout>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {

PanelTitle::PanelTitle(qreal scale, QWidget* parent)
    : QWidget(parent), scale_(scale), title_(new CachedLabel(this)), reference_(new CachedLabel(this)) {
    title_->setObjectName(QStringLiteral("title"));
    reference_->setObjectName(QStringLiteral("title-reference"));
    for (CachedLabel* label : {title_, reference_}) {
        label->setTextFormat(Qt::PlainText);
        label->setOneLineFirst();  // title and reference on one line while there is room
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
