// The case file: model -> JSON (file and canonical content), and the
// validating reader JSON -> model (docs/case-format.md).
#include "casefile/case_json.h"

#include "casefile/attachment_rule.h"

#include "casefile/case_eval.h"
#include "casefile/case_text.h"

#include "annex_b.h"
#include "registry.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QStringDecoder>
#include <QTimeZone>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crashspeed::casefile {

QByteArray prettyJson(const QJsonValue& value);  // json_text.cpp

namespace {

struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};

QString qs(const std::string& s) { return QString::fromStdString(s); }

// ---- Model -> JSON ----------------------------------------------------------------

QJsonObject basisJson(const Basis& b) {
    QJsonObject o;
    o[QStringLiteral("kind")] = basisKindId(b.kind);
    switch (b.kind) {
    case Basis::Kind::None: break;
    case Basis::Kind::Text: o[QStringLiteral("text")] = b.text; break;
    case Basis::Kind::Measured: o[QStringLiteral("note")] = b.text; break;
    case Basis::Kind::Annex:
        o[QStringLiteral("table")] = b.table;
        o[QStringLiteral("row")] = b.row;
        o[QStringLiteral("column")] = b.column;
        break;
    }
    return o;
}

QJsonObject inputJson(const InputEntry& e) {
    QJsonObject o;
    switch (e.kind) {
    case InputEntry::Kind::Value: o[QStringLiteral("value")] = e.value; break;
    case InputEntry::Kind::Range:
        o[QStringLiteral("min")] = e.min;
        o[QStringLiteral("max")] = e.max;
        break;
    case InputEntry::Kind::Choice: o[QStringLiteral("choice")] = e.choice; break;
    }
    if (e.basis.kind != Basis::Kind::None) {
        o[QStringLiteral("basis")] = basisJson(e.basis);
    }
    return o;
}

QJsonValue optionalNumber(const std::optional<double>& v) {
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

QJsonObject recordedJson(const RecordedResults& r) {
    QJsonObject o;
    o[QStringLiteral("version")] = r.version;
    o[QStringLiteral("commit")] = r.commit;
    QJsonObject outputs;
    for (const auto& out : r.outputs) {
        QJsonObject v;
        v[QStringLiteral("value")] = optionalNumber(out.value);
        if (out.min && out.max) {
            v[QStringLiteral("min")] = *out.min;
            v[QStringLiteral("max")] = *out.max;
        }
        outputs[out.id] = v;
    }
    o[QStringLiteral("outputs")] = outputs;
    if (!r.errorCode.isEmpty()) {
        QJsonObject e;
        e[QStringLiteral("code")] = r.errorCode;
        e[QStringLiteral("message")] = r.errorMessage;
        o[QStringLiteral("error")] = e;
    }
    return o;
}

QJsonObject uncertaintyJson(const Uncertainty& u) {
    QJsonObject o;
    o[QStringLiteral("samples")] = u.samples;
    o[QStringLiteral("seed")] = u.seed;
    QJsonArray percentiles;
    for (double p : u.percentiles) {
        percentiles.append(p);
    }
    o[QStringLiteral("percentiles")] = percentiles;
    QJsonObject inputs;
    for (const auto& in : u.inputs) {
        QJsonObject d;
        d[QStringLiteral("distribution")] = distributionId(in.kind);
        switch (in.kind) {
        case Distribution::Kind::Fixed: break;  // never kept (validateCase)
        case Distribution::Kind::Uniform:
            d[QStringLiteral("min")] = in.a;
            d[QStringLiteral("max")] = in.b;
            break;
        case Distribution::Kind::Normal:
            d[QStringLiteral("mean")] = in.a;
            d[QStringLiteral("sd")] = in.b;
            break;
        case Distribution::Kind::Triangular:
            d[QStringLiteral("min")] = in.a;
            d[QStringLiteral("mode")] = in.b;
            d[QStringLiteral("max")] = in.c;
            break;
        }
        inputs[in.parameter] = d;
    }
    o[QStringLiteral("inputs")] = inputs;
    QJsonArray correlations;
    for (const auto& c : u.correlations) {
        QJsonObject x;
        x[QStringLiteral("first")] = c.first;
        x[QStringLiteral("second")] = c.second;
        x[QStringLiteral("r")] = c.r;
        correlations.append(x);
    }
    o[QStringLiteral("correlations")] = correlations;
    return o;
}

QJsonObject metadataJson(const Metadata& m) {
    QJsonObject o;
    o[QStringLiteral("case_number")] = m.caseNumber;
    o[QStringLiteral("commissioning_party")] = m.commissioningParty;
    o[QStringLiteral("accepted")] = m.accepted.isValid() ? m.accepted.toString(Qt::ISODate) : QString();
    o[QStringLiteral("institution")] = m.institution;
    QJsonArray examiners;
    for (const auto& e : m.examiners) {
        QJsonObject x;
        x[QStringLiteral("name")] = e.name;
        x[QStringLiteral("certificate")] = e.certificate;
        examiners.append(x);
    }
    o[QStringLiteral("examiners")] = examiners;
    o[QStringLiteral("summary")] = m.summary;
    o[QStringLiteral("materials")] = m.materials;
    o[QStringLiteral("vehicle_data")] = m.vehicleData;
    o[QStringLiteral("damage")] = m.damage;
    o[QStringLiteral("opinion")] = m.opinion;
    o[QStringLiteral("notes")] = m.notes;
    return o;
}

// The case without hash-irrelevant fields; recorded results only when given.
QJsonObject caseJson(const Case& c, const std::vector<RecordedResults>* recorded) {
    QJsonObject root;
    root[QStringLiteral("format")] = QString::fromLatin1(kFormatName);
    root[QStringLiteral("version")] = formatVersionFor(c);
    root[QStringLiteral("metadata")] = metadataJson(c.metadata);
    QJsonArray calculations;
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        const Calculation& calc = c.calculations[i];
        QJsonObject o;
        o[QStringLiteral("form")] = calc.formId;
        o[QStringLiteral("label")] = calc.label;
        o[QStringLiteral("notes")] = calc.notes;
        QJsonObject inputs;
        for (const auto& e : calc.inputs) {
            inputs[e.parameter] = inputJson(e);
        }
        o[QStringLiteral("inputs")] = inputs;
        if (calc.uncertainty) {
            o[QStringLiteral("uncertainty")] = uncertaintyJson(*calc.uncertainty);
        }
        if (recorded != nullptr && i < recorded->size()) {
            o[QStringLiteral("recorded")] = recordedJson((*recorded)[i]);
        }
        calculations.append(o);
    }
    root[QStringLiteral("calculations")] = calculations;
    QJsonArray attachments;
    for (const auto& a : c.attachments) {
        QJsonObject o;
        o[QStringLiteral("name")] = a.name;
        o[QStringLiteral("role")] = roleId(a.role);
        o[QStringLiteral("mime")] = a.mimeType;
        o[QStringLiteral("description")] = a.description;
        o[QStringLiteral("data")] = QString::fromLatin1(a.data.toBase64());
        attachments.append(o);
    }
    root[QStringLiteral("attachments")] = attachments;
    return root;
}

QString savedText(const QDateTime& t) { return t.toUTC().toString(Qt::ISODate); }

// ---- Errors --------------------------------------------------------------------------

