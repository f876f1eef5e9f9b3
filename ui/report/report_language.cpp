#include "report/report_language.h"

#include "registry.h"

#include <QCoreApplication>

namespace crashspeed::report {

namespace {
// True when the core's texts are Chinese already on this thread (its
// catalogue, or a translator the application installed): the first form's
// title (a core text every catalogue has) comes back translated.
bool coreTextsTranslated() {
    const auto& all = forms();
    if (all.empty() || all.front().title == nullptr) {
        return false;
    }
    const char* title = all.front().title;
    return casefile::coreText(title, casefile::Language::Chinese) != QString::fromUtf8(title);
}
} // namespace

CoreTextLanguage::CoreTextLanguage(casefile::Language lang) {
    if (lang != casefile::Language::Chinese || coreTextsTranslated()) {
        return;
    }
    if (translator_.load(QStringLiteral(":/report/i18n/crashspeed_zh_CN.qm"))) {
        previous_ = casefile::setThreadCoreCatalogue(&translator_);
        set_ = true;
    }
}

CoreTextLanguage::~CoreTextLanguage() {
    if (set_) {
        casefile::setThreadCoreCatalogue(previous_);
    }
}

} // namespace crashspeed::report
