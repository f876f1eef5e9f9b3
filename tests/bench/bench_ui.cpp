// Benchmark of the desktop application (prints figures, asserts nothing; not
// registered with CTest). Run offscreen:
//   QT_QPA_PLATFORM=offscreen build/dev/tests/bench_ui
// 1. Keystroke latency: from a key press in a panel's main input to updated
//    results and charts (painted), for every panel; the heaviest panel's
//    median and 99th percentile. Targets: median <= 2 ms, p99 <= 8 ms.
// 2. Start-up: crashspeed --quit-when-shown against a bare Qt Widgets window
//    with one chart, in the same run, all on one CPU: the time from starting
//    the process to its first complete frame (the shown window), the ratio of
//    the medians (target <= 1.3); the same to the process's exit; and the
//    median of each start-up stage (CRASHSPEED_STARTUP_TRACE).
//    `bench_ui --startup` prints these only.
// 3. `bench_ui --grab DIR [en|zh_CN] [ZOOM]`: after three keystrokes in each
//    panel, saves its Calculation steps tab (the whole derivation, scrolled
//    parts too), its formula box and its solutions to DIR/steps-<form>.png,
//    DIR/formula-<form>.png and DIR/solutions-<form>.png: pictures to compare before and after a change
//    of the typesetter or the views, pixel for pixel.
#include "shell/app_setup.h"
#include "panel/chart_tabs.h"
#include "panel/derivation_view.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/language.h"
#include "shell/main_window.h"
#include "registry.h"
#include "shell/zoom.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <string>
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
    // The same span in CPU time of this thread: on a machine shared with
    // other work the wall time waits for the CPU, this figure does not.
    std::vector<double> paintedCpu;
};

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

// CRASHSPEED_BENCH_CENSUS=1: counts, per keystroke, the paint, move,
// resize and layout-request events each class of widget receives (what a
// keystroke repaints and lays out again), printed after each panel, with
// the CPU time of each class's paint events (timed by the application).
class EventCensus : public QObject {
public:
    static QString nameOf(const QObject* watched) {
        QString name = QString::fromLatin1(watched->metaObject()->className());
        if (!watched->objectName().isEmpty()) {
            name += QLatin1Char('#') + watched->objectName();
        } else if (const QObject* parent = watched->parent()) {
            name += QStringLiteral(" in ") + QString::fromLatin1(parent->metaObject()->className()) +
                    QLatin1Char('#') + parent->objectName();
        }
        return name;
    }
    bool eventFilter(QObject* watched, QEvent* event) override {
        const char* kind = nullptr;
        switch (event->type()) {
        case QEvent::Paint: kind = "paint"; break;
        case QEvent::Move: kind = "move"; break;
        case QEvent::Resize: kind = "resize"; break;
        case QEvent::LayoutRequest: kind = "layout-request"; break;
        default: return false;
        }
        ++counts[{kind, nameOf(watched).toStdString()}];
        return false;
    }
    void print(int keys) const {
        for (const auto& [key, n] : counts) {
            std::printf("    %-15s %6.2f", key.first.c_str(), static_cast<double>(n) / keys);
            if (const auto it = paintMs.find(key.second); key.first == std::string("paint") && it != paintMs.end()) {
                std::printf(" %8.4f ms", it->second / keys);
            } else {
                std::printf("            ");
            }
            std::printf("  %s\n", key.second.c_str());
        }
    }
    std::map<std::pair<std::string, std::string>, int> counts;
    std::map<std::string, double> paintMs;  // CPU time in paint events, per class
    static inline EventCensus* active = nullptr;
};

