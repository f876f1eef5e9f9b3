#include "panel/message_view.h"

#include "widgets/cached_label.h"
#include "models/core_text.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace crashspeed::ui {
namespace {

QString htmlList(const QStringList& items) {
    QString html = QStringLiteral("<ul style='margin-left:-20px'>");
    for (const auto& item : items) {
        html += QStringLiteral("<li>") + item.toHtmlEscaped() + QStringLiteral("</li>");
    }
    return html + QStringLiteral("</ul>");
}

// Fills a grid with headed lists of plain labels: a heading in bold across
// both columns, then a bullet and an item's text a line (selectable under
// the mouse). One rich-text label with <ul> lists cost the first panel's
// start-up a few milliseconds of text-document layout.
void fillLists(QGridLayout* grid, const std::vector<std::pair<QString, QStringList>>& lists) {
    while (QLayoutItem* item = grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    QWidget* parent = grid->parentWidget();
    int line = 0;
    for (const auto& [heading, items] : lists) {
        if (items.isEmpty()) {
            continue;
        }
        auto* title = new QLabel(heading, parent);
        title->setTextFormat(Qt::PlainText);
        setBold(title, true);
        grid->addWidget(title, line++, 0, 1, 2);
        for (const QString& text : items) {
            auto* bullet = new QLabel(QStringLiteral("•"), parent);
            auto* item = new CachedLabel(text, parent);
            item->setTextFormat(Qt::PlainText);
            item->setWordWrap(true);
            item->setSelectableOnHover();
            grid->addWidget(bullet, line, 0, Qt::AlignTop | Qt::AlignRight);
            grid->addWidget(item, line++, 1);
        }
    }
}

} // namespace

MessageView::MessageView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), warnings_(new CachedLabel(this)), notes_(new QWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    warnings_->setWordWrap(true);
    warnings_->setTextFormat(Qt::RichText);
    warnings_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* notesGrid = new QGridLayout(notes_);
    notesGrid->setContentsMargins(0, 4, 0, 0);
    notesGrid->setHorizontalSpacing(6);
    notesGrid->setVerticalSpacing(2);
    notesGrid->setColumnStretch(1, 1);
    // The warnings change with the values: held so that a new text reaches
    // the panel's layout only when it changes the size.
    warningsHolder_ = new LabelHolder(warnings_, this);
    layout->addWidget(warningsHolder_);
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

void MessageView::refresh() {
    const QStringList warnings = warningTexts(model_);
    const QStringList bases = basisTexts(model_);
    QString html;
    QStringList plain;  // the same for screen readers, without the tags
    if (!warnings.isEmpty()) {
        html += QStringLiteral("<b style='color:#8a5a00'>%1</b>").arg(tr("Warnings").toHtmlEscaped()) + htmlList(warnings);
        plain << tr("Warnings") << warnings;
    }
    if (!bases.isEmpty()) {
        html += QStringLiteral("<b>%1</b>").arg(tr("Basis of the coefficients").toHtmlEscaped()) + htmlList(bases);
        plain << tr("Basis of the coefficients") << bases;
    }
    if (html != warnings_->text()) {
        warnings_->setAccessibleName(plain.join(QLatin1Char('\n')));
    }
    warnings_->setTextCached(html);
    warningsHolder_->setVisible(!html.isEmpty());
    warningsHolder_->checkHints();
}

void MessageView::retranslateNotes() {
    const QStringList notes = noteTexts(model_.form());
    const QStringList errata = errataTexts(model_.form());
    fillLists(static_cast<QGridLayout*>(notes_->layout()),
              {{tr("Notes"), notes}, {tr("Errata of the reference applied here"), errata}});
    notes_->setVisible(!notes.isEmpty() || !errata.isEmpty());
}

} // namespace crashspeed::ui
