// The speed identification report (车速鉴定报告) of a case, following
// GB/T 33195-2016 4.2.6, as a paginated document: A4, a header and footer on
// every page (software, version, commit, case number, page x of y), the case
// information, every calculation (principle, formula, reference, inputs with
// units and bases, results in km/h with bands and warnings, errata, a chart),
// the opinion, the signature block, the attachments and, last, the SHA-256 of
// the case's canonical content. Needs a QGuiApplication (fonts).
//
// Bounded: a text attachment prints its first lines (at most 200, about
// 20,000 characters, each line at most 2,000) and says how much it left out;
// an image is decoded when its page is painted, once, at the size printed
// (at most 300 dpi), and dropped after it; charts are drawn likewise. User
// text is isolated from the report's own (bidirectional isolates) with its
// explicit bidirectional controls shown as "[U+202E]", and elided in the page
// header. A layout that the pages cannot show is an error, never a blank PDF.
//
// Threads: writeReportPdf and paintReport may run on any thread (QPdfWriter,
// QPainter, QTextDocument, QImage; no widgets, nothing installed in the
// application), one report per thread at a time on its own device.
#pragma once

#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include <QDateTime>
#include <QString>

#include <atomic>
#include <functional>

class QPagedPaintDevice;

namespace crashspeed::report {

struct ReportOptions {
    casefile::Language language = casefile::Language::English;
    QDateTime generated;  // shown on the report; invalid: now
    // The fraction done, 0 to 1, never decreasing, ending at 1 on success:
    // after each calculation and its chart, during each Monte Carlo run,
    // after the layout and after each page. Called on the report's thread or
    // on its Monte Carlo run's threads, one call at a time; keep it quick
    // (post it to the GUI thread, do not paint from it).
    std::function<void(double)> progress;
    // When set and it becomes true (from any thread), the report stops at
    // its next step (between calculations, within a Monte Carlo run, between
    // pages): writeReportPdf writes nothing, the result says cancelled.
    // paintReport on a printer may have sent pages by then: abort the print
    // job (QPrinter::abort) on a cancelled result.
    const std::atomic<bool>* cancel = nullptr;
};

struct ReportResult {
    bool ok = false;
    bool cancelled = false;  // stopped by ReportOptions::cancel (error says so too)
    QString error;
    int pages = 0;
    QString sha256;  // of the case's canonical content, as printed
    int images = 0;            // images drawn (attachments decoded, charts), each once
    int unreadableImages = 0;  // image attachments whose data could not be decoded (a box says so)
};

// Writes the report as PDF through casefile::SafeFile: complete, or the
// previous file unchanged (a failure, a full disk, a cancel); a target that
// is not a regular file (a FIFO, a device, a folder) is refused. The case
// must be valid (casefile::validateCase).
ReportResult writeReportPdf(const casefile::Case& c, const QString& pdfPath, const ReportOptions& options = {});

// Writes the same report as an OpenDocument text file (.odt) for a word
// processor (LibreOffice, WPS, Word), through QTextDocumentWriter and
// casefile::SafeFile as writeReportPdf: its formulas, charts and images are
// pictures in it; the page header and footer are the PDF's alone (pages
// is 0: the word processor paginates).
ReportResult writeReportOdt(const casefile::Case& c, const QString& odtPath, const ReportOptions& options = {});

// Writes the report as PDF, or as .odt when the path ends in ".odt".
ReportResult writeReport(const casefile::Case& c, const QString& path, const ReportOptions& options = {});
bool isOdtPath(const QString& path);

// Paints the report on any paged device (a QPdfWriter, or a QPrinter for the
// GUI's Print); the device's page size is set to A4 portrait.
ReportResult paintReport(const casefile::Case& c, QPagedPaintDevice& device, const ReportOptions& options = {});

// The report body as HTML (for tests and previews); images are referenced as
// report://… names that paintReport draws when their page is painted.
QString reportHtml(const casefile::Case& c, const ReportOptions& options = {});

} // namespace crashspeed::report
