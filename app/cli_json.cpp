#include "cli_json.h"

#include "annex_b.h"
#include "errata.h"
#include "registry.h"

#include <cmath>
#include <cstdio>

namespace crashspeed::cli {

QString qs(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QString qs(const char* text) { return text == nullptr ? QString() : QString::fromUtf8(text); }

std::string oneLine(std::string_view text) {
    QString s = qs(text);  // invalid UTF-8 becomes U+FFFD
    for (QChar& c : s) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7F) {
            c = QLatin1Char(' ');
        }
    }
    const QByteArray utf8 = s.toUtf8();
    return std::string(utf8.constData(), static_cast<std::size_t>(utf8.size()));
}

namespace {

// A finite double as a JSON number; anything else as null (and noted).
QJsonValue number(double value, bool* nonFinite = nullptr) {
    if (!std::isfinite(value)) {
        if (nonFinite != nullptr) {
            *nonFinite = true;
        }
        return QJsonValue(QJsonValue::Null);
    }
    return QJsonValue(value == 0 ? 0.0 : value);
}

QJsonValue stringOrNull(std::string_view text) {
    return text.empty() ? QJsonValue(QJsonValue::Null) : QJsonValue(qs(text));
}

// A JSON array with toJson(item) for every item of a list.
template <typename List, typename ToJson>
QJsonArray arrayOf(const List& list, ToJson toJson) {
    QJsonArray out;
    for (const auto& item : list) {
        out.append(toJson(item));
    }
    return out;
}

QJsonArray stringArray(const auto& list) {
    return arrayOf(list, [](const auto& text) { return qs(text); });
}

// The fields an input and an output share (INTERFACE.md "list").
template <typename Spec>
QJsonObject quantityJson(const Spec& spec) {
    return QJsonObject{{"id", qs(spec.id)},     {"symbol", qs(spec.symbol)},
                       {"unit", qs(spec.unit)}, {"name", qs(spec.name)},
                       {"description", qs(spec.description)}, {"section", qs(spec.section)}};
}

QString choiceId(const InputSpec& input, double index) {
    if (!std::isfinite(index) || index < 0 || index >= static_cast<double>(input.choices.size())) {
        return QString();
    }
    return qs(input.choices[static_cast<std::size_t>(index)].id);
}

QJsonObject inputSpecJson(const InputSpec& input) {
    QJsonObject o = quantityJson(input);
    o["used"] = input.used;
    if (!input.source.empty()) {
        o["source"] = qs(input.source);
    }
    if (!input.annexTable.empty()) {
        o["annex_table"] = qs(input.annexTable);
    }
    if (input.isChoice()) {
        o["default"] = choiceId(input, input.defaultValue);
        o["min"] = QJsonValue(QJsonValue::Null);
        o["max"] = QJsonValue(QJsonValue::Null);
        o["choices"] = arrayOf(input.choices, [](const Choice& choice) { return qs(choice.id); });
        o["choice_labels"] = arrayOf(input.choices, [](const Choice& choice) { return qs(choice.label); });
    } else {
        o["default"] = number(input.defaultValue);
        o["min"] = number(input.min);
        o["max"] = number(input.max);
        o["min_open"] = input.minOpen;
        o["max_open"] = input.maxOpen;
    }
    return o;
}

QJsonObject messageJson(const Message& m) {
    QJsonObject o;
    o["code"] = qs(m.code);
    o["parameter"] = stringOrNull(m.parameter);
    o["message"] = qs(oneLine(m.english()));
    return o;
}

QJsonValue cellJson(const std::optional<AnnexValue>& cell) {
    if (!cell) {
        return QJsonValue(QJsonValue::Null);
    }
    QJsonObject o;
    o["min"] = number(cell->min);
    o["max"] = number(cell->max);
    o["approximate"] = cell->approximate;
    return o;
}

} // namespace

QJsonObject formJson(const FormSpec& form) {
    QJsonObject o;
    o["id"] = qs(form.id);
    o["title"] = qs(form.title);
    o["title_zh"] = qs(form.titleZh);
    o["short_title"] = qs(form.shortTitle);
    o["short_title_zh"] = qs(form.shortTitleZh);
    o["reference"] = qs(form.reference);
    o["group"] = qs(form.group);
    o["formula"] = qs(form.formula);
    o["main_input"] = stringOrNull(form.mainInput);
    o["notes"] = stringArray(form.notes);
    // Each erratum that touches the form, with its text (issue #12), so that a
    // script can show what was corrected.
    o["errata"] = arrayOf(form.errata, [](const std::string& id) {
        QJsonObject e;
        e["id"] = qs(id);
        if (const Erratum* erratum = findErratum(id)) {
            e["text"] = qs(std::string(erratum->where) + ": printed " + erratum->printed + "; used: " + erratum->applied);
            e["where"] = qs(erratum->where);
            e["printed"] = qs(erratum->printed);
            e["applied"] = qs(erratum->applied);
        } else {
            e["text"] = QJsonValue(QJsonValue::Null);
        }
        return e;
    });
    o["inputs"] = arrayOf(form.inputs, inputSpecJson);
    o["outputs"] = arrayOf(form.outputs, quantityJson<OutputSpec>);
    return o;
}

QJsonArray formsJson() { return arrayOf(forms(), formJson); }