struct Failure {
    CaseError error;
};

QString escapePointer(QString key) {
    key.replace(QLatin1Char('~'), QStringLiteral("~0"));
    key.replace(QLatin1Char('/'), QStringLiteral("~1"));
    return key;
}

// A location in the document: the JSON pointer and its human description.
struct Loc {
    QString pointer;
    QString where;

    Loc child(const QString& key, const QString& human) const {
        return {pointer + QLatin1Char('/') + escapePointer(key),
                where.isEmpty() ? human : (human.isEmpty() ? where : where + QStringLiteral(", ") + human)};
    }
    Loc field(const QString& key) const { return child(key, Text::tr("field \"%1\"").arg(key)); }
    // An element of an array: its description replaces the array's.
    Loc item(int index, const QString& human) const {
        return {pointer + QLatin1Char('/') + QString::number(index), human};
    }
    [[noreturn]] void fail(const QString& what) const { throw Failure{CaseError{pointer, where, what}}; }
};

QString shortQuote(const QString& s) {
    QString t = s.left(40);
    for (QChar& ch : t) {
        if (ch.unicode() < 0x20) {
            ch = QLatin1Char(' ');
        }
    }
    return QLatin1Char('"') + t + (s.size() > 40 ? QStringLiteral("…\"") : QStringLiteral("\""));
}

QString found(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null: return Text::tr("found null");
    case QJsonValue::Bool: return Text::tr("found %1").arg(v.toBool() ? QStringLiteral("true") : QStringLiteral("false"));
    case QJsonValue::Double: return Text::tr("found the number %1").arg(QString::fromLatin1(jsonNumber(v.toDouble())));
    case QJsonValue::String: return Text::tr("found the text %1").arg(shortQuote(v.toString()));
    case QJsonValue::Array: return Text::tr("found an array");
    case QJsonValue::Object: return Text::tr("found an object");
    case QJsonValue::Undefined: return Text::tr("it is missing");
    }
    return {};
}

// ---- JSON -> model: typed accessors ---------------------------------------------------------

QJsonObject object(const QJsonValue& v, const Loc& loc) {
    if (!v.isObject()) {
        loc.fail(Text::tr("expected an object {…}, %1").arg(found(v)));
    }
    return v.toObject();
}

QJsonArray array(const QJsonValue& v, const Loc& loc, int maxItems) {
    if (!v.isArray()) {
        loc.fail(Text::tr("expected an array […], %1").arg(found(v)));
    }
    const QJsonArray a = v.toArray();
    if (a.size() > maxItems) {
        loc.fail(Text::tr("expected at most %1 items, found %2").arg(maxItems).arg(a.size()));
    }
    return a;
}

void checkText(const QString& s, const Loc& loc, int maxChars) {
    if (!QStringView(s).isValidUtf16()) {
        loc.fail(Text::tr("the text is not valid Unicode"));
    }
    if (s.size() > maxChars) {
        loc.fail(Text::tr("expected at most %1 characters, found %2").arg(maxChars).arg(s.size()));
    }
}

QString text(const QJsonValue& v, const Loc& loc, int maxChars) {
    if (!v.isString()) {
        loc.fail(Text::tr("expected a text \"…\", %1").arg(found(v)));
    }
    const QString s = v.toString();
    checkText(s, loc, maxChars);
    return s;
}

double number(const QJsonValue& v, const Loc& loc) {
    if (!v.isDouble()) {
        loc.fail(Text::tr("expected a number, %1").arg(found(v)));
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) {
        loc.fail(Text::tr("expected a finite number"));
    }
    return d;
}

int integer(const QJsonValue& v, const Loc& loc, int lo, int hi) {
    const double d = number(v, loc);
    if (d != std::floor(d) || d < lo || d > hi) {
        loc.fail(Text::tr("expected a whole number from %1 to %2, found %3")
                     .arg(lo)
                     .arg(hi)
                     .arg(QString::fromLatin1(jsonNumber(d))));
    }
    return static_cast<int>(d);
}

// Refuses unknown fields and requires the required ones.
void checkKeys(const QJsonObject& o, const Loc& loc, const QStringList& required,
               const QStringList& optional = {}) {
    for (const auto& key : o.keys()) {
        if (!required.contains(key) && !optional.contains(key)) {
            QStringList all = required + optional;
            all.sort();
            checkText(key, loc, limits::kMaxShortText);
            loc.fail(Text::tr("unknown field %1 (the fields here are: %2)")
                         .arg(shortQuote(key), all.join(QStringLiteral(", "))));
        }
    }
    for (const auto& key : required) {
        if (!o.contains(key)) {
            loc.fail(Text::tr("the required field \"%1\" is missing").arg(key));
        }
    }
}

// ---- JSON -> model: the parts ------------------------------------------------------------------

Basis readBasis(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    if (!o.contains(QStringLiteral("kind"))) {
        loc.fail(Text::tr("the required field \"kind\" is missing"));
    }
    const QString kind = text(o.value(QStringLiteral("kind")), loc.field(QStringLiteral("kind")), 20);
    if (kind == QLatin1String("text")) {
        checkKeys(o, loc, {QStringLiteral("kind"), QStringLiteral("text")});
        return Basis::fromText(text(o.value(QStringLiteral("text")), loc.field(QStringLiteral("text")), limits::kMaxLongText));
    }
    if (kind == QLatin1String("measured")) {
        checkKeys(o, loc, {QStringLiteral("kind")}, {QStringLiteral("note")});
        return Basis::measured(o.contains(QStringLiteral("note"))
                                   ? text(o.value(QStringLiteral("note")), loc.field(QStringLiteral("note")), limits::kMaxLongText)
                                   : QString());
    }
    if (kind == QLatin1String("annex")) {
        checkKeys(o, loc, {QStringLiteral("kind"), QStringLiteral("table"), QStringLiteral("row"), QStringLiteral("column")});
        return Basis::annex(text(o.value(QStringLiteral("table")), loc.field(QStringLiteral("table")), 20),
                            integer(o.value(QStringLiteral("row")), loc.field(QStringLiteral("row")), 0, 10000),
                            integer(o.value(QStringLiteral("column")), loc.field(QStringLiteral("column")), 0, 10000));
    }
    if (kind == QLatin1String("none")) {
        checkKeys(o, loc, {QStringLiteral("kind")});
        return Basis::none();
    }
    loc.field(QStringLiteral("kind")).fail(Text::tr("expected \"text\", \"annex\", \"measured\" or \"none\", found %1").arg(shortQuote(kind)));
}

