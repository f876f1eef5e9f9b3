#include "teaching/errata_view.h"

#include "models/core_text.h"
#include "errata.h"
#include "teaching/errata_demo.h"
#include "models/number_format.h"
#include "widgets/panel_title.h"
#include "registry.h"

#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <cmath>

namespace crashspeed::ui {
namespace {

QString roleColor(DemoLine::Role role) {
    switch (role) {
    case DemoLine::Role::printed: return QStringLiteral("#b71c1c");
    case DemoLine::Role::applied: return QStringLiteral("#1b5e20");
    case DemoLine::Role::check: return QStringLiteral("#0d47a1");
    case DemoLine::Role::paper: return QStringLiteral("#555555");
    }
    return {};
}

QString lineValue(const DemoLine& line) {
    QString v;
    if (!std::isfinite(line.value)) {
        v = missingValue();
    } else if (line.decimals >= 0) {
        v = QLocale().toString(line.value, 'f', line.decimals);
    } else {
        v = formatResult(line.value, line.unit);
    }
    return line.unit.empty() ? v : QStringLiteral("%1 %2").arg(v, unitText(line.unit));
}

} // namespace

ErrataView::ErrataView(QWidget* parent)
    : Retranslating(parent), title_(new PanelTitle(1.3, this)), intro_(new QLabel(this)), list_(new QListWidget(this)),
      browser_(new QTextBrowser(this)) {
    setObjectName(QStringLiteral("errata-view"));
    list_->setObjectName(QStringLiteral("errata-list"));
    browser_->setObjectName(QStringLiteral("errata-text"));
    browser_->setOpenLinks(false);
    intro_->setWordWrap(true);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(list_);
    split->addWidget(browser_);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 3);
    list_->setMinimumWidth(list_->fontMetrics().horizontalAdvance(QStringLiteral("G1  GB/T 33195-2016 Table A.1 row 11")));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(title_);
    layout->addWidget(intro_);
    layout->addWidget(split, 1);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row >= 0) {
            browser_->scrollToAnchor(list_->item(row)->data(Qt::UserRole).toString());
        }
    });
    retranslate();
}

bool ErrataView::showErratum(const QString& id) {
    for (int k = 0; k < list_->count(); ++k) {
        if (list_->item(k)->data(Qt::UserRole).toString() == id) {
            list_->setCurrentRow(k);
            browser_->scrollToAnchor(id);
            return true;
        }
    }
    return false;
}

QString ErrataView::erratumHtml(const QString& id) {
    const Erratum* e = findErratum(id.toStdString());
    if (e == nullptr) {
        return {};
    }
    QString html = QStringLiteral("<h3><a name='%1'></a>%1 — %2</h3>").arg(id, coreText(e->where).toHtmlEscaped());
    html += QStringLiteral("<table cellspacing='4'><tr><td><b>%1</b></td><td>%2</td></tr>"
                           "<tr><td><b>%3</b></td><td>%4</td></tr></table>")
                .arg(tr("Printed:"), coreText(e->printed).toHtmlEscaped(), tr("Applied:"), coreText(e->applied).toHtmlEscaped());
    QStringList forms;
    for (const auto& form : crashspeed::forms()) {
        if (std::find(form.errata.begin(), form.errata.end(), id.toStdString()) != form.errata.end()) {
            forms << formTitle(form).toHtmlEscaped();
        }
    }
    if (!forms.isEmpty()) {
        html += QStringLiteral("<p>%1</p>").arg(tr("Applied in: %1").arg(forms.join(QStringLiteral("; "))));
    }
    if (const auto demo = ErrataDemos::compute(id.toStdString())) {
        html += QStringLiteral("<p><i>%1</i></p>").arg(tr("Computed now by CrashSpeed's core for %1:").arg(demo->data.toHtmlEscaped()));
        html += QStringLiteral("<table cellspacing='2' cellpadding='3' border='0'>");
        for (const DemoLine& line : demo->lines) {
            html += QStringLiteral("<tr><td style='color:%1'>%2</td><td>%3</td><td align='right' style='color:%1'><b>%4</b></td></tr>")
                        .arg(roleColor(line.role), ErrataDemos::roleName(line.role).toHtmlEscaped(),
                             line.label.toHtmlEscaped(), lineValue(line).toHtmlEscaped());
        }
        html += QStringLiteral("</table>");
    }
    return html;
}

void ErrataView::retranslate() {
    title_->setTexts(tr("Errata of the references"));
    list_->setAccessibleName(tr("Errata of the references"));
    intro_->setText(tr("Every correction CrashSpeed applies to Batista (2008) and to GB/T 33195-2016, with the printed "
                       "and the applied formula. The numbers are computed now, by the same functions the forms use: "
                       "red is what the printed formula gives, green what CrashSpeed uses, blue an independent check, "
                       "grey what the paper prints."));
    const int current = list_->currentRow();
    list_->clear();
    QString html;
    for (const Erratum& e : errata()) {
        const QString id = QString::fromUtf8(e.id);
        auto* item = new QListWidgetItem(QStringLiteral("%1  %2").arg(id, coreText(e.where)), list_);
        item->setData(Qt::UserRole, id);
        item->setToolTip(erratumText(e));
        html += erratumHtml(id);
    }
    browser_->setHtml(html);
    if (current >= 0 && current < list_->count()) {
        list_->setCurrentRow(current);
    }
}

} // namespace crashspeed::ui
