// Benchmark of the desktop application (prints figures, asserts nothing; not
// registered with CTest). Run offscreen:
//   QT_QPA_PLATFORM=offscreen build/dev/tests/bench_ui
// 1. Keystroke latency: from a key press in a panel's main input to updated
//    results and charts (painted), for every panel; the heaviest panel's
//    median and 99th percentile. Targets: median <= 2 ms, p99 <= 8 ms.
// 2. Start-up: crashspeed --quit-when-shown against a bare Qt Widgets window
//    with one chart, in the same run; the ratio of the medians (target <= 1.3).
#include "app_setup.h"
#include "charts/chart_tabs.h"
#include "form_panel.h"
#include "input_row.h"
#include "language.h"
#include "main_window.h"
#include "registry.h"
#include "zoom.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace {

struct Stats {
    double median = 0;
    double p99 = 0;
    double max = 0;
};

Stats stats(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    Stats s;
    if (ms.empty()) {
        return s;
    }
    s.median = ms[ms.size() / 2];
    s.p99 = ms[std::min(ms.size() - 1, static_cast<std::size_t>(static_cast<double>(ms.size()) * 0.99))];
    s.max = ms.back();
    return s;
}

// Types a digit and erases it, again and again, in the panel's main input
// (so that the value stays valid), timing each key to the painted window.
struct Timings {
    std::vector<double> update;   // key handled: evaluation, results and chart series updated
    std::vector<double> painted;  // and the changed widgets repainted
};

Timings keystrokes(crashspeed::ui::FormPanel* panel, int count) {
    const auto& form = panel->form();
    int input = form.inputIndex(form.mainInput);
    if (input < 0 || panel->row(input)->valueEdit() == nullptr) {
        input = 0;
    }
    QLineEdit* edit = panel->row(input)->valueEdit();
    if (edit == nullptr) {
        return {};
    }
    edit->setFocus();
    edit->end(false);
    if (!edit->text().contains(QLatin1Char('.'))) {
        QTest::keyClick(edit, Qt::Key_Period);  // digits then change the value a little
    }
    QApplication::processEvents();
    Timings t;
    QElapsedTimer timer;
    for (int k = 0; k < count; ++k) {
        const bool type = k % 2 == 0;
        timer.start();
        if (type) {
            QTest::keyClick(edit, static_cast<Qt::Key>(Qt::Key_1 + (k / 2) % 9));
        } else {
            QTest::keyClick(edit, Qt::Key_Backspace);
        }
        t.update.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        // The posted events: the repaint of what changed (results, chart).
        QApplication::processEvents();
        t.painted.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
    }
    return t;
}

std::vector<double> startups(const QString& program, const QStringList& args, int runs, const QString& config) {
    std::vector<double> ms;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), config);  // never the user's settings
    for (int k = 0; k < runs; ++k) {
        QProcess process;
        process.setProcessEnvironment(env);
        QElapsedTimer timer;
        timer.start();
        process.start(program, args);
        if (!process.waitForFinished(30000) || process.exitCode() != 0) {
            std::fprintf(stderr, "bench_ui: %s failed\n", qPrintable(program));
            return {};
        }
        ms.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
    }
    return ms;
}

} // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QTemporaryDir config;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, config.path());
    QCoreApplication::setOrganizationName(QStringLiteral("CrashSpeedBench"));
    QCoreApplication::setApplicationName(QStringLiteral("CrashSpeedBench"));
    const int keys = argc > 1 ? std::max(20, QString::fromLocal8Bit(argv[1]).toInt()) : 400;
    // bench_ui KEYS FORM-ID: only that panel's keystrokes (for profiling).
    const QString only = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();

    crashspeed::ui::Language language;
    language.apply(QStringLiteral("zh_CN"));
    crashspeed::ui::Zoom zoom;
    crashspeed::ui::MainWindow window(language, zoom);
    window.resize(1440, 900);
    window.show();
    QApplication::processEvents();

    std::printf("Keystroke to updated results and charts (ms), %d keys per panel, default chart tab:\n", keys);
    std::printf("  %-28s %17s   %17s\n", "", "updated", "updated+painted");
    std::printf("  %-28s %8s %8s   %8s %8s\n", "panel", "median", "p99", "median", "p99");
    QString heaviest;
    Stats worst, worstUpdate;
    for (const auto& form : crashspeed::forms()) {
        const QString id = QString::fromStdString(form.id);
        if (!only.isEmpty() && id != only) {
            continue;
        }
        window.showEntry(id);
        auto* panel = window.formPanel(id);
        QApplication::processEvents();
        const Timings t = keystrokes(panel, keys);
        const Stats u = stats(t.update);
        const Stats s = stats(t.painted);
        std::printf("  %-28s %8.3f %8.3f   %8.3f %8.3f\n", form.id.c_str(), u.median, u.p99, s.median, s.p99);
        if (s.median > worst.median) {
            worst = s;
            worstUpdate = u;
            heaviest = id;
        }
    }
    std::printf("Heaviest panel %s: updated median %.3f ms, p99 %.3f ms; updated and painted median %.3f ms (target <= 2), p99 %.3f ms (target <= 8)\n\n",
                qPrintable(heaviest), worstUpdate.median, worstUpdate.p99, worst.median, worst.p99);
    if (!only.isEmpty()) {
        return 0;
    }

    // Every chart of the heaviest throw panel, each as the visible tab.
    auto* panel = window.formPanel(QStringLiteral("throw-analysis"));
    window.showEntry(QStringLiteral("throw-analysis"));
    using Kind = crashspeed::ui::ChartTabs::Kind;
    for (Kind kind : {Kind::sweep, Kind::trajectory, Kind::grade, Kind::angle}) {
        panel->charts()->showChart(kind);
        QApplication::processEvents();
        const Timings t = keystrokes(panel, keys);
        const Stats u = stats(t.update);
        const Stats s = stats(t.painted);
        std::printf("throw-analysis, %-14s tab: updated median %.3f / p99 %.3f ms; painted median %.3f / p99 %.3f ms\n",
                    qPrintable(crashspeed::ui::ChartTabs::kindName(kind)), u.median, u.p99, s.median, s.p99);
    }
    window.hide();

    const int runs = 10;
    QTemporaryDir childConfig;
    const Stats bare = stats(startups(QStringLiteral(CRASHSPEED_BARE_WINDOW), {}, runs, childConfig.path()));
    const Stats en = stats(startups(QStringLiteral(CRASHSPEED_GUI), {QStringLiteral("--quit-when-shown"), QStringLiteral("--lang"), QStringLiteral("en")}, runs, childConfig.path()));
    const Stats zh = stats(startups(QStringLiteral(CRASHSPEED_GUI), {QStringLiteral("--quit-when-shown"), QStringLiteral("--lang"), QStringLiteral("zh_CN")}, runs, childConfig.path()));
    std::printf("\nStart-up to the shown window (ms, median of %d, offscreen):\n", runs);
    std::printf("  bare Qt Widgets window with one chart  %8.1f\n", bare.median);
    std::printf("  crashspeed --lang en                   %8.1f  ratio %.2f (target <= 1.3)\n", en.median,
                bare.median > 0 ? en.median / bare.median : 0.0);
    std::printf("  crashspeed --lang zh_CN                %8.1f  ratio %.2f (target <= 1.3)\n", zh.median,
                bare.median > 0 ? zh.median / bare.median : 0.0);
    return 0;
}
