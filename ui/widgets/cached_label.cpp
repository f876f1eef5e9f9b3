#include "widgets/cached_label.h"

#include <QEvent>
#include <QFontMetricsF>

#include <algorithm>

namespace crashspeed::ui {
namespace {

constexpr qsizetype kMaxRemembered = 64;

bool measureDigitsAreTabular(const QFont& font) {
    for (const bool bold : {false, true}) {
        QFont f = font;
        f.setBold(bold);
        const QFontMetricsF fm(f);
        const qreal zero = fm.horizontalAdvance(QLatin1Char('0'));
        for (char d = '1'; d <= '9'; ++d) {
            if (fm.horizontalAdvance(QLatin1Char(d)) != zero) {
                return false;
            }
        }
    }
    return true;
}

// Once per font (every label of a panel asks).
bool digitsAreTabular(const QFont& font) {
    static QHash<QString, bool> known;
    const QString key = font.key();
    if (const auto it = known.constFind(key); it != known.constEnd()) {
        return *it;
    }
    const bool tabular = measureDigitsAreTabular(font);
    known.insert(key, tabular);
    return tabular;
}

} // namespace

void setBold(QWidget* widget, bool bold) {
    if (widget->font().bold() != bold) {
        QFont font = widget->font();
        font.setBold(bold);
        widget->setFont(font);
    }
}

void setItalic(QWidget* widget, bool italic) {
    if (widget->font().italic() != italic) {
        QFont font = widget->font();
        font.setItalic(italic);
        widget->setFont(font);
    }
}

void setTextColor(QWidget* widget, const QColor& color) {
    if (widget->palette().color(QPalette::WindowText) != color) {
        QPalette palette = widget->palette();
        palette.setColor(QPalette::WindowText, color);
        widget->setPalette(palette);
    }
}

CachedLabel::CachedLabel(QWidget* parent) : QLabel(parent) {}
CachedLabel::CachedLabel(const QString& text, QWidget* parent) : QLabel(text, parent) {}

void CachedLabel::setTextCached(const QString& text) {
    if (text == this->text()) {
        return;
    }
    setText(text);
    if (growOnly_) {
        fit(false);
    }
}

void CachedLabel::setGrowOnly(bool on, int minimumWidth) {
    growOnly_ = on;
    floor_ = minimumWidth;
    if (on) {
        fit(true);
    }
}

void CachedLabel::fit(bool afresh) {
    if (afresh) {
        setMinimumSize(0, 0);
        setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    }
    const QSize now = maximumSize();
    const QSize hint = sizeHint().expandedTo(QSize(floor_, 0));  // QLabel expands its hint to the minimum size too
    if (afresh || hint.width() > now.width() || hint.height() != now.height()) {
        setFixedSize(afresh ? hint : QSize(std::max(hint.width(), now.width()), hint.height()));
    }
}

void CachedLabel::setSelectableOnHover() {
    selectableOnHover_ = true;
    setTextInteractionFlags(underMouse() ? Qt::TextSelectableByMouse : Qt::NoTextInteraction);
}

void CachedLabel::setOneLineFirst() {
    oneLineFirst_ = true;
    setWordWrap(true);
    sizes_.clear();
    updateGeometry();
}

void CachedLabel::enterEvent(QEnterEvent* event) {
    if (selectableOnHover_) {
        setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
    QLabel::enterEvent(event);
}

void CachedLabel::leaveEvent(QEvent* event) {
    if (selectableOnHover_ && !hasSelectedText()) {
        setTextInteractionFlags(Qt::NoTextInteraction);
    }
    QLabel::leaveEvent(event);
}

QString CachedLabel::key() const {
    if (tabular_ < 0) {
        tabular_ = digitsAreTabular(font()) ? 1 : 0;
    }
    QString k = text();
    if (tabular_ == 1) {
        for (QChar& c : k) {
            if (c >= QLatin1Char('1') && c <= QLatin1Char('9')) {
                c = QLatin1Char('0');
            }
        }
    }
    return k;
}

QSize CachedLabel::remembered(int kindOrWidth) const {
    const QString k = key() + QLatin1Char('\x1f') + QString::number(kindOrWidth);
    if (const auto it = sizes_.constFind(k); it != sizes_.constEnd()) {
        return *it;
    }
    QSize s;
    if (kindOrWidth == Kind::size && oneLineFirst_) {
        const QMargins m = contentsMargins();
        const int width = fontMetrics().size(Qt::TextSingleLine, text()).width() + m.left() + m.right();
        s = QSize(width, QLabel::heightForWidth(width));
    } else if (kindOrWidth == Kind::size) {
        s = QLabel::sizeHint();
    } else if (kindOrWidth == Kind::minimum) {
        s = QLabel::minimumSizeHint();
    } else {
        s = QSize(kindOrWidth, QLabel::heightForWidth(kindOrWidth));
    }
    if (sizes_.size() >= kMaxRemembered) {
        sizes_.clear();
    }
    sizes_.insert(k, s);
    return s;
}

QSize CachedLabel::sizeHint() const { return remembered(Kind::size); }
QSize CachedLabel::minimumSizeHint() const { return remembered(Kind::minimum); }

int CachedLabel::heightForWidth(int width) const {
    if (width < 0) {
        return QLabel::heightForWidth(width);
    }
    return remembered(width).height();
}

void CachedLabel::changeEvent(QEvent* event) {
    switch (event->type()) {
    case QEvent::FontChange:
    case QEvent::StyleChange:
    case QEvent::ContentsRectChange:
        sizes_.clear();
        tabular_ = -1;
        QLabel::changeEvent(event);
        if (growOnly_ && event->type() != QEvent::ContentsRectChange) {
            fit(true);
        }
        return;
    case QEvent::LanguageChange:
        QLabel::changeEvent(event);
        if (growOnly_) {
            fit(true);  // the texts of the new language may be shorter
        }
        return;
    default:
        break;
    }
    QLabel::changeEvent(event);
}

LabelHolder::LabelHolder(CachedLabel* label, QWidget* parent) : QWidget(parent), label_(label) {
    label_->setParent(this);
    QSizePolicy policy = label_->sizePolicy();
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
    last_ = hints();
}

LabelHolder::Hints LabelHolder::hints() const {
    Hints h{label_->sizeHint(), label_->minimumSizeHint(), width(), -1};
    if (width() > 0) {
        h.height = label_->heightForWidth(width());
    }
    return h;
}

QSize LabelHolder::sizeHint() const { return label_->isHidden() ? QSize(0, 0) : label_->sizeHint(); }
QSize LabelHolder::minimumSizeHint() const { return label_->isHidden() ? QSize(0, 0) : label_->minimumSizeHint(); }
int LabelHolder::heightForWidth(int width) const { return label_->isHidden() ? 0 : label_->heightForWidth(width); }

void LabelHolder::checkHints() {
    const Hints now = hints();
    if (now != last_ || !isVisible()) {
        last_ = now;
        updateGeometry();
    }
}

bool LabelHolder::event(QEvent* event) {
    if (event->type() == QEvent::LayoutRequest) {
        // The label asks for a new layout (text, font): only when its hints
        // changed does the panel need one.
        checkHints();
        label_->setGeometry(rect());
        return true;
    }
    return QWidget::event(event);
}

void LabelHolder::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    label_->setGeometry(rect());
    last_ = hints();
}

} // namespace crashspeed::ui