InputEntry readInput(const QString& parameter, const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    InputEntry e;
    e.parameter = parameter;
    const bool hasValue = o.contains(QStringLiteral("value"));
    const bool hasMin = o.contains(QStringLiteral("min"));
    const bool hasMax = o.contains(QStringLiteral("max"));
    const bool hasChoice = o.contains(QStringLiteral("choice"));
    const int shapes = int(hasValue) + int(hasMin || hasMax) + int(hasChoice);
    if (shapes != 1) {
        loc.fail(shapes == 0 ? Text::tr("expected {\"value\": n}, {\"min\": a, \"max\": b} or {\"choice\": \"id\"}; none of them is given")
                             : Text::tr("expected only one of \"value\", \"min\"/\"max\" and \"choice\""));
    }
    if (hasValue) {
        checkKeys(o, loc, {QStringLiteral("value")}, {QStringLiteral("basis")});
        e.kind = InputEntry::Kind::Value;
        e.value = number(o.value(QStringLiteral("value")), loc.field(QStringLiteral("value")));
    } else if (hasChoice) {
        checkKeys(o, loc, {QStringLiteral("choice")}, {QStringLiteral("basis")});
        e.kind = InputEntry::Kind::Choice;
        e.choice = text(o.value(QStringLiteral("choice")), loc.field(QStringLiteral("choice")), limits::kMaxShortText);
    } else {
        checkKeys(o, loc, {QStringLiteral("min"), QStringLiteral("max")}, {QStringLiteral("basis")});
        e.kind = InputEntry::Kind::Range;
        e.min = number(o.value(QStringLiteral("min")), loc.field(QStringLiteral("min")));
        e.max = number(o.value(QStringLiteral("max")), loc.field(QStringLiteral("max")));
    }
    if (o.contains(QStringLiteral("basis"))) {
        e.basis = readBasis(o.value(QStringLiteral("basis")), loc.child(QStringLiteral("basis"), Text::tr("basis")));
    }
    return e;
}

std::optional<double> optionalNumberAt(const QJsonObject& o, const QString& key, const Loc& loc) {
    const QJsonValue v = o.value(key);
    if (v.isNull()) {
        return std::nullopt;
    }
    return number(v, loc.field(key));
}

RecordedResults readRecorded(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    checkKeys(o, loc, {QStringLiteral("version"), QStringLiteral("commit"), QStringLiteral("outputs")},
              {QStringLiteral("error")});
    RecordedResults r;
    r.version = text(o.value(QStringLiteral("version")), loc.field(QStringLiteral("version")), limits::kMaxShortText);
    r.commit = text(o.value(QStringLiteral("commit")), loc.field(QStringLiteral("commit")), limits::kMaxShortText);
    const Loc outLoc = loc.child(QStringLiteral("outputs"), QString());
    const QJsonObject outputs = object(o.value(QStringLiteral("outputs")), outLoc);
    if (outputs.size() > kMaxOutputs * 4) {
        outLoc.fail(Text::tr("expected at most %1 outputs, found %2").arg(kMaxOutputs * 4).arg(outputs.size()));
    }
    for (auto it = outputs.begin(); it != outputs.end(); ++it) {
        checkText(it.key(), outLoc, limits::kMaxShortText);
        const Loc l = outLoc.child(it.key(), Text::tr("output %1").arg(it.key()));
        const QJsonObject out = object(it.value(), l);
        checkKeys(out, l, {QStringLiteral("value")}, {QStringLiteral("min"), QStringLiteral("max")});
        RecordedOutput ro;
        ro.id = it.key();
        ro.value = optionalNumberAt(out, QStringLiteral("value"), l);
        if (out.contains(QStringLiteral("min")) != out.contains(QStringLiteral("max"))) {
            l.fail(Text::tr("expected both \"min\" and \"max\", or neither"));
        }
        if (out.contains(QStringLiteral("min"))) {
            ro.min = optionalNumberAt(out, QStringLiteral("min"), l);
            ro.max = optionalNumberAt(out, QStringLiteral("max"), l);
        }
        r.outputs.push_back(ro);
    }
    if (o.contains(QStringLiteral("error"))) {
        const Loc l = loc.field(QStringLiteral("error"));
        const QJsonObject e = object(o.value(QStringLiteral("error")), l);
        checkKeys(e, l, {QStringLiteral("code"), QStringLiteral("message")});
        r.errorCode = text(e.value(QStringLiteral("code")), l.field(QStringLiteral("code")), limits::kMaxShortText);
        r.errorMessage = text(e.value(QStringLiteral("message")), l.field(QStringLiteral("message")), limits::kMaxLongText);
        if (r.errorCode.isEmpty()) {
            l.field(QStringLiteral("code")).fail(Text::tr("expected a non-empty error code"));
        }
    }
    return r;
}

// The set-up's types and fields; what they mean is checked by validateCase.
Uncertainty readUncertainty(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    checkKeys(o, loc, {QStringLiteral("samples"), QStringLiteral("seed"), QStringLiteral("percentiles"), QStringLiteral("inputs")},
              {QStringLiteral("correlations")});
    Uncertainty u;
    u.samples = integer(o.value(QStringLiteral("samples")), loc.field(QStringLiteral("samples")), limits::kMinSamples,
                        limits::kMaxSamples);
    u.seed = integer(o.value(QStringLiteral("seed")), loc.field(QStringLiteral("seed")), 1, limits::kMaxSeed);
    const Loc pLoc = loc.field(QStringLiteral("percentiles"));
    const QJsonArray percentiles = array(o.value(QStringLiteral("percentiles")), pLoc, limits::kMaxPercentiles);
    u.percentiles.clear();
    for (int k = 0; k < percentiles.size(); ++k) {
        u.percentiles.push_back(number(percentiles.at(k), pLoc.item(k, pLoc.where)));
    }
    const Loc inLoc = loc.child(QStringLiteral("inputs"), QString());
    const QJsonObject inputs = object(o.value(QStringLiteral("inputs")), inLoc);
    constexpr int kMaxUncertainInputs = 64;
    if (inputs.size() > kMaxUncertainInputs) {
        inLoc.fail(Text::tr("expected at most %1 inputs, found %2").arg(kMaxUncertainInputs).arg(inputs.size()));
    }
    for (auto it = inputs.begin(); it != inputs.end(); ++it) {
        checkText(it.key(), inLoc, limits::kMaxShortText);
        const Loc l = inLoc.child(it.key(), Text::tr("input %1").arg(it.key()));
        const QJsonObject d = object(it.value(), l);
        if (!d.contains(QStringLiteral("distribution"))) {
            l.fail(Text::tr("the required field \"distribution\" is missing"));
        }
        const Loc kLoc = l.field(QStringLiteral("distribution"));
        const QString kind = text(d.value(QStringLiteral("distribution")), kLoc, 20);
        UncertainInput in;
        in.parameter = it.key();
        const auto at = [&](const char* key) {
            const QString k = QString::fromLatin1(key);
            return number(d.value(k), l.field(k));
        };
        const QString dist = QStringLiteral("distribution");
        if (kind == distributionId(Distribution::Kind::Uniform)) {
            checkKeys(d, l, {dist, QStringLiteral("min"), QStringLiteral("max")});
            in = {in.parameter, Distribution::Kind::Uniform, at("min"), at("max"), 0};
        } else if (kind == distributionId(Distribution::Kind::Normal)) {
            checkKeys(d, l, {dist, QStringLiteral("mean"), QStringLiteral("sd")});
            in = {in.parameter, Distribution::Kind::Normal, at("mean"), at("sd"), 0};
        } else if (kind == distributionId(Distribution::Kind::Triangular)) {
            checkKeys(d, l, {dist, QStringLiteral("min"), QStringLiteral("mode"), QStringLiteral("max")});
            in = {in.parameter, Distribution::Kind::Triangular, at("min"), at("mode"), at("max")};
        } else {
            kLoc.fail(Text::tr("expected \"uniform\", \"normal\" or \"triangular\" (an input that is not listed is fixed), found %1")
                          .arg(shortQuote(kind)));
        }
        u.inputs.push_back(in);
    }
    if (o.contains(QStringLiteral("correlations"))) {
        const Loc cLoc = loc.field(QStringLiteral("correlations"));
        const QJsonArray correlations = array(o.value(QStringLiteral("correlations")), cLoc, limits::kMaxCorrelations);
        for (int k = 0; k < correlations.size(); ++k) {
            const Loc l = cLoc.item(k, Text::tr("%1, correlation %2").arg(loc.where).arg(k + 1));
            const QJsonObject x = object(correlations.at(k), l);
            checkKeys(x, l, {QStringLiteral("first"), QStringLiteral("second"), QStringLiteral("r")});
            u.correlations.push_back({text(x.value(QStringLiteral("first")), l.field(QStringLiteral("first")), limits::kMaxShortText),
                                      text(x.value(QStringLiteral("second")), l.field(QStringLiteral("second")), limits::kMaxShortText),
                                      number(x.value(QStringLiteral("r")), l.field(QStringLiteral("r")))});
        }
    }
    return u;
}

