#include "shell/app_setup.h"

#include "widgets/action_icons.h"
#include "git_version.h"
#include "shell/language.h"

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
    installApplicationStyle();
    (void)app;
}

void setApplicationIcon(QApplication& app) {
    // The installed icon theme's 8-bit images (resources/icons/hicolor, made
    // from crashspeed.svg), at the sizes window managers and the About box use.
    QIcon icon;
    for (const char* size : {"32x32", "64x64", "256x256"}) {
        icon.addFile(QStringLiteral(":/icons/hicolor/%1/crashspeed.png").arg(QLatin1String(size)));
    }
    app.setWindowIcon(icon);
}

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
