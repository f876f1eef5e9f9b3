#include "shell/screenshot.h"

#include "panel/chart_tabs.h"
#include "panel/form_panel.h"
#include "shell/main_window.h"
#include "shell/navigator.h"
#include "panel/solutions_view.h"
#include "uncertainty/uncertainty_view.h"

#include <QApplication>
#include <QDir>
#include <QEventLoop>
#include <QLayout>
#include <QTimer>
#include <QPixmap>

namespace crashspeed::ui {
namespace {

constexpr QSize kWindowSize(1440, 900);
constexpr QSize kChartSize(960, 600);

bool save(QWidget* widget, const QString& path, QStringList& written) {
    QApplication::processEvents();
    if (!widget->grab().save(path, "PNG")) {
        return false;
    }
    written << path;
    return true;
}

// A chart alone, at a fixed size, then back into its tab.
bool saveChart(QWidget* chart, const QString& path, QStringList& written) {
    QWidget* parent = chart->parentWidget();
    QLayout* layout = parent != nullptr ? parent->layout() : nullptr;
    chart->setParent(nullptr);
    chart->resize(kChartSize);
    chart->setAttribute(Qt::WA_DontShowOnScreen);
    chart->show();
    const bool ok = save(chart, path, written);
    chart->hide();
    chart->setParent(parent);
    if (layout != nullptr) {
        layout->addWidget(chart);
    }
    chart->show();
    return ok;
}

} // namespace

QStringList renderScreenshots(MainWindow& window, const QString& dir, QString* error) {
    QStringList written;
    if (!QDir().mkpath(dir)) {
        if (error != nullptr) {
            *error = QStringLiteral("cannot create %1").arg(dir);
        }
        return {};
    }
    const QDir out(dir);
    window.resize(kWindowSize);
    window.show();
    auto fail = [&](const QString& path) {
        if (error != nullptr) {
            *error = QStringLiteral("cannot write %1").arg(path);
        }
        return QStringList{};
    };
    for (const QString& id : window.navigator()->entries()) {
        window.showEntry(id);
        // Entry ids such as "annex:B.1" and "teaching:errata" become annex-B.1.png, teaching-errata.png.
        QString name = id;
        name.replace(QLatin1Char(':'), QLatin1Char('-'));
        const QString path = out.filePath(name + QStringLiteral(".png"));
        if (!save(&window, path, written)) {
            return fail(path);
        }
    }
    // The Solutions list of each form that has one (every root with its
    // status), alone: DIR/solutions-<form-id>.png.
    for (const QString& id : window.navigator()->entries()) {
        FormPanel* panel = window.formPanel(id);
        if (panel == nullptr || panel->solutions() == nullptr) {
            continue;
        }
        window.showEntry(id);
        const QString path = out.filePath(QStringLiteral("solutions-%1.png").arg(id));
        if (!save(panel->solutions(), path, written)) {
            return fail(path);
        }
    }
    // Each chart once, from the form it belongs to; the result-against-input
    // chart from the Searle form (its min and max curves).
    struct Shot {
        const char* form;
        ChartTabs::Kind kind;
    };
    const Shot shots[] = {{"throw-searle", ChartTabs::Kind::sweep},
                          {"throw-analysis", ChartTabs::Kind::trajectory},
                          {"throw-reconstruction", ChartTabs::Kind::grade},
                          {"throw-reconstruction", ChartTabs::Kind::angle}};
    for (const Shot& shot : shots) {
        FormPanel* panel = window.formPanel(QLatin1String(shot.form));
        if (panel == nullptr || !panel->charts()->hasChart(shot.kind)) {
            continue;
        }
        window.showEntry(QLatin1String(shot.form));
        QWidget* chart = panel->charts()->showChart(shot.kind);
        const QString path = out.filePath(QStringLiteral("chart-%1.png").arg(ChartTabs::kindName(shot.kind)));
        if (chart == nullptr || !saveChart(chart, path, written)) {
            return fail(path);
        }
        panel->charts()->setCurrentIndex(0);
    }
    // The uncertainty tab after a run: the reconstruction with its measured
    // quantities uncertain (its own set-up, reset afterwards).
    if (FormPanel* panel = window.formPanel(QStringLiteral("throw-reconstruction"))) {
        window.showEntry(QStringLiteral("throw-reconstruction"));
        auto* view = qobject_cast<UncertaintyView*>(panel->charts()->showChart(ChartTabs::Kind::uncertainty));
        if (view != nullptr) {
            const UncertaintyModel::State before = view->model().state();
            const FormSpec& form = panel->form();
            view->model().setKind(form.inputIndex("sp"), DistributionKind::Normal);
            view->model().setKind(form.inputIndex("mu"), DistributionKind::Uniform);
            view->model().setKind(form.inputIndex("theta"), DistributionKind::Triangular);
            view->model().setKind(form.inputIndex("s0"), DistributionKind::Normal);
            view->reload();
            QEventLoop loop;
            QObject::connect(view, &UncertaintyView::runFinished, &loop, &QEventLoop::quit);
            QTimer::singleShot(60000, &loop, &QEventLoop::quit);
            if (view->run()) {
                loop.exec();
            }
            const QString path = out.filePath(QStringLiteral("uncertainty.png"));
            const bool ok = save(&window, path, written);
            view->model().setState(before);
            view->reload();
            panel->charts()->setCurrentIndex(0);
            if (!ok) {
                return fail(path);
            }
        }
    }
    return written;
}

} // namespace crashspeed::ui