Calculation readCalculation(const QJsonValue& v, const Loc& at, int version) {
    Loc loc = at;
    const QJsonObject o = object(v, loc);
    if (o.value(QStringLiteral("form")).isString()) {
        // Name the form in every message about this calculation.
        loc.where += QStringLiteral(" (%1)").arg(o.value(QStringLiteral("form")).toString().left(40));
    }
    checkKeys(o, loc, {QStringLiteral("form"), QStringLiteral("inputs")},
              {QStringLiteral("label"), QStringLiteral("notes"), QStringLiteral("recorded"), QStringLiteral("uncertainty")});
    Calculation c;
    const Loc formLoc = loc.field(QStringLiteral("form"));
    c.formId = text(o.value(QStringLiteral("form")), formLoc, limits::kMaxShortText);
    const FormSpec* form = findForm(c.formId.toStdString());
    if (form == nullptr) {
        QStringList ids;
        for (const auto& f : forms()) {
            ids << qs(f.id);
        }
        formLoc.fail(Text::tr("unknown form %1 (the forms are: %2)").arg(shortQuote(c.formId), ids.join(QStringLiteral(", "))));
    }
    if (o.contains(QStringLiteral("label"))) {
        c.label = text(o.value(QStringLiteral("label")), loc.field(QStringLiteral("label")), limits::kMaxShortText);
    }
    if (o.contains(QStringLiteral("notes"))) {
        c.notes = text(o.value(QStringLiteral("notes")), loc.field(QStringLiteral("notes")), limits::kMaxLongText);
    }
    const Loc inLoc = loc.child(QStringLiteral("inputs"), QString());
    const QJsonObject inputs = object(o.value(QStringLiteral("inputs")), inLoc);
    for (const auto& key : inputs.keys()) {
        checkText(key, inLoc, limits::kMaxShortText);
        if (form->inputIndex(key.toStdString()) < 0) {
            QStringList ids;
            for (const auto& spec : form->inputs) {
                ids << qs(spec.id);
            }
            inLoc.fail(Text::tr("unknown parameter %1 of form %2 (its parameters are: %3)")
                           .arg(shortQuote(key), c.formId, ids.join(QStringLiteral(", "))));
        }
    }
    // In the form's order; every parameter must be given.
    for (const auto& spec : form->inputs) {
        const QString id = qs(spec.id);
        if (!inputs.contains(id)) {
            inLoc.fail(Text::tr("the input \"%1\" (%2) is missing: a case file gives every input of the form")
                           .arg(id, QString::fromUtf8(spec.name)));
        }
        c.inputs.push_back(readInput(id, inputs.value(id), inLoc.child(id, Text::tr("input %1").arg(id))));
    }
    if (o.contains(QStringLiteral("uncertainty"))) {
        const Loc l = loc.child(QStringLiteral("uncertainty"), Text::tr("uncertainty set-up"));
        if (version < 2) {
            l.fail(Text::tr("an uncertainty set-up needs format version 2 (this file says version %1)").arg(version));
        }
        c.uncertainty = readUncertainty(o.value(QStringLiteral("uncertainty")), l);
        // A JSON object has no order: the set-up lists its inputs in the form's.
        std::stable_sort(c.uncertainty->inputs.begin(), c.uncertainty->inputs.end(),
                         [form](const UncertainInput& a, const UncertainInput& b) {
                             return form->inputIndex(a.parameter.toStdString()) < form->inputIndex(b.parameter.toStdString());
                         });
    }
    if (o.contains(QStringLiteral("recorded"))) {
        c.recorded = readRecorded(o.value(QStringLiteral("recorded")),
                                  loc.child(QStringLiteral("recorded"), Text::tr("recorded results")));
    }
    return c;
}

Metadata readMetadata(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    checkKeys(o, loc,
              {QStringLiteral("case_number"), QStringLiteral("commissioning_party"), QStringLiteral("accepted"),
               QStringLiteral("institution"), QStringLiteral("examiners"), QStringLiteral("summary"),
               QStringLiteral("materials"), QStringLiteral("vehicle_data"), QStringLiteral("damage"),
               QStringLiteral("opinion"), QStringLiteral("notes")});
    Metadata m;
    const auto shortText = [&](const char* key) {
        const QString k = QString::fromLatin1(key);
        return text(o.value(k), loc.field(k), limits::kMaxShortText);
    };
    const auto longText = [&](const char* key) {
        const QString k = QString::fromLatin1(key);
        return text(o.value(k), loc.field(k), limits::kMaxLongText);
    };
    m.caseNumber = shortText("case_number");
    m.commissioningParty = shortText("commissioning_party");
    m.institution = shortText("institution");
    const Loc dateLoc = loc.field(QStringLiteral("accepted"));
    const QString date = text(o.value(QStringLiteral("accepted")), dateLoc, 20);
    if (!date.isEmpty()) {
        m.accepted = QDate::fromString(date, Qt::ISODate);
        if (!m.accepted.isValid() || m.accepted.toString(Qt::ISODate) != date) {
            dateLoc.fail(Text::tr("expected a date YYYY-MM-DD (or \"\"), found %1").arg(shortQuote(date)));
        }
    }
    const Loc exLoc = loc.field(QStringLiteral("examiners"));
    const QJsonArray examiners = array(o.value(QStringLiteral("examiners")), exLoc, limits::kMaxExaminers);
    for (int i = 0; i < examiners.size(); ++i) {
        const Loc l = exLoc.item(i, Text::tr("metadata, examiner %1").arg(i + 1));
        const QJsonObject x = object(examiners.at(i), l);
        checkKeys(x, l, {QStringLiteral("name")}, {QStringLiteral("certificate")});
        Examiner e;
        e.name = text(x.value(QStringLiteral("name")), l.field(QStringLiteral("name")), limits::kMaxShortText);
        if (x.contains(QStringLiteral("certificate"))) {
            e.certificate = text(x.value(QStringLiteral("certificate")), l.field(QStringLiteral("certificate")), limits::kMaxShortText);
        }
        m.examiners.push_back(e);
    }
    m.summary = longText("summary");
    m.materials = longText("materials");
    m.vehicleData = longText("vehicle_data");
    m.damage = longText("damage");
    m.opinion = longText("opinion");
    m.notes = longText("notes");
    return m;
}

