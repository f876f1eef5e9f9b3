// How the report's body falls on its pages (report_pages.h).
#include "report/report_pages.h"

#include "report/report_formula.h"

#include <QAbstractTextDocumentLayout>
#include <QSet>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextTable>

#include <cmath>
#include <limits>

namespace crashspeed::report::detail {
namespace {

// At most this many moves (each a full layout); a document that needs more
// keeps the layout it has then.
constexpr int kMostMoves = 400;

int pageOf(double y, double pageHeight) { return static_cast<int>(std::floor(y / pageHeight)); }

QRectF blockRect(QTextDocument& doc, const QTextBlock& block) { return doc.documentLayout()->blockBoundingRect(block); }

bool breaksBefore(const QTextBlock& block) {
    return block.blockFormat().pageBreakPolicy() == QTextFormat::PageBreak_AlwaysBefore;
}

// False when the block, or a heading above it, starts its page already.
bool breakBefore(QTextDocument& doc, QTextBlock block) {
    // The headings just above it on the same page go with it (a page break
    // before each would leave each alone on a page).
    const double pageTop = std::floor(doc.documentLayout()->blockBoundingRect(block).top() / doc.pageSize().height());
    for (QTextBlock before = block.previous();
         before.isValid() && before.blockFormat().headingLevel() > 0 && QTextCursor(before).currentTable() == nullptr &&
         std::floor(doc.documentLayout()->blockBoundingRect(before).top() / doc.pageSize().height()) == pageTop;
         before = before.previous()) {
        block = before;
        if (breaksBefore(block)) {
            return false;
        }
    }
    if (breaksBefore(block)) {
        return false;
    }
    QTextCursor cursor(block);
    QTextBlockFormat format = block.blockFormat();
    format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
    cursor.setBlockFormat(format);
    relayout(doc);
    return true;
}

// A block that holds one formula and nothing else.
bool isFormula(const QTextBlock& block) {
    if (block.text() != QString(QChar::ObjectReplacementCharacter)) {
        return false;
    }
    const auto it = block.begin();
    return !it.atEnd() && it.fragment().charFormat().objectType() == kFormulaObject;
}

// A heading, or a derivation step's caption (a block before a formula), in
// the lower half of a page whose next block ends on the next page, moves.
bool fixKeepWithNext(QTextDocument& doc, const QTextBlock& block, double pageHeight) {
    const QTextBlock next = block.next();
    if (!next.isValid() || breaksBefore(block) || isFormula(block) ||
        (block.blockFormat().headingLevel() == 0 && !isFormula(next))) {
        return false;
    }
    const QRectF here = blockRect(doc, block);
    const QRectF after = blockRect(doc, next);
    const int page = pageOf(here.top(), pageHeight);
    return page != pageOf(after.bottom() - 1, pageHeight) && here.top() > (page + 0.5) * pageHeight && breakBefore(doc, block);
}

// The block named by `anchor` and the table after it, when not on one page, move.
bool fixAnchoredTable(QTextDocument& doc, const QTextBlock& block, double pageHeight, const QString& anchor) {
    bool named = false;
    for (auto it = block.begin(); !it.atEnd() && !named; ++it) {
        named = it.fragment().charFormat().anchorNames().contains(anchor);
    }
    QTextTable* table = named && block.next().isValid() ? QTextCursor(block.next()).currentTable() : nullptr;
    if (table == nullptr || breaksBefore(block)) {
        return false;
    }
    const QRectF head = blockRect(doc, block);
    const QRectF frame = doc.documentLayout()->frameBoundingRect(table);
    return pageOf(head.top(), pageHeight) != pageOf(frame.bottom() - 1, pageHeight) && frame.bottom() - head.top() < pageHeight &&
           breakBefore(doc, block);
}

// The extent of a table row: from the top of its cells' first blocks to
// the bottom of their last.
std::pair<double, double> rowExtent(QTextDocument& doc, QTextTable& table, int row) {
    double top = std::numeric_limits<double>::infinity();
    double bottom = -top;
    for (int column = 0; column < table.columns(); ++column) {
        const QTextTableCell cell = table.cellAt(row, column);
        if (!cell.isValid() || cell.row() != row || cell.column() != column) {
            continue;  // spanned
        }
        const QTextBlock first = doc.findBlock(cell.firstPosition());
        const QTextBlock last = doc.findBlock(cell.lastPosition());
        top = std::min(top, blockRect(doc, first).top());
        bottom = std::max(bottom, blockRect(doc, last).bottom());
    }
    return {top, bottom};
}

// The table's first row split across pages goes whole to the next page.
// QTextDocument splits rows between lines of text and moves a whole row
// only when the first line of every cell is past the page's foot
// (QTextDocumentLayout::layoutTable); so the row above grows, by bottom
// padding, to put them there. A split first row (or header) moves its table.
bool fixSplitRow(QTextDocument& doc, QTextTable& table, double pageHeight) {
    for (int row = 0; row < table.rows(); ++row) {
        const auto [top, bottom] = rowExtent(doc, table, row);
        if (!std::isfinite(top) || pageOf(top, pageHeight) == pageOf(bottom - 1, pageHeight) || bottom - top > 0.8 * pageHeight) {
            continue;  // on one page, or too tall for one (it splits, as in a word processor)
        }
        if (row <= table.format().headerRowCount()) {
            QTextTableFormat format = table.format();
            if (format.pageBreakPolicy() == QTextFormat::PageBreak_AlwaysBefore) {
                continue;
            }
            format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
            table.setFormat(format);
            relayout(doc);
            return true;
        }
        const double missing = (pageOf(top, pageHeight) + 1) * pageHeight - top + 2;
        const double padding = table.format().cellPadding();
        for (int column = 0; column < table.columns(); ++column) {
            QTextTableCell cell = table.cellAt(row - 1, column);
            if (!cell.isValid() || cell.column() != column) {
                continue;
            }
            QTextTableCellFormat format = cell.format().toTableCellFormat();
            const double now = format.hasProperty(QTextFormat::TableCellBottomPadding) ? format.bottomPadding() : padding;
            format.setBottomPadding(now + missing);
            cell.setFormat(format);
        }
        relayout(doc);
        return true;
    }
    return false;
}

// Fixes the first problem in the document's order, if any: a fix moves
// only what is below it, so the fixes made before stay right.
bool fixFirstProblem(QTextDocument& doc, double pageHeight, const QString& anchor) {
    QSet<const QTextTable*> seen;
    for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
        if (QTextTable* table = QTextCursor(block).currentTable()) {
            if (!seen.contains(table)) {
                seen.insert(table);
                if (fixSplitRow(doc, *table, pageHeight)) {
                    return true;
                }
            }
            continue;
        }
        if (fixAnchoredTable(doc, block, pageHeight, anchor) || fixKeepWithNext(doc, block, pageHeight)) {
            return true;
        }
    }
    return false;
}

} // namespace

