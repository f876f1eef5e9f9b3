// The core's texts in the interface's language. They are translated in one
// place, casefile/case_text.h, for the interface as for the report, the CSV
// and the CLI: the names below are its functions, whose language defaults to
// the interface's (casefile::interfaceLanguage()). What is here besides is
// the interface's own: symbols, short names, its sentence for an erratum.
#pragma once

#include "casefile/case_text.h"

#include "errata.h"
#include "form.h"

#include <QString>

#include <string>

namespace crashspeed::ui {

// coreText(text), formTitle(form), formReference(form),
// messageText(message, form = nullptr), unitText(unit), rangeText(lo, hi):
// see case_text.h.
using casefile::coreText;
using casefile::formReference;
using casefile::formShortTitle;
using casefile::displaySymbol;
using casefile::formTitle;
using casefile::messageText;
using casefile::rangeText;
using casefile::referenceText;
using casefile::unitText;

// True when the interface language is Simplified Chinese (QLocale default).
bool chineseActive();

// A symbol written in the core as plain text (a step's "tanθ"). A
// parameter's symbol: displaySymbol(spec), the notation the formulas typeset.
QString symbolText(const std::string& symbol);
// How the interface names an input in a sentence or a title: its symbol, or
// for a choice (whose core symbol is its parameter id) its translated name.
QString inputShortName(const InputSpec& spec);

// One erratum as a sentence: where: printed → applied.
QString erratumText(const Erratum& erratum);

} // namespace crashspeed::ui
