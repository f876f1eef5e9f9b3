#include "case/case_view.h"

#include "widgets/cached_label.h"

#include "models/case_document.h"
#include "casefile/case_chain.h"
#include "casefile/case_eval.h"
#include "casefile/case_text.h"
#include "models/core_text.h"
#include "registry.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace crashspeed::ui {
namespace {

// The main output of calculation `index` with its band, in its case (a
// linked input takes its upstream output; bands joint over the chain):
// "v1 = 42.69 km/h (41.88–43.49)".
QString mainResult(const casefile::Case& c, int index) {
    const casefile::CalculationOutcome outcome = casefile::evaluateInCase(c, index);
    if (outcome.form == nullptr || outcome.form->outputs.empty()) {
        return {};
    }
    if (!outcome.ok()) {
        return QCoreApplication::translate("crashspeed::ui::CaseView", "no result");
    }
    // The form's main result (the first speed it gives, unless it names another).
    const int o = outcome.form->mainOutputIndex();
    const OutputSpec& out = outcome.form->outputs[static_cast<std::size_t>(o)];
    const auto value = outcome.result.nominal.output(o);
    if (!value) {
        return QStringLiteral("%1 = —").arg(displaySymbol(out));
    }
    QString text = QStringLiteral("%1 = %2 %3")
                       .arg(displaySymbol(out), casefile::roundedResult(*value, out.unit), unitText(out.unit))
                       .trimmed();
    if (static_cast<std::size_t>(o) < outcome.result.bands.size()) {
        if (const auto& band = outcome.result.bands[static_cast<std::size_t>(o)]) {
            text += QStringLiteral(" (%1)")
                        .arg(casefile::rangeText(casefile::roundedResult(band->min, out.unit), casefile::roundedResult(band->max, out.unit)));
        }
    }
    return text;
}

} // namespace

CaseView::CaseView(CaseDocument& document, QWidget* parent)
    : Retranslating(parent), document_(document), header_(new CachedLabel(this)), caseName_(new CachedLabel(this)),
      empty_(new CachedLabel(this)),
      list_(new QTreeWidget(this)),
      open_(new QPushButton(this)), add_(new QPushButton(this)), rename_(new QPushButton(this)),
      remove_(new QPushButton(this)), info_(new QPushButton(this)), refreshTimer_(new QTimer(this)) {
    setObjectName(QStringLiteral("case-view"));
    // The case number in bold, the file's name in grey below it.
    header_->setObjectName(QStringLiteral("case-header"));
    caseName_->setObjectName(QStringLiteral("case-name"));
    for (QLabel* label : {header_, caseName_, empty_}) {
        label->setTextFormat(Qt::PlainText);
        label->setWordWrap(true);
    }
    setBold(header_, true);
    setTextColor(caseName_, QColor(0x55, 0x55, 0x55));
    empty_->setObjectName(QStringLiteral("case-empty"));
    setTextColor(empty_, QColor(0x55, 0x55, 0x55));
    list_->setObjectName(QStringLiteral("calculations"));
    // Two lines an item: the label (or form), then the main result.
    list_->setColumnCount(2);
    list_->setRootIsDecorated(false);
    list_->setUniformRowHeights(false);
    list_->setAlternatingRowColors(true);
    list_->header()->setStretchLastSection(true);
    list_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);

    open_->setObjectName(QStringLiteral("case-open"));
    add_->setObjectName(QStringLiteral("case-add"));
    rename_->setObjectName(QStringLiteral("case-rename"));
    remove_->setObjectName(QStringLiteral("case-remove"));
    info_->setObjectName(QStringLiteral("case-info"));
    auto* buttons = new QGridLayout;
    buttons->addWidget(add_, 0, 0);
    buttons->addWidget(open_, 0, 1);
    buttons->addWidget(rename_, 1, 0);
    buttons->addWidget(remove_, 1, 1);
    buttons->addWidget(info_, 2, 0, 1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(header_);
    layout->addWidget(caseName_);
    layout->addWidget(empty_);
    layout->addWidget(list_, 1);
    layout->addLayout(buttons);

    refreshTimer_->setSingleShot(true);
    connect(refreshTimer_, &QTimer::timeout, this, &CaseView::refresh);
    connect(&document_, &CaseDocument::calculationsChanged, this, [this] { scheduleRefresh(0); });
    connect(&document_, &CaseDocument::caseInfoChanged, this, [this] { scheduleRefresh(0); });
    connect(&document_, &CaseDocument::fileChanged, this, [this] { scheduleRefresh(0); });
    // Results follow the typing in a bound panel, a little later.
    connect(&document_, &CaseDocument::calculationEdited, this, [this] { scheduleRefresh(300); });
    connect(list_, &QTreeWidget::itemActivated, this, [this] {
        if (currentCalculation() >= 0) {
            emit openRequested(currentCalculation());
        }
    });
    connect(list_, &QTreeWidget::currentItemChanged, this, [this] { updateButtons(); });
    connect(open_, &QPushButton::clicked, this, [this] { emit openRequested(currentCalculation()); });
    connect(add_, &QPushButton::clicked, this, &CaseView::addRequested);
    connect(rename_, &QPushButton::clicked, this, [this] { emit renameRequested(currentCalculation()); });
    connect(remove_, &QPushButton::clicked, this, [this] { emit removeRequested(currentCalculation()); });
    connect(info_, &QPushButton::clicked, this, &CaseView::infoRequested);
    retranslate();
}

