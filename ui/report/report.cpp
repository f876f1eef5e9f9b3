// The report laid out and painted: the body (report_builder.h) in a
// QTextDocument of A4 pages, checked that the pages can show it, and each page
// painted with its header and footer; the entry points of report.h.
#include "report/report.h"

#include "report/report_builder.h"
#include "report/report_images.h"
#include "report/report_labels.h"
#include "report/report_language.h"
#include "report/report_progress.h"
#include "report/report_text.h"

#include "casefile/case_json.h"
#include "casefile/safe_file.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QDir>
#include <QFileDevice>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>

#include <cmath>

namespace crashspeed::report {

using casefile::Language;
using detail::Builder;
using detail::Progress;
using detail::kCalculationUnits;
using detail::kChartUnits;
using detail::monteCarloUnits;
using detail::isolated;
using detail::visibleBidiControls;

namespace {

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
constexpr int kMaxPages = 5000;

QFont reportFont(Language lang) {
    QFont font;
    if (lang == Language::Chinese) {
        font.setFamilies({QStringLiteral("WenQuanYi Micro Hei"), QStringLiteral("DejaVu Sans")});
    } else {
        font.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
    }
    font.setPointSizeF(9.5);
    // A non-zero letter spacing turns ligatures off, so that the PDF's text
    // reads "fi", not "ﬁ" (copy and paste, search, pdftotext).
    font.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return font;
}

const char* kStyle =
    "h1 { font-size: 18pt; } h2 { font-size: 13pt; margin-top: 14px; } h3 { font-size: 11pt; margin-top: 12px; }"
    " th { font-weight: bold; } code { font-family: 'DejaVu Sans Mono'; font-size: 8pt; }"
    " pre { font-family: 'DejaVu Sans Mono', 'WenQuanYi Micro Hei'; font-size: 8.5pt; }";

// Lays the whole document out again. After a change of one block's format,
// QTextDocumentLayout relays out incrementally and may leave the blocks below
// where they were and the document's size stale: the pages after would come
// out blank. setPageSize() starts a full layout; pageCount() finishes it.
void relayout(QTextDocument& doc) {
    doc.setPageSize(doc.pageSize());
    doc.pageCount();
}

// A heading left at the bottom of a page, its text on the next, moves to the
// next page too (QTextDocument has no "keep with next").
void keepHeadingsWithNext(QTextDocument& doc, double pageHeight) {
    for (int pass = 0; pass < 8; ++pass) {
        bool moved = false;
        for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
            const QTextBlock next = block.next();
            if (block.blockFormat().headingLevel() == 0 || !next.isValid() ||
                block.blockFormat().pageBreakPolicy() == QTextFormat::PageBreak_AlwaysBefore) {
                continue;
            }
            const QRectF here = doc.documentLayout()->blockBoundingRect(block);
            const QRectF after = doc.documentLayout()->blockBoundingRect(next);
            if (std::floor(here.top() / pageHeight) != std::floor(after.bottom() / pageHeight) &&
                here.top() > pageHeight * 0.5 + std::floor(here.top() / pageHeight) * pageHeight) {
                QTextCursor cursor(block);
                QTextBlockFormat format = block.blockFormat();
                format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
                cursor.setBlockFormat(format);
                relayout(doc);
                moved = true;
                break;  // the layout below has changed
            }
        }
        if (!moved) {
            return;
        }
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

// User text for one line of the page header: isolated, and elided to `width`
// (device pixels) in the metrics given.
QString headerText(const QString& text, const QFontMetricsF& metrics, double width) {
    const QString shown = visibleBidiControls(text);
    return isolated(metrics.elidedText(shown, Qt::ElideRight, std::max(0.0, width)));
}

ReportResult cancelledResult() {
    ReportResult r;
    r.cancelled = true;
    r.error = Text::tr("the report was cancelled");
    return r;
}

} // namespace

QString reportHtml(const casefile::Case& c, const ReportOptions& options) {
    const CoreTextLanguage coreTexts(options.language);
    Builder b{c, options.language, casefile::canonicalSha256(c), 600};
    b.evaluate(true);
    b.runUncertainty();
    b.readImageSizes();
    return b.html();
}

ReportResult paintReport(const casefile::Case& c, QPagedPaintDevice& device, const ReportOptions& options) {
    ReportResult result;
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        result.error = Text::tr("the report needs a QGuiApplication (fonts)");
        return result;
    }
    Progress progress(options);
    progress.start();
    if (progress.cancelled()) {
        return cancelledResult();
    }
    if (const auto e = casefile::validateCase(c); e.isError()) {
        result.error = e.text();
        return result;
    }
    const Language lang = options.language;
    const CoreTextLanguage coreTexts(lang);
    device.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    const double dpm = device.logicalDpiX() / 25.4;  // device pixels per millimetre
    const QRectF page(0, 0, device.width(), device.height());
    const QRectF body(20 * dpm, 22 * dpm, page.width() - 40 * dpm, page.height() - 22 * dpm - 20 * dpm);

