// The report as an OpenDocument text file (report.h writeReportOdt): the
// same body as the PDF, through QTextDocumentWriter, its formulas, charts
// and images as pictures (an .odt holds no QPainter drawing).
#include "report/report.h"

#include "report/report_builder.h"
#include "report/report_formula.h"
#include "report/report_language.h"
#include "report/report_pages.h"
#include "report/report_progress.h"

#include "casefile/case_json.h"
#include "casefile/safe_file.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QGuiApplication>
#include <QTextBlock>
#include <QTextDocument>
#include <QTextDocumentWriter>
#include <QUrl>

#include <cmath>

namespace crashspeed::report {

using detail::Builder;
using detail::Progress;
using detail::Text;

namespace {

// The body's width, A4 less 20 mm each side, in the 96-dpi units of
// QTextDocument (and of the OpenDocument writer).
constexpr double kBodyWidth = 170 / 25.4 * 96;
// The resolution the charts and images are put in at.
constexpr double kPictureDpi = 200;

// Every chart and image of the body as a picture resource of `doc`, made
// at its printed size (formulas apart: formulaPictures).
void imagePictures(QTextDocument& doc, const Builder& b) {
    for (QTextBlock block = doc.begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextCharFormat format = it.fragment().charFormat();
            if (!format.isImageFormat()) {
                continue;
            }
            const QTextImageFormat image = format.toImageFormat();
            if (formulaIndex(image.name()) >= 0 || doc.resource(QTextDocument::ImageResource, QUrl(image.name())).isValid()) {
                continue;
            }
            const double scale = kPictureDpi / 96;
            const QSize pixels(std::max(1, static_cast<int>(std::lround(image.width() * scale))),
                               std::max(1, static_cast<int>(std::lround(image.height() * scale))));
            const QImage picture = b.image(image.name(), pixels);
            if (!picture.isNull()) {
                doc.addResource(QTextDocument::ImageResource, QUrl(image.name()), picture);
            }
        }
    }
}

ReportResult failed(const QString& error) {
    ReportResult r;
    r.error = error;
    return r;
}

} // namespace

ReportResult writeReportOdt(const casefile::Case& c, const QString& odtPath, const ReportOptions& options) {
    Progress progress(options);
    if (progress.cancelled()) {
        return failed(Text::tr("the report was cancelled"));
    }
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        return failed(Text::tr("the report needs a QGuiApplication (fonts)"));
    }
    if (const auto e = casefile::validateCase(c); e.isError()) {
        return failed(e.text());
    }
    const CoreTextLanguage coreTexts(options.language);
    double monteCarlo = 0;
    for (const auto& calc : c.calculations) {
        monteCarlo += detail::monteCarloUnits(calc);
    }
    const auto calculations = static_cast<double>(c.calculations.size());
    progress.setTotal(calculations * (detail::kCalculationUnits + detail::kChartUnits) + monteCarlo + 1);
    progress.start();
    Builder b{c, options.language, casefile::canonicalSha256(c), kBodyWidth, &progress};
    if (options.generated.isValid()) {
        b.generated = options.generated;
    }
    ReportResult result;
    if (!b.evaluate(true) || !b.runUncertainty()) {
        result.cancelled = true;
        result.error = Text::tr("the report was cancelled");
        return result;
    }
    b.readImageSizes();
    QTextDocument doc;
    detail::styleDocument(doc, options.language);
    doc.setHtml(b.html());
    formulaPictures(doc, b.formulas, kBodyWidth);
    imagePictures(doc, b);
    if (progress.cancelled()) {
        result.cancelled = true;
        result.error = Text::tr("the report was cancelled");
        return result;
    }
    // Made in memory (QTextDocumentWriter's zip writer closes its device),
    // then written whole or not at all.
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QTextDocumentWriter writer(&buffer, "odf");
    if (!writer.write(&doc)) {
        return failed(Text::tr("cannot write %1: the OpenDocument writer failed").arg(QDir::toNativeSeparators(odtPath)));
    }
    if (const QString error = casefile::writeFileSafely(odtPath, buffer.data()); !error.isEmpty()) {
        return failed(error);
    }
    result.ok = true;
    result.sha256 = b.sha;
    progress.finish();
    return result;
}

} // namespace crashspeed::report
