#include "casefile/derivation_text.h"

#include <QLocale>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace crashspeed::casefile {
namespace {

bool zh(Language lang) { return lang == Language::Chinese; }

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

// A cell's value after "=": an output as the results show it (its unit's
// fixed decimals), an intermediate quantity with four significant digits.
QString valueTex(const DerivationCell& cell, bool output) {
    if (!cell.value) {
        return QStringLiteral("\\text{—}");
    }
    // Four significant digits, but never fewer than the integer digits
    // (Fig. 7's D = 40484, not 4.048 × 10⁴).
    const double magnitude = std::abs(*cell.value);
    const int integerDigits = magnitude >= 1 ? static_cast<int>(std::floor(std::log10(magnitude))) + 1 : 0;
    QString number = output ? roundedResult(*cell.value, cell.unit, QLocale::c())
                            : fromStd(expr::texNumber(*cell.value, std::clamp(integerDigits, 4, 15)));
    const QString unit = fromStd(texUnit(cell.unit));
    if (unit.isEmpty()) {
        return number;
    }
    return number + (cell.unit == "deg" ? QString() : QStringLiteral("\\,")) + unit;
}

bool isOutput(const FormSpec& form, const DerivationCell& cell) { return form.outputIndex(cell.id) >= 0; }

// A text for \text{...}: braces and backslashes would end it.
QString textArgument(QString text) {
    text.remove(QLatin1Char('\\'));
    text.replace(QLatin1Char('{'), QLatin1Char('('));
    text.replace(QLatin1Char('}'), QLatin1Char(')'));
    return text;
}

} // namespace

QString bandText(const Band& band, const std::string& unit, Language lang) {
    QString text = rangeText(roundedResult(band.min, unit, QLocale::c()), roundedResult(band.max, unit, QLocale::c()), lang);
    if (!unit.empty()) {
        text += QLatin1Char(' ') + unitText(unit);
    }
    return text;
}

QString derivationLineTex(const FormSpec& form, const Derivation& d, const DerivationCell& cell,
                          const std::optional<Band>& band, Language lang) {
    return derivationLineTex(form, d, cell, band, lang, fromStd(d.tex(cell)));
}

QString derivationLineTex(const FormSpec& form, const Derivation& d, const DerivationCell& cell,
                          const std::optional<Band>& band, Language lang, const QString& symbolic) {
    QString tex = fromStd(cell.symbol) + QStringLiteral(" = ");
    // A conversion (θ in radians, p as a fraction) shares its input's
    // symbol: "θ = 16π/180 = 0.2793 rad", not "θ = θπ/180"; a cell written
    // as its own symbol (tan θ = tan θ) skips the repetition.
    if (!cell.isInput() && !cell.conversion && symbolic != fromStd(cell.symbol)) {
        tex += symbolic + QStringLiteral(" = ");
    }
    if (!cell.isInput()) {
        const bool single = cell.expr.args().empty();  // a number or one reference
        if (!single && cell.value) {
            tex += fromStd(d.substitutedTex(cell, false)) + QStringLiteral(" = ");
        }
    }
    tex += valueTex(cell, isOutput(form, cell));
    // A band whose ends round alike says nothing the value does not.
    if (band && roundedResult(band->min, cell.unit) != roundedResult(band->max, cell.unit)) {
        tex += QStringLiteral("\\quad \\text{(") + textArgument(bandText(*band, cell.unit, lang)) + QStringLiteral(")}");
    }
    return tex;
}

QString derivationCaption(const DerivationCell& cell, Language lang) {
    const QString name = coreText(cell.name, lang);
    const QString source = referenceText(cell.source, lang);
    if (source.isEmpty()) {
        return name;
    }
    return name + QStringLiteral(" · ") + source;
}

QString derivationInputsText(const Derivation& d, Language lang) {
    QStringList parts;
    for (const DerivationCell& cell : d.cells) {
        if (cell.isInput()) {
            parts << fromStd(d.plainText(cell));
        }
    }
    return parts.join(zh(lang) ? QStringLiteral("；") : QStringLiteral("; "));
}

QStringList derivationChoicesText(const Derivation& d, Language lang) {
    QStringList lines;
    for (const DerivationChoice& choice : d.choices) {
        lines << coreText(choice.reason, lang);
    }
    return lines;
}

