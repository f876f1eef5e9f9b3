#include "uncertainty/uncertainty_inputs.h"

#include "models/core_text.h"
#include "models/number_format.h"
#include "models/number_parse.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

namespace crashspeed::ui {
namespace {

constexpr DistributionKind kKinds[] = {DistributionKind::Fixed, DistributionKind::Uniform, DistributionKind::Normal,
                                      DistributionKind::Triangular};

int parameterCount(DistributionKind kind) {
    switch (kind) {
    case DistributionKind::Fixed: return 1;
    case DistributionKind::Uniform:
    case DistributionKind::Normal: return 2;
    case DistributionKind::Triangular: return 3;
    }
    return 1;
}

double parameter(const Distribution& d, int k) { return k == 0 ? d.a : (k == 1 ? d.b : d.c); }

QString inputLabel(const InputSpec& in) {
    return in.unit.empty() ? displaySymbol(in) : QStringLiteral("%1 (%2)").arg(displaySymbol(in), unitText(in.unit));
}

} // namespace

void markSetupField(QWidget* field, bool marked, const QString& reason) {
    field->setStyleSheet(marked ? QStringLiteral("background: #ffd7d7") : QString());
    if (marked && !reason.isEmpty()) {
        field->setToolTip(reason);
    }
}

UncertaintyInputs::UncertaintyInputs(UncertaintyModel& model, const FormModel& panel, QWidget* parent)
    : Retranslating(parent), model_(model), panel_(panel), grid_(new QGridLayout), corrTitle_(new QLabel(this)),
      pairsLayout_(new QVBoxLayout), addPair_(new QPushButton(this)) {
    setObjectName(QStringLiteral("uncertainty-inputs"));
    grid_->setContentsMargins(0, 0, 0, 0);
    grid_->setHorizontalSpacing(4);
    grid_->setVerticalSpacing(2);
    // Columns: input, distribution, then per parameter its caption and its
    // field, the reset button last.
    for (int k = 0; k < 3; ++k) {
        header_[k] = new QLabel(this);
        grid_->addWidget(header_[k], 0, 2 + 2 * k, 1, 2);
    }
    for (int i : model.eligibleInputs()) {
        buildRow(i);
    }
    for (int k = 0; k < 3; ++k) {
        grid_->setColumnStretch(3 + 2 * k, 1);
    }
    addPair_->setObjectName(QStringLiteral("add-correlation"));
    connect(addPair_, &QPushButton::clicked, this, [this] {
        const auto inputs = model_.eligibleInputs();
        addCorrelation(inputs.empty() ? -1 : inputs.front(), inputs.size() > 1 ? inputs[1] : -1, 0.5);
    });
    auto* corrBar = new QHBoxLayout;
    corrBar->addWidget(corrTitle_, 1);
    corrBar->addWidget(addPair_);
    pairsLayout_->setContentsMargins(0, 0, 0, 0);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(grid_);
    layout->addLayout(corrBar);
    layout->addLayout(pairsLayout_);
    retranslate();
    refresh();
}

InputValue UncertaintyInputs::panelValue(int input) const { return panel_.input(input).value; }

void UncertaintyInputs::buildRow(int input) {
    Row row;
    row.input = input;
    const QString id = QString::fromStdString(model_.form().inputs[static_cast<std::size_t>(input)].id);
    row.label = new QLabel(this);
    row.kind = new QComboBox(this);
    row.kind->setObjectName(QStringLiteral("kind-") + id);
    for (DistributionKind kind : kKinds) {
        row.kind->addItem(QString(), static_cast<int>(kind));
    }
    const int r = static_cast<int>(rows_.size()) + 1;
    grid_->addWidget(row.label, r, 0);
    grid_->addWidget(row.kind, r, 1);
    for (int k = 0; k < 3; ++k) {
        row.fields[k] = new QLineEdit(this);
        row.fields[k]->setObjectName(QStringLiteral("param%1-").arg(k) + id);
        row.fields[k]->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("0000.000")));
        row.captions[k] = new QLabel(this);
        row.captions[k]->setObjectName(QStringLiteral("param%1-caption-").arg(k) + id);
        row.captions[k]->setBuddy(row.fields[k]);
        grid_->addWidget(row.captions[k], r, 2 + 2 * k, Qt::AlignRight);
        grid_->addWidget(row.fields[k], r, 3 + 2 * k);
        connect(row.fields[k], &QLineEdit::editingFinished, this, [this, input] {
            for (const Row& each : rows_) {
                if (each.input == input) {
                    fieldsEdited(each);
                }
            }
        });
    }
    row.reset = new QToolButton(this);
    row.reset->setText(QStringLiteral("↺"));
    row.reset->setAutoRaise(true);
    grid_->addWidget(row.reset, r, 8);
    rows_.push_back(row);
    connect(row.kind, &QComboBox::activated, this, [this, input](int index) {
        for (const Row& each : rows_) {
            if (each.input == input) {
                model_.setKind(input, static_cast<DistributionKind>(each.kind->itemData(index).toInt()));
                refreshRow(each);
            }
        }
        emit changed();
    });
    connect(row.reset, &QToolButton::clicked, this, [this, input] {
        model_.resetInput(input);
        refresh();
        emit changed();
    });
}

