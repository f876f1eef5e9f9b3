#include "message_view.h"

#include "cached_label.h"
#include "core_text.h"

#include <QEvent>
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

} // namespace

QStringList warningTexts(const FormModel& model) {
    QStringList out;
    const auto& evaluation = model.evaluation();
    if (!evaluation.ok()) {
        return out;
    }
    for (const auto& w : evaluation.result.nominal.warnings) {
        out << messageText(w, &model.form());
    }
    if (evaluation.result.failedSamples > 0) {
        out << MessageView::tr("Part of the ranges has no physical solution (%1 of %2 sampled points); the band covers the rest.")
                   .arg(evaluation.result.failedSamples)
                   .arg(evaluation.result.samples);
    }
    if (evaluation.result.hasBands()) {
        out << MessageView::tr("Values are at the midpoint of each range; the band is the smallest and largest value over all the ranges.");
    }
    return out;
}

QStringList noteTexts(const FormSpec& form) {
    QStringList out;
    for (const char* note : form.notes) {
        out << coreText(note);
    }
    return out;
}

QStringList errataTexts(const FormSpec& form) {
    QStringList out;
    for (const auto& id : form.errata) {
        if (const Erratum* e = findErratum(id)) {
            out << erratumText(*e);
        }
    }
    return out;
}

QStringList basisTexts(const FormModel& model) {
    QStringList out;
    for (int i = 0; i < model.inputCount(); ++i) {
        if (model.input(i).basis.valid()) {
            out << QStringLiteral("%1: %2").arg(symbolText(model.spec(i).symbol), annexBasisText(model.input(i).basis));
        }
    }
    return out;
}

MessageView::MessageView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), warnings_(new CachedLabel(this)), notes_(new CachedLabel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QLabel* label : {static_cast<QLabel*>(warnings_), notes_}) {
        label->setWordWrap(true);
        label->setTextFormat(Qt::RichText);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    }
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
    if (!warnings.isEmpty()) {
        html += QStringLiteral("<b style='color:#8a5a00'>%1</b>").arg(tr("Warnings").toHtmlEscaped()) + htmlList(warnings);
    }
    if (!bases.isEmpty()) {
        html += QStringLiteral("<b>%1</b>").arg(tr("Basis of the coefficients").toHtmlEscaped()) + htmlList(bases);
    }
    warnings_->setTextCached(html);
    warningsHolder_->setVisible(!html.isEmpty());
    warningsHolder_->checkHints();
}

void MessageView::retranslateNotes() {
    QString html;
    if (const QStringList notes = noteTexts(model_.form()); !notes.isEmpty()) {
        html += QStringLiteral("<b>%1</b>").arg(tr("Notes").toHtmlEscaped()) + htmlList(notes);
    }
    if (const QStringList errata = errataTexts(model_.form()); !errata.isEmpty()) {
        html += QStringLiteral("<b>%1</b>").arg(tr("Errata of the reference applied here").toHtmlEscaped()) + htmlList(errata);
    }
    notes_->setText(html);
    notes_->setVisible(!html.isEmpty());
}

} // namespace crashspeed::ui
