// Runs a Monte Carlo set-up off the GUI thread (a QThread around the core's
// runMonteCarlo, which spreads the samples over its own threads), with
// progress and Cancel. The window keeps its event loop meanwhile.
#pragma once

#include "casefile/case_model.h"
#include "montecarlo.h"

#include <QObject>

#include <atomic>
#include <functional>
#include <memory>

class QThread;

namespace crashspeed::ui {

class UncertaintyRunner : public QObject {
    Q_OBJECT

public:
    explicit UncertaintyRunner(QObject* parent = nullptr);
    // Cancels a run still going and waits for it.
    ~UncertaintyRunner() override;

    // Starts a run; false (nothing started) while another is running.
    bool start(const FormSpec& form, MonteCarloSetup setup);
    // A run of calculation `index` of `c` through its chain (issue #17:
    // casefile::runUncertainty(c, index), the CLI's statistics); `setup` is
    // the panel's, for the view (its staleness check, the tornado).
    bool startChain(const FormSpec& form, MonteCarloSetup setup, casefile::Case c, int index);
    // Asks the running set-up to stop; finished() follows with result().cancelled.
    void cancel();
    bool running() const { return thread_ != nullptr; }

    // The last finished run and its set-up.
    const MonteCarloResult& result() const { return result_; }
    const MonteCarloSetup& setup() const { return setup_; }
    const FormSpec* form() const { return form_; }

signals:
    void progressed(double fraction);  // 0..1, now and then
    void finished();                    // result() holds the outcome

private:
    // Starts `work` on the run's thread with the progress callback.
    bool launch(const FormSpec& form, MonteCarloSetup setup,
                std::function<MonteCarloResult(const std::function<bool(double)>&)> work);
    struct Shared {
        std::atomic<bool> cancel{false};
        MonteCarloResult result;
    };
    void collect();

    QThread* thread_ = nullptr;
    std::shared_ptr<Shared> shared_;
    const FormSpec* form_ = nullptr;
    MonteCarloSetup setup_;
    MonteCarloResult result_;
};

} // namespace crashspeed::ui
