#include "panel/message_view.h"

#include "widgets/cached_label.h"
#include "models/core_text.h"

#include <QColor>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>

namespace crashspeed::ui {
namespace {

// A headed list; a heading without a colour takes the label's own.
struct List {
    QString heading;
    QStringList items;
    QColor headingColor = {};
};
using Lists = std::vector<List>;

// Fills a grid with headed lists of plain labels: a heading in bold across
// both columns, then a bullet and an item's text a line (selectable under
// the mouse). One rich-text label with <ul> lists cost the first panel's
// start-up a few milliseconds of text-document layout, and a keystroke,
// whose new numbers it parsed and laid out as a new document, 2 of its 13
// million instructions. An item held (LabelHolder) tells the grid of a new
// text only when its size changes. Returns the items' labels, in order.
std::vector<CachedLabel*> fillLists(QGridLayout* grid, const Lists& lists, bool held) {
    while (QLayoutItem* item = grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    QWidget* parent = grid->parentWidget();
    std::vector<CachedLabel*> labels;
    int line = 0;
    for (const auto& [heading, items, headingColor] : lists) {
        if (items.isEmpty()) {
            continue;
        }
        auto* title = new QLabel(heading, parent);
        title->setTextFormat(Qt::PlainText);
        setBold(title, true);
        if (headingColor.isValid()) {
            setTextColor(title, headingColor);
        }
        grid->addWidget(title, line++, 0, 1, 2);
        for (const QString& text : items) {
            auto* bullet = new QLabel(QStringLiteral("•"), parent);
            auto* item = new CachedLabel(text, parent);
            item->setTextFormat(Qt::PlainText);
            item->setWordWrap(true);
            item->setSelectableOnHover();
            grid->addWidget(bullet, line, 0, Qt::AlignTop | Qt::AlignRight);
            grid->addWidget(held ? static_cast<QWidget*>(new LabelHolder(item, parent)) : item, line++, 1);
            labels.push_back(item);
        }
    }
    return labels;
}

QGridLayout* listGrid(QWidget* widget, int top) {
    auto* grid = new QGridLayout(widget);
    grid->setContentsMargins(0, top, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(2);
    grid->setColumnStretch(1, 1);
    return grid;
}

// The lists have the shape shown: the same headings, as many items each.
bool sameShape(const Lists& lists, const std::vector<std::pair<QString, qsizetype>>& shown) {
    return std::equal(lists.begin(), lists.end(), shown.begin(), shown.end(), [](const List& list, const auto& shape) {
        return list.heading == shape.first && list.items.size() == shape.second;
    });
}

} // namespace

MessageView::MessageView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), warnings_(new QWidget(this)), notes_(new QWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    listGrid(warnings_, 0);
    listGrid(notes_, 4);
    layout->addWidget(warnings_);
    layout->addWidget(notes_);
    warnings_->setObjectName(QStringLiteral("warnings"));
    notes_->setObjectName(QStringLiteral("notes"));
    retranslateNotes();
    refresh();
}

void MessageView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateNotes();
        refresh();
    }
    QWidget::changeEvent(event);
}

// The warnings' numbers are new at every keystroke: the same headings and
// as many items give each item label its new text (only a changed one is
// painted again), anything else fills the lists anew.
void MessageView::refresh() {
    const Lists lists{{tr("Warnings"), warningTexts(model_), QColor(0x8a, 0x5a, 0x00)},
                      {tr("Basis of the coefficients"), basisTexts(model_)}};
    if (warningItems_.empty() || !sameShape(lists, shown_)) {
        warningItems_ = fillLists(static_cast<QGridLayout*>(warnings_->layout()), lists, true);
    } else {
        std::size_t k = 0;
        for (const List& list : lists) {
            for (const QString& text : list.items) {
                warningItems_[k++]->setTextCached(text);
            }
        }
    }
    shown_.clear();
    for (const List& list : lists) {
        shown_.emplace_back(list.heading, list.items.size());
    }
    warnings_->setVisible(!warningItems_.empty());
}

void MessageView::retranslateNotes() {
    const QStringList notes = noteTexts(model_.form());
    const QStringList errata = errataTexts(model_.form());
    fillLists(static_cast<QGridLayout*>(notes_->layout()),
              {{tr("Notes"), notes}, {tr("Errata of the reference applied here"), errata}}, false);
    notes_->setVisible(!notes.isEmpty() || !errata.isEmpty());
}

} // namespace crashspeed::ui
