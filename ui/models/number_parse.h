// Parsing of numbers typed into the panels: the locale's decimal separator
// and '.' are both accepted, so are full-width digits and punctuation typed
// with a Chinese input method ("０．６", "0，6") and the minus sign "−".
// A field also takes a range in every notation people type (parseValueText).
#pragma once

#include <QLocale>
#include <QString>

#include <optional>
#include <utility>

namespace crashspeed::ui {

enum class ParseProblem { none, empty, notANumber, twoSeparators };

struct ParsedNumber {
    std::optional<double> value;
    ParseProblem problem = ParseProblem::none;
};

// Maps full-width digits and punctuation, the Unicode minus and the
// ideographic full stop to their ASCII forms and trims white space.
QString normalizeNumberText(const QString& text);

ParsedNumber parseNumberText(const QString& text, const QLocale& locale = QLocale());

// The two ends of a range as typed, when the text is one: LO..HI, LO~HI,
// LO～HI (full-width tilde, as a Chinese input method types it; the
// standard's Annex B prints "0.80~1.00"), LO–HI (en dash) or LO-HI (a
// hyphen typed for the dash). A dash or minus at the start, after another
// sign or after an exponent's e is a sign ("-3..-1", "–3–-1", "1e-3..2e-3").
// nullopt for a text
// with no range separator; the ends are returned untrimmed and unchecked.
std::optional<std::pair<QString, QString>> splitRangeText(const QString& text);

// A value as typed in one field: a number, or a range whose ends are numbers
// (parseNumberText each). `bad` is the end at fault when problem is set.
struct ParsedValueText {
    bool range = false;
    std::optional<double> lo, hi;  // a number: lo == hi
    ParseProblem problem = ParseProblem::none;
    QString bad;  // the offending text (the whole text, or one end of a range)
};

// The one parser of the values the interface takes: every field of a panel
// (the CLI's and the case file's syntax is core/value_parse.h; "~" is never
// a distribution here).
ParsedValueText parseValueText(const QString& text, const QLocale& locale = QLocale());

} // namespace crashspeed::ui