Attachment readAttachment(const QJsonValue& v, const Loc& at) {
    Loc loc = at;
    const QJsonObject o = object(v, loc);
    if (o.value(QStringLiteral("name")).isString()) {
        loc.where += QStringLiteral(" (%1)").arg(shortQuote(o.value(QStringLiteral("name")).toString()));
    }
    checkKeys(o, loc, {QStringLiteral("name"), QStringLiteral("role"), QStringLiteral("mime"), QStringLiteral("data")},
              {QStringLiteral("description")});
    Attachment a;
    a.name = text(o.value(QStringLiteral("name")), loc.field(QStringLiteral("name")), limits::kMaxShortText);
    const Loc roleLoc = loc.field(QStringLiteral("role"));
    const QString role = text(o.value(QStringLiteral("role")), roleLoc, 40);
    if (role == roleId(Attachment::Role::SceneDiagram)) {
        a.role = Attachment::Role::SceneDiagram;
    } else if (role == roleId(Attachment::Role::Supplementary)) {
        a.role = Attachment::Role::Supplementary;
    } else if (role == roleId(Attachment::Role::Other)) {
        a.role = Attachment::Role::Other;
    } else {
        roleLoc.fail(Text::tr("expected \"scene-diagram\", \"supplementary\" or \"other\", found %1").arg(shortQuote(role)));
    }
    a.mimeType = text(o.value(QStringLiteral("mime")), loc.field(QStringLiteral("mime")), 100);
    if (o.contains(QStringLiteral("description"))) {
        a.description = text(o.value(QStringLiteral("description")), loc.field(QStringLiteral("description")), limits::kMaxLongText);
    }
    const Loc dataLoc = loc.field(QStringLiteral("data"));
    const QString data = text(o.value(QStringLiteral("data")), dataLoc, static_cast<int>(limits::kMaxFileBytes));
    if (data.size() > (limits::kMaxAttachmentBytes + 2) / 3 * 4) {
        dataLoc.fail(Text::tr("the attachment is larger than %1 MiB").arg(limits::kMaxAttachmentBytes / (1024 * 1024)));
    }
    auto decoded = QByteArray::fromBase64Encoding(data.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded || decoded.decoded.toBase64() != data.toLatin1()) {
        dataLoc.fail(Text::tr("expected the data in base64 (RFC 4648, standard alphabet, padded, no line breaks)"));
    }
    a.data = decoded.decoded;
    return a;
}

// ---- The raw bytes: size, depth, duplicate keys ------------------------------------------------------

struct LineColumn {
    int line = 1;
    int column = 1;
};

LineColumn lineColumn(const QByteArray& bytes, qsizetype offset) {
    LineColumn lc;
    for (qsizetype i = 0; i < offset && i < bytes.size(); ++i) {
        if (bytes[i] == '\n') {
            ++lc.line;
            lc.column = 1;
        } else if ((static_cast<unsigned char>(bytes[i]) & 0xC0) != 0x80) {
            ++lc.column;
        }
    }
    return lc;
}

QString atOffset(const QByteArray& bytes, qsizetype offset) {
    const LineColumn lc = lineColumn(bytes, offset);
    return Text::tr("line %1, column %2").arg(lc.line).arg(lc.column);
}

// One pass over the text, before QJsonDocument sees it: the nesting depth
// (a deep document is refused here, not recursed into) and keys given twice
// in one object (QJsonDocument would silently keep the last one).
std::optional<CaseError> scanStructure(const QByteArray& bytes) {
    struct Level {
        bool isObject;
        bool expectKey;
        QSet<QByteArray> keys;
    };
    std::vector<Level> stack;
    bool inString = false;
    bool escaped = false;
    bool stringIsKey = false;
    qsizetype stringStart = 0;
    for (qsizetype i = 0; i < bytes.size(); ++i) {
        const char c = bytes[i];
        if (inString) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                inString = false;
                if (stringIsKey) {
                    QByteArray key = bytes.mid(stringStart, i - stringStart);
                    if (key.contains('\\')) {
                        const QJsonDocument d = QJsonDocument::fromJson("[\"" + key + "\"]");
                        key = d.array().at(0).toString().toUtf8();
                    }
                    if (stack.back().keys.contains(key)) {
                        return CaseError{QString(), atOffset(bytes, stringStart - 1),
                                         Text::tr("the field %1 is given twice in the same object")
                                             .arg(shortQuote(QString::fromUtf8(key)))};
                    }
                    stack.back().keys.insert(key);
                    stack.back().expectKey = false;
                }
            }
            continue;
        }
        switch (c) {
        case '"':
            inString = true;
            stringStart = i + 1;
            stringIsKey = !stack.empty() && stack.back().isObject && stack.back().expectKey;
            break;
        case '{':
        case '[':
            if (static_cast<int>(stack.size()) >= limits::kMaxDepth) {
                return CaseError{QString(), atOffset(bytes, i),
                                 Text::tr("the document is nested more than %1 levels deep").arg(limits::kMaxDepth)};
            }
            stack.push_back(Level{c == '{', c == '{', {}});
            break;
        case '}':
        case ']':
            if (!stack.empty()) {
                stack.pop_back();
            }
            break;
        case ',':
            if (!stack.empty() && stack.back().isObject) {
                stack.back().expectKey = true;
            }
            break;
        default: break;
        }
    }
    return std::nullopt;
}

QString parseErrorText(QJsonParseError::ParseError e) {
    switch (e) {
    case QJsonParseError::UnterminatedObject: return Text::tr("an object is not closed with } (is the file truncated?)");
    case QJsonParseError::MissingNameSeparator: return Text::tr("expected : after a field name");
    case QJsonParseError::UnterminatedArray: return Text::tr("an array is not closed with ] (is the file truncated?)");
    case QJsonParseError::MissingValueSeparator: return Text::tr("expected , or a closing bracket");
    case QJsonParseError::IllegalValue: return Text::tr("expected a value (text, number, true, false, null, object or array)");
    case QJsonParseError::TerminationByNumber: return Text::tr("the file ends inside a number (is it truncated?)");
    case QJsonParseError::IllegalNumber: return Text::tr("not a valid finite number (NaN, Infinity and numbers beyond ±1.8e308 or below 2.2e-308 are not allowed)");
    case QJsonParseError::IllegalEscapeSequence: return Text::tr("invalid escape sequence in a text");
    case QJsonParseError::IllegalUTF8String: return Text::tr("the text is not valid UTF-8");
    case QJsonParseError::UnterminatedString: return Text::tr("a text is not closed with \" (is the file truncated?)");
    case QJsonParseError::MissingObject: return Text::tr("expected an object {…} (is the file empty?)");
    case QJsonParseError::DeepNesting: return Text::tr("the document is nested too deeply");
    case QJsonParseError::DocumentTooLarge: return Text::tr("the document is too large");
    case QJsonParseError::GarbageAtEnd: return Text::tr("unexpected text after the end of the document");
    case QJsonParseError::NoError: break;
    }
    return Text::tr("not valid JSON");
}

QString numberText(double x) { return QString::fromLatin1(jsonNumber(x)); }

