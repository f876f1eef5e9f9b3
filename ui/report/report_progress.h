// The report's progress and the units of work it counts. Internal to
// crashspeed_report.
#pragma once

#include "report/report.h"

#include "casefile/case_model.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>

namespace crashspeed::report::detail {

// The report's progress and its cancellation (ReportOptions). The work is
// counted in units fixed before it starts (a calculation 1, its chart 0.5, a
// Monte Carlo run its samples over 20,000, the layout and the painting a
// share each), so that the fraction never goes back. Reports may come from
// the Monte Carlo run's threads: they are serialised here.
class Progress {
public:
    explicit Progress(const ReportOptions& options) : callback_(options.progress), cancel_(options.cancel) {}

    bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
    void setTotal(double units) { total_ = std::max(units, 1e-9); }
    // Adds `units` done.
    void step(double units) {
        done_ += units;
        report(done_);
    }
    // The fraction `f` of the next `units`, from any thread; false once cancelled.
    bool part(double units, double f) {
        report(done_ + units * std::clamp(f, 0.0, 1.0));
        return !cancelled();
    }
    void start() { report(0); }
    void finish() { report(total_); }

private:
    void report(double units) {
        if (!callback_) {
            return;
        }
        const double f = std::clamp(units / total_, 0.0, 1.0);
        const std::lock_guard lock(mutex_);
        if (f > last_) {
            last_ = f;
            callback_(f);
        }
    }
    std::function<void(double)> callback_;
    const std::atomic<bool>* cancel_;
    std::mutex mutex_;
    double total_ = 1;
    double done_ = 0;  // only the report's own thread changes it
    double last_ = -1;
};

inline constexpr double kCalculationUnits = 1.0;
inline constexpr double kChartUnits = 0.5;
inline double monteCarloUnits(const casefile::Calculation& calc) {
    return calc.uncertainty ? std::max(0.1, calc.uncertainty->samples / 20000.0) : 0.0;
}

} // namespace crashspeed::report::detail
