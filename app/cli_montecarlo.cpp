#include "cli_montecarlo.h"

#include "value_parse.h"

#include <QJsonArray>

#include <cmath>

namespace crashspeed::cli {
namespace {

QString key(const std::string& id) { return QString::fromStdString(id); }

// "p05", "p50", "p95", "p2.5", "p99.9"
QString percentileKey(double percent) {
    QString digits = QString::fromStdString(formatNumber(percent));
    if (percent < 10 && percent == std::floor(percent)) {
        digits.prepend(QLatin1Char('0'));
    }
    return QStringLiteral("p") + digits;
}

Message syntaxError(const InputSpec& input, std::string_view text, const char* what) {
    return makeMessage(code::invalidNumber, input.id, "%1 = \"%2\" is not a valid %3",
                       {input.id, std::string(text.substr(0, 40)), what});
}

} // namespace

bool usesSamplingSyntax(std::string_view text) {
    return text.find('~') != std::string_view::npos || text.substr(0, 4) == "tri:";
}

McParsed parseMcValue(const InputSpec& input, std::string_view text) {
    McParsed out;
    if (input.isChoice() || !usesSamplingSyntax(text)) {
        ParsedValue parsed = parseInputValue(input, text);
        out.error = parsed.error;
        out.value = parsed.value;
        if (parsed.value) {
            out.distribution = parsed.value->ranged() ? Distribution::uniform(*parsed.value->lo, *parsed.value->hi)
                                                      : Distribution::fixed(parsed.value->value);
        }
        return out;
    }
    if (text.substr(0, 4) == "tri:") {
        std::vector<double> parts;
        std::string_view rest = text.substr(4);
        while (true) {
            const auto comma = rest.find(',');
            const auto number = parseNumber(rest.substr(0, comma));
            if (!number) {
                out.error = syntaxError(input, text, "triangular distribution: write tri:MIN,MODE,MAX");
                return out;
            }
            parts.push_back(*number);
            if (comma == std::string_view::npos) {
                break;
            }
            rest = rest.substr(comma + 1);
        }
        if (parts.size() != 3) {
            out.error = syntaxError(input, text, "triangular distribution: write tri:MIN,MODE,MAX");
            return out;
        }
        for (double v : parts) {
            if (auto problem = validateInput(input, v)) {
                out.error = problem;
                return out;
            }
        }
        if (!(parts[0] <= parts[1] && parts[1] <= parts[2] && parts[0] < parts[2])) {
            out.error = makeMessage(code::outOfRange, input.id,
                                    "%1 = \"%2\": a triangular distribution needs MIN ≤ MODE ≤ MAX and MIN < MAX",
                                    {input.id, std::string(text.substr(0, 40))});
            return out;
        }
        out.distribution = Distribution::triangular(parts[0], parts[1], parts[2]);
        out.value = InputValue{parts[1], parts[0], parts[2]};
        return out;
    }
    const auto tilde = text.find('~');
    const auto mean = parseNumber(text.substr(0, tilde));
    const auto sd = parseNumber(text.substr(tilde + 1));
    if (!mean || !sd) {
        out.error = syntaxError(input, text, "normal distribution: write MEAN~SD, e.g. 0.6~0.05");
        return out;
    }
    if (auto problem = validateInput(input, *mean)) {
        out.error = problem;
        return out;
    }
    if (!(*sd > 0)) {
        out.error = makeMessage(code::outOfRange, input.id,
                                "%1 = \"%2\": the standard deviation must be positive",
                                {input.id, std::string(text.substr(0, 40))});
        return out;
    }
    out.distribution = Distribution::normal(*mean, *sd);
    out.value = InputValue::fixed(*mean);
    return out;
}

std::optional<Message> addMonteCarlo(const FormSpec& form, const std::vector<Distribution>& distributions,
                                     const McOptions& options, QJsonObject& document) {
    MonteCarloSetup setup;
    setup.inputs = distributions;
    setup.samples = options.samples;
    setup.seed = options.seed;
    for (double p : options.extraPercentiles) {
        setup.percentiles.push_back(p);
    }
    for (const std::string& text : options.correlations) {
        const auto comma = text.find(',');
        const auto equals = text.find('=');
        const auto r = equals == std::string::npos ? std::nullopt : parseNumber(std::string_view(text).substr(equals + 1));
        if (comma == std::string::npos || equals == std::string::npos || equals < comma || !r) {
            return makeMessage(code::invalidNumber, "", "--corr \"%1\" is not of the form A,B=R (e.g. --corr mu,sp=0.5)",
                               {text.substr(0, 40)});
        }
        const std::string a = text.substr(0, comma), b = text.substr(comma + 1, equals - comma - 1);
        const int i = form.inputIndex(a), j = form.inputIndex(b);
        if (i < 0 || j < 0) {
            return makeMessage(code::unknownParameter, i < 0 ? a : b, "--corr names \"%1\", which is not a parameter of %2",
                               {i < 0 ? a : b, form.id});
        }
        setup.correlations.push_back({i, j, *r});
    }
    const MonteCarloResult result = runMonteCarlo(form, setup);
    if (result.error) {
        return result.error;
    }
    addMonteCarloResult(form, setup, result, document);
    return std::nullopt;
}

void addMonteCarloResult(const FormSpec& form, const MonteCarloSetup& setup, const MonteCarloResult& result,
                         QJsonObject& document) {
    const std::vector<Distribution>& distributions = setup.inputs;
    QJsonObject outputs = document[QStringLiteral("outputs")].toObject();
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        const auto& stats = result.outputs[o];
        QJsonObject mc;
        mc[QStringLiteral("n")] = static_cast<double>(result.samples);
        mc[QStringLiteral("failed")] = static_cast<double>(stats ? stats->failed : result.samples);
        if (stats) {
            mc[QStringLiteral("mean")] = stats->mean;
            mc[QStringLiteral("sd")] = stats->sd;
            for (std::size_t k = 0; k < setup.percentiles.size(); ++k) {
                mc[percentileKey(setup.percentiles[k])] = stats->percentiles[k];
            }
        } else {
            mc[QStringLiteral("mean")] = QJsonValue::Null;
            mc[QStringLiteral("sd")] = QJsonValue::Null;
        }
        QJsonObject out = outputs[key(form.outputs[o].id)].toObject();
        out[QStringLiteral("mc")] = mc;
        outputs[key(form.outputs[o].id)] = out;
    }
    document[QStringLiteral("outputs")] = outputs;
    QJsonObject inputs = document[QStringLiteral("inputs")].toObject();
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const Distribution& d = distributions[i];
        QJsonObject dist;
        switch (d.kind) {
        case Distribution::Kind::Fixed: continue;
        case Distribution::Kind::Uniform:
            dist = {{QStringLiteral("kind"), QStringLiteral("uniform")}, {QStringLiteral("min"), d.a}, {QStringLiteral("max"), d.b}};
            break;
        case Distribution::Kind::Normal:
            dist = {{QStringLiteral("kind"), QStringLiteral("normal")}, {QStringLiteral("mean"), d.a}, {QStringLiteral("sd"), d.b}};
            break;
        case Distribution::Kind::Triangular:
            dist = {{QStringLiteral("kind"), QStringLiteral("triangular")}, {QStringLiteral("min"), d.a},
                    {QStringLiteral("mode"), d.b}, {QStringLiteral("max"), d.c}};
            break;
        }
        QJsonObject in = inputs[key(form.inputs[i].id)].toObject();
        in[QStringLiteral("distribution")] = dist;
        inputs[key(form.inputs[i].id)] = in;
    }
    document[QStringLiteral("inputs")] = inputs;
    QJsonObject run{{QStringLiteral("samples"), static_cast<double>(result.samples)},
                    {QStringLiteral("seed"), static_cast<double>(setup.seed)},
                    {QStringLiteral("failed"), static_cast<double>(result.failedSamples)}};
    document[QStringLiteral("monte_carlo")] = run;
}

} // namespace crashspeed::cli