// Times each paint event while a census is taken (a paint event does not
// nest in another one: each widget's is sent on its own).
class BenchApplication : public QApplication {
public:
    using QApplication::QApplication;
    bool notify(QObject* receiver, QEvent* event) override {
        if (EventCensus::active == nullptr || event->type() != QEvent::Paint) {
            return QApplication::notify(receiver, event);
        }
        const double start = threadCpuMs();
        const bool result = QApplication::notify(receiver, event);
        EventCensus::active->paintMs[EventCensus::nameOf(receiver).toStdString()] += threadCpuMs() - start;
        return result;
    }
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
    EventCensus census;
    const bool counting = qEnvironmentVariableIsSet("CRASHSPEED_BENCH_CENSUS");
    if (counting) {
        QApplication::instance()->installEventFilter(&census);
        EventCensus::active = &census;
    }
    for (int k = 0; k < count; ++k) {
        const bool type = k % 2 == 0;
        timer.start();
        const double cpuStart = threadCpuMs();
        if (type) {
            QTest::keyClick(edit, static_cast<Qt::Key>(Qt::Key_1 + (k / 2) % 9));
        } else {
            QTest::keyClick(edit, Qt::Key_Backspace);
        }
        t.update.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        // The posted events: the repaint of what changed (results, chart).
        QApplication::processEvents();
        t.painted.push_back(static_cast<double>(timer.nsecsElapsed()) / 1e6);
        t.paintedCpu.push_back(threadCpuMs() - cpuStart);
    }
    if (counting) {
        QApplication::instance()->removeEventFilter(&census);
        EventCensus::active = nullptr;
        std::printf("  events per keystroke in %s:\n", form.id.c_str());
        census.print(count);
    }
    return t;
}

// One start-up: the time from starting the process to its first complete
// frame (the shown window), from the steady clock both processes read; the
// process's wall time, from start to exit (the exit included); and the
// stages it marks with CRASHSPEED_STARTUP_TRACE (first_frame.h), in ms
// since main().
struct Startup {
    double toFrame = -1;
    double wall = -1;
    std::map<std::string, double> stages;
};

long long steadyMicroseconds() {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// The programs all run on one CPU: the two virtual CPUs of the development
// machine can differ by half in speed for minutes at a time, and a program
// that happened to start on the slower one made the ratio swing.
Startup startup(const QString& program, const QStringList& args, const QString& config, int cpu) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), config);  // never the user's settings
    env.insert(QStringLiteral("CRASHSPEED_STARTUP_TRACE"), QStringLiteral("1"));
    QProcess process;
    process.setProcessEnvironment(env);
    process.setChildProcessModifier([cpu] {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(cpu, &set);
        sched_setaffinity(0, sizeof set, &set);
    });
    QElapsedTimer timer;
    timer.start();
    const long long started = steadyMicroseconds();
    process.start(program, args);
    if (!process.waitForFinished(30000) || process.exitCode() != 0) {
        std::fprintf(stderr, "bench_ui: %s failed\n", qPrintable(program));
        return {};
    }
    Startup s;
    s.wall = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    for (const QByteArray& line : process.readAllStandardError().split('\n')) {
        const QList<QByteArray> f = line.simplified().split(' ');
        if (f.size() == 4 && f[0] == "startup") {
            s.stages[f[1].toStdString()] = f[2].toDouble();
            if (f[1] == "first-frame") {
                s.toFrame = static_cast<double>(f[3].toLongLong() - started) / 1e3;
            }
        }
    }
    if (s.toFrame < 0) {
        std::fprintf(stderr, "bench_ui: %s marked no first frame\n", qPrintable(program));
        return {};
    }
    return s;
}

