// A chart of a calculation for the report: its speed result against the
// form's main input, the other inputs held at their values, drawn with QPainter.
#pragma once

#include "casefile/case_eval.h"
#include "casefile/case_text.h"

#include <QImage>
#include <QString>

#include <vector>

namespace crashspeed::report {

struct ChartData {
    int input = -1;                 // the swept input (form index)
    std::vector<int> outputs;       // the curves (form output indices)
    double lo = 0, hi = 0;          // the swept interval
    std::vector<std::vector<std::pair<double, double>>> curves;  // one per output, defined points only
    double currentX = 0;
    std::vector<std::optional<double>> currentY;  // one per output
    bool valid() const;
};

// The chart's data; invalid when the form has no numeric main input or the
// calculation has no result.
ChartData chartData(const casefile::CalculationOutcome& outcome, int samples = 80);

// The chart drawn on an image of the given size (pixels), ready to embed.
QImage drawChart(const ChartData& data, const FormSpec& form, casefile::Language lang, QSize size);

// The output whose distribution the report draws for a Monte Carlo run: the
// chart's first curve (a speed), else the first output with a value; -1: none.
int distributionOutput(const FormSpec& form, const MonteCarloResult& result);

// An output's distribution over the Monte Carlo samples: the histogram as
// bars (share of samples, left axis), the empirical cumulative distribution
// at the bins' edges as a line (right axis, 0 to 1), and dashed lines at the
// given percentiles (percent, value).
QImage drawDistribution(const OutputStatistics& st, const OutputSpec& out,
                        const std::vector<std::pair<double, double>>& percentiles, casefile::Language lang, QSize size);

} // namespace crashspeed::report
