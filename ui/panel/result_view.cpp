#include "panel/result_view.h"

#include "widgets/band_bar.h"
#include "widgets/cached_label.h"
#include "widgets/symbol_label.h"
#include "models/core_text.h"
#include "models/number_format.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>

#include <cstring>

namespace crashspeed::ui {

ResultView::ResultView(const FormSpec& form, QWidget* parent) : Retranslating(parent), form_(form) {
    setObjectName(QStringLiteral("results"));
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(10);
    grid->setColumnStretch(3, 2);
    grid->setColumnStretch(5, 1);
    int line = 0;
    const char* current = nullptr;
    bandHeader_ = new QLabel(this);
    bandHeader_->setTextFormat(Qt::PlainText);
    setBold(bandHeader_, true);
    bandHeader_->setVisible(false);
    rows_.resize(form.outputs.size());
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        const OutputSpec& out = form.outputs[o];
        if (current == nullptr || std::strcmp(current, out.section) != 0) {
            current = out.section;
            auto* heading = new QLabel(this);
            heading->setObjectName(QStringLiteral("section"));
            heading->setTextFormat(Qt::PlainText);
            setBold(heading, true);
            grid->addWidget(heading, line, 0, 1, 4);
            if (sections_.empty()) {
                grid->addWidget(bandHeader_, line, 4, 1, 2);
            }
            sections_.push_back({current, heading});
            ++line;
        }
        Row& row = rows_[o];
        const QString id = QString::fromStdString(out.id);
        row.symbol = new SymbolLabel(QString::fromStdString(out.texSymbol()), this);
        row.symbol->setObjectName(QStringLiteral("result-symbol-") + id);
        row.value = new CachedLabel(this);
        row.value->setObjectName(QStringLiteral("result-") + id);
        row.value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        row.value->setSelectableOnHover();
        row.value->setGrowOnly(true, row.value->fontMetrics().horizontalAdvance(QStringLiteral("00000.00")));
        row.unit = new QLabel(unitText(out.unit), this);
        row.unit->setTextFormat(Qt::PlainText);
        // One line, whole: the sheet is as wide as its longest name.
        row.name = new CachedLabel(this);
        row.name->setObjectName(QStringLiteral("result-name-") + id);
        row.name->setTextFormat(Qt::PlainText);
        row.band = new CachedLabel(this);
        row.band->setObjectName(QStringLiteral("band-") + id);
        row.band->setSelectableOnHover();
        row.band->setGrowOnly(true);
        row.bar = new BandBar(this);
        row.bar->setObjectName(QStringLiteral("bar-") + id);
        grid->addWidget(row.symbol, line, 0);
        // Fixed, grow-only sizes: a new value repaints its label only.
        grid->addWidget(row.value, line, 1, Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(row.unit, line, 2);
        grid->addWidget(row.name, line, 3);
        grid->addWidget(row.band, line, 4, Qt::AlignLeft | Qt::AlignVCenter);
        grid->addWidget(row.bar, line, 5);
        ++line;
    }
    retranslate();
}

QLabel* ResultView::valueLabel(int output) const { return rows_[static_cast<std::size_t>(output)].value; }
QLabel* ResultView::bandLabel(int output) const { return rows_[static_cast<std::size_t>(output)].band; }

void ResultView::retranslate() {
    for (const auto& s : sections_) {
        const QString title = *s.title != '\0' ? coreText(s.title) : tr("RESULTS");
        s.label->setText(title);
    }
    bandHeader_->setText(tr("band (min – max)"));
    for (std::size_t o = 0; o < rows_.size(); ++o) {
        const OutputSpec& out = form_.outputs[o];
        rows_[o].name->setText(coreText(out.name));
        // The tooltip in rich text, the accessible description the same in
        // plain text (a screen reader would read the tags out).
        const QString symbol = rows_[o].symbol->text();
        QString head = coreText(out.description);
        if (!out.unit.empty()) {
            head += QStringLiteral(" [%1]").arg(unitText(out.unit));
        }
        const QString reference = tr("Reference: %1").arg(formReference(form_));
        const QString idLine = tr("Output id: %1").arg(QString::fromStdString(out.id));
        const QString tip = QStringLiteral("<b>%1</b> — %2<br>%3<br><i>%4</i>")
                                .arg(symbol.toHtmlEscaped(), head.toHtmlEscaped(), reference.toHtmlEscaped(), idLine.toHtmlEscaped());
        const QString plain = QStringLiteral("%1 — %2\n%3\n%4").arg(symbol, head, reference, idLine);
        for (QWidget* w : {static_cast<QWidget*>(rows_[o].symbol), static_cast<QWidget*>(rows_[o].value),
                           static_cast<QWidget*>(rows_[o].name)}) {
            w->setToolTip(tip);
            w->setAccessibleDescription(plain);
        }
        rows_[o].bar->setToolTip(tr("The bar spans the band of %1 over the ranged inputs; the line marks the nominal value.")
                                     .arg(symbol));
        rows_[o].bar->setAccessibleName(tr("Band of %1").arg(symbol));
    }
    showEvaluation(last_);
}

void ResultView::showEvaluation(const FormModel::Evaluation& evaluation) {
    last_ = evaluation;
    const bool ok = evaluation.ok();
    const auto& result = evaluation.result;
    const bool banded = ok && result.hasBands();
    bandHeader_->setVisible(banded);
    for (std::size_t o = 0; o < rows_.size(); ++o) {
        const int index = static_cast<int>(o);
        const std::string& unit = form_.outputs[o].unit;
        Row& row = rows_[o];
        const std::optional<double> value = ok ? result.nominal.output(index) : std::nullopt;
        row.value->setTextCached(formatResult(value, unit));
        row.value->setEnabled(ok);
        std::optional<Band> band;
        if (banded && o < result.bands.size()) {
            band = result.bands[o];
        }
        if (band && value) {
            row.band->setTextCached(rangeText(formatResult(band->min, unit), formatResult(band->max, unit)));
            row.bar->setBand(value, band->min, band->max);
        } else {
            row.band->setTextCached(banded ? missingValue() : QString());
            row.bar->setBand(std::nullopt, std::nullopt, std::nullopt);
        }
        row.band->setVisible(banded);
        row.bar->setVisible(banded);
    }
}

} // namespace crashspeed::ui
