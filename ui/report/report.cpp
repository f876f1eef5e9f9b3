// The report laid out and painted: the body (report_builder.h) in a
// QTextDocument of A4 pages, checked that the pages can show it, and each page
// painted with its header and footer; the entry points of report.h.
#include "report/report.h"

#include "report/report_builder.h"
#include "report/report_formula.h"
#include "report/report_images.h"
#include "report/report_labels.h"
#include "report/report_language.h"
#include "report/report_pages.h"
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
using detail::Text;
using detail::reportFont;
using detail::styleDocument;
using detail::keepBlocksTogether;
using detail::layoutProblem;
using detail::relayout;

namespace {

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
    if (options.generated.isValid()) {
        b.generated = options.generated;
    }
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
    if (options.generated.isValid()) {
        b.generated = options.generated;
    }
    if (!b.evaluate(true) || !b.runUncertainty()) {
        return cancelledResult();
    }
    b.readImageSizes();

    ReportImageHandler imageHandler(imageScale, [&b](const QString& name, QSize pixels) { return b.image(name, pixels); },
                               label("imageUnreadable", lang));
    QTextDocument doc;
    doc.documentLayout()->setPaintDevice(&device);
    doc.documentLayout()->registerHandler(QTextFormat::ImageObject, &imageHandler);
    FormulaObjectHandler formulaHandler(body.width());
    doc.documentLayout()->registerHandler(kFormulaObject, &formulaHandler);
    styleDocument(doc, lang);
    doc.setPageSize(body.size());
    doc.setHtml(b.html());
    embedFormulas(doc, b.formulas);
    if (progress.cancelled()) {
        return cancelledResult();
    }
    relayout(doc);
    keepBlocksTogether(doc, body.height(), detail::kSignatureAnchor);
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
    // The header: the institution and the case number, each elided to its
    // share of the line (the first page's table holds them whole); the
    // footer: the software and the case's hash, and the page.
    const QString institution = c.metadata.institution.trimmed().isEmpty()
                                    ? QString()
                                    : headerText(c.metadata.institution, smallMetrics, body.width() * 0.55);
    const double caseWidth = body.width() - smallMetrics.horizontalAdvance(institution) - 8 * dpm;
    const QString caseText =
        c.metadata.caseNumber.isEmpty() ? label("none", lang) : headerText(c.metadata.caseNumber, smallMetrics, caseWidth);
    const QString footer = label("footer", lang).arg(casefile::softwareVersion(), casefile::softwareCommit(), b.sha.left(16));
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
        painter.drawText(head, Qt::AlignLeft | Qt::AlignBottom, institution);
        painter.drawText(head, Qt::AlignRight | Qt::AlignBottom, caseText);
        painter.drawLine(QPointF(body.left(), 19 * dpm), QPointF(body.right(), 19 * dpm));
        const QRectF foot(body.left(), page.height() - 16 * dpm, body.width(), 8 * dpm);
        painter.drawLine(QPointF(body.left(), foot.top()), QPointF(body.right(), foot.top()));
        painter.drawText(foot, Qt::AlignLeft | Qt::AlignVCenter, footer);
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

bool isOdtPath(const QString& path) { return path.endsWith(QLatin1String(".odt"), Qt::CaseInsensitive); }

ReportResult writeReport(const casefile::Case& c, const QString& path, const ReportOptions& options) {
    return isOdtPath(path) ? writeReportOdt(c, path, options) : writeReportPdf(c, path, options);
}

} // namespace crashspeed::report