// What an uncertainty set-up means: numeric inputs of the form, each once, in
// the form's order; parameters that make a distribution; correlations
// between two different listed normal inputs. Whether the parameters suit the
// input's valid range is the Monte Carlo run's to say (like an input value
// out of range, it is not a file error).
void validateUncertainty(const Uncertainty& u, const FormSpec& form, const Loc& loc) {
    if (u.samples < limits::kMinSamples || u.samples > limits::kMaxSamples) {
        loc.field(QStringLiteral("samples")).fail(Text::tr("expected a whole number from %1 to %2, found %3").arg(limits::kMinSamples).arg(limits::kMaxSamples).arg(u.samples));
    }
    if (u.seed < 1 || u.seed > limits::kMaxSeed) {
        loc.field(QStringLiteral("seed")).fail(Text::tr("expected a whole number from %1 to %2, found %3").arg(1).arg(limits::kMaxSeed).arg(u.seed));
    }
    if (const QString problem = percentilesProblem(u.percentiles); !problem.isEmpty()) {
        loc.field(QStringLiteral("percentiles")).fail(problem);
    }
    const Loc inLoc = loc.child(QStringLiteral("inputs"), QString());
    int previous = -1;
    for (const auto& in : u.inputs) {
        const Loc l = inLoc.child(in.parameter, Text::tr("input %1").arg(in.parameter.left(40)));
        const int index = form.inputIndex(in.parameter.toStdString());
        if (index < 0) {
            l.fail(Text::tr("unknown parameter %1 of form %2").arg(shortQuote(in.parameter), qs(form.id)));
        }
        const InputSpec& spec = form.inputs[static_cast<std::size_t>(index)];
        if (spec.isChoice() || !spec.used) {
            l.fail(spec.isChoice() ? Text::tr("a choice cannot be uncertain") : Text::tr("this form does not use the input"));
        }
        if (index <= previous) {
            l.fail(Text::tr("the inputs are given twice or out of the form's order"));
        }
        previous = index;
        if (!std::isfinite(in.a) || !std::isfinite(in.b) || !std::isfinite(in.c)) {
            l.fail(Text::tr("expected finite numbers"));
        }
        if (in.kind == Distribution::Kind::Fixed) {
            l.fail(Text::tr("a fixed input is not listed (it keeps its value)"));
        }
        if (const auto problem = shapeProblem(in.distribution(), spec.id)) {
            l.fail(messageText(*problem, &form));
        }
    }
    if (static_cast<int>(u.correlations.size()) > limits::kMaxCorrelations) {
        loc.field(QStringLiteral("correlations")).fail(Text::tr("expected at most %1 correlations, found %2").arg(limits::kMaxCorrelations).arg(u.correlations.size()));
    }
    QSet<QString> pairs;
    for (std::size_t k = 0; k < u.correlations.size(); ++k) {
        const UncertainCorrelation& c = u.correlations[k];
        const Loc l = loc.field(QStringLiteral("correlations")).item(static_cast<int>(k), Text::tr("%1, correlation %2").arg(loc.where).arg(k + 1));
        for (const QString* id : {&c.first, &c.second}) {
            const UncertainInput* in = u.input(*id);
            if (in == nullptr || in->kind != Distribution::Kind::Normal) {
                l.fail(Text::tr("%1 is not a normal input of the set-up: only normal inputs can be correlated").arg(shortQuote(*id)));
            }
        }
        if (c.first == c.second) {
            l.fail(Text::tr("an input cannot be correlated with itself"));
        }
        if (!std::isfinite(c.r) || c.r <= -1 || c.r >= 1) {
            l.field(QStringLiteral("r")).fail(Text::tr("expected a correlation strictly between −1 and 1, found %1").arg(numberText(c.r)));
        }
        const QString key = c.first < c.second ? c.first + QLatin1Char('/') + c.second : c.second + QLatin1Char('/') + c.first;
        if (pairs.contains(key)) {
            l.fail(Text::tr("the pair %1, %2 is given twice").arg(c.first, c.second));
        }
        pairs.insert(key);
    }
}

} // namespace

QString CaseError::text() const {
    return where.isEmpty() ? what : where + QStringLiteral(": ") + what;
}

// ---- Validation of the model --------------------------------------------------------------------------