// The start-up figures: the three programs in turn, `runs` times each.
void startupFigures(int runs) {
    QTemporaryDir config;
    struct Program {
        const char* label;
        QString path;
        QStringList args;
        std::vector<double> toFrame;
        std::vector<double> wall;
        std::map<std::string, std::vector<double>> stages;
    };
    const QStringList quit{QStringLiteral("--quit-when-shown"), QStringLiteral("--lang")};
    std::vector<Program> programs{
        {"bare Qt Widgets window with one chart", QStringLiteral(CRASHSPEED_BARE_WINDOW), {}, {}, {}, {}},
        {"crashspeed --lang en", QStringLiteral(CRASHSPEED_GUI), quit + QStringList{QStringLiteral("en")}, {}, {}, {}},
        {"crashspeed --lang zh_CN", QStringLiteral(CRASHSPEED_GUI), quit + QStringList{QStringLiteral("zh_CN")}, {}, {}, {}},
    };
    const int cpu = std::max(0, sched_getcpu());
    for (Program& p : programs) {
        startup(p.path, p.args, config.path(), cpu);  // once unmeasured: the settings file and the page cache
    }
    for (int k = 0; k < runs; ++k) {
        for (Program& p : programs) {  // interleaved: a slow moment of the machine hits all three
            const Startup s = startup(p.path, p.args, config.path(), cpu);
            if (s.wall < 0) {
                return;
            }
            p.toFrame.push_back(s.toFrame);
            p.wall.push_back(s.wall);
            for (const auto& [stage, ms] : s.stages) {
                p.stages[stage].push_back(ms);
            }
        }
    }
    // The target's measure: process start to the shown window (first frame).
    // The wall time to exit adds the exit, which is not start-up.
    const auto figures = [&](const char* title, std::vector<double> Program::*sample, bool target) {
        const double bare = stats(programs[0].*sample).median;
        std::printf("%s (ms, median of %d, offscreen, all on CPU %d):\n", title, runs, cpu);
        for (const Program& p : programs) {
            const double median = stats(p.*sample).median;
            std::printf("  %-40s %7.1f", p.label, median);
            if (&p != &programs[0]) {
                std::printf("  ratio %.2f%s", bare > 0 ? median / bare : 0.0, target ? " (target <= 1.3)" : "");
            }
            std::printf("\n");
        }
    };
    figures("Start-up, process start to the first complete frame", &Program::toFrame, true);
    figures("Process start to exit after the first frame", &Program::wall, false);
    std::printf("Stages, ms since main() (median):\n");
    for (const Program& p : programs) {
        std::printf("  %-40s", p.label);
        for (const char* stage : {"application", "main-window", "first-panel", "shown", "first-paint", "first-frame"}) {
            if (const auto it = p.stages.find(stage); it != p.stages.end()) {
                std::printf(" %s %.1f", stage, stats(it->second).median);
            }
        }
        std::printf("\n");
    }
}