// After a change of one block's format,
// QTextDocumentLayout relays out incrementally and may leave the blocks below
// where they were and the document's size stale: the pages after would come
// out blank. setPageSize() starts a full layout; pageCount() finishes it.
void relayout(QTextDocument& doc) {
    doc.setPageSize(doc.pageSize());
    doc.pageCount();
}

QFont reportFont(casefile::Language /*lang*/) {
    QFont font;
    // Serif faces: DejaVu Serif for Latin letters and digits, AR PL UMing (a
    // Ming face, as 宋体) for Chinese. Noto Serif CJK SC only where UMing is
    // missing: it maps the Kangxi and CJK radicals (U+2E80–U+2FD5) to the
    // glyphs of the ideographs, and Qt's PDF writer names each glyph by the
    // lowest code point that maps to it, so that the PDF's text would read
    // "⻋速" (U+2EC9) for 车速 and "⽰例" for 示例: searching and copying fail.
    // Its digits in Latin words lose their text altogether (pdftotext prints
    // "GB/T -" for GB/T 33195-2016), hence a Latin face first.
    font.setFamilies({QStringLiteral("DejaVu Serif"), QStringLiteral("AR PL UMing CN"), QStringLiteral("Noto Serif CJK SC"),
                      QStringLiteral("WenQuanYi Micro Hei")});
    font.setPointSizeF(10);
    // A non-zero letter spacing turns ligatures off, so that the PDF's text
    // reads "fi", not "ﬁ" (copy and paste, search, pdftotext).
    font.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return font;
}

