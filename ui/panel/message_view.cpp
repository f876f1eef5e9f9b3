#include "panel/message_view.h"

#include "widgets/cached_label.h"
#include "models/core_text.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QAbstractTextDocumentLayout>
#include <QPainter>
#include <QStyleOption>
#include <QTextDocument>
#include <QVBoxLayout>

#include <algorithm>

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

// The warnings: a rich-text list whose numbers are new at every keystroke.
// A QLabel lays a new rich text out four times before it paints it (the
// text, its text option, its frame and its width each start the layout
// again): the dearest part of a keystroke in the panels with warnings. This
// label lays it out once, into a document of its own set up as QLabel sets
// up its own, and paints it as QLabel does (QLabel::paintEvent, rich text).
// While the mouse is over it, or a selection is kept, it is the selectable
// QLabel itself.
class WarningsLabel : public CachedLabel {
public:
    explicit WarningsLabel(QWidget* parent) : CachedLabel(parent) {
        document_.setUndoRedoEnabled(false);
        document_.setDocumentMargin(0);  // QLabel: the root frame's margin 0
    }

protected:
    void paintEvent(QPaintEvent* event) override {
        if (textInteractionFlags() != Qt::NoTextInteraction || textFormat() != Qt::RichText) {
            CachedLabel::paintEvent(event);
            return;
        }
        QPainter painter(this);
        drawFrame(&painter);
        const QRect area = contentsRect().adjusted(margin(), margin(), -margin(), -margin());
        layOut(area.width());
        const qreal height = document_.documentLayout()->documentSize().height();
        qreal top = 0;
        if (alignment() & Qt::AlignVCenter) {
            top = std::max((area.height() - height) / 2, qreal(0));
        } else if (alignment() & Qt::AlignBottom) {
            top = std::max(area.height() - height, qreal(0));
        }
        QStyleOption option;
        option.initFrom(this);
        QAbstractTextDocumentLayout::PaintContext context;
        context.palette = option.palette;
        if (foregroundRole() != QPalette::Text && isEnabled()) {
            context.palette.setColor(QPalette::Text, context.palette.color(foregroundRole()));
        }
        painter.translate(QPointF(area.x(), area.y() + top));
        painter.setClipRect(QRectF(0, 0, area.width(), area.height()));
        document_.documentLayout()->draw(&painter, context);
    }
    void changeEvent(QEvent* event) override {
        laidText_.clear();  // a font or a style: laid out anew
        CachedLabel::changeEvent(event);
    }

private:
    void layOut(int width) {
        if (laidText_ == text() && laidWidth_ == width && laidFont_ == font()) {
            return;
        }
        // The options first, each only when new (each lays the document out
        // again), the text last: one layout.
        QTextOption option = document_.defaultTextOption();
        option.setAlignment(Qt::Alignment(QFlag(int(alignment()) | (wordWrap() ? int(Qt::TextWordWrap) : 0))));  // as QLabel
        option.setWrapMode(wordWrap() ? QTextOption::WordWrap : QTextOption::ManualWrap);
        if (option.alignment() != document_.defaultTextOption().alignment() ||
            option.wrapMode() != document_.defaultTextOption().wrapMode()) {
            document_.setDefaultTextOption(option);
        }
        if (laidFont_ != font()) {
            document_.setDefaultFont(font());
        }
        if (document_.textWidth() != width) {
            document_.setTextWidth(width);
        }
        document_.setHtml(text());
        laidText_ = text();
        laidWidth_ = width;
        laidFont_ = font();
    }

    QTextDocument document_;
    QString laidText_;
    int laidWidth_ = -1;
    QFont laidFont_;
};

} // namespace

MessageView::MessageView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), warnings_(new WarningsLabel(this)), notes_(new QWidget(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    warnings_->setWordWrap(true);
    warnings_->setTextFormat(Qt::RichText);
    warnings_->setSelectableOnHover();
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