// bench_ui --grab DIR [LANG] [ZOOM] (see the top of the file).
int grabPanels(crashspeed::ui::MainWindow& window, const QString& dir) {
    using Kind = crashspeed::ui::ChartTabs::Kind;
    QDir().mkpath(dir);
    for (const auto& form : crashspeed::forms()) {
        const QString id = QString::fromStdString(form.id);
        window.showEntry(id);
        auto* panel = window.formPanel(id);
        if (!panel->charts()->hasChart(Kind::steps)) {
            continue;
        }
        panel->charts()->showChart(Kind::steps);
        QApplication::processEvents();
        keystrokes(panel, 3);  // a digit typed, erased and typed again
        QApplication::processEvents();
        QWidget* steps = panel->charts()->derivationView();
        QWidget* formula = panel->findChild<QWidget*>(QStringLiteral("formula-box"));
        if (!steps->grab().save(QStringLiteral("%1/steps-%2.png").arg(dir, id)) || formula == nullptr ||
            !formula->grab().save(QStringLiteral("%1/formula-%2.png").arg(dir, id))) {
            std::fprintf(stderr, "bench_ui: cannot write into %s\n", qPrintable(dir));
            return 1;
        }
        if (QWidget* solutions = panel->findChild<QWidget*>(QStringLiteral("solutions"))) {
            solutions->grab().save(QStringLiteral("%1/solutions-%2.png").arg(dir, id));
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    BenchApplication app(argc, argv);
    QTemporaryDir config;
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, config.path());
    QCoreApplication::setOrganizationName(QStringLiteral("CrashSpeedBench"));
    QCoreApplication::setApplicationName(QStringLiteral("CrashSpeedBench"));
    const int runs = 15;
    // bench_ui --startup: the start-up figures only.
    if (argc > 1 && QByteArray(argv[1]) == "--startup") {
        startupFigures(runs);
        return 0;
    }
    const bool grab = argc > 2 && QByteArray(argv[1]) == "--grab";
    const int keys = grab ? 0 : argc > 1 ? std::max(20, QString::fromLocal8Bit(argv[1]).toInt()) : 400;
    // bench_ui KEYS FORM-ID [TAB]: only that panel's keystrokes, with that
    // chart tab shown (sweep, trajectory, grade-factor, steps, ...), for
    // profiling.
    const QString only = !grab && argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();
    const QString onlyTab = !grab && argc > 3 ? QString::fromLocal8Bit(argv[3]) : QString();

    crashspeed::ui::Language language;
    language.apply(grab && argc > 3 ? QString::fromLocal8Bit(argv[3]) : QStringLiteral("zh_CN"));
    crashspeed::ui::Zoom zoom;
    if (grab && argc > 4) {
        zoom.setFactor(QString::fromLocal8Bit(argv[4]).toDouble());
    }
    crashspeed::ui::MainWindow window(language, zoom);
    window.resize(1440, 900);
    window.show();
    QApplication::processEvents();
    if (grab) {
        return grabPanels(window, QString::fromLocal8Bit(argv[2]));
    }

    using Kind = crashspeed::ui::ChartTabs::Kind;
    // One pass over every panel: with its default chart tab, or with the
    // Steps tab (the typeset derivation, issue #14) shown.
    const auto pass = [&](bool steps) {
        std::printf("Keystroke to updated results and charts (ms), %d keys per panel, %s:\n", keys,
                    steps ? "Calculation steps tab (the derivation) shown" : "default chart tab");
        std::printf("  %-28s %17s   %17s   %17s\n", "", "updated", "updated+painted", "painted, CPU time");
        std::printf("  %-28s %8s %8s   %8s %8s   %8s %8s\n", "panel", "median", "p99", "median", "p99", "median", "p99");
        QString heaviest;
        Stats worst, worstUpdate;
        for (const auto& form : crashspeed::forms()) {
            const QString id = QString::fromStdString(form.id);
            if (!only.isEmpty() && id != only) {
                continue;
            }
            window.showEntry(id);
            auto* panel = window.formPanel(id);
            for (Kind kind : {Kind::sweep, Kind::trajectory, Kind::grade, Kind::angle, Kind::uncertainty, Kind::steps}) {
                const bool wanted = steps ? kind == Kind::steps
                                          : !onlyTab.isEmpty() && crashspeed::ui::ChartTabs::kindName(kind) == onlyTab;
                if (wanted && panel->charts()->hasChart(kind)) {
                    panel->charts()->showChart(kind);
                }
            }
            QApplication::processEvents();
            const Timings t = keystrokes(panel, keys);
            const Stats u = stats(t.update);
            const Stats s = stats(t.painted);
            const Stats c = stats(t.paintedCpu);
            std::printf("  %-28s %8.3f %8.3f   %8.3f %8.3f   %8.3f %8.3f\n", form.id.c_str(), u.median, u.p99, s.median,
                        s.p99, c.median, c.p99);
            if (s.median > worst.median) {
                worst = s;
                worstUpdate = u;
                heaviest = id;
            }
            if (steps) {
                panel->charts()->showChart(Kind::sweep);  // back to the default tab
            }
        }
        std::printf("Heaviest panel %s: updated median %.3f ms, p99 %.3f ms; updated and painted median %.3f ms (target <= 2), p99 %.3f ms (target <= 8)\n\n",
                    qPrintable(heaviest), worstUpdate.median, worstUpdate.p99, worst.median, worst.p99);
    };
    pass(false);
    if (onlyTab.isEmpty()) {
        pass(true);
    }
    if (!only.isEmpty()) {
        return 0;
    }

    // Every chart of the heaviest throw panel, each as the visible tab.
    auto* panel = window.formPanel(QStringLiteral("throw-analysis"));
    window.showEntry(QStringLiteral("throw-analysis"));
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

    startupFigures(runs);
    return 0;
}
