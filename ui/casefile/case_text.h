// The one place that puts the core's texts into a language (English or
// Simplified Chinese): core texts, form titles and references, messages,
// errata; and the texts of a case: input values, bases, rounded results.
// Shared by the report, the CSV export, the clipboard summary, the reader's
// messages and the interface (models/core_text.h takes these functions as
// they are, in the interface's language).
#pragma once

#include "casefile/case_model.h"

#include "errata.h"
#include "form.h"
#include "message.h"

#include <QLocale>
#include <QString>

#include <optional>
#include <string>

class QTranslator;

namespace crashspeed::casefile {

enum class Language { English, Chinese };

// "en" or "zh_CN" (also "zh", "zh-CN"); nullopt for anything else.
std::optional<Language> languageFromCode(const QString& code);

// The interface's language: Chinese while the default QLocale is Chinese
// (the GUI sets it with its catalogue), else English. The default of the
// functions below, for the interface; a report or an export passes its own.
Language interfaceLanguage();

// A core text (CS_TR-marked, context "core"): the English text as is, or
// for Chinese the text through this thread's core catalogue, else
// QCoreApplication::translate("core", text) (falls back to English while
// the catalogue lacks it). Empty for a null or empty text.
QString coreText(const char* text, Language lang = interfaceLanguage());

// The catalogue the texts of this header read the core's texts from on the
// calling thread, before the application's translators, while set (null: the
// application's alone). A Chinese report sets it for its lifetime instead of
// installing a translator: installing one retranslates the whole interface
// and, from a worker thread, sends it events from the wrong thread. Returns
// the previous one; the catalogue must outlive its use.
const QTranslator* setThreadCoreCatalogue(const QTranslator* catalogue);
const QTranslator* threadCoreCatalogue();

// The one title rule: the form's title as a core text; in Chinese, while
// the catalogue has no translation of it, FormSpec::titleZh.
QString formTitle(const FormSpec& form, Language lang = interfaceLanguage());
// The navigator's short title (FormSpec::shortTitle / shortTitleZh).
QString formShortTitle(const FormSpec& form, Language lang = interfaceLanguage());
// The reference ("Batista (2008) Fig. 2 …") with the standard's and paper's
// words translated ("Table" → "表", "row" → "序号").
QString formReference(const FormSpec& form, Language lang = interfaceLanguage());
// A reference to the sources ("GB/T 33195-2016 Table A.1 row 1, note 1",
// "eq. (24)") in the language: its few words translated.
QString referenceText(const std::string& reference, Language lang = interfaceLanguage());
// A message with its arguments substituted. When form is given, an argument
// that is the id of one of its inputs or outputs is shown as that
// parameter's symbol (μ rather than mu).
QString messageText(const Message& message, const FormSpec* form = nullptr,
                    Language lang = interfaceLanguage());
// One erratum as the report prints it: "B1 where: printed …; applied: …".
QString erratumText(const Erratum& erratum, Language lang);
QString unitText(const std::string& unit);  // "deg" -> "°", "" -> ""
// A quantity's symbol in plain Unicode, as the formula box, the sheet and
// the report typeset it (its texSymbol(): v_C0, φ₁, θₐₗₜ, m_P): the one
// notation of issue #14 in the texts that cannot typeset (messages, lists,
// menus, the clipboard). CLI ids do not change.
QString displaySymbol(const InputSpec& spec);
QString displaySymbol(const OutputSpec& spec);
// An input's symbol as the tables show it (the panel's rows, the report's
// inputs): empty for a choice, whose core symbol is its parameter id.
QString inputSymbol(const InputSpec& spec);

// Numbers for people: inputs exactly as stored (shortest round-trip form);
// results by one rounding rule, the same in the calculation panel
// (models/number_format.h), the report and the clipboard summary:
// 2 decimals (km/h, m, s, °, %, m/s²); kg 0; a coefficient (dimensionless,
// or a step's m² or m⁴: the coefficients of Batista's quadratic and quartic)
// 3, or 4 below 0.1 so that a small one keeps its significant digits.
// Never "-0.00"; "—" for a value that is not finite.
QString exactNumber(double value);
int resultDecimals(double value, const std::string& unit);
QString roundedResult(double value, const std::string& unit, const QLocale& locale = QLocale::c());

// The one way a range is shown and printed, everywhere (panel, Annex view,
// case view, report, tooltips): "0.45–0.55" in English (en dash),
// "0.45～0.55" in Chinese (the standard's notation: Table B.1 prints
// "0.80~1.00"); with spaces around it when an end is negative ("-3 – -1").
// The ends as given (rounded or exact already). The case file and the CSV
// keep their own LO..HI / min, max columns; the fields read every notation
// (models/number_parse.h).
QString rangeText(const QString& lo, const QString& hi, Language lang = interfaceLanguage());
// The same with the ends exact (exactNumber).
QString rangeText(double lo, double hi, Language lang = interfaceLanguage());

// "0.7", "0.65–0.75" / "0.65～0.75" (with unit when given), or the choice's label.
QString inputValueText(const InputEntry& entry, const InputSpec* spec, Language lang,
                       bool withUnit = true);
// The basis as one sentence: "Table B.1 (…): concrete, new, dry, below 48 km/h: 0.80–1.00".
QString basisText(const Basis& basis, Language lang);
// The basis of an input: basisText(entry.basis), and for an Annex B cell
// whose value the examiner changed since, "modified from …" / "由 … 修改".
QString basisText(const InputEntry& entry, Language lang);
// An Annex B basis whose cell the entry's value no longer equals (typed
// over, or narrowed to part of the cell's range).
bool annexBasisModified(const InputEntry& entry);
// The same for a value lo..hi (lo == hi: one number) and an Annex B basis;
// false for a basis that is no existing Annex B cell.
bool annexBasisModified(const Basis& basis, double lo, double hi);
// The Annex B cell as "0.80–1.00" / "约 0.5", with the decimals the
// standard prints (annexDecimals); empty when it does not exist.
QString annexCellText(const QString& table, int row, int column, Language lang);
// The decimals GB/T 33195-2016 prints in a table's cells: Tables B.1 and
// B.3 two throughout ("0.80~1.00", "0.31~0.40"); B.2, B.4 and B.5 as
// few as the value needs ("0.55~0.7", "约0.5", "约0.011"): -1.
int annexDecimals(const std::string& table);
// One value of an Annex B table with that table's decimals (annexDecimals).
QString annexNumber(double value, const std::string& table);

} // namespace crashspeed::casefile