std::vector<const DerivationCell*> formulaBoxCells(const FormSpec& form, const Derivation& d, int most) {
    std::vector<const DerivationCell*> speeds;
    std::vector<const DerivationCell*> all;
    for (const OutputSpec& output : form.outputs) {
        const DerivationCell* cell = d.find(output.id);
        if (cell == nullptr || !cell->value || cell->isInput()) {
            continue;
        }
        all.push_back(cell);
        if (output.unit == "km/h") {
            speeds.push_back(cell);
        }
    }
    std::vector<const DerivationCell*> shown = speeds.empty() ? all : speeds;
    if (static_cast<int>(shown.size()) > most) {
        shown.resize(static_cast<std::size_t>(most));
    }
    return shown;
}

QString formulaBoxTex(const Derivation& d, const DerivationCell& cell) {
    return fromStd(cell.symbol) + QStringLiteral(" = ") + fromStd(d.formulaTex(cell));
}

QString equationLabel(const FormSpec& form, const std::string& source, Language lang) {
    static const QRegularExpression equation(QStringLiteral("eqs?\\. (\\([0-9A-Za-z.]+\\)(?:[–-]\\([0-9A-Za-z.]+\\))?)"));
    const QString text = fromStd(source);
    if (const auto match = equation.match(text); match.hasMatch()) {
        return match.captured(1);
    }
    QString rest = text;
    if (rest.startsWith(fromStd(form.reference))) {
        rest = rest.mid(static_cast<qsizetype>(form.reference.size()));
    }
    while (rest.startsWith(QLatin1Char(',')) || rest.startsWith(QLatin1Char(' '))) {
        rest.remove(0, 1);
    }
    return referenceText(rest.toStdString(), lang);
}

std::optional<Band> outputBand(const FormSpec& form, const DerivationCell& cell,
                               const std::vector<std::optional<Band>>& bands) {
    const int index = form.outputIndex(cell.id);
    if (index < 0 || static_cast<std::size_t>(index) >= bands.size()) {
        return std::nullopt;
    }
    return bands[static_cast<std::size_t>(index)];
}

QString derivationLatex(const FormSpec& form, const Derivation& d, const std::vector<std::optional<Band>>& bands,
                        Language lang) {
    QStringList lines;
    lines << QStringLiteral("%% %1 (%2)").arg(formTitle(form, lang), formReference(form, lang));
    lines << QStringLiteral("%% ") + derivationInputsText(d, lang);
    for (const QString& choice : derivationChoicesText(d, lang)) {
        lines << QStringLiteral("%% ") + choice;
    }
    lines << QStringLiteral("\\begin{align*}");
    QStringList rows;
    for (const DerivationCell& cell : d.cells) {
        if (cell.isInput()) {
            continue;
        }
        QString row = derivationLineTex(form, d, cell, outputBand(form, cell, bands), lang);
        row.replace(row.indexOf(QStringLiteral(" = ")), 3, QStringLiteral(" &= "));
        rows << row + QStringLiteral(" && \\text{") + textArgument(derivationCaption(cell, lang)) + QLatin1Char('}');
    }
    lines << rows.join(QStringLiteral(" \\\\\n"));
    lines << QStringLiteral("\\end{align*}");
    return lines.join(QLatin1Char('\n'));
}

QString derivationPlainText(const FormSpec& form, const Derivation& d, const std::vector<std::optional<Band>>& bands,
                            Language lang) {
    QStringList lines;
    lines << QStringLiteral("%1 (%2)").arg(formTitle(form, lang), formReference(form, lang));
    lines << derivationInputsText(d, lang);
    lines << derivationChoicesText(d, lang);
    for (const DerivationCell& cell : d.cells) {
        if (cell.isInput()) {
            continue;
        }
        QString line = fromStd(d.plainText(cell));
        if (const auto band = outputBand(form, cell, bands)) {
            line += QStringLiteral(" (") + bandText(*band, cell.unit, lang) + QLatin1Char(')');
        }
        lines << line + QStringLiteral("   [") + derivationCaption(cell, lang) + QLatin1Char(']');
    }
    return lines.join(QLatin1Char('\n'));
}

} // namespace crashspeed::casefile