    // The work to come, in Progress units.
    int images = 0;
    for (const auto& a : c.attachments) {
        images += a.mimeType.startsWith(QLatin1String("image/")) ? 1 : 0;
    }
    const auto calculations = static_cast<double>(c.calculations.size());
    double monteCarlo = 0;
    for (const auto& calc : c.calculations) {
        monteCarlo += monteCarloUnits(calc);
    }
    const double layoutUnits = 0.1 * (2 * calculations + static_cast<double>(c.attachments.size()) + 4);
    const double paintUnits = layoutUnits + 0.5 * images + 0.1 * calculations;
    progress.setTotal(calculations * (kCalculationUnits + kChartUnits) + monteCarlo + layoutUnits + paintUnits);

    // Images are sized in layout units of 1/96 inch (as QTextDocument's
    // own handler assumes), whatever the screen: the same pages everywhere.
    const double imageScale = device.logicalDpiY() / 96.0;
    Builder b{c, lang, casefile::canonicalSha256(c), body.width() / imageScale, &progress};
    if (!b.evaluate(true) || !b.runUncertainty()) {
        return cancelledResult();
    }
    b.readImageSizes();

    ReportImageHandler imageHandler(imageScale, [&b](const QString& name, QSize pixels) { return b.image(name, pixels); },
                               label("imageUnreadable", lang));
    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&device);
    doc.documentLayout()->registerHandler(QTextFormat::ImageObject, &imageHandler);
    doc.setDefaultFont(reportFont(lang));
    doc.setDefaultStyleSheet(QString::fromLatin1(kStyle));
    doc.setDocumentMargin(0);
    doc.setPageSize(body.size());
    doc.setHtml(b.html());
    if (progress.cancelled()) {
        return cancelledResult();
    }
    relayout(doc);
    keepHeadingsWithNext(doc, body.height());
    const int pages = doc.pageCount();
    if (const QString problem = layoutProblem(doc, body.height(), pages); !problem.isEmpty()) {
        result.error = problem;
        return result;
    }
    progress.step(layoutUnits);
    if (progress.cancelled()) {
        return cancelledResult();
    }

