#include "casefile/case_export.h"

#include "casefile/case_chain.h"
#include "casefile/case_eval.h"
#include "casefile/case_json.h"
#include "casefile/input_use.h"

#include "registry.h"

namespace crashspeed::casefile {
namespace {

QString pick(Language lang, const char* en, const char* zh) {
    return QString::fromUtf8(lang == Language::Chinese ? zh : en);
}

QByteArray csvCell(const QString& text) {
    QByteArray utf8 = text.toUtf8();
    if (utf8.contains(',') || utf8.contains('"') || utf8.contains('\n') || utf8.contains('\r')) {
        utf8.replace("\"", "\"\"");
        utf8 = '"' + utf8 + '"';
    }
    return utf8;
}

void csvRow(QByteArray& out, const QStringList& cells) {
    for (qsizetype i = 0; i < cells.size(); ++i) {
        if (i > 0) {
            out += ',';
        }
        out += csvCell(cells[i]);
    }
    out += "\r\n";
}

QString optionalNumber(const std::optional<double>& v) { return v ? exactNumber(*v) : QString(); }

} // namespace

QByteArray exportCsv(const Case& c, Language lang, bool withBom) {
    QByteArray out;
    if (withBom) {
        out += "\xEF\xBB\xBF";
    }
    csvRow(out, {QStringLiteral("calculation"), QStringLiteral("form"), QStringLiteral("label"), QStringLiteral("kind"),
                 QStringLiteral("parameter"), QStringLiteral("symbol"), QStringLiteral("value"), QStringLiteral("min"),
                 QStringLiteral("max"), QStringLiteral("unit"), QStringLiteral("basis")});
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        const Calculation& calc = c.calculations[i];
        const CalculationOutcome outcome = evaluateInCase(c, static_cast<int>(i));
        const QString n = QString::number(i + 1);
        if (outcome.form == nullptr) {
            csvRow(out, {n, calc.formId, calc.label, QStringLiteral("error"), {}, {}, {}, {}, {}, {},
                         QString::fromStdString(outcome.result.nominal.error->english())});
            continue;
        }
        const FormSpec& form = *outcome.form;
        for (const auto& spec : form.inputs) {
            const InputEntry* e = calc.input(QString::fromStdString(spec.id));
            if (e == nullptr) {
                continue;
            }
            QString value;
            QString lo;
            QString hi;
            QString basis = e->basis.kind == Basis::Kind::None ? QString() : basisText(*e, lang);
            if (e->link) {
                // The upstream output's value and band (resolveLinks), and where it comes from.
                value = exactNumber(e->value);
                if (e->min < e->max) {
                    lo = exactNumber(e->min);
                    hi = exactNumber(e->max);
                }
                const QString from = pick(lang, "output %1 of calculation %2", "计算 %2 的输出 %1")
                                         .arg(e->link->output).arg(e->link->calculation + 1);
                basis = basis.isEmpty() ? from : from + QStringLiteral("; ") + basis;
            } else if (e->kind == InputEntry::Kind::Value) {
                value = exactNumber(e->value);
            } else if (e->kind == InputEntry::Kind::Range) {
                value = exactNumber(InputValue::rangeMidpoint(e->min, e->max));  // the core's nominal value
                lo = exactNumber(e->min);
                hi = exactNumber(e->max);
            } else {
                value = e->choice;
            }
            csvRow(out, {n, calc.formId, calc.label, QStringLiteral("input"), e->parameter,
                         QString::fromStdString(spec.symbol), value, lo, hi, unitText(spec.unit), basis});
        }
        if (!outcome.ok()) {
            csvRow(out, {n, calc.formId, calc.label, QStringLiteral("error"),
                         QString::fromStdString(outcome.result.nominal.error->parameter), {}, {}, {}, {}, {},
                         messageText(*outcome.result.nominal.error, &form, lang)});
            continue;
        }
        for (std::size_t k = 0; k < form.outputs.size(); ++k) {
            const auto& spec = form.outputs[k];
            std::optional<double> lo;
            std::optional<double> hi;
            if (outcome.result.hasBands() && k < outcome.result.bands.size() && outcome.result.bands[k]) {
                lo = outcome.result.bands[k]->min;
                hi = outcome.result.bands[k]->max;
            }
            csvRow(out, {n, calc.formId, calc.label, QStringLiteral("output"), QString::fromStdString(spec.id),
                         QString::fromStdString(spec.symbol),
                         optionalNumber(outcome.result.nominal.output(static_cast<int>(k))), optionalNumber(lo),
                         optionalNumber(hi), unitText(spec.unit), {}});
        }
    }
    return out;
}

