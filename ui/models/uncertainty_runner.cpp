#include "models/uncertainty_runner.h"

#include "casefile/case_chain.h"

#include <QPointer>
#include <QThread>

namespace crashspeed::ui {

UncertaintyRunner::UncertaintyRunner(QObject* parent) : QObject(parent) {}

UncertaintyRunner::~UncertaintyRunner() {
    if (thread_ != nullptr) {
        shared_->cancel = true;
        thread_->wait();
        delete thread_;
    }
}

bool UncertaintyRunner::start(const FormSpec& form, MonteCarloSetup setup) {
    const FormSpec* f = &form;
    MonteCarloSetup copy = setup;
    return launch(form, std::move(setup),
                  [f, copy](const std::function<bool(double)>& progress) { return runMonteCarlo(*f, copy, progress); });
}

bool UncertaintyRunner::startChain(const FormSpec& form, MonteCarloSetup setup, casefile::Case c, int index) {
    const int threads = setup.threads;
    return launch(form, std::move(setup), [c = std::move(c), index, threads](const std::function<bool(double)>& progress) {
        std::optional<MonteCarloResult> r = casefile::runUncertainty(c, index, threads, progress);
        if (!r) {
            MonteCarloResult failed;
            failed.error = casefile::linkProblem(c).value_or(Message{"no-solution", "", QT_TRANSLATE_NOOP("core", "the chain of calculations could not be run"), {}});
            return failed;
        }
        return std::move(*r);
    });
}

bool UncertaintyRunner::launch(const FormSpec& form, MonteCarloSetup setup,
                               std::function<MonteCarloResult(const std::function<bool(double)>&)> work) {
    if (thread_ != nullptr) {
        return false;
    }
    form_ = &form;
    setup_ = std::move(setup);
    shared_ = std::make_shared<Shared>();
    auto shared = shared_;
    QPointer<UncertaintyRunner> self(this);
    thread_ = QThread::create([shared, self, work = std::move(work)] {
        // Called from the core's worker threads: the signal is queued to the
        // GUI thread, and dropped there if the runner is gone.
        auto progress = [shared, self](double fraction) {
            QMetaObject::invokeMethod(
                self.data(), [self, fraction] {
                    if (self) {
                        emit self->progressed(fraction);
                    }
                },
                Qt::QueuedConnection);
            return !shared->cancel.load();
        };
        shared->result = work(progress);
    });
    thread_->setObjectName(QStringLiteral("monte-carlo"));
    connect(thread_, &QThread::finished, this, &UncertaintyRunner::collect);
    thread_->start(QThread::LowPriority);
    return true;
}

void UncertaintyRunner::cancel() {
    if (shared_ && thread_ != nullptr) {
        shared_->cancel = true;
    }
}

void UncertaintyRunner::collect() {
    if (thread_ == nullptr) {
        return;
    }
    thread_->wait();
    thread_->deleteLater();
    thread_ = nullptr;
    result_ = std::move(shared_->result);
    shared_.reset();
    emit finished();
}

} // namespace crashspeed::ui
