#include "shell/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>

namespace crashspeed::ui {

Language::Language(QObject* parent) : QObject(parent) {}

Language::~Language() {
    if (installed_) {
        QCoreApplication::removeTranslator(&app_);
        QCoreApplication::removeTranslator(&qt_);
    }
}

QStringList Language::codes() { return {QStringLiteral("en"), QStringLiteral("zh_CN")}; }

QString Language::displayName(const QString& code) {
    if (code == QLatin1String("zh_CN")) {
        return QStringLiteral("简体中文");
    }
    return QStringLiteral("English");
}

bool Language::isKnown(const QString& code) { return codes().contains(code); }

bool Language::apply(const QString& code) {
    if (!isKnown(code)) {
        return false;
    }
    if (code == current_) {
        return true;
    }
    QLocale locale(code == QLatin1String("zh_CN") ? QLocale(QLocale::Chinese, QLocale::China)
                                                  : QLocale(QLocale::English, QLocale::UnitedStates));
    // No thousands separators: "1460" and "1,460" must never be confused.
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    QLocale::setDefault(locale);
    if (installed_) {
        QCoreApplication::removeTranslator(&app_);
        QCoreApplication::removeTranslator(&qt_);
        installed_ = false;
    }
    const bool appLoaded = app_.load(QStringLiteral(":/i18n/crashspeed_") + code);
    const bool qtLoaded = code != QLatin1String("en") &&
                          qt_.load(QStringLiteral("qtbase_") + code, QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    current_ = code;
    if (qtLoaded) {
        QCoreApplication::installTranslator(&qt_);
    }
    if (appLoaded) {
        QCoreApplication::installTranslator(&app_);
    }
    installed_ = appLoaded || qtLoaded;
    if (!installed_) {
        // Nothing to install (English): widgets still need to hear of it.
        QEvent event(QEvent::LanguageChange);
        QCoreApplication::sendEvent(QCoreApplication::instance(), &event);
    }
    emit changed(code);
    return true;
}

} // namespace crashspeed::ui