QString resultsSummary(const Case& c, Language lang) {
    QString out;
    out += pick(lang, "Case %1", "案件 %1").arg(c.metadata.caseNumber.isEmpty() ? pick(lang, "(no number)", "（无编号）")
                                                                            : c.metadata.caseNumber);
    out += QStringLiteral(" — CrashSpeed %1 (%2)\n").arg(softwareVersion(), softwareCommit());
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        const Calculation& calc = c.calculations[i];
        const CalculationOutcome outcome = evaluateInCase(c, static_cast<int>(i));
        out += QLatin1Char('\n');
        if (outcome.form == nullptr) {
            out += QStringLiteral("%1. %2: %3\n").arg(i + 1).arg(calc.formId,
                                                           QString::fromStdString(outcome.result.nominal.error->english()));
            continue;
        }
        const FormSpec& form = *outcome.form;
        out += QStringLiteral("%1. %2").arg(i + 1).arg(formTitle(form, lang));
        if (!calc.label.isEmpty()) {
            out += QStringLiteral(" — ") + calc.label;
        }
        out += QStringLiteral(" (") + formReference(form, lang) + QStringLiteral(")\n");
        const std::vector<InputUse> use = inputUse(calc, form);  // y10, y11 only with Fig. A.1, …
        for (std::size_t k = 0; k < form.inputs.size(); ++k) {
            const InputSpec& spec = form.inputs[k];
            const InputEntry* e = calc.input(QString::fromStdString(spec.id));
            if (e == nullptr || !use[k].used) {
                continue;
            }
            out += QStringLiteral("   %1 = %2").arg(QString::fromStdString(spec.symbol), inputValueText(*e, &spec, lang));
            if (e->basis.kind != Basis::Kind::None) {
                out += QStringLiteral("   [") + basisText(*e, lang) + QLatin1Char(']');
            }
            out += QLatin1Char('\n');
        }
        if (!outcome.ok()) {
            out += pick(lang, "   no result: %1\n", "   无结果：%1\n")
                       .arg(messageText(*outcome.result.nominal.error, &form, lang));
            continue;
        }
        for (std::size_t k = 0; k < form.outputs.size(); ++k) {
            const auto& spec = form.outputs[k];
            const auto value = outcome.result.nominal.output(static_cast<int>(k));
            const QString unit = spec.unit.empty() ? QString() : QLatin1Char(' ') + unitText(spec.unit);
            out += QStringLiteral("   → %1 = %2%3").arg(QString::fromStdString(spec.symbol),
                                                        value ? roundedResult(*value, spec.unit) : QStringLiteral("—"), unit);
            if (outcome.result.hasBands() && k < outcome.result.bands.size() && outcome.result.bands[k]) {
                out += QStringLiteral("  [%1, %2]").arg(roundedResult(outcome.result.bands[k]->min, spec.unit),
                                                         roundedResult(outcome.result.bands[k]->max, spec.unit));
            }
            out += QLatin1Char('\n');
        }
        for (const auto& w : outcome.result.nominal.warnings) {
            out += QStringLiteral("   ! ") + messageText(w, &form, lang) + QLatin1Char('\n');
        }
    }
    out += QLatin1Char('\n') + QStringLiteral("SHA-256: ") + canonicalSha256(c) + QLatin1Char('\n');
    return out;
}

} // namespace crashspeed::casefile