CaseError validateCase(const Case& c) {
    try {
        const Loc root;
        const Loc meta = root.child(QStringLiteral("metadata"), Text::tr("metadata"));
        const Metadata& m = c.metadata;
        checkText(m.caseNumber, meta.field(QStringLiteral("case_number")), limits::kMaxShortText);
        checkText(m.commissioningParty, meta.field(QStringLiteral("commissioning_party")), limits::kMaxShortText);
        checkText(m.institution, meta.field(QStringLiteral("institution")), limits::kMaxShortText);
        for (const auto& [value, key] : {std::pair{&m.summary, "summary"}, {&m.materials, "materials"},
                                         {&m.vehicleData, "vehicle_data"}, {&m.damage, "damage"},
                                         {&m.opinion, "opinion"}, {&m.notes, "notes"}}) {
            checkText(*value, meta.field(QString::fromLatin1(key)), limits::kMaxLongText);
        }
        const Loc exLoc = meta.field(QStringLiteral("examiners"));
        if (static_cast<int>(m.examiners.size()) > limits::kMaxExaminers) {
            exLoc.fail(Text::tr("expected at most %1 examiners, found %2").arg(limits::kMaxExaminers).arg(m.examiners.size()));
        }
        for (std::size_t i = 0; i < m.examiners.size(); ++i) {
            const Loc l = exLoc.item(static_cast<int>(i), Text::tr("metadata, examiner %1").arg(i + 1));
            checkText(m.examiners[i].name, l.field(QStringLiteral("name")), limits::kMaxShortText);
            checkText(m.examiners[i].certificate, l.field(QStringLiteral("certificate")), limits::kMaxShortText);
            if (m.examiners[i].name.trimmed().isEmpty()) {
                l.field(QStringLiteral("name")).fail(Text::tr("expected the examiner's name"));
            }
        }

        const Loc calcs = root.child(QStringLiteral("calculations"), Text::tr("the list of calculations"));
        if (static_cast<int>(c.calculations.size()) > limits::kMaxCalculations) {
            calcs.fail(Text::tr("expected at most %1 calculations, found %2").arg(limits::kMaxCalculations).arg(c.calculations.size()));
        }
        for (std::size_t i = 0; i < c.calculations.size(); ++i) {
            const Calculation& calc = c.calculations[i];
            const Loc loc = calcs.item(static_cast<int>(i), Text::tr("calculation %1 (%2)").arg(i + 1).arg(calc.formId.left(40)));
            const FormSpec* form = findForm(calc.formId.toStdString());
            if (form == nullptr) {
                loc.field(QStringLiteral("form")).fail(Text::tr("unknown form %1").arg(shortQuote(calc.formId)));
            }
            checkText(calc.label, loc.field(QStringLiteral("label")), limits::kMaxShortText);
            checkText(calc.notes, loc.field(QStringLiteral("notes")), limits::kMaxLongText);
            const Loc inLoc = loc.child(QStringLiteral("inputs"), QString());
            QSet<QString> seen;
            for (const auto& e : calc.inputs) {
                const Loc l = inLoc.child(e.parameter, Text::tr("input %1").arg(e.parameter.left(40)));
                const int index = form->inputIndex(e.parameter.toStdString());
                if (index < 0) {
                    l.fail(Text::tr("unknown parameter %1 of form %2").arg(shortQuote(e.parameter), calc.formId));
                }
                if (seen.contains(e.parameter)) {
                    l.fail(Text::tr("the input is given twice"));
                }
                seen.insert(e.parameter);
                const InputSpec& spec = form->inputs[static_cast<std::size_t>(index)];
                if (spec.isChoice()) {
                    QStringList ids;
                    for (const auto& ch : spec.choices) {
                        ids << qs(ch.id);
                    }
                    if (e.kind != InputEntry::Kind::Choice) {
                        l.fail(Text::tr("expected a choice {\"choice\": …} (one of %1)").arg(ids.join(QStringLiteral(", "))));
                    }
                    if (spec.choiceIndex(e.choice.toStdString()) < 0) {
                        l.field(QStringLiteral("choice")).fail(Text::tr("unknown choice %1 (the choices are: %2)")
                                                                   .arg(shortQuote(e.choice), ids.join(QStringLiteral(", "))));
                    }
                } else if (e.kind == InputEntry::Kind::Choice) {
                    l.fail(Text::tr("expected a number {\"value\": n} or a range {\"min\": a, \"max\": b}, found a choice"));
                } else if (e.kind == InputEntry::Kind::Value) {
                    if (!std::isfinite(e.value)) {
                        l.field(QStringLiteral("value")).fail(Text::tr("expected a finite number"));
                    }
                } else {
                    if (!std::isfinite(e.min) || !std::isfinite(e.max)) {
                        l.fail(Text::tr("expected finite numbers for \"min\" and \"max\""));
                    }
                    if (e.min > e.max) {
                        l.fail(Text::tr("expected min ≤ max, found min %1 > max %2")
                                   .arg(QString::fromLatin1(jsonNumber(e.min)), QString::fromLatin1(jsonNumber(e.max))));
                    }
                }
                const Basis& b = e.basis;
                const Loc bl = l.child(QStringLiteral("basis"), Text::tr("basis"));
                checkText(b.text, bl, limits::kMaxLongText);
                if (b.kind == Basis::Kind::Text && b.text.trimmed().isEmpty()) {
                    bl.field(QStringLiteral("text")).fail(Text::tr("expected the basis as text (use kind \"none\" for no basis)"));
                }
                if (b.kind == Basis::Kind::Annex) {
                    const AnnexTable* table = findAnnexTable(b.table.toStdString());
                    if (table == nullptr) {
                        bl.field(QStringLiteral("table")).fail(Text::tr("unknown Annex B table %1 (the tables are B.1 to B.5)").arg(shortQuote(b.table)));
                    }
                    if (b.row < 0 || b.row >= static_cast<int>(table->rows.size())) {
                        bl.field(QStringLiteral("row")).fail(Text::tr("table %1 has rows 0 to %2, found %3").arg(b.table).arg(table->rows.size() - 1).arg(b.row));
                    }
                    if (b.column < 0 || b.column >= static_cast<int>(table->columns.size())) {
                        bl.field(QStringLiteral("column")).fail(Text::tr("table %1 has columns 0 to %2, found %3").arg(b.table).arg(table->columns.size() - 1).arg(b.column));
                    }
                    const auto& cells = table->rows[static_cast<std::size_t>(b.row)].cells;
                    if (static_cast<std::size_t>(b.column) >= cells.size() || !cells[static_cast<std::size_t>(b.column)]) {
                        bl.fail(Text::tr("table %1 has no value in row %2, column %3").arg(b.table).arg(b.row).arg(b.column));
                    }
                }
            }
            for (const auto& spec : form->inputs) {
                if (!seen.contains(qs(spec.id))) {
                    inLoc.fail(Text::tr("the input \"%1\" (%2) is missing: a case file gives every input of the form")
                                   .arg(qs(spec.id), QString::fromUtf8(spec.name)));
                }
            }
            if (calc.uncertainty) {
                validateUncertainty(*calc.uncertainty, *form, loc.child(QStringLiteral("uncertainty"), Text::tr("uncertainty set-up")));
            }
        }

        const Loc atts = root.child(QStringLiteral("attachments"), Text::tr("the list of attachments"));
        if (static_cast<int>(c.attachments.size()) > limits::kMaxAttachments) {
            atts.fail(Text::tr("expected at most %1 attachments, found %2").arg(limits::kMaxAttachments).arg(c.attachments.size()));
        }
        for (std::size_t i = 0; i < c.attachments.size(); ++i) {
            const Attachment& a = c.attachments[i];
            const Loc loc = atts.item(static_cast<int>(i), Text::tr("attachment %1 (%2)").arg(i + 1).arg(shortQuote(a.name)));
            // One rule with the dialog that adds attachments (attachment_rule.h).
            if (const QString why = attachmentNameProblem(a.name); !why.isEmpty()) {
                loc.field(QStringLiteral("name")).fail(why);
            }
            checkText(a.description, loc.field(QStringLiteral("description")), limits::kMaxLongText);
            if (const QString why = attachmentDataProblem(a.data, a.mimeType, a.role); !why.isEmpty()) {
                // The "mime" field is at fault for an unknown type or a scene
                // diagram that is no image; the data for the rest.
                const bool known = QStringList{QStringLiteral("image/png"), QStringLiteral("image/jpeg"), QStringLiteral("text/plain")}.contains(a.mimeType);
                const bool typeAtFault = !a.data.isEmpty() && a.data.size() <= limits::kMaxAttachmentBytes &&
                                         (!known || attachmentDataProblem(a.data, a.mimeType, Attachment::Role::Other).isEmpty());
                loc.field(typeAtFault ? QStringLiteral("mime") : QStringLiteral("data")).fail(why);
            }
        }
    } catch (const Failure& f) {
        return f.error;
    }
    return {};
}

// ---- Writing ------------------------------------------------------------------------------------------

QByteArray serializeCase(const Case& c, const WriterInfo& writer, const std::optional<RecoveryInfo>& recovery) {
    std::vector<RecordedResults> recorded;
    for (const auto& outcome : evaluateCase(c)) {
        recorded.push_back(recordResults(outcome, writer.version, writer.commit));
    }
    QJsonObject root = caseJson(c, &recorded);
    QJsonObject w;
    w[QStringLiteral("software")] = writer.software;
    w[QStringLiteral("version")] = writer.version;
    w[QStringLiteral("commit")] = writer.commit;
    if (writer.saved.isValid()) {
        w[QStringLiteral("saved")] = savedText(writer.saved);
    }
    root[QStringLiteral("written_by")] = w;
    if (recovery) {
        QJsonObject r;
        r[QStringLiteral("original_path")] = recovery->originalPath;
        root[QStringLiteral("recovery")] = r;
    }
    return prettyJson(root);
}

QByteArray canonicalContent(const Case& c) { return canonicalJson(caseJson(c, nullptr)); }

QString canonicalSha256(const Case& c) {
    return QString::fromLatin1(QCryptographicHash::hash(canonicalContent(c), QCryptographicHash::Sha256).toHex());
}

// ---- Reading ------------------------------------------------------------------------------------------

