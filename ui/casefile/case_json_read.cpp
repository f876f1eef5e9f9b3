// The case file, read: the validating reader JSON -> model
// (docs/case-format.md). Every type, field and limit is checked as it is
// read, the first problem named by its JSON Pointer and in words; then the
// model is validated (case_validate.cpp) and every calculation recomputed.
// Field names from case_keys.h.
#include "casefile/case_json.h"

#include "casefile/case_check.h"
#include "casefile/case_chain.h"
#include "casefile/case_eval.h"
#include "casefile/case_keys.h"
#include "casefile/case_text.h"

#include "annex_b.h"
#include "registry.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace crashspeed::casefile {

using detail::Failure;
using detail::Loc;
using detail::Text;
using detail::atOffset;
using detail::checkText;
using detail::parseErrorText;
using detail::qs;
using detail::scanStructure;
using detail::shortQuote;

namespace {

// What a value is, for a message: "found the number 3", "it is missing".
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

// ---- Typed accessors: the value, or the first problem thrown ------------------------------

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
    QJsonArray a = v.toArray();
    if (a.size() > maxItems) {
        loc.fail(Text::tr("expected at most %1 items, found %2").arg(maxItems).arg(a.size()));
    }
    return a;
}

QString text(const QJsonValue& v, const Loc& loc, int maxChars) {
    if (!v.isString()) {
        loc.fail(Text::tr("expected a text \"…\", %1").arg(found(v)));
    }
    QString s = v.toString();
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

// ---- The parts of a case ------------------------------------------------------------------------

Basis readBasis(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    if (!o.contains(key::kind)) {
        loc.fail(Text::tr("the required field \"kind\" is missing"));
    }
    const QString kind = text(o.value(key::kind), loc.field(key::kind), 20);
    if (kind == basisKindId(Basis::Kind::Text)) {
        checkKeys(o, loc, {key::kind, key::text});
        return Basis::fromText(text(o.value(key::text), loc.field(key::text), limits::kMaxLongText));
    }
    if (kind == basisKindId(Basis::Kind::Measured)) {
        checkKeys(o, loc, {key::kind}, {key::note});
        return Basis::measured(o.contains(key::note)
                                   ? text(o.value(key::note), loc.field(key::note), limits::kMaxLongText)
                                   : QString());
    }
    if (kind == basisKindId(Basis::Kind::Annex)) {
        checkKeys(o, loc, {key::kind, key::table, key::row, key::column});
        return Basis::annex(text(o.value(key::table), loc.field(key::table), 20),
                            integer(o.value(key::row), loc.field(key::row), 0, 10000),
                            integer(o.value(key::column), loc.field(key::column), 0, 10000));
    }
    if (kind == basisKindId(Basis::Kind::None)) {
        checkKeys(o, loc, {key::kind});
        return Basis::none();
    }
    loc.field(key::kind).fail(Text::tr("expected \"text\", \"annex\", \"measured\" or \"none\", found %1").arg(shortQuote(kind)));
}

InputEntry readInput(const QString& parameter, const QJsonValue& v, const Loc& loc, int version) {
    const QJsonObject o = object(v, loc);
    InputEntry e;
    e.parameter = parameter;
    const bool hasValue = o.contains(key::value);
    const bool hasMin = o.contains(key::min);
    const bool hasMax = o.contains(key::max);
    const bool hasChoice = o.contains(key::choice);
    const bool hasLink = o.contains(key::link);
    const int shapes = int(hasValue) + int(hasMin || hasMax) + int(hasChoice) + int(hasLink);
    if (shapes != 1) {
        loc.fail(shapes == 0 ? Text::tr("expected {\"value\": n}, {\"min\": a, \"max\": b}, {\"choice\": \"id\"} or {\"link\": …}; none of them is given")
                             : Text::tr("expected only one of \"value\", \"min\"/\"max\", \"choice\" and \"link\""));
    }
    if (hasValue) {
        checkKeys(o, loc, {key::value}, {key::basis});
        e.kind = InputEntry::Kind::Value;
        e.value = number(o.value(key::value), loc.field(key::value));
    } else if (hasChoice) {
        checkKeys(o, loc, {key::choice}, {key::basis});
        e.kind = InputEntry::Kind::Choice;
        e.choice = text(o.value(key::choice), loc.field(key::choice), limits::kMaxShortText);
    } else if (hasLink) {
        checkKeys(o, loc, {key::link}, {key::basis});
        const Loc l = loc.child(key::link, Text::tr("link"));
        if (version < 3) {
            l.fail(Text::tr("a linked input needs format version 3 (this file says version %1)").arg(version));
        }
        const QJsonObject link = object(o.value(key::link), l);
        checkKeys(link, l, {key::calculation, key::output});
        // Which calculation and output exist is validateCase's to say.
        e.link = InputLink{integer(link.value(key::calculation), l.field(key::calculation), 1, limits::kMaxCalculations) - 1,
                           text(link.value(key::output), l.field(key::output), limits::kMaxShortText)};
    } else {
        checkKeys(o, loc, {key::min, key::max}, {key::basis});
        e.kind = InputEntry::Kind::Range;
        e.min = number(o.value(key::min), loc.field(key::min));
        e.max = number(o.value(key::max), loc.field(key::max));
    }
    if (o.contains(key::basis)) {
        e.basis = readBasis(o.value(key::basis), loc.child(key::basis, Text::tr("basis")));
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
    checkKeys(o, loc, {key::version, key::commit, key::outputs},
              {key::error});
    RecordedResults r;
    r.version = text(o.value(key::version), loc.field(key::version), limits::kMaxShortText);
    r.commit = text(o.value(key::commit), loc.field(key::commit), limits::kMaxShortText);
    const Loc outLoc = loc.child(key::outputs, QString());
    const QJsonObject outputs = object(o.value(key::outputs), outLoc);
    if (outputs.size() > qsizetype{kMaxOutputs} * 4) {
        outLoc.fail(Text::tr("expected at most %1 outputs, found %2").arg(kMaxOutputs * 4).arg(outputs.size()));
    }
    for (auto it = outputs.begin(); it != outputs.end(); ++it) {
        checkText(it.key(), outLoc, limits::kMaxShortText);
        const Loc l = outLoc.child(it.key(), Text::tr("output %1").arg(it.key()));
        const QJsonObject out = object(it.value(), l);
        checkKeys(out, l, {key::value}, {key::min, key::max});
        RecordedOutput ro;
        ro.id = it.key();
        ro.value = optionalNumberAt(out, key::value, l);
        if (out.contains(key::min) != out.contains(key::max)) {
            l.fail(Text::tr("expected both \"min\" and \"max\", or neither"));
        }
        if (out.contains(key::min)) {
            ro.min = optionalNumberAt(out, key::min, l);
            ro.max = optionalNumberAt(out, key::max, l);
        }
        r.outputs.push_back(ro);
    }
    if (o.contains(key::error)) {
        const Loc l = loc.field(key::error);
        const QJsonObject e = object(o.value(key::error), l);
        checkKeys(e, l, {key::code, key::message});
        r.errorCode = text(e.value(key::code), l.field(key::code), limits::kMaxShortText);
        r.errorMessage = text(e.value(key::message), l.field(key::message), limits::kMaxLongText);
        if (r.errorCode.isEmpty()) {
            l.field(key::code).fail(Text::tr("expected a non-empty error code"));
        }
    }
    return r;
}

// The set-up's types and fields; what they mean is checked by validateCase.
Uncertainty readUncertainty(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    checkKeys(o, loc, {key::samples, key::seed, key::percentiles, key::inputs},
              {key::correlations});
    Uncertainty u;
    u.samples = integer(o.value(key::samples), loc.field(key::samples), limits::kMinSamples,
                        limits::kMaxSamples);
    u.seed = integer(o.value(key::seed), loc.field(key::seed), 1, limits::kMaxSeed);
    const Loc pLoc = loc.field(key::percentiles);
    const QJsonArray percentiles = array(o.value(key::percentiles), pLoc, limits::kMaxPercentiles);
    u.percentiles.clear();
    for (int k = 0; k < percentiles.size(); ++k) {
        u.percentiles.push_back(number(percentiles.at(k), pLoc.item(k, pLoc.where)));
    }
    const Loc inLoc = loc.child(key::inputs, QString());
    const QJsonObject inputs = object(o.value(key::inputs), inLoc);
    constexpr int kMaxUncertainInputs = 64;
    if (inputs.size() > kMaxUncertainInputs) {
        inLoc.fail(Text::tr("expected at most %1 inputs, found %2").arg(kMaxUncertainInputs).arg(inputs.size()));
    }
    for (auto it = inputs.begin(); it != inputs.end(); ++it) {
        checkText(it.key(), inLoc, limits::kMaxShortText);
        const Loc l = inLoc.child(it.key(), Text::tr("input %1").arg(it.key()));
        const QJsonObject d = object(it.value(), l);
        if (!d.contains(key::distribution)) {
            l.fail(Text::tr("the required field \"distribution\" is missing"));
        }
        const Loc kLoc = l.field(key::distribution);
        const QString kind = text(d.value(key::distribution), kLoc, 20);
        UncertainInput in;
        in.parameter = it.key();
        const auto at = [&](QLatin1String name) { return number(d.value(name), l.field(name)); };
        const QString dist = key::distribution;
        if (kind == distributionId(Distribution::Kind::Uniform)) {
            checkKeys(d, l, {dist, key::min, key::max});
            in = {in.parameter, Distribution::Kind::Uniform, at(key::min), at(key::max), 0};
        } else if (kind == distributionId(Distribution::Kind::Normal)) {
            checkKeys(d, l, {dist, key::mean, key::sd});
            in = {in.parameter, Distribution::Kind::Normal, at(key::mean), at(key::sd), 0};
        } else if (kind == distributionId(Distribution::Kind::Triangular)) {
            checkKeys(d, l, {dist, key::min, key::mode, key::max});
            in = {in.parameter, Distribution::Kind::Triangular, at(key::min), at(key::mode), at(key::max)};
        } else {
            kLoc.fail(Text::tr("expected \"uniform\", \"normal\" or \"triangular\" (an input that is not listed is fixed), found %1")
                          .arg(shortQuote(kind)));
        }
        u.inputs.push_back(in);
    }
    if (o.contains(key::correlations)) {
        const Loc cLoc = loc.field(key::correlations);
        const QJsonArray correlations = array(o.value(key::correlations), cLoc, limits::kMaxCorrelations);
        for (int k = 0; k < correlations.size(); ++k) {
            const Loc l = cLoc.item(k, Text::tr("%1, correlation %2").arg(loc.where).arg(k + 1));
            const QJsonObject x = object(correlations.at(k), l);
            checkKeys(x, l, {key::first, key::second, key::r});
            u.correlations.push_back({text(x.value(key::first), l.field(key::first), limits::kMaxShortText),
                                      text(x.value(key::second), l.field(key::second), limits::kMaxShortText),
                                      number(x.value(key::r), l.field(key::r))});
        }
    }
    return u;
}

Calculation readCalculation(const QJsonValue& v, const Loc& at, int version) {
    Loc loc = at;
    const QJsonObject o = object(v, loc);
    if (o.value(key::form).isString()) {
        // Name the form in every message about this calculation.
        loc.where += QStringLiteral(" (%1)").arg(o.value(key::form).toString().left(40));
    }
    checkKeys(o, loc, {key::form, key::inputs},
              {key::label, key::notes, key::recorded, key::uncertainty});
    Calculation c;
    const Loc formLoc = loc.field(key::form);
    c.formId = text(o.value(key::form), formLoc, limits::kMaxShortText);
    const FormSpec* form = findForm(c.formId.toStdString());
    if (form == nullptr) {
        QStringList ids;
        for (const auto& f : forms()) {
            ids << qs(f.id);
        }
        formLoc.fail(Text::tr("unknown form %1 (the forms are: %2)").arg(shortQuote(c.formId), ids.join(QStringLiteral(", "))));
    }
    if (o.contains(key::label)) {
        c.label = text(o.value(key::label), loc.field(key::label), limits::kMaxShortText);
    }
    if (o.contains(key::notes)) {
        c.notes = text(o.value(key::notes), loc.field(key::notes), limits::kMaxLongText);
    }
    const Loc inLoc = loc.child(key::inputs, QString());
    const QJsonObject inputs = object(o.value(key::inputs), inLoc);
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
        c.inputs.push_back(readInput(id, inputs.value(id), inLoc.child(id, Text::tr("input %1").arg(id)), version));
    }
    if (o.contains(key::uncertainty)) {
        const Loc l = loc.child(key::uncertainty, Text::tr("uncertainty set-up"));
        if (version < 2) {
            l.fail(Text::tr("an uncertainty set-up needs format version 2 (this file says version %1)").arg(version));
        }
        c.uncertainty = readUncertainty(o.value(key::uncertainty), l);
        // A JSON object has no order: the set-up lists its inputs in the form's.
        std::stable_sort(c.uncertainty->inputs.begin(), c.uncertainty->inputs.end(),
                         [form](const UncertainInput& a, const UncertainInput& b) {
                             return form->inputIndex(a.parameter.toStdString()) < form->inputIndex(b.parameter.toStdString());
                         });
    }
    if (o.contains(key::recorded)) {
        c.recorded = readRecorded(o.value(key::recorded),
                                  loc.child(key::recorded, Text::tr("recorded results")));
    }
    return c;
}

Metadata readMetadata(const QJsonValue& v, const Loc& loc) {
    const QJsonObject o = object(v, loc);
    checkKeys(o, loc,
              {key::caseNumber, key::commissioningParty, key::accepted,
               key::institution, key::examiners, key::summary,
               key::materials, key::vehicleData, key::damage,
               key::opinion, key::notes});
    Metadata m;
    const auto shortText = [&](QLatin1String name) { return text(o.value(name), loc.field(name), limits::kMaxShortText); };
    const auto longText = [&](QLatin1String name) { return text(o.value(name), loc.field(name), limits::kMaxLongText); };
    m.caseNumber = shortText(key::caseNumber);
    m.commissioningParty = shortText(key::commissioningParty);
    m.institution = shortText(key::institution);
    const Loc dateLoc = loc.field(key::accepted);
    const QString date = text(o.value(key::accepted), dateLoc, 20);
    if (!date.isEmpty()) {
        m.accepted = QDate::fromString(date, Qt::ISODate);
        if (!m.accepted.isValid() || m.accepted.toString(Qt::ISODate) != date) {
            dateLoc.fail(Text::tr("expected a date YYYY-MM-DD (or \"\"), found %1").arg(shortQuote(date)));
        }
    }
    const Loc exLoc = loc.field(key::examiners);
    const QJsonArray examiners = array(o.value(key::examiners), exLoc, limits::kMaxExaminers);
    for (int i = 0; i < examiners.size(); ++i) {
        const Loc l = exLoc.item(i, Text::tr("metadata, examiner %1").arg(i + 1));
        const QJsonObject x = object(examiners.at(i), l);
        checkKeys(x, l, {key::name}, {key::certificate});
        Examiner e;
        e.name = text(x.value(key::name), l.field(key::name), limits::kMaxShortText);
        if (x.contains(key::certificate)) {
            e.certificate = text(x.value(key::certificate), l.field(key::certificate), limits::kMaxShortText);
        }
        m.examiners.push_back(e);
    }
    m.summary = longText(key::summary);
    m.materials = longText(key::materials);
    m.vehicleData = longText(key::vehicleData);
    m.damage = longText(key::damage);
    m.opinion = longText(key::opinion);
    m.notes = longText(key::notes);
    return m;
}

Attachment readAttachment(const QJsonValue& v, const Loc& at) {
    Loc loc = at;
    const QJsonObject o = object(v, loc);
    if (o.value(key::name).isString()) {
        loc.where += QStringLiteral(" (%1)").arg(shortQuote(o.value(key::name).toString()));
    }
    checkKeys(o, loc, {key::name, key::role, key::mime, key::data},
              {key::description});
    Attachment a;
    a.name = text(o.value(key::name), loc.field(key::name), limits::kMaxShortText);
    const Loc roleLoc = loc.field(key::role);
    const QString role = text(o.value(key::role), roleLoc, 40);
    if (role == roleId(Attachment::Role::SceneDiagram)) {
        a.role = Attachment::Role::SceneDiagram;
    } else if (role == roleId(Attachment::Role::Supplementary)) {
        a.role = Attachment::Role::Supplementary;
    } else if (role == roleId(Attachment::Role::Other)) {
        a.role = Attachment::Role::Other;
    } else {
        roleLoc.fail(Text::tr("expected \"scene-diagram\", \"supplementary\" or \"other\", found %1").arg(shortQuote(role)));
    }
    a.mimeType = text(o.value(key::mime), loc.field(key::mime), 100);
    if (o.contains(key::description)) {
        a.description = text(o.value(key::description), loc.field(key::description), limits::kMaxLongText);
    }
    const Loc dataLoc = loc.field(key::data);
    const QString data = text(o.value(key::data), dataLoc, static_cast<int>(limits::kMaxFileBytes));
    if (data.size() > (limits::kMaxAttachmentBytes + 2) / 3 * 4) {
        dataLoc.fail(Text::tr("the attachment is larger than %1 MiB").arg(limits::kMaxAttachmentBytes / limits::kMebibyte));
    }
    auto decoded = QByteArray::fromBase64Encoding(data.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (!decoded || decoded.decoded.toBase64() != data.toLatin1()) {
        dataLoc.fail(Text::tr("expected the data in base64 (RFC 4648, standard alphabet, padded, no line breaks)"));
    }
    a.data = decoded.decoded;
    return a;
}


} // namespace

// ---- The whole file ---------------------------------------------------------------------------------

ReadResult readCase(const QByteArray& input) {
    ReadResult result;
    const auto failWith = [&](CaseError e) {
        result.error = std::move(e);
        return result;
    };
    if (input.size() > limits::kMaxFileBytes) {
        return failWith({QString(), QString(), Text::tr("the file is larger than %1 MiB").arg(limits::kMaxFileBytes / limits::kMebibyte)});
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
        if (!structural->duplicateKey) {
            return failWith(structural->error);
        }
        QJsonParseError pe;
        QJsonDocument::fromJson(bytes, &pe);
        if (pe.error == QJsonParseError::NoError) {
            return failWith(structural->error);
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
        const QJsonValue format = o.value(key::format);
        if (format.toString() != QLatin1String(kFormatName)) {
            root.field(key::format).fail(
                Text::tr("this is not a CrashSpeed case file: expected \"format\": \"%1\", %2")
                    .arg(QString::fromLatin1(kFormatName), found(format)));
        }
        const Loc vLoc = root.field(key::version);
        if (!o.contains(key::version)) {
            vLoc.fail(Text::tr("the required field \"version\" is missing"));
        }
        const int version = integer(o.value(key::version), vLoc, 1, 1000000);
        if (version > kFormatVersion) {
            QString by;
            const QJsonObject w = o.value(key::writtenBy).toObject();
            if (w.value(key::version).isString()) {
                by = Text::tr(" (written by CrashSpeed %1)").arg(w.value(key::version).toString().left(40));
            }
            vLoc.fail(Text::tr("this case file has format version %1%2; this CrashSpeed %3 reads format version %4 and older. "
                               "Open it with a newer CrashSpeed; it has not been changed")
                          .arg(version)
                          .arg(by, softwareVersion())
                          .arg(kFormatVersion));
        }
        checkKeys(o, root, {key::format, key::version, key::metadata, key::calculations},
                  {key::writtenBy, key::recovery, key::attachments});
        if (o.contains(key::writtenBy)) {
            const Loc l = root.child(key::writtenBy, Text::tr("written_by"));
            const QJsonObject w = object(o.value(key::writtenBy), l);
            checkKeys(w, l, {key::software, key::version, key::commit}, {key::saved});
            WriterInfo info;
            info.software = text(w.value(key::software), l.field(key::software), limits::kMaxShortText);
            info.version = text(w.value(key::version), l.field(key::version), limits::kMaxShortText);
            info.commit = text(w.value(key::commit), l.field(key::commit), limits::kMaxShortText);
            if (w.contains(key::saved)) {
                const Loc sl = l.field(key::saved);
                const QString saved = text(w.value(key::saved), sl, 40);
                info.saved = QDateTime::fromString(saved, Qt::ISODate);
                if (!info.saved.isValid()) {
                    sl.fail(Text::tr("expected a date and time YYYY-MM-DDTHH:MM:SSZ, found %1").arg(shortQuote(saved)));
                }
                info.saved = info.saved.toUTC();
            }
            result.writtenBy = info;
        }
        if (o.contains(key::recovery)) {
            const Loc l = root.child(key::recovery, Text::tr("recovery"));
            const QJsonObject r = object(o.value(key::recovery), l);
            checkKeys(r, l, {key::originalPath});
            result.recovery = RecoveryInfo{text(r.value(key::originalPath), l.field(key::originalPath), 4096)};
        }
        Case c;
        c.metadata = readMetadata(o.value(key::metadata), root.child(key::metadata, Text::tr("metadata")));
        const Loc cl = root.child(key::calculations, Text::tr("the list of calculations"));
        const QJsonArray calculations = array(o.value(key::calculations), cl, limits::kMaxCalculations);
        for (int i = 0; i < calculations.size(); ++i) {
            c.calculations.push_back(readCalculation(calculations.at(i), cl.item(i, Text::tr("calculation %1").arg(i + 1)), version));
        }
        if (o.contains(key::attachments)) {
            const Loc al = root.child(key::attachments, Text::tr("the list of attachments"));
            const QJsonArray attachments = array(o.value(key::attachments), al, limits::kMaxAttachments);
            for (int i = 0; i < attachments.size(); ++i) {
                c.attachments.push_back(readAttachment(attachments.at(i), al.item(i, Text::tr("attachment %1").arg(i + 1))));
            }
        }
        if (const CaseError e = validateCase(c); e.isError()) {
            return failWith(e);
        }
        resolveLinks(c);
        // Results are recomputed; the recorded ones only prompt warnings.
        const auto outcomes = evaluateCase(c);
        for (std::size_t i = 0; i < outcomes.size(); ++i) {
            result.warnings += compareWithRecorded(c.calculations[i], static_cast<int>(i), outcomes[i]);
            for (const auto& e : c.calculations[i].inputs) {
                if (e.basis.kind != Basis::Kind::Annex || e.link || outcomes[i].form == nullptr) {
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
                                                inputValueText(e, nullptr, interfaceLanguage(), false),
                                                annexCellText(e.basis.table, e.basis.row, e.basis.column, interfaceLanguage()));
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