const UncertaintyInputs::Row* UncertaintyInputs::row(std::string_view inputId) const {
    const int i = model_.form().inputIndex(inputId);
    for (const Row& r : rows_) {
        if (r.input == i) {
            return &r;
        }
    }
    return nullptr;
}

void UncertaintyInputs::refresh() {
    for (const Row& row : rows_) {
        refreshRow(row);
    }
}

void UncertaintyInputs::refreshRow(const Row& row) {
    const InputValue value = panelValue(row.input);
    // A linked input is no distribution of its own: the chain's run pushes
    // each sample of its upstream calculation into it (issue #17).
    const auto& link = panel_.input(row.input).link;
    const DistributionKind kind = link ? DistributionKind::Fixed : model_.kind(row.input, value);
    const Distribution d = link ? Distribution::fixed(value.value) : model_.distribution(row.input, value);
    const bool custom = !link && model_.input(row.input).custom.has_value();
    const QString follows = link ? tr("Follows calculation %1 sample by sample").arg(link->calculation + 1) : QString();
    row.kind->setEnabled(!link);
    row.kind->setToolTip(follows);
    row.kind->setAccessibleDescription(follows);
    row.kind->setCurrentIndex(row.kind->findData(static_cast<int>(kind)));
    const int n = parameterCount(kind);
    QStringList names;
    switch (kind) {
    case DistributionKind::Fixed: names = {tr("value")}; break;
    case DistributionKind::Uniform: names = {tr("low"), tr("high")}; break;
    case DistributionKind::Normal: names = {tr("mean"), tr("sd")}; break;
    case DistributionKind::Triangular: names = {tr("min"), tr("mode"), tr("max")}; break;
    }
    for (int k = 0; k < 3; ++k) {
        QLineEdit* f = row.fields[k];
        f->setVisible(k < n);
        f->setEnabled(kind != DistributionKind::Fixed);
        f->setPlaceholderText(names.value(k));
        row.captions[k]->setVisible(k < n);
        row.captions[k]->setText(names.value(k));
        const InputSpec& in = model_.form().inputs[static_cast<std::size_t>(row.input)];
        //: The accessible name of a distribution parameter field: "mean of v_C0".
        f->setAccessibleName(tr("%1 of %2").arg(names.value(k), inputLabel(in)));
        markSetupField(f, false);
        if (k < n) {
            f->setText(formatInput(parameter(d, k)));
            QFont font = f->font();
            font.setItalic(!custom);
            f->setFont(font);
            f->setToolTip(link ? follows
                          : kind == DistributionKind::Fixed
                              ? tr("Fixed at the panel's value")
                              : (custom ? tr("%1, as typed").arg(names.value(k))
                                        : tr("%1, from the panel's value; type to set it").arg(names.value(k))));
        }
    }
    row.reset->setEnabled(!link && model_.input(row.input).kind.has_value());
}

void UncertaintyInputs::fieldsEdited(const Row& row) {
    const InputValue value = panelValue(row.input);
    const DistributionKind kind = model_.kind(row.input, value);
    if (kind == DistributionKind::Fixed) {
        return;
    }
    const Distribution current = model_.distribution(row.input, value);
    double p[3] = {0, 0, 0};
    bool changedAny = false;
    for (int k = 0; k < parameterCount(kind); ++k) {
        const ParsedNumber parsed = parseNumberText(row.fields[k]->text());
        if (!parsed.value) {
            markSetupField(row.fields[k], true, tr("Not a number: %1").arg(row.fields[k]->text()));
            return;
        }
        p[k] = *parsed.value;
        changedAny = changedAny || formatInput(p[k]) != formatInput(parameter(current, k));
    }
    if (!changedAny) {
        refreshRow(row);  // the fields show the set-up again (a wrong entry corrected back)
        return;           // focus left a field that still shows the set-up's value
    }
    // The shape of the distribution (the rule of the Monte Carlo run and of
    // case files): a wrong one is marked and not taken, so the set-up always
    // has a valid shape.
    const Distribution typed{kind, p[0], p[1], p[2]};
    if (const auto problem = shapeProblem(typed, model_.form().inputs[static_cast<std::size_t>(row.input)].id)) {
        for (int k = 0; k < parameterCount(kind); ++k) {
            markSetupField(row.fields[k], true, messageText(*problem, &model_.form()));
        }
        return;
    }
    model_.setCustom(row.input, typed);
    refreshRow(row);
    emit changed();
}

