// What a report shows, computed once (every calculation, its chart's data,
// every kept Monte Carlo run, the images' sizes), and the report's body as
// HTML. Internal to crashspeed_report: report.cpp lays the body out and
// paints the pages; report_builder.cpp computes, report_sections.cpp writes
// the sections (GB/T 33195-2016 4.2.6).
#pragma once

#include "report/report_chart.h"
#include "report/report_progress.h"

#include "casefile/case_chain.h"
#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include "derivation.h"

#include <QDateTime>
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>
#include <utility>
#include <vector>

namespace crashspeed::report::detail {

// The pixels the report's charts are drawn at (their width and height on
// the page follow from the body's width).
inline constexpr QSize kChartPixels(1800, 950);
inline constexpr QSize kDistributionPixels(1800, 900);

// The anchor at the signature block's heading.
inline constexpr char kSignatureAnchor[] = "signature-block";

struct Builder {
    const casefile::Case& c;
    casefile::Language lang;
    QString sha;
    double bodyWidth = 0;  // layout units, for image widths
    Progress* progress = nullptr;
    QDateTime generated = QDateTime::currentDateTime();  // the report's date
    std::vector<casefile::CalculationOutcome> outcomes;
    std::vector<ChartData> charts;                    // report://chart/i (invalid: none)
    std::vector<std::optional<MonteCarloResult>> mc;  // per calculation: its kept uncertainty set-up, run
    // Per calculation that takes inputs from others and keeps a set-up: the
    // run through its chain, with the statistics of every output of the
    // chain (mc holds its own outputs' of the same run).
    std::vector<std::optional<casefile::ChainUncertainty>> chainMc;
    std::vector<int> mcCharts;                        // report://mc/i: the output drawn (-1: none)
    std::vector<QSize> imageSizes;                    // per attachment: an image's size (invalid: not an image, or unreadable)

    // ---- The data (report_builder.cpp) ----
    bool cancelled() const;
    // Evaluates every calculation and, with `withCharts`, the data of its
    // chart. False when cancelled.
    bool evaluate(bool withCharts);
    // Runs every kept uncertainty set-up (same digits as the GUI and the CLI
    // for the same N and seed) and picks the output whose distribution is
    // drawn. False when cancelled.
    bool runUncertainty();
    // The sizes of the image attachments, from their headers (nothing is
    // decoded here).
    void readImageSizes();
    // The image named `name` at `pixels`, made now (ReportImageHandler).
    QImage image(const QString& name, QSize pixels) const;
    // The 5th, 50th and 95th percentiles when kept, else all of them.
    static std::vector<std::pair<double, double>> percentileMarks(const std::vector<double>& percents, const OutputStatistics& st);

    // ---- The body as HTML (report_sections.cpp) ----
    // The structure of a 司法鉴定意见书: 基本情况, 基本案情, 资料摘要,
    // 分析说明 (technical basis, every calculation), 鉴定意见, 落款, 附件,
    // and the verification data.
    QString html();
    QString L(const char* key) const;
    QString orNone(const QString& s) const;
    void row(QString& h, const char* key, const QString& valueHtml) const;
    QString examinersHtml() const;
    void titleBlock(QString& h) const;
    void basicInformation(QString& h) const;
    void caseFacts(QString& h) const;
    void materialsSection(QString& h) const;
    void analysisSection(QString& h);
    void basisPart(QString& h) const;
    void opinionSection(QString& h) const;
    void signatureSection(QString& h) const;
    void attachmentSection(QString& h) const;
    void integritySection(QString& h) const;
    QString tableStart() const;
    QString headerRow(const QStringList& cells, const std::vector<int>& widths = {}) const;
    QString number(double v) const;
    // An image of `pixels`' proportions, `width` layout units wide: width
    // and height both given, so that the layout needs no image.
    static QString img(const QString& name, double width, QSize pixels);
    // A typeset formula (report_formula.h), kept in `formulas`.
    QString formula(const QString& tex);
    QStringList formulas;

    // ---- One calculation (report_calculation.cpp) ----
    // "（二）" / "4.2 " and the title, as a heading.
    QString partHeading(int part, const QString& title) const;
    void calculation(QString& h, std::size_t i, int& figure);
    void inputsTable(QString& h, std::size_t i) const;
    void resultsTable(QString& h, std::size_t i) const;
    // 推论过程: the choices taken and every computed cell, its name and
    // source, then "symbol = formula = the numbers put in = value".
    void derivationPart(QString& h, std::size_t i);
    void warningsAndErrata(QString& h, std::size_t i) const;
    // The kept Monte Carlo set-up (distributions, correlations, N, seed) and
    // its statistics for every output, with the main output's distribution;
    // for a chain, the uncertain inputs of every calculation of the chain and
    // the statistics of every output of the chain (report_uncertainty.cpp).
    void uncertaintySection(QString& h, std::size_t i, int& figure) const;
    // The uncertain inputs of calculation `calc` as table rows (with its
    // number first when `numbered`), and "r(φ1, φ2) = 0.5; …".
    QString uncertainInputRows(std::size_t calc, bool numbered) const;
    QString correlationsText(std::size_t calc) const;
    // The statistics of one output as table cells (mean, SD, percentiles, unit).
    QString statisticsCells(const std::optional<OutputStatistics>& st, const OutputSpec& o, std::size_t percentiles) const;
    void distributionFigure(QString& h, std::size_t i, int& figure) const;

    // ---- Chained calculations (report_chain.cpp, issue #17) ----
    // The output an input is linked to, its value and band (none when its
    // ends round alike), from the upstream calculation's outcome.
    struct Upstream {
        const OutputSpec* spec = nullptr;
        std::optional<double> value;
        std::optional<Band> band;
    };
    std::optional<Upstream> upstreamOutput(const casefile::InputLink& link) const;
    // "42.36 km/h（41.44～43.26 km/h）" by the results' rounding rule;
    // without the unit "42.36（41.44～43.26）".
    QString upstreamAmount(const Upstream& up, bool withUnit) const;
    // The calculations calculation i takes inputs from directly (0-based, sorted).
    std::vector<int> linkedFrom(std::size_t i) const;
    // "calculation 1" / "calculations 1, 2" ("计算 1" / "计算 1、2").
    QString calculationsText(const std::vector<int>& calculations) const;
    // Under the heading: which calculations this one takes inputs from.
    void chainLine(QString& h, std::size_t i) const;
    // In the principle: a chain's bands are its true extremes over the
    // primary ranged inputs of the whole chain.
    void chainPrinciple(QString& h, std::size_t i) const;
    // The first steps of the derivation: one per linked input.
    void chainSteps(QString& h, std::size_t i, int& step) const;
    // A linked input's basis (HTML): "取自计算 1 的输出 v", then the examiner's own.
    QString linkedBasis(const casefile::InputEntry& e) const;
    // A linked input's value (HTML): the upstream output's value and band.
    QString linkedValue(const casefile::InputEntry& e) const;
    // Whether the calculation's inputs use the input (a choice does not
    // use the inputs of the options it did not take).
    bool inputShown(std::size_t i, const InputSpec& spec) const;
    std::vector<Derivation> derivations;  // per calculation (empty cells: none)
};

} // namespace crashspeed::report::detail