void styleDocument(QTextDocument& doc, casefile::Language lang) {
    static const char* const style =
        // Sans-serif headings: DejaVu Sans, and WenQuanYi Micro Hei for Chinese
        // (Noto Sans CJK SC has Noto Serif's radicals: reportFont).
        "h1, h2, h3, h4, th { font-family: 'DejaVu Sans', 'WenQuanYi Micro Hei'; }"
        " h1 { font-size: 18pt; } h2 { font-size: 13pt; margin-top: 14px; } h3 { font-size: 11pt; margin-top: 12px; }"
        " h4 { font-size: 10pt; margin-top: 8px; margin-bottom: 4px; } th { font-weight: bold; }"
        " p.institution { font-size: 13pt; } p.step { font-size: 9pt; margin-top: 6px; margin-bottom: 2px; }"
        " p.formula { margin-left: 18px; margin-bottom: 4px; }"
        " pre { font-family: 'DejaVu Sans Mono', 'WenQuanYi Micro Hei'; font-size: 8.5pt; }";
    doc.setDefaultFont(reportFont(lang));
    doc.setDefaultStyleSheet(QString::fromLatin1(style));
    doc.setDocumentMargin(0);
}

void keepBlocksTogether(QTextDocument& doc, double pageHeight, const char* anchor) {
    const QString name = QString::fromLatin1(anchor);
    for (int moves = 0; moves < kMostMoves && fixFirstProblem(doc, pageHeight, name); ++moves) {
    }
}

// Whether the laid-out document is one the pages can show: every block of
// the body laid out, in order, inside the pages counted, and the last on the
// last page. Empty when it is; else what is wrong. (QTextDocument's layout
// has no error: past its fixed-point range, a million-line text came out as
// one blank page.)
QString layoutProblem(QTextDocument& doc, double pageHeight, int pages) {
    if (pages < 1) {
        return Text::tr("the report's layout has no page");
    }
    if (pages > kMaxPages) {
        return Text::tr("the report would have %1 pages, more than the %2 a report may have").arg(pages).arg(kMaxPages);
    }
    const double height = doc.documentLayout()->documentSize().height();
    // QFixed (26.6 fixed point in an int) holds about 3.3e7: stay well inside.
    if (!std::isfinite(height) || height > 1.6e7 || height > pages * pageHeight + 1) {
        return Text::tr("the report's layout is %1 pixels long, which %2 pages cannot hold").arg(height).arg(pages);
    }
    const QTextFrame* root = doc.rootFrame();
    double lastTop = -1;
    QTextBlock last;
    for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
        const QRectF r = doc.documentLayout()->blockBoundingRect(block);
        if (!std::isfinite(r.top()) || !std::isfinite(r.bottom()) || r.top() < -1 || r.bottom() > pages * pageHeight + 1) {
            return Text::tr("block %1 of the report is laid out outside its %2 pages").arg(block.blockNumber()).arg(pages);
        }
        if (!block.text().isEmpty() && (block.layout() == nullptr || block.layout()->lineCount() == 0)) {
            return Text::tr("block %1 of the report is not laid out").arg(block.blockNumber());
        }
        if (QTextCursor(block).currentFrame() == root) {
            if (r.top() < lastTop - 1) {
                return Text::tr("block %1 of the report is laid out above the one before it").arg(block.blockNumber());
            }
            lastTop = r.top();
            if (!block.text().trimmed().isEmpty()) {
                last = block;
            }
        }
    }
    if (!last.isValid()) {
        return Text::tr("the report's layout is empty");
    }
    const QRectF end = doc.documentLayout()->blockBoundingRect(last);
    if (static_cast<int>(std::floor(end.top() / pageHeight)) != pages - 1) {
        return Text::tr("the end of the report is laid out on page %1, not on the last (%2)")
            .arg(static_cast<int>(std::floor(end.top() / pageHeight)) + 1)
            .arg(pages);
    }
    return {};
}


} // namespace crashspeed::report::detail
