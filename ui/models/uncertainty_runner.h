// Runs a Monte Carlo set-up off the GUI thread (a QThread around the core's
// runMonteCarlo, which spreads the samples over its own threads), with
// progress and Cancel. The window keeps its event loop meanwhile.
#pragma once

#include "montecarlo.h"

#include <QObject>

#include <atomic>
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
