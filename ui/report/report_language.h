// Makes the core's texts Chinese while a Chinese report is built, in any process.
#pragma once

#include "case_text.h"

#include <QTranslator>

namespace crashspeed::report {

// The report prints the core's texts (form titles, parameter names, notes,
// errata) through QCoreApplication::translate("core", …). The GUI installs
// the catalogue of its interface language, the CLI none at all; so for a
// Chinese report this installs the Chinese catalogue embedded in
// crashspeed_report (:/report/i18n) for its lifetime, unless the core's texts
// are already Chinese. An English report needs nothing: the core's texts are
// English.
class CoreTextLanguage {
public:
    explicit CoreTextLanguage(casefile::Language lang);
    ~CoreTextLanguage();
    CoreTextLanguage(const CoreTextLanguage&) = delete;
    CoreTextLanguage& operator=(const CoreTextLanguage&) = delete;

private:
    QTranslator translator_;
    bool installed_ = false;
};

} // namespace crashspeed::report
