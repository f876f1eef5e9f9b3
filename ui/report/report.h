// The speed identification report (车速鉴定报告) of a case, following
// GB/T 33195-2016 4.2.6, as a paginated document: A4, a header and footer on
// every page (software, version, commit, case number, page x of y), the case
// information, every calculation (principle, formula, reference, inputs with
// units and bases, results in km/h with bands and warnings, errata, a chart),
// the opinion, the signature block, the attachments and, last, the SHA-256 of
// the case's canonical content. Needs a QGuiApplication (fonts).
#pragma once

#include "case_model.h"
#include "case_text.h"

#include <QDateTime>
#include <QString>

class QPagedPaintDevice;

namespace crashspeed::report {

struct ReportOptions {
    casefile::Language language = casefile::Language::English;
    QDateTime generated;  // shown on the report; invalid: now
};

struct ReportResult {
    bool ok = false;
    QString error;
    int pages = 0;
    QString sha256;  // of the case's canonical content, as printed
};

// Writes the report as PDF, atomically (the previous file survives a failure).
// The case must be valid (casefile::validateCase).
ReportResult writeReportPdf(const casefile::Case& c, const QString& pdfPath, const ReportOptions& options = {});

// Paints the report on any paged device (a QPdfWriter, or a QPrinter for the
// GUI's Print); the device's page size is set to A4 portrait.
ReportResult paintReport(const casefile::Case& c, QPagedPaintDevice& device, const ReportOptions& options = {});

// The report body as HTML (for tests and previews); images are referenced as
// report://… resources that paintReport supplies.
QString reportHtml(const casefile::Case& c, const ReportOptions& options = {});

} // namespace crashspeed::report
