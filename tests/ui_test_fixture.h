// Shared fixture of the GUI tests (offscreen): throwaway settings in a
// temporary directory, the application identity, the English language, and a
// watchdog that closes any modal dialog a test did not expect and fails it.
#pragma once

#include "app_setup.h"
#include "language.h"
#include "zoom.h"

#include <QApplication>
#include <QDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <functional>
#include <memory>

namespace crashspeed::test {

class UiTestFixture : public QObject {
public:
    UiTestFixture() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
        QSettings::setPath(QSettings::IniFormat, QSettings::SystemScope, settingsDir_.path());
        QCoreApplication::setOrganizationName(QStringLiteral("CrashSpeedTest"));
        QCoreApplication::setApplicationName(QStringLiteral("CrashSpeedTest"));
        watchdog_.setInterval(50);
        QObject::connect(&watchdog_, &QTimer::timeout, this, [this] { check(); });
        watchdog_.start();
    }

    QString settingsPath() const { return settingsDir_.path(); }
    ui::Language& language() { return language_; }
    ui::Zoom& zoom() { return zoom_; }

    // The next modal dialog is expected: handler runs on it (and should
    // accept or reject it).
    void expectDialog(std::function<void(QDialog*)> handler) { handler_ = std::move(handler); }
    bool dialogHandled() const { return handled_; }
    // Unexpected dialogs seen since the last call (each was closed).
    QStringList takeUnexpected() {
        QStringList out = unexpected_;
        unexpected_.clear();
        handled_ = false;
        return out;
    }

private:
    void check() {
        QWidget* modal = QApplication::activeModalWidget();
        if (modal == nullptr) {
            return;
        }
        auto* dialog = qobject_cast<QDialog*>(modal);
        if (handler_ && dialog != nullptr) {
            auto handler = std::move(handler_);
            handler_ = nullptr;
            handled_ = true;
            handler(dialog);
            return;
        }
        unexpected_ << modal->metaObject()->className() + QStringLiteral(" \"") + modal->windowTitle() + QLatin1Char('"');
        if (dialog != nullptr) {
            dialog->reject();
        } else {
            modal->close();
        }
    }

    QTemporaryDir settingsDir_;
    QTimer watchdog_;
    ui::Language language_;
    ui::Zoom zoom_;
    std::function<void(QDialog*)> handler_;
    bool handled_ = false;
    QStringList unexpected_;
};

} // namespace crashspeed::test