ReadResult readCase(const QByteArray& input) {
    ReadResult result;
    const auto failWith = [&](CaseError e) {
        result.error = std::move(e);
        return result;
    };
    if (input.size() > limits::kMaxFileBytes) {
        return failWith({QString(), QString(), Text::tr("the file is larger than %1 MiB").arg(limits::kMaxFileBytes / (1024 * 1024))});
    }
    QByteArray bytes = input;
    if (bytes.startsWith("\xEF\xBB\xBF")) {
        bytes.remove(0, 3);  // a UTF-8 byte-order mark, as some editors write
    }
    if (bytes.trimmed().isEmpty()) {
        return failWith({QString(), QString(), Text::tr("the file is empty")});
    }
    if (const auto structural = scanStructure(bytes); structural) {
        // Depth first: it is checked before anything recurses. A duplicate key
        // is reported only for an otherwise well-formed document.
        if (!structural->what.contains(QLatin1String("twice"))) {
            return failWith(*structural);
        }
        QJsonParseError pe;
        QJsonDocument::fromJson(bytes, &pe);
        if (pe.error == QJsonParseError::NoError) {
            return failWith(*structural);
        }
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError) {
        return failWith({QString(), atOffset(bytes, pe.offset),
                         Text::tr("not a valid JSON document: %1").arg(parseErrorText(pe.error))});
    }
    try {
        const Loc root;
        if (!doc.isObject()) {
            root.fail(Text::tr("expected a CrashSpeed case file (a JSON object with \"format\": \"%1\")").arg(QString::fromLatin1(kFormatName)));
        }
        const QJsonObject o = doc.object();
        const QJsonValue format = o.value(QStringLiteral("format"));
        if (format.toString() != QLatin1String(kFormatName)) {
            root.field(QStringLiteral("format")).fail(
                Text::tr("this is not a CrashSpeed case file: expected \"format\": \"%1\", %2")
                    .arg(QString::fromLatin1(kFormatName), found(format)));
        }
        const Loc vLoc = root.field(QStringLiteral("version"));
        if (!o.contains(QStringLiteral("version"))) {
            vLoc.fail(Text::tr("the required field \"version\" is missing"));
        }
        const int version = integer(o.value(QStringLiteral("version")), vLoc, 1, 1000000);
        if (version > kFormatVersion) {
            QString by;
            const QJsonObject w = o.value(QStringLiteral("written_by")).toObject();
            if (w.value(QStringLiteral("version")).isString()) {
                by = Text::tr(" (written by CrashSpeed %1)").arg(w.value(QStringLiteral("version")).toString().left(40));
            }
            vLoc.fail(Text::tr("this case file has format version %1%2; this CrashSpeed %3 reads format version %4 and older. "
                               "Open it with a newer CrashSpeed; it has not been changed")
                          .arg(version)
                          .arg(by, softwareVersion())
                          .arg(kFormatVersion));
        }
        checkKeys(o, root, {QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("metadata"), QStringLiteral("calculations")},
                  {QStringLiteral("written_by"), QStringLiteral("recovery"), QStringLiteral("attachments")});
        if (o.contains(QStringLiteral("written_by"))) {
            const Loc l = root.child(QStringLiteral("written_by"), Text::tr("written_by"));
            const QJsonObject w = object(o.value(QStringLiteral("written_by")), l);
            checkKeys(w, l, {QStringLiteral("software"), QStringLiteral("version"), QStringLiteral("commit")}, {QStringLiteral("saved")});
            WriterInfo info;
            info.software = text(w.value(QStringLiteral("software")), l.field(QStringLiteral("software")), limits::kMaxShortText);
            info.version = text(w.value(QStringLiteral("version")), l.field(QStringLiteral("version")), limits::kMaxShortText);
            info.commit = text(w.value(QStringLiteral("commit")), l.field(QStringLiteral("commit")), limits::kMaxShortText);
            if (w.contains(QStringLiteral("saved"))) {
                const Loc sl = l.field(QStringLiteral("saved"));
                const QString saved = text(w.value(QStringLiteral("saved")), sl, 40);
                info.saved = QDateTime::fromString(saved, Qt::ISODate);
                if (!info.saved.isValid()) {
                    sl.fail(Text::tr("expected a date and time YYYY-MM-DDTHH:MM:SSZ, found %1").arg(shortQuote(saved)));
                }
                info.saved = info.saved.toUTC();
            }
            result.writtenBy = info;
        }
        if (o.contains(QStringLiteral("recovery"))) {
            const Loc l = root.child(QStringLiteral("recovery"), Text::tr("recovery"));
            const QJsonObject r = object(o.value(QStringLiteral("recovery")), l);
            checkKeys(r, l, {QStringLiteral("original_path")});
            result.recovery = RecoveryInfo{text(r.value(QStringLiteral("original_path")), l.field(QStringLiteral("original_path")), 4096)};
        }
        Case c;
        c.metadata = readMetadata(o.value(QStringLiteral("metadata")), root.child(QStringLiteral("metadata"), Text::tr("metadata")));
        const Loc cl = root.child(QStringLiteral("calculations"), Text::tr("the list of calculations"));
        const QJsonArray calculations = array(o.value(QStringLiteral("calculations")), cl, limits::kMaxCalculations);
        for (int i = 0; i < calculations.size(); ++i) {
            c.calculations.push_back(readCalculation(calculations.at(i), cl.item(i, Text::tr("calculation %1").arg(i + 1)), version));
        }
        if (o.contains(QStringLiteral("attachments"))) {
            const Loc al = root.child(QStringLiteral("attachments"), Text::tr("the list of attachments"));
            const QJsonArray attachments = array(o.value(QStringLiteral("attachments")), al, limits::kMaxAttachments);
            for (int i = 0; i < attachments.size(); ++i) {
                c.attachments.push_back(readAttachment(attachments.at(i), al.item(i, Text::tr("attachment %1").arg(i + 1))));
            }
        }
        if (const CaseError e = validateCase(c); e.isError()) {
            return failWith(e);
        }
        // Results are recomputed; the recorded ones only prompt warnings.
        const auto outcomes = evaluateCase(c);
        for (std::size_t i = 0; i < outcomes.size(); ++i) {
            result.warnings += compareWithRecorded(c.calculations[i], static_cast<int>(i), outcomes[i]);
            for (const auto& e : c.calculations[i].inputs) {
                if (e.basis.kind != Basis::Kind::Annex || outcomes[i].form == nullptr) {
                    continue;
                }
                const AnnexTable* table = findAnnexTable(e.basis.table.toStdString());
                const auto& cell = table->rows[static_cast<std::size_t>(e.basis.row)].cells[static_cast<std::size_t>(e.basis.column)];
                const double lo = e.kind == InputEntry::Kind::Range ? e.min : e.value;
                const double hi = e.kind == InputEntry::Kind::Range ? e.max : e.value;
                if (e.kind != InputEntry::Kind::Choice && (lo < cell->min - 1e-12 || hi > cell->max + 1e-12)) {
                    result.warnings << Text::tr("calculation %1 (%2), input %3: the value %4 lies outside the Annex B cell it cites (%5)")
                                           .arg(i + 1)
                                           .arg(c.calculations[i].formId, e.parameter,
                                                inputValueText(e, nullptr, Language::English, false),
                                                annexCellText(e.basis.table, e.basis.row, e.basis.column, Language::English));
                }
            }
        }
        result.value = std::move(c);
    } catch (const Failure& f) {
        result.value.reset();
        result.error = f.error;
    }
    return result;
}

} // namespace crashspeed::casefile
