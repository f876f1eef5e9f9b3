#include "panel/solutions_view.h"

#include "widgets/cached_label.h"
#include "widgets/symbol_label.h"
#include "models/core_text.h"
#include "models/number_format.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

#include <cmath>

namespace crashspeed::ui {
namespace {

bool isRootStep(const Step& step) { return step.isRoot(); }

bool isUsedRoot(const Step& step) { return step.kind == Step::Kind::usedRoot; }

bool isPhysicalRoot(const Step& step) { return step.kind == Step::Kind::usedRoot || step.kind == Step::Kind::root; }

constexpr std::string_view kAlt = "_alt";

// A number cell: right-aligned, as wide as its widest value so far.
CachedLabel* numberCell(QWidget* parent) {
    auto* cell = new CachedLabel(parent);
    cell->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    cell->setGrowOnly(true, cell->fontMetrics().horizontalAdvance(QStringLiteral("-0.0000")));
    return cell;
}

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
    : QWidget(parent), model_(model), title_(new QLabel(this)), roots_(new QGridLayout), pairs_(new QGridLayout),
      usedHeader_(new QLabel(this)), otherHeader_(new QLabel(this)), note_(new CachedLabel(this)) {
    setObjectName(QStringLiteral("solutions"));
    setBold(title_, true);
    setBold(usedHeader_, true);
    setBold(otherHeader_, true);
    note_->setWordWrap(true);
    for (QGridLayout* grid : {roots_, pairs_}) {
        grid->setContentsMargins(0, 0, 0, 0);
        grid->setHorizontalSpacing(8);
        grid->setVerticalSpacing(1);
    }
    roots_->setColumnStretch(3, 1);  // the status: it wraps when the sheet is narrow
    pairs_->setColumnStretch(4, 1);
    // The pairs "x" (used by the results) and "x_alt" (the other root).
    const FormSpec& form = model.form();
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        const OutputSpec& alt = form.outputs[o];
        if (!alt.id.ends_with(kAlt)) {
            continue;
        }
        const int main = form.outputIndex(std::string_view(alt.id).substr(0, alt.id.size() - kAlt.size()));
        if (main >= 0) {
            pairOutputs_.emplace_back(main, static_cast<int>(o));
        }
    }
    if (!pairOutputs_.empty()) {
        pairs_->addWidget(usedHeader_, 0, 1, Qt::AlignRight);
        pairs_->addWidget(otherHeader_, 0, 2, Qt::AlignRight);
    } else {
        usedHeader_->hide();
        otherHeader_->hide();
    }
    for (std::size_t k = 0; k < pairOutputs_.size(); ++k) {
        const OutputSpec& primary = form.outputs[static_cast<std::size_t>(pairOutputs_[k].first)];
        PairRow row{new SymbolLabel(QString::fromStdString(primary.texSymbol()), this), numberCell(this), numberCell(this),
                    new QLabel(unitText(primary.unit), this)};
        setBold(row.used, true);
        const int line = static_cast<int>(k) + 1;
        pairs_->addWidget(row.symbol, line, 0);
        pairs_->addWidget(row.used, line, 1, Qt::AlignRight);
        pairs_->addWidget(row.other, line, 2, Qt::AlignRight);
        pairs_->addWidget(row.unit, line, 3);
        pairRows_.push_back(row);
    }
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(3);
    layout->addWidget(title_);
    layout->addLayout(roots_);
    layout->addLayout(pairs_);
    layout->addWidget(note_);
    refresh();
}

void SolutionsView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        refresh();
    }
    QWidget::changeEvent(event);
}

SolutionsView::RootRow& SolutionsView::rootRow(int k) {
    while (static_cast<int>(rootRows_.size()) <= k) {
        const int line = static_cast<int>(rootRows_.size());
        auto* status = new CachedLabel;
        RootRow row{new QLabel(this), numberCell(this), new CachedLabel(this), status, new LabelHolder(status, this)};
        row.status->setObjectName(QStringLiteral("root-status"));
        row.status->setOneLineFirst();  // a long reason wraps rather than widen the sheet
        roots_->addWidget(row.symbol, line, 0);
        roots_->addWidget(row.value, line, 1, Qt::AlignRight);
        roots_->addWidget(row.equation, line, 2);
        roots_->addWidget(row.statusCell, line, 3);
        rootRows_.push_back(row);
    }
    return rootRows_[static_cast<std::size_t>(k)];
}

