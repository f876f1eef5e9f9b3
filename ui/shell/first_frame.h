// The first frame of the application, and the start-up stages on the way
// to it. Header-only, so that bench_bare_window (the start-up reference of
// bench_ui) measures itself exactly as crashspeed does.
//
// CRASHSPEED_STARTUP_TRACE=1 prints "startup <stage> <ms since main()>
// <steady clock in µs>" on stderr for every stage marked; bench_ui prints
// the medians, and from the steady clock (CLOCK_MONOTONIC, the same in every
// process) the time from its own start of the process to the first frame.
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QObject>
#include <QTimer>

#include <chrono>
#include <cstdio>
#include <functional>
#include <utility>
#include <vector>

namespace crashspeed::ui {

inline QElapsedTimer& startupClock() {
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return clock;
}

// Marks a start-up stage (main() calls it first, which starts the clock).
inline void startupMark(const char* stage) {
    static const bool enabled = qEnvironmentVariableIsSet("CRASHSPEED_STARTUP_TRACE");
    const double ms = static_cast<double>(startupClock().nsecsElapsed()) / 1e6;
    if (enabled) {
        const auto steady = std::chrono::steady_clock::now().time_since_epoch();
        std::fprintf(stderr, "startup %s %.2f %lld\n", stage, ms,
                     static_cast<long long>(std::chrono::duration_cast<std::chrono::microseconds>(steady).count()));
    }
}

// Runs its callbacks once the first frame is complete: the first widget's
// paint starts the frame, and a zero timer posted then fires after the whole
// frame has been painted and flushed. It watches every widget of the
// application. A window that is never painted (started minimised, on another
// desktop) still gets its callbacks, after `fallbackMs`.
class FirstFrame : public QObject {
public:
    explicit FirstFrame(int fallbackMs = 1000) {
        QCoreApplication::instance()->installEventFilter(this);
        QTimer::singleShot(fallbackMs, this, [this] { run(); });
    }

    void then(std::function<void()> callback) { callbacks_.push_back(std::move(callback)); }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint && !painted_) {
            painted_ = true;
            startupMark("first-paint");
            QTimer::singleShot(0, this, [this] {
                startupMark("first-frame");
                run();
            });
        }
        return QObject::eventFilter(watched, event);
    }

private:
    void run() {
        if (done_) {
            return;
        }
        done_ = true;
        QCoreApplication::instance()->removeEventFilter(this);
        for (const auto& callback : callbacks_) {
            callback();
        }
    }

    bool painted_ = false;
    bool done_ = false;
    std::vector<std::function<void()>> callbacks_;
};

} // namespace crashspeed::ui
