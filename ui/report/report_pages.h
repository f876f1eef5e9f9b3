// How the report's body falls on its pages: a full layout, headings kept
// with what follows them, table rows never split across pages, the
// signature block whole on one page, and the check that the pages can show
// the laid-out body. Internal to crashspeed_report.
#pragma once

#include "casefile/case_text.h"

#include <QCoreApplication>
#include <QFont>
#include <QString>

class QTextDocument;

namespace crashspeed::report::detail {

// The report's own messages (its errors), for the interface's catalogue.
struct Text {
    Q_DECLARE_TR_FUNCTIONS(report)
};

// The most pages a report may have. Ordinary cases need a few per
// calculation and attachment; only a case whose own texts (bases, notes,
// summary: 100,000 characters each, within a 32 MiB file) run to thousands of
// pages reaches it, and QTextDocument's fixed-point layout ends not far
// beyond (about 11,000 pages at 300 dpi). Past it the report fails, naming
// the count, rather than print a broken document.
inline constexpr int kMaxPages = 5000;

// The body's font: a serif (Noto Serif CJK SC, with its Latin letters), 10 pt.
QFont reportFont(casefile::Language lang);
// The default font and the style sheet (sans-serif headings) of the body.
void styleDocument(QTextDocument& doc, casefile::Language lang);

// Lays the whole document out again (see report_pages.cpp).
void relayout(QTextDocument& doc);

// Moves to the next page: a heading (or a derivation step's caption) left
// at the bottom of a page with what follows it on the next; the block at
// `anchor` and the table after it (the signature block) when they would
// not be on one page; a table row that would be split (QTextDocument splits
// rows between lines of text). Each move lays the document out again.
void keepBlocksTogether(QTextDocument& doc, double pageHeight, const char* anchor);

// Empty when the pages can show the laid-out document; else what is wrong.
QString layoutProblem(QTextDocument& doc, double pageHeight, int pages);

} // namespace crashspeed::report::detail
