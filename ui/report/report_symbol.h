// A quantity's symbol in the report's HTML, typeset as the derivation sets
// it (issue #14 item 4, one notation): the LaTeX symbol of the form
// (InputSpec::texSymbol(), OutputSpec::texSymbol(), a derivation cell's
// symbol) parsed by the typesetter's parser, math letters in italic (Latin
// and lowercase Greek, as TeX), scripts as <sub> and <sup>: μ_p, φ₁, v_C0 as
// the source prints them, never the program's ids (mup, phi1). Text in a
// table cell, so that it wraps, is found by a search of the PDF, and the
// .odt keeps it as text with sub- and superscripts.
// Internal to crashspeed_report.
#pragma once

#include <QString>

#include <string>

namespace crashspeed {
struct InputSpec;
struct OutputSpec;
}

namespace crashspeed::report::detail {

// The symbol's HTML; a LaTeX the parser refuses is printed as it is, escaped.
QString symbolHtml(const QString& tex);
QString symbolHtml(const InputSpec& spec);   // empty for a choice (it has no symbol)
QString symbolHtml(const OutputSpec& spec);

} // namespace crashspeed::report::detail
