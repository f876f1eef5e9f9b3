// User text in the report's HTML, and the excerpt of a text attachment
// that it prints (report.h: bounded, bidirectional controls shown).
// Internal to crashspeed_report.
#pragma once

#include "casefile/case_text.h"

#include <QByteArray>
#include <QString>

#include <string>

namespace crashspeed::report::detail {

// Escaped for HTML.
QString esc(const QString& s);

// The explicit bidirectional embeddings, overrides and isolates (U+202A to
// U+202E, U+2066 to U+2069) of user text, made visible ("[U+202E]"): a
// right-to-left override in a case number would otherwise print its digits
// in the reverse order, the report showing a number the case does not hold.
// Right-to-left letters and the implicit marks (U+200E, U+200F, U+061C) keep
// their meaning.
QString visibleBidiControls(const QString& s);

// One line of user text as it is printed among the report's own words: its
// bidirectional controls visible, and the whole isolated (U+2068 FIRST
// STRONG ISOLATE … U+2069 POP DIRECTIONAL ISOLATE), so that right-to-left
// text keeps its own order without reordering the label or the digits
// beside it. Not escaped.
QString isolated(const QString& line);

// User text in the report's HTML: escaped, isolated line by line, line breaks kept.
QString para(const QString& s);

inline QString qs(const std::string& s) { return QString::fromStdString(s); }

// A count as people read it: "1,000,000".
QString count(qint64 n);

// How much of a text attachment the report prints: the first lines, up to
// kMaxShownLines of them and about kMaxShownCharacters characters, each line
// cut after kMaxLineCharacters (and marked so). The rest is in the case file,
// and the report says so, with the size and SHA-256 of the whole.
inline constexpr qsizetype kMaxShownLines = 200;
inline constexpr qsizetype kMaxShownCharacters = 20000;
inline constexpr qsizetype kMaxLineCharacters = 2000;

struct TextExcerpt {
    QString html;              // the lines shown, escaped, cut lines marked
    qsizetype lines = 0;       // in the whole text
    qsizetype characters = 0;  // in the whole text (code points)
    qsizetype shownLines = 0;
    qsizetype cutLines = 0;  // shown, but cut after kMaxLineCharacters
    bool partial() const { return shownLines < lines || cutLines > 0; }
};

// Reads the bytes once, converting only the lines it shows (a text
// attachment may hold 16 MiB: a million lines).
TextExcerpt textExcerpt(const QByteArray& data, casefile::Language lang);

} // namespace crashspeed::report::detail
