#include "teaching/verification_view.h"

#include "charts/verification_chart.h"
#include "models/core_text.h"
#include "models/number_format.h"
#include "widgets/panel_title.h"
#include "registry.h"
#include "verification.h"

#include <QEvent>
#include <QHeaderView>
#include <QTimer>
#include <QLabel>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace crashspeed::ui {
namespace {

const QColor kGood(0xe8, 0xf5, 0xe9);
const QColor kDiffers(0xff, 0xe0, 0xb2);

QTableWidgetItem* cell(const QString& text, VerificationView::CellKind kind, std::optional<double> value = std::nullopt) {
    auto* item = new QTableWidgetItem(text);
    item->setData(VerificationView::kindRole, static_cast<int>(kind));
    if (value) {
        item->setData(VerificationView::valueRole, *value);
    }
    if (kind != VerificationView::label && kind != VerificationView::note) {
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    }
    return item;
}

// "mc = 1542 kg, mp = 80 kg, …" for the table's common inputs.
QString commonText(const PaperTable& table) {
    const FormSpec* form = findForm(table.formId);
    QStringList parts;
    for (const auto& [id, value] : table.common) {
        const int i = form != nullptr ? form->inputIndex(id) : -1;
        if (i < 0) {
            continue;
        }
        const InputSpec& in = form->inputs[static_cast<std::size_t>(i)];
        parts << QStringLiteral("%1 = %2%3").arg(displaySymbol(in), formatInput(value),
                                                 in.unit.empty() ? QString() : QLatin1Char(' ') + unitText(in.unit));
    }
    return parts.join(QStringLiteral(", "));
}

} // namespace

VerificationView::VerificationView(QWidget* parent)
    : Retranslating(parent), title_(new PanelTitle(1.3, this)), intro_(new QLabel(this)), tabs_(new QTabWidget(this)),
      chart_(new VerificationChart(this)) {
    setObjectName(QStringLiteral("verification-view"));
    tabs_->setObjectName(QStringLiteral("verification-tables"));
    intro_->setWordWrap(true);
    for (std::size_t t = 0; t < paperTables().size(); ++t) {
        auto* page = new QWidget(tabs_);
        auto* layout = new QVBoxLayout(page);
        layout->setContentsMargins(2, 2, 2, 2);
        auto* caption = new QLabel(page);
        caption->setWordWrap(true);
        caption->setTextInteractionFlags(Qt::TextSelectableByMouse);
        auto* table = new QTableWidget(page);
        table->setObjectName(QStringLiteral("verification-") + QString::fromStdString(paperTables()[t].id));
        table->setEditTriggers(QAbstractItemView::NoEditTriggers);
        table->verticalHeader()->setVisible(false);
        table->horizontalHeader()->setStretchLastSection(true);
        layout->addWidget(caption);
        layout->addWidget(table, 1);
        captions_.push_back(caption);
        tables_.push_back(table);
        tabs_->addTab(page, QString());
    }
    auto* split = new QSplitter(Qt::Vertical, this);
    split->setChildrenCollapsible(false);
    split->addWidget(tabs_);
    split->addWidget(chart_);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(intro_);
    layout->addWidget(split, 1);
    retranslate();
}

int VerificationView::tableCount() const { return static_cast<int>(tables_.size()); }
QTableWidget* VerificationView::table(int k) const { return tables_[static_cast<std::size_t>(k)]; }

