// Translation of the core's user-visible text (context "core") and of the
// core's structured messages, for the current language.
#pragma once

#include "errata.h"
#include "form.h"
#include "message.h"

#include <QString>

namespace crashspeed::ui {

// True when the interface language is Simplified Chinese (QLocale default).
bool chineseActive();

// QCoreApplication::translate("core", text); empty for a null or empty text.
QString coreText(const char* text);

// The form title in the current language; falls back to FormSpec::titleZh
// when the language is Chinese and the catalogue has no translation yet.
QString formTitle(const FormSpec& form);

// The reference ("Batista (2008) Fig. 2 …") with the standard's and paper's
// words translated ("Table" → "表", "row" → "序号").
QString formReference(const FormSpec& form);

// A translated message with its arguments substituted. When form is given,
// an argument that is the id of one of its inputs or outputs is shown as that
// parameter's symbol (μ rather than mu).
QString messageText(const Message& message, const FormSpec* form = nullptr);

// "μ" + " (unit)" etc.
QString unitText(const std::string& unit);

// The symbol of a parameter, as the paper or standard writes it.
QString symbolText(const std::string& symbol);
// How the interface names an input in a sentence or a title: its symbol, or
// for a choice (whose core symbol is its parameter id) its translated name.
QString inputShortName(const InputSpec& spec);

// One erratum as a sentence: where: printed → applied.
QString erratumText(const Erratum& erratum);

} // namespace crashspeed::ui
