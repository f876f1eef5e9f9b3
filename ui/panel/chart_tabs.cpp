#include "panel/chart_tabs.h"

#include "models/case_document.h"

#include "charts/chart_series.h"
#include "charts/factor_chart.h"
#include "charts/sweep_chart.h"
#include "charts/trajectory_chart.h"
#include "panel/derivation_view.h"
#include "uncertainty/uncertainty_view.h"

#include <QEvent>
#include <QResizeEvent>
#include <QScrollBar>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>

namespace crashspeed::ui {
namespace {

// The current μ, p and θ of a throw form: from its inputs, or from the
// outputs of the forms that compute them.
std::optional<double> caseValue(const FormModel& model, std::initializer_list<const char*> inputs,
                                std::initializer_list<const char*> outputs) {
    for (const char* id : inputs) {
        if (const int i = model.indexOf(id); i >= 0) {
            return model.input(i).value.value;
        }
    }
    if (!model.evaluation().ok()) {
        return std::nullopt;
    }
    for (const char* id : outputs) {
        if (const int o = model.form().outputIndex(id); o >= 0) {
            if (auto v = model.evaluation().result.nominal.output(o)) {
                return v;
            }
        }
    }
    return std::nullopt;
}

// The Steps tab's scroll area. A new height of one of the derivation's rows
// (a number a digit longer breaks the line) lays the derivation out again,
// and QScrollArea then resizes it and lays out its own children: the
// latter raises the two scroll bars in turn, which repaints both (each a
// third of a millisecond) although nothing of theirs changed. Here the
// scroll bars are laid out only when their ranges changed, as they would
// be anyway (QAbstractScrollArea relays every change of range).
class StepsScroll : public QScrollArea {
public:
    using QScrollArea::QScrollArea;

protected:
    bool viewportEvent(QEvent* event) override {
        if (event->type() != QEvent::LayoutRequest || widget() == nullptr) {
            return QScrollArea::viewportEvent(event);
        }
        const Ranges before = ranges();
        QResizeEvent same(size(), size());
        QScrollArea::resizeEvent(&same);  // the widget's new size and the scroll bars' ranges
        if (ranges() != before) {
            return QScrollArea::viewportEvent(event);
        }
        return true;
    }

private:
    struct Ranges {
        int hMax, hPage, vMax, vPage;
        bool operator==(const Ranges&) const = default;
    };
    Ranges ranges() const {
        return {horizontalScrollBar()->maximum(), horizontalScrollBar()->pageStep(), verticalScrollBar()->maximum(),
                verticalScrollBar()->pageStep()};
    }
};

bool isThrowForm(const FormSpec& form) {
    return form.group == "batista" && form.inputIndex("p") >= 0;
}

} // namespace

QString ChartTabs::kindName(Kind kind) {
    switch (kind) {
    case Kind::sweep:
        return QStringLiteral("sweep");
    case Kind::grade:
        return QStringLiteral("grade-factor");
    case Kind::angle:
        return QStringLiteral("angle-factor");
    case Kind::trajectory:
        return QStringLiteral("trajectory");
    case Kind::uncertainty:
        return QStringLiteral("uncertainty");
    case Kind::steps:
        return QStringLiteral("steps");
    }
    return {};
}

ChartTabs::ChartTabs(CaseDocument& document, const QString& formId, QWidget* parent)
    : QTabWidget(parent), document_(document), formId_(formId), model_(document.panel(formId)->model) {
    setObjectName(QStringLiteral("charts"));
    setDocumentMode(true);
    std::vector<Kind> kinds{Kind::sweep};
    if (formHasTrajectory(model_.form())) {
        kinds.push_back(Kind::trajectory);
    }
    if (isThrowForm(model_.form())) {
        kinds.push_back(Kind::grade);
        kinds.push_back(Kind::angle);
    }
    kinds.push_back(Kind::uncertainty);
    kinds.push_back(Kind::steps);
    for (Kind kind : kinds) {
        auto* page = new QWidget(this);
        page->setObjectName(QStringLiteral("tab-") + kindName(kind));
        auto* layout = new QVBoxLayout(page);
        layout->setContentsMargins(2, 2, 2, 2);
        pages_.push_back({kind, page});
        addTab(page, QString());
    }
    connect(this, &QTabWidget::currentChanged, this, [this](int tab) {
        if (tab >= 0) {
            update(tab);
        }
    });
    retranslate();
}

bool ChartTabs::hasChart(Kind kind) const {
    return std::any_of(pages_.begin(), pages_.end(), [kind](const Page& p) { return p.kind == kind; });
}

QWidget* ChartTabs::showChart(Kind kind) {
    for (std::size_t t = 0; t < pages_.size(); ++t) {
        if (pages_[t].kind == kind) {
            setCurrentIndex(static_cast<int>(t));
            update(static_cast<int>(t));
            return pages_[t].content;
        }
    }
    return nullptr;
}

void ChartTabs::ensureBuilt(int tab) {
    Page& p = pages_[static_cast<std::size_t>(tab)];
    if (p.content != nullptr) {
        return;
    }
    switch (p.kind) {
    case Kind::sweep:
        p.content = sweep_ = new SweepChart(model_, p.page);
        break;
    case Kind::grade:
        p.content = grade_ = new FactorChart(FactorChart::Kind::grade, p.page);
        break;
    case Kind::angle:
        p.content = angle_ = new FactorChart(FactorChart::Kind::angle, p.page);
        break;
    case Kind::trajectory:
        p.content = trajectory_ = new TrajectoryChart(p.page);
        break;
    case Kind::uncertainty:
        p.content = uncertainty_ = new UncertaintyView(model_, document_, formId_, p.page);
        break;
    case Kind::steps: {
        auto* scroll = new StepsScroll(p.page);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        steps_ = new DerivationView(model_, scroll);
        scroll->setWidget(steps_);
        p.content = scroll;
        break;
    }
    }
    p.page->layout()->addWidget(p.content);
}

void ChartTabs::refresh() {
    for (auto& p : pages_) {
        p.dirty = true;
    }
    if (currentIndex() >= 0 && isVisible()) {
        update(currentIndex());
    }
}

void ChartTabs::update(int tab) {
    ensureBuilt(tab);
    Page& p = pages_[static_cast<std::size_t>(tab)];
    if (!p.dirty) {
        return;
    }
    p.dirty = false;
    const bool ok = model_.evaluation().ok();
    switch (p.kind) {
    case Kind::sweep:
        sweep_->refresh();
        break;
    case Kind::grade:
        grade_->setCase(ok ? caseValue(model_, {"mu"}, {"mu_min"}) : std::nullopt,
                        ok ? caseValue(model_, {"p"}, {}) : std::nullopt);
        break;
    case Kind::angle:
        angle_->setCase(ok ? caseValue(model_, {"mu"}, {"mu_min"}) : std::nullopt,
                        ok ? caseValue(model_, {"theta"}, {"theta", "theta_min"}) : std::nullopt);
        break;
    case Kind::trajectory:
        trajectory_->setTrajectory(ok ? throwTrajectory(model_.form(), model_.nominalValues()) : Trajectory{});
        break;
    case Kind::uncertainty:
        uncertainty_->refresh();
        break;
    case Kind::steps:
        steps_->refresh();
        break;
    }
}

void ChartTabs::showEvent(QShowEvent* event) {
    QTabWidget::showEvent(event);
    if (currentIndex() >= 0) {
        update(currentIndex());
    }
}

void ChartTabs::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        for (auto& p : pages_) {
            p.dirty = true;
        }
        if (currentIndex() >= 0) {
            update(currentIndex());
        }
    }
    QTabWidget::changeEvent(event);
}

void ChartTabs::retranslate() {
    for (std::size_t t = 0; t < pages_.size(); ++t) {
        QString title;
        switch (pages_[t].kind) {
        case Kind::sweep:
            title = tr("Result against input");
            break;
        case Kind::grade:
            title = tr("Grade factor (Fig. 4)");
            break;
        case Kind::angle:
            title = tr("Launch angle factor (Fig. 5)");
            break;
        case Kind::trajectory:
            title = tr("Trajectory");
            break;
        case Kind::uncertainty:
            title = tr("Uncertainty");
            break;
        case Kind::steps:
            title = tr("Calculation steps");
            break;
        }
        setTabText(static_cast<int>(t), title);
    }
}

} // namespace crashspeed::ui