void SolutionsView::refresh() {
    title_->setText(tr("Solutions"));
    usedHeader_->setText(tr("used by the results"));
    otherHeader_->setText(tr("other root"));
    const auto& evaluation = model_.evaluation();
    const bool current = evaluation.current;
    const EvalResult& r = evaluation.result.nominal;
    // All the roots the calculation found, each with its status; the root
    // the results use in bold.
    int shown = 0;
    int used = 0;
    if (current) {
        for (const auto& s : r.steps) {
            if (!isRootStep(s)) {
                continue;
            }
            RootRow& row = rootRow(shown++);
            const bool isUsed = isUsedRoot(s);
            used += isUsed ? 1 : 0;
            row.symbol->setText(symbolText(s.symbol) + QStringLiteral(" ="));
            row.value->setTextCached(std::isfinite(s.value) ? QLocale().toString(s.value, 'f', 4) : missingValue());
            row.equation->setTextCached(coreText(s.name));
            // The status in words: used, another physical root, or why it is no solution.
            row.status->setTextCached(messageText(s.status, &model_.form()));
            setBold(row.status, isUsed);
            setBold(row.value, isUsed);
        }
    }
    for (std::size_t k = 0; k < rootRows_.size(); ++k) {
        const bool visible = static_cast<int>(k) < shown;
        const RootRow& row = rootRows_[k];
        for (QWidget* cell : {static_cast<QWidget*>(row.symbol), static_cast<QWidget*>(row.value),
                              static_cast<QWidget*>(row.equation), static_cast<QWidget*>(row.status),
                              static_cast<QWidget*>(row.statusCell)}) {
            cell->setVisible(visible);
        }
    }
    // The pairs, with the values of both roots; the other root's column only
    // when there is another physical root (ERRATA.md B17: at Fig. 7's data
    // the other root of (39) is extraneous, and theta_alt is null).
    const bool pairs = current && r.ok() && !pairOutputs_.empty();
    bool other = false;
    for (const auto& [main, alt] : pairOutputs_) {
        other = other || (pairs && r.output(alt).has_value());
    }
    usedHeader_->setVisible(pairs);
    otherHeader_->setVisible(other);
    for (std::size_t k = 0; k < pairRows_.size(); ++k) {
        PairRow& row = pairRows_[k];
        const FormSpec& form = model_.form();
        const auto& [main, alt] = pairOutputs_[k];
        if (pairs) {
            row.used->setTextCached(formatResult(r.output(main), form.outputs[static_cast<std::size_t>(main)].unit));
            row.other->setTextCached(formatResult(r.output(alt), form.outputs[static_cast<std::size_t>(alt)].unit));
        }
        for (QWidget* cell : {static_cast<QWidget*>(row.symbol), static_cast<QWidget*>(row.used), static_cast<QWidget*>(row.unit)}) {
            cell->setVisible(pairs);
        }
        row.other->setVisible(other);
    }
    int physical = 0;
    for (const auto& s : r.steps) {
        physical += current && isPhysicalRoot(s) ? 1 : 0;
    }
    QString note;
    if (!current || (shown == 0 && pairOutputs_.empty())) {
        note = missingValue();
    } else if (!r.ok()) {
        note = tr("No physical solution for these inputs: no root gives back the measured distances.");
    } else if (shown > 0 && physical == 0 && pairOutputs_.empty()) {
        note = tr("None of the roots is a physical solution.");
    }
    note_->setTextCached(note);
    note_->setVisible(!note.isEmpty());
}

QString SolutionsView::text() const {
    QStringList lines{title_->text()};
    for (const RootRow& row : rootRows_) {
        if (!row.symbol->isHidden()) {
            lines << QStringList{row.symbol->text(), row.value->text(), row.equation->text(), row.status->text()}.join(QLatin1Char('\t'));
        }
    }
    if (!usedHeader_->isHidden()) {
        const bool other = !otherHeader_->isHidden();
        QStringList header{QString(), usedHeader_->text()};
        if (other) {
            header << otherHeader_->text();
        }
        lines << header.join(QLatin1Char('\t'));
        for (const PairRow& row : pairRows_) {
            QStringList cells{row.symbol->text(), row.used->text()};
            if (other) {
                cells << row.other->text();
            }
            lines << (cells << row.unit->text()).join(QLatin1Char('\t'));
        }
    }
    if (!note_->isHidden()) {
        lines << note_->text();
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace crashspeed::ui
