// The fixed labels of the speed identification report, in English and in
// Chinese (GLOSSARY.md terms), until the translation catalogue covers them.
#pragma once

#include "casefile/case_text.h"

#include <QString>

namespace crashspeed::report {

// The label for key in the language; the key itself when it is unknown
// (a test checks that every key used is in the table).
QString label(const char* key, casefile::Language lang);
bool hasLabel(const char* key);

} // namespace crashspeed::report
