#include "solutions_view.h"

#include "cached_label.h"
#include "core_text.h"
#include "number_format.h"

#include <QEvent>
#include <QLabel>
#include <QVBoxLayout>

#include <QLocale>

#include <cmath>

namespace crashspeed::ui {
namespace {

bool isRootStep(const Step& step) { return step.kind != Step::Kind::quantity; }

bool isUsedRoot(const Step& step) { return step.kind == Step::Kind::usedRoot; }

constexpr std::string_view kAlt = "_alt";

} // namespace

bool formHasSolutions(const FormSpec& form) {
    for (const auto& out : form.outputs) {
        if (out.id.ends_with(kAlt)) {
            return true;
        }
    }
    if (form.evaluate == nullptr) {
        return false;
    }
    const EvalResult r = evaluate(form, form.defaults(), true);
    for (const auto& s : r.steps) {
        if (isRootStep(s)) {
            return true;
        }
    }
    return false;
}

SolutionsView::SolutionsView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), label_(new CachedLabel(this)) {
    setObjectName(QStringLiteral("solutions"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::RichText);
    label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    holder_ = new LabelHolder(label_, this);
    layout->addWidget(holder_);
    refresh();
}

void SolutionsView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        refresh();
    }
    QWidget::changeEvent(event);
}

void SolutionsView::refresh() {
    const auto& evaluation = model_.evaluation();
    const FormSpec& form = model_.form();
    if (!evaluation.current) {
        label_->setTextCached(QStringLiteral("<b>%1</b><br>%2").arg(tr("Solutions").toHtmlEscaped(), missingValue()));
        holder_->checkHints();
        return;
    }
    const EvalResult& r = evaluation.result.nominal;
    QString html = QStringLiteral("<b>%1</b>").arg(tr("Solutions").toHtmlEscaped());
    // All the roots the calculation found, each with its status.
    QString roots;
    int used = 0;
    for (const auto& s : r.steps) {
        if (!isRootStep(s)) {
            continue;
        }
        const bool isUsed = isUsedRoot(s);
        used += isUsed ? 1 : 0;
        roots += QStringLiteral("<tr><td>%1 = </td><td align='right'>%2</td><td>&nbsp;%3</td></tr>")
                     .arg(symbolText(s.symbol).toHtmlEscaped(), std::isfinite(s.value) ? QLocale().toString(s.value, 'f', 4) : missingValue(),
                          (isUsed ? QStringLiteral("<b>%1</b>") : QStringLiteral("%1")).arg(coreText(s.name).toHtmlEscaped()));
    }
    if (!roots.isEmpty()) {
        html += QStringLiteral("<table cellspacing='2'>") + roots + QStringLiteral("</table>");
    }
    // The pairs "x" (used by the results) and "x_alt" (the other root).
    QString pairs;
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        const OutputSpec& alt = form.outputs[o];
        if (!alt.id.ends_with(kAlt)) {
            continue;
        }
        const int main = form.outputIndex(std::string_view(alt.id).substr(0, alt.id.size() - kAlt.size()));
        if (main < 0) {
            continue;
        }
        const OutputSpec& primary = form.outputs[static_cast<std::size_t>(main)];
        pairs += QStringLiteral("<tr><td>%1</td><td align='right'><b>%2</b></td><td align='right'>%3</td><td>%4</td></tr>")
                     .arg(symbolText(primary.symbol).toHtmlEscaped(), formatResult(r.output(main), primary.unit),
                          formatResult(r.output(static_cast<int>(o)), alt.unit), unitText(primary.unit).toHtmlEscaped());
    }
    if (!pairs.isEmpty()) {
        html += QStringLiteral("<table cellspacing='4'><tr><th></th><th>%1</th><th>%2</th><th></th></tr>")
                    .arg(tr("used by the results").toHtmlEscaped(), tr("other root").toHtmlEscaped()) +
                pairs + QStringLiteral("</table>");
    }
    if (roots.isEmpty() && pairs.isEmpty()) {
        html += QStringLiteral("<br>") + missingValue();
    }
    if (!r.ok()) {
        html += QStringLiteral("<br>") + tr("No admissible solution for these inputs.").toHtmlEscaped();
    } else if (!roots.isEmpty() && used == 0 && pairs.isEmpty()) {
        html += QStringLiteral("<br>") + tr("None of the roots is admissible.").toHtmlEscaped();
    }
    label_->setTextCached(html);
    holder_->checkHints();
}

} // namespace crashspeed::ui
