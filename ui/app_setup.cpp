#include "app_setup.h"

#include "git_version.h"
#include "language.h"

#include <QApplication>
#include <QIcon>
#include <QLocale>
#include <QSettings>

namespace crashspeed::ui {

void setupApplication(QApplication& app) {
    QCoreApplication::setOrganizationName(QStringLiteral("CrashSpeed"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("crashspeed.invalid"));
    QCoreApplication::setApplicationName(QStringLiteral("CrashSpeed"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CRASHSPEED_VERSION " (" CRASHSPEED_GIT_COMMIT ")"));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("CrashSpeed"));
    QGuiApplication::setDesktopFileName(QStringLiteral("crashspeed"));
    (void)app;
}

void setApplicationIcon(QApplication& app) { app.setWindowIcon(QIcon(QStringLiteral(":/icons/crashspeed.png"))); }

QString startupLanguage(const QString& commandLine) {
    if (Language::isKnown(commandLine)) {
        return commandLine;
    }
    const QString saved = QSettings().value(QLatin1String(settings_key::language)).toString();
    if (Language::isKnown(saved)) {
        return saved;
    }
    return QLocale::system().language() == QLocale::Chinese ? QStringLiteral("zh_CN") : QStringLiteral("en");
}

} // namespace crashspeed::ui