void VerificationView::retranslate() {
    title_->setTexts(tr("Paper verification: Batista (2008) Tables 1, 2, 6, 7, 8"));
    intro_->setText(tr("Each row is computed now from its inputs by the same form the panels use, with the corrected "
                       "captions of the errata. Δ = |computed − printed|; up to %1 it is the printed rounding (green), "
                       "beyond it the print differs (orange, see the note). Err is the paper's (reference − mean)/reference. "
                       "The chart shows the mean of each row's computed bounds, with a bar from the lower to the upper bound.")
                        .arg(QLocale().toString(kTolerance)));
    const auto& all = paperTables();
    for (std::size_t t = 0; t < all.size(); ++t) {
        const PaperTable& pt = all[t];
        QStringList errataIds;
        for (const auto& e : pt.errata) {
            errataIds << QString::fromStdString(e);
        }
        const FormSpec* form = findForm(pt.formId);
        tabs_->setTabText(static_cast<int>(t), coreText(pt.caption).section(QStringLiteral(" – "), 0, 0));
        captions_[t]->setText(tr("<b>%1</b><br>Form: %2. Inputs: %3 (errata %4).")
                                  .arg(coreText(pt.caption).toHtmlEscaped(),
                                       form != nullptr ? formTitle(*form).toHtmlEscaped() : QString::fromStdString(pt.formId),
                                       commonText(pt).toHtmlEscaped(), errataIds.join(QStringLiteral(", "))));
        QTableWidget* table = tables_[t];
        table->setAccessibleName(coreText(pt.caption));
        QStringList headers{tr("Row"), tr("v_C0 %1 (km/h)").arg(coreText(pt.referenceLabel))};
        for (const auto& column : pt.columns) {
            const QString name = coreText(column.label);
            headers << tr("%1 printed").arg(name) << tr("%1 computed").arg(name) << tr("Δ");
        }
        headers << tr("mean (km/h)") << tr("Err (%)") << tr("Note");
        table->clear();
        table->setColumnCount(static_cast<int>(headers.size()));
        table->setHorizontalHeaderLabels(headers);
        table->setRowCount(static_cast<int>(pt.rows.size()));
        for (std::size_t r = 0; r < pt.rows.size(); ++r) {
            const PaperRow& row = pt.rows[r];
            const ComputedRow c = computePaperRow(pt, row);
            const int y = static_cast<int>(r);
            int x = 0;
            table->setItem(y, x++, cell(QString::fromStdString(row.label), label));
            table->setItem(y, x++, cell(formatResult(row.reference, "km/h"), reference, row.reference));
            bool differs = false;
            for (std::size_t k = 0; k < pt.columns.size(); ++k) {
                const auto printedValue = k < row.printed.size() ? row.printed[k] : std::nullopt;
                const auto computedValue = k < c.values.size() ? c.values[k] : std::nullopt;
                const bool speed = pt.columns[k].output.rfind("vc0", 0) == 0;
                const std::string unit = speed ? "km/h" : "";
                table->setItem(y, x++, cell(printedValue ? QLocale().toString(*printedValue, 'f', 2) : missingValue(), printed, printedValue));
                table->setItem(y, x++, cell(formatResult(computedValue, unit), computed, computedValue));
                std::optional<double> delta;
                if (printedValue && computedValue) {
                    delta = std::abs(*computedValue - *printedValue);
                }
                auto* d = cell(delta ? QLocale().toString(*delta, 'f', 4) : missingValue(), residual, delta);
                const bool ok = delta && *delta <= kTolerance + 1e-9;
                differs = differs || (printedValue && !ok);
                d->setBackground(ok ? kGood : kDiffers);
                table->setItem(y, x++, d);
            }
            table->setItem(y, x++, cell(formatResult(c.mean, "km/h"), mean, c.mean));
            table->setItem(y, x++, cell(formatResult(c.errorPercent, "%"), error, c.errorPercent));
            QString noteText = row.note != nullptr ? coreText(row.note) : QString();
            if (!c.error.empty()) {
                noteText = QString::fromStdString(c.error);
            }
            auto* n = cell(noteText, note);
            n->setToolTip(noteText);
            if (differs) {
                n->setBackground(kDiffers);
            }
            table->setItem(y, x++, n);
        }
    }
    fitTables();
    chart_->rebuild();
}

// The columns and rows fit their texts in the current font: the
// presentation zoom changes it (at 175 % the widths of 100 % cut "0.…").
void VerificationView::fitTables() {
    for (QTableWidget* table : tables_) {
        table->resizeColumnsToContents();
        table->resizeRowsToContents();
    }
}

void VerificationView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::FontChange) {
        // After the children have their new font (they get it after this widget).
        QTimer::singleShot(0, this, &VerificationView::fitTables);
    }
    Retranslating::changeEvent(event);
}

} // namespace crashspeed::ui