int CaseView::currentCalculation() const {
    const QTreeWidgetItem* item = list_->currentItem();
    return item == nullptr ? -1 : list_->indexOfTopLevelItem(const_cast<QTreeWidgetItem*>(item));
}

void CaseView::selectCalculation(int index) {
    if (stale_) {
        refresh();
    }
    if (QTreeWidgetItem* item = list_->topLevelItem(index)) {
        list_->setCurrentItem(item);
    }
}

void CaseView::scheduleRefresh(int delayMs) {
    stale_ = true;
    if (isVisible()) {
        refreshTimer_->start(delayMs);
    }
}

void CaseView::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (stale_) {
        refresh();
    }
}

void CaseView::refresh() {
    stale_ = false;
    refreshTimer_->stop();
    const casefile::Case& c = document_.caseData();
    const QString number = c.metadata.caseNumber.isEmpty() ? tr("no case number") : c.metadata.caseNumber;
    header_->setText(number);
    caseName_->setText(document_.displayName());
    const int current = currentCalculation();
    // Which calculations a panel has open (they follow its edits).
    std::vector<bool> open(static_cast<std::size_t>(document_.calculationCount()), false);
    for (const auto& form : forms()) {
        const int i = document_.panelCalculation(QString::fromStdString(form.id));
        if (i >= 0) {
            open[static_cast<std::size_t>(i)] = true;
        }
    }
    const int count = document_.calculationCount();
    empty_->setVisible(count == 0);
    while (list_->topLevelItemCount() > count) {
        delete list_->takeTopLevelItem(list_->topLevelItemCount() - 1);
    }
    while (list_->topLevelItemCount() < count) {
        list_->addTopLevelItem(new QTreeWidgetItem);
    }
    for (int i = 0; i < count; ++i) {
        const casefile::Calculation& calc = document_.calculation(i);
        // The calculations it takes inputs from (its result follows them).
        std::vector<casefile::Calculation> chain;
        std::vector<int> from;
        for (const int k : casefile::upstreamOf(c, i)) {
            chain.push_back(c.calculations[static_cast<std::size_t>(k)]);
        }
        for (const auto& e : calc.inputs) {
            if (e.link && std::find(from.begin(), from.end(), e.link->calculation) == from.end()) {
                from.push_back(e.link->calculation);
            }
        }
        const FormSpec* form = findForm(calc.formId.toStdString());
        const QString title = form != nullptr ? formTitle(*form) : calc.formId;
        QTreeWidgetItem* item = list_->topLevelItem(i);
        QStringList sources;
        for (const int k : from) {
            sources << QString::number(k + 1);
        }
        // "2 ← 1": calculation 2 takes inputs from calculation 1.
        item->setText(0, sources.isEmpty() ? QString::number(i + 1)
                                           : QStringLiteral("%1 ← %2").arg(i + 1).arg(sources.join(QStringLiteral(", "))));
        if (results_.size() <= static_cast<std::size_t>(i)) {
            results_.resize(static_cast<std::size_t>(i) + 1);
        }
        auto& cached = results_[static_cast<std::size_t>(i)];
        if (cached.second.isEmpty() || !(cached.first == chain)) {
            cached = {chain, mainResult(c, i)};
        }
        // Two lines: the label (or the form), then the main result; a label
        // as the item's widget, as items do not wrap texts of two lines.
        const QString name = calc.label.isEmpty() ? title : calc.label;
        // While its panel holds an invalid input, the last valid result is
        // not what the panel shows: the item says so instead of showing it.
        const QString problem = document_.calculationProblem(i);
        const QString result = problem.isEmpty() ? cached.second : tr("not current: an input is invalid");
        item->setData(1, Qt::AccessibleTextRole, name + QLatin1Char(' ') + result);
        auto* text = qobject_cast<QLabel*>(list_->itemWidget(item, 1));
        if (text == nullptr) {
            text = new QLabel(list_);
            text->setTextFormat(Qt::RichText);
            text->setAttribute(Qt::WA_TransparentForMouseEvents);
            text->setContentsMargins(3, 2, 3, 2);
            list_->setItemWidget(item, 1, text);
        }
        const bool isOpen = open[static_cast<std::size_t>(i)];
        text->setText(QStringLiteral("%1%2<br><span style='color:%3'>%4</span>")
                          .arg(isOpen ? QStringLiteral("<b>") : QString(), name.toHtmlEscaped(),
                               problem.isEmpty() ? QStringLiteral("#1b5e20") : QStringLiteral("#b71c1c"), result.toHtmlEscaped()));
        text->setProperty("current", problem.isEmpty());
        item->setSizeHint(1, QSize(0, text->fontMetrics().lineSpacing() * 2 + 8));
        QString tip = QStringLiteral("<b>%1</b><br>%2").arg(title.toHtmlEscaped(),
                                                            form != nullptr ? formReference(*form).toHtmlEscaped() : QString());
        if (!calc.notes.isEmpty()) {
            tip += QStringLiteral("<br><i>%1</i>").arg(calc.notes.toHtmlEscaped());
        }
        for (const auto& e : calc.inputs) {
            if (e.link && e.link->calculation >= 0 && e.link->calculation < count) {
                const FormSpec* up = findForm(c.calculations[static_cast<std::size_t>(e.link->calculation)].formId.toStdString());
                const int in = form != nullptr ? form->inputIndex(e.parameter.toStdString()) : -1;
                const int out = up != nullptr ? up->outputIndex(e.link->output.toStdString()) : -1;
                tip += QStringLiteral("<br>") +
                       tr("Takes %1 from %2 of calculation %3")
                           .arg(in >= 0 ? inputShortName(form->inputs[static_cast<std::size_t>(in)]) : e.parameter,
                                out >= 0 ? displaySymbol(up->outputs[static_cast<std::size_t>(out)]) : e.link->output)
                           .arg(e.link->calculation + 1)
                           .toHtmlEscaped();
            }
        }
        if (!problem.isEmpty()) {
            tip += QStringLiteral("<br>") + problem.toHtmlEscaped();
        }
        if (open[static_cast<std::size_t>(i)]) {
            tip += QStringLiteral("<br>") + tr("Open in its panel: edits of the panel change this calculation.").toHtmlEscaped();
        }
        for (int col = 0; col < 2; ++col) {
            item->setToolTip(col, tip);
            QFont font = item->font(col);
            font.setBold(open[static_cast<std::size_t>(i)]);
            item->setFont(col, font);
        }
    }
    if (current >= 0 && current < count) {
        list_->setCurrentItem(list_->topLevelItem(current));
    } else if (count > 0 && list_->currentItem() == nullptr) {
        list_->setCurrentItem(list_->topLevelItem(count - 1));
    }
    updateButtons();
}

void CaseView::updateButtons() {
    const bool any = currentCalculation() >= 0;
    open_->setEnabled(any);
    rename_->setEnabled(any);
    remove_->setEnabled(any);
}

void CaseView::retranslate() {
    results_.clear();  // the cached result texts are in the old language
    list_->setHeaderLabels({tr("#"), tr("Calculation and main result")});
    list_->setAccessibleName(tr("Calculations of the case"));
    empty_->setText(tr("No calculations yet. “Add to Case” in a form's panel stores its values here; the case file saves them with their bases."));
    open_->setText(tr("&Open"));
    open_->setToolTip(tr("Show this calculation in its form's panel, where its edits go"));
    add_->setText(tr("A&dd Current Panel"));  // Alt+A is the chart's "Against"
    add_->setToolTip(tr("Store the current panel's values as a new calculation of the case"));
    rename_->setText(tr("La&bel and Notes…"));
    remove_->setText(tr("Re&move"));
    info_->setText(tr("Case &Information…"));
    info_->setToolTip(tr("Case number, commissioning party, examiners, summary, damage, the scene diagram…"));
    scheduleRefresh(0);
}

} // namespace crashspeed::ui
