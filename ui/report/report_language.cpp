#include "report_language.h"

#include "registry.h"

#include <QCoreApplication>

namespace crashspeed::report {

namespace {
// True when a translator for Chinese core texts is already installed: the
// first form's title (a core text every catalogue has) comes back translated.
bool coreTextsTranslated() {
    const auto& all = forms();
    if (all.empty() || all.front().title == nullptr) {
        return false;
    }
    const char* title = all.front().title;
    return QCoreApplication::translate("core", title) != QString::fromUtf8(title);
}
} // namespace

CoreTextLanguage::CoreTextLanguage(casefile::Language lang) {
    if (lang != casefile::Language::Chinese || QCoreApplication::instance() == nullptr || coreTextsTranslated()) {
        return;
    }
    if (translator_.load(QStringLiteral(":/report/i18n/crashspeed_zh_CN.qm"))) {
        installed_ = QCoreApplication::installTranslator(&translator_);
    }
}

CoreTextLanguage::~CoreTextLanguage() {
    if (installed_) {
        QCoreApplication::removeTranslator(&translator_);
    }
}

} // namespace crashspeed::report