    QPainter painter;
    if (!painter.begin(&device)) {
        result.error = Text::tr("cannot paint on the output device");
        return result;
    }
    QFont small = reportFont(lang);
    small.setPointSizeF(7.5);
    const QFontMetricsF smallMetrics(small, &device);
    const QString header = label("header", lang).arg(QStringLiteral("CrashSpeed"), casefile::softwareVersion(), casefile::softwareCommit());
    // The case number takes what the header's left part leaves, less a gap;
    // a longer one is elided (the first page's table holds all of it).
    const QString caseLabel = label("caseShort", lang);
    const double caseWidth = body.width() - smallMetrics.horizontalAdvance(header) - 8 * dpm -
                             smallMetrics.horizontalAdvance(caseLabel.arg(QString()));
    const QString caseText =
        caseLabel.arg(c.metadata.caseNumber.isEmpty() ? label("none", lang) : headerText(c.metadata.caseNumber, smallMetrics, caseWidth));
    for (int i = 0; i < pages; ++i) {
        if (progress.cancelled()) {
            painter.end();
            return cancelledResult();
        }
        if (i > 0 && !device.newPage()) {
            painter.end();
            result.error = Text::tr("cannot start page %1 of %2 on the output device").arg(i + 1).arg(pages);
            return result;
        }
        // Header and footer.
        painter.setFont(small);
        painter.setPen(QPen(Qt::black, 0.25 * dpm));
        const QRectF head(body.left(), 10 * dpm, body.width(), 8 * dpm);
        painter.drawText(head, Qt::AlignLeft | Qt::AlignBottom, header);
        painter.drawText(head, Qt::AlignRight | Qt::AlignBottom, caseText);
        painter.drawLine(QPointF(body.left(), 19 * dpm), QPointF(body.right(), 19 * dpm));
        const QRectF foot(body.left(), page.height() - 16 * dpm, body.width(), 8 * dpm);
        painter.drawLine(QPointF(body.left(), foot.top()), QPointF(body.right(), foot.top()));
        painter.drawText(foot, Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("SHA-256 ") + b.sha.left(16) + QStringLiteral("…"));
        painter.drawText(foot, Qt::AlignRight | Qt::AlignVCenter, label("page", lang).arg(i + 1).arg(pages));
        // The body: the document's page i.
        painter.save();
        painter.translate(body.topLeft());
        const QRectF clip(0, i * body.height(), body.width(), body.height());
        painter.translate(0, -clip.top());
        painter.setClipRect(clip);
        QAbstractTextDocumentLayout::PaintContext context;
        context.clip = clip;
        context.palette.setColor(QPalette::Text, Qt::black);
        doc.documentLayout()->draw(&painter, context);
        painter.restore();
        progress.part(paintUnits, static_cast<double>(i + 1) / pages);
    }
    if (!painter.end()) {
        result.error = Text::tr("cannot finish painting the report on the output device");
        return result;
    }
    result.ok = true;
    result.pages = pages;
    result.sha256 = b.sha;
    result.images = imageHandler.made();
    result.unreadableImages = imageHandler.failed();
    progress.finish();
    return result;
}

ReportResult writeReportPdf(const casefile::Case& c, const QString& pdfPath, const ReportOptions& options) {
    ReportResult result;
    if (options.cancel != nullptr && options.cancel->load()) {
        return cancelledResult();
    }
    casefile::SafeFile file(pdfPath);
    if (!file.open()) {
        result.error = file.errorString();
        return result;
    }
    {
        QPdfWriter writer(file.device());
        writer.setResolution(300);
        writer.setCreator(QStringLiteral("CrashSpeed %1 (%2)").arg(casefile::softwareVersion(), casefile::softwareCommit()));
        writer.setTitle(label("title", options.language) + QStringLiteral(" ") + visibleBidiControls(c.metadata.caseNumber));
        result = paintReport(c, writer, options);
    }
    if (!result.ok) {
        // A write that failed (a full disk) is the reason, not what it then
        // made the painter say ("cannot start page 3").
        const auto* written = qobject_cast<const QFileDevice*>(file.device());
        if (!result.cancelled && written != nullptr && written->error() != QFileDevice::NoError) {
            result.error = Text::tr("cannot write %1: %2").arg(QDir::toNativeSeparators(pdfPath), written->errorString());
        }
        file.cancel();
        return result;
    }
    // Cancelled after the last page: still nothing written.
    if (options.cancel != nullptr && options.cancel->load()) {
        file.cancel();
        return cancelledResult();
    }
    if (!file.commit()) {
        result.ok = false;
        result.error = file.errorString();
    }
    return result;
}

} // namespace crashspeed::report