QJsonArray tablesJson() {
    return arrayOf(annexTables(), [](const AnnexTable& table) {
        QJsonObject t;
        t["id"] = qs(table.id);
        t["title"] = qs(table.title);
        t["title_zh"] = qs(table.titleZh);
        t["quantity"] = qs(table.quantity);
        t["columns"] = arrayOf(table.columns, [](const auto& column) {
            return QJsonObject{{"label", qs(column.label)}, {"label_zh", qs(column.labelZh)}};
        });
        t["rows"] = arrayOf(table.rows, [](const auto& row) {
            QJsonObject r;
            r["group"] = qs(row.group);
            r["group_zh"] = qs(row.groupZh);
            r["label"] = qs(row.label);
            r["label_zh"] = qs(row.labelZh);
            r["cells"] = arrayOf(row.cells, cellJson);
            return r;
        });
        t["notes"] = stringArray(table.notes);
        t["notes_zh"] = stringArray(table.notesZh);
        return t;
    });
}

QJsonObject evalJson(const FormSpec& form, const std::vector<InputValue>& values,
                     const BandedResult& result, bool withSteps) {
    bool nonFinite = false;
    QJsonObject o;
    o["form"] = qs(form.id);

    QJsonObject inputs;
    for (std::size_t i = 0; i < form.inputs.size() && i < values.size(); ++i) {
        const InputSpec& spec = form.inputs[i];
        const InputValue& v = values[i];
        QJsonObject in;
        if (spec.isChoice()) {
            in["value"] = choiceId(spec, v.value);
        } else {
            in["value"] = number(v.value, &nonFinite);
            if (v.ranged()) {
                in["min"] = number(*v.lo, &nonFinite);
                in["max"] = number(*v.hi, &nonFinite);
            }
        }
        in["unit"] = qs(spec.unit);
        inputs[qs(spec.id)] = in;
    }
    o["inputs"] = inputs;

    const EvalResult& r = result.nominal;
    QJsonObject outputs;
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        const int index = static_cast<int>(k);
        QJsonObject out;
        const auto value = r.output(index);
        out["value"] = value ? number(*value, &nonFinite) : QJsonValue(QJsonValue::Null);
        out["unit"] = qs(form.outputs[k].unit);
        if (result.hasBands()) {
            const auto& band = k < result.bands.size() ? result.bands[k] : std::nullopt;
            out["min"] = band ? number(band->min, &nonFinite) : QJsonValue(QJsonValue::Null);
            out["max"] = band ? number(band->max, &nonFinite) : QJsonValue(QJsonValue::Null);
        }
        outputs[qs(form.outputs[k].id)] = out;
    }
    o["outputs"] = outputs;

    if (withSteps) {
        o["steps"] = arrayOf(r.steps, [&nonFinite](const Step& step) {
            QJsonObject s;
            s["symbol"] = qs(step.symbol);
            s["name"] = qs(step.name);
            s["value"] = number(step.value, &nonFinite);
            s["unit"] = qs(step.unit);
            if (step.isRoot()) {
                // A root of (39), (43) or (45): what the results do with it, and why.
                s["root"] = qs(step.status.code);
                s["status"] = qs(step.status.english());
            }
            return s;
        });
    }
    QJsonArray warnings = arrayOf(r.warnings, messageJson);
    if (nonFinite) {
        // Defensive only: the core never returns a non-finite value.
        warnings.append(messageJson(makeMessage(
            "non-finite", "", "A non-finite value was replaced by null: do not rely on this result")));
    }
    o["warnings"] = warnings;

    if (result.hasBands()) {
        QJsonObject search;
        search["samples"] = result.samples;
        search["failed_samples"] = result.failedSamples;
        o["band_search"] = search;
    }
    return o;
}

void addDerivation(const FormSpec& form, const Derivation& derivation, QJsonObject& document) {
    if (form.derive == nullptr) {
        document["derivation"] = QJsonValue(QJsonValue::Null);
        QJsonArray warnings = document["warnings"].toArray();
        warnings.append(messageJson(makeMessage("no-derivation", "", "%1 has no derivation yet", {form.id})));
        document["warnings"] = warnings;
        return;
    }
    const QJsonValue null(QJsonValue::Null);
    document["derivation"] = arrayOf(derivation.cells, [&](const DerivationCell& cell) {
        return QJsonObject{{"id", qs(cell.id)},
                           {"symbol", qs(cell.symbol)},
                           {"unit", qs(cell.unit)},
                           {"value", cell.value ? number(*cell.value) : null},
                           {"expr", cell.isInput() ? null : QJsonValue(qs(derivation.exprText(cell)))},
                           {"tex", cell.isInput() ? null : QJsonValue(qs(derivation.tex(cell)))},
                           {"name", qs(cell.name)},
                           {"source", qs(cell.source)}};
    });
    document["derivation_choices"] = arrayOf(derivation.choices, [](const DerivationChoice& choice) {
        return QJsonObject{{"input", qs(choice.input)}, {"choice", qs(choice.choice)}, {"reason", qs(choice.reason)}};
    });
}

QJsonObject errorJson(std::string_view formId, const Message& error) {
    QJsonObject o;
    o["form"] = stringOrNull(formId);
    o["error"] = messageJson(error);
    return o;
}

bool printJson(const QJsonDocument& document) {
    const QByteArray text = document.toJson(QJsonDocument::Indented);
    const bool ok = std::fwrite(text.constData(), 1, static_cast<std::size_t>(text.size()), stdout) ==
                    static_cast<std::size_t>(text.size());
    return std::fflush(stdout) == 0 && ok;
}

} // namespace crashspeed::cli
