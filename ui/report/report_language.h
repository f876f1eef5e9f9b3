// Makes the core's texts Chinese while a Chinese report is built, in any
// process and on any thread.
#pragma once

#include "casefile/case_text.h"

#include <QTranslator>

namespace crashspeed::report {

// The report prints the core's texts (form titles, parameter names, notes,
// errata) through casefile::coreText(). The GUI installs the catalogue of its
// interface language, the CLI none at all; so for a Chinese report this
// loads the Chinese catalogue embedded in crashspeed_report (:/report/i18n)
// and makes it the calling thread's core catalogue for its lifetime
// (casefile::setThreadCoreCatalogue), unless the core's texts are already
// Chinese there. Nothing is installed in the application: the interface
// keeps its language, and a report may run on a worker thread. An English
// report needs nothing: the core's texts are English.
class CoreTextLanguage {
public:
    explicit CoreTextLanguage(casefile::Language lang);
    ~CoreTextLanguage();
    CoreTextLanguage(const CoreTextLanguage&) = delete;
    CoreTextLanguage& operator=(const CoreTextLanguage&) = delete;

private:
    QTranslator translator_;
    bool set_ = false;
    const QTranslator* previous_ = nullptr;
};

} // namespace crashspeed::report