void UncertaintyInputs::addCorrelation(int first, int second, double r) {
    addPairRow(first, second, r);
    pairEdited();
}

void UncertaintyInputs::reload() {
    loading_ = true;
    for (const PairRow& p : pairs_) {
        p.box->hide();
        p.box->deleteLater();
    }
    pairs_.clear();
    for (const auto& c : model_.correlations) {
        addPairRow(c.first, c.second, c.r);
    }
    refresh();
    loading_ = false;
}

void UncertaintyInputs::addPairRow(int first, int second, double r) {
    PairRow pair;
    pair.box = new QWidget(this);
    auto* layout = new QHBoxLayout(pair.box);
    layout->setContentsMargins(0, 0, 0, 0);
    pair.first = new QComboBox(pair.box);
    pair.second = new QComboBox(pair.box);
    pair.r = new QLineEdit(formatInput(r), pair.box);
    pair.r->setObjectName(QStringLiteral("correlation-r"));
    auto* remove = new QToolButton(pair.box);
    remove->setText(QStringLiteral("✕"));
    remove->setAutoRaise(true);
    for (int i : model_.eligibleInputs()) {
        const QString text = inputLabel(model_.form().inputs[static_cast<std::size_t>(i)]);
        pair.first->addItem(text, i);
        pair.second->addItem(text, i);
    }
    pair.first->setCurrentIndex(pair.first->findData(first));
    pair.second->setCurrentIndex(pair.second->findData(second));
    auto* rLabel = new QLabel(QStringLiteral("r ="), pair.box);
    layout->addWidget(pair.first, 1);
    layout->addWidget(pair.second, 1);
    layout->addWidget(rLabel);
    layout->addWidget(pair.r);
    layout->addWidget(remove);
    pairsLayout_->addWidget(pair.box);
    pairs_.push_back(pair);
    connect(pair.first, &QComboBox::currentIndexChanged, this, &UncertaintyInputs::pairEdited);
    connect(pair.second, &QComboBox::currentIndexChanged, this, &UncertaintyInputs::pairEdited);
    connect(pair.r, &QLineEdit::editingFinished, this, &UncertaintyInputs::pairEdited);
    QWidget* box = pair.box;
    connect(remove, &QToolButton::clicked, this, [this, box] { removePair(box); });
    pair.r->setToolTip(tr("Correlation coefficient, strictly between −1 and 1; both inputs must be normal"));
    pair.r->setAccessibleName(tr("Correlation coefficient r"));
    remove->setAccessibleName(tr("Remove this correlation"));
    pair.first->setAccessibleName(tr("First input of the correlation"));
    pair.second->setAccessibleName(tr("Second input of the correlation"));
}

void UncertaintyInputs::removePair(QWidget* box) {
    for (auto it = pairs_.begin(); it != pairs_.end(); ++it) {
        if (it->box == box) {
            pairs_.erase(it);
            box->deleteLater();
            break;
        }
    }
    pairEdited();
}

void UncertaintyInputs::pairEdited() {
    if (loading_) {
        return;
    }
    model_.correlations.clear();
    for (const PairRow& p : pairs_) {
        const ParsedNumber r = parseNumberText(p.r->text());
        markSetupField(p.r, !r.value);
        model_.correlations.push_back({p.first->currentData().toInt(), p.second->currentData().toInt(), r.value.value_or(0.0)});
    }
    emit changed();
}

void UncertaintyInputs::retranslate() {
    header_[0]->setText(tr("Parameters"));
    header_[1]->clear();
    header_[2]->clear();
    for (const Row& row : rows_) {
        const InputSpec& in = model_.form().inputs[static_cast<std::size_t>(row.input)];
        row.label->setText(inputLabel(in));
        row.label->setToolTip(QStringLiteral("%1\n%2").arg(coreText(in.name), allowedRangeText(in)));
        row.kind->setItemText(0, tr("fixed (panel's value)"));
        row.kind->setItemText(1, tr("uniform"));
        row.kind->setItemText(2, tr("normal, truncated"));
        row.kind->setItemText(3, tr("triangular"));
        row.kind->setToolTip(tr("Distribution of %1 in the Monte Carlo run").arg(displaySymbol(in)));
        row.reset->setToolTip(tr("Back to the panel's value or range"));
        row.reset->setAccessibleName(tr("Back to the panel's value or range of %1").arg(inputLabel(in)));
    }
    corrTitle_->setText(tr("Correlations between normal inputs:"));
    addPair_->setText(tr("Add correlation"));
    refresh();
}

} // namespace crashspeed::ui
