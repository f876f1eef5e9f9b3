#include "models/uncertainty_runner.h"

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
    if (thread_ != nullptr) {
        return false;
    }
    form_ = &form;
    setup_ = std::move(setup);
    shared_ = std::make_shared<Shared>();
    auto shared = shared_;
    QPointer<UncertaintyRunner> self(this);
    const FormSpec* f = &form;
    MonteCarloSetup copy = setup_;
    thread_ = QThread::create([shared, self, f, copy] {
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
        shared->result = runMonteCarlo(*f, copy, progress);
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
