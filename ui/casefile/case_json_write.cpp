// The case file, written: the model as JSON, for the file (indented, with
// fresh recorded results) and as the canonical content that is hashed
// (docs/case-format.md). Field names from case_keys.h.
#include "casefile/case_json.h"

#include "casefile/case_eval.h"
#include "casefile/case_keys.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonObject>

#include <vector>

namespace crashspeed::casefile {

QByteArray prettyJson(const QJsonValue& value);  // json_text.cpp

namespace {

QJsonObject basisJson(const Basis& b) {
    QJsonObject o;
    o[key::kind] = basisKindId(b.kind);
    switch (b.kind) {
    case Basis::Kind::None: break;
    case Basis::Kind::Text: o[key::text] = b.text; break;
    case Basis::Kind::Measured: o[key::note] = b.text; break;
    case Basis::Kind::Annex:
        o[key::table] = b.table;
        o[key::row] = b.row;
        o[key::column] = b.column;
        break;
    }
    return o;
}

QJsonObject inputJson(const InputEntry& e) {
    QJsonObject o;
    if (e.link) {
        // Only the link: the value is the upstream output's (case_eval.h).
        QJsonObject link;
        link[key::calculation] = e.link->calculation + 1;
        link[key::output] = e.link->output;
        o[key::link] = link;
    } else if (e.kind == InputEntry::Kind::Value) {
        o[key::value] = e.value;
    } else if (e.kind == InputEntry::Kind::Range) {
        o[key::min] = e.min;
        o[key::max] = e.max;
    } else {
        o[key::choice] = e.choice;
    }
    if (e.basis.kind != Basis::Kind::None) {
        o[key::basis] = basisJson(e.basis);
    }
    return o;
}

QJsonValue optionalNumber(const std::optional<double>& v) {
    return v ? QJsonValue(*v) : QJsonValue(QJsonValue::Null);
}

QJsonObject recordedJson(const RecordedResults& r) {
    QJsonObject o;
    o[key::version] = r.version;
    o[key::commit] = r.commit;
    QJsonObject outputs;
    for (const auto& out : r.outputs) {
        QJsonObject v;
        v[key::value] = optionalNumber(out.value);
        if (out.min && out.max) {
            v[key::min] = *out.min;
            v[key::max] = *out.max;
        }
        outputs[out.id] = v;
    }
    o[key::outputs] = outputs;
    if (!r.errorCode.isEmpty()) {
        QJsonObject e;
        e[key::code] = r.errorCode;
        e[key::message] = r.errorMessage;
        o[key::error] = e;
    }
    return o;
}

QJsonObject uncertaintyJson(const Uncertainty& u) {
    QJsonObject o;
    o[key::samples] = u.samples;
    o[key::seed] = u.seed;
    QJsonArray percentiles;
    for (double p : u.percentiles) {
        percentiles.append(p);
    }
    o[key::percentiles] = percentiles;
    QJsonObject inputs;
    for (const auto& in : u.inputs) {
        QJsonObject d;
        d[key::distribution] = distributionId(in.kind);
        switch (in.kind) {
        case Distribution::Kind::Fixed: break;  // never kept (validateCase)
        case Distribution::Kind::Uniform:
            d[key::min] = in.a;
            d[key::max] = in.b;
            break;
        case Distribution::Kind::Normal:
            d[key::mean] = in.a;
            d[key::sd] = in.b;
            break;
        case Distribution::Kind::Triangular:
            d[key::min] = in.a;
            d[key::mode] = in.b;
            d[key::max] = in.c;
            break;
        }
        inputs[in.parameter] = d;
    }
    o[key::inputs] = inputs;
    QJsonArray correlations;
    for (const auto& c : u.correlations) {
        QJsonObject x;
        x[key::first] = c.first;
        x[key::second] = c.second;
        x[key::r] = c.r;
        correlations.append(x);
    }
    o[key::correlations] = correlations;
    return o;
}

QJsonObject metadataJson(const Metadata& m) {
    QJsonObject o;
    o[key::caseNumber] = m.caseNumber;
    o[key::commissioningParty] = m.commissioningParty;
    o[key::accepted] = m.accepted.isValid() ? m.accepted.toString(Qt::ISODate) : QString();
    o[key::institution] = m.institution;
    QJsonArray examiners;
    for (const auto& e : m.examiners) {
        QJsonObject x;
        x[key::name] = e.name;
        x[key::certificate] = e.certificate;
        examiners.append(x);
    }
    o[key::examiners] = examiners;
    o[key::summary] = m.summary;
    o[key::materials] = m.materials;
    o[key::vehicleData] = m.vehicleData;
    o[key::damage] = m.damage;
    o[key::opinion] = m.opinion;
    o[key::notes] = m.notes;
    return o;
}

// The case without hash-irrelevant fields; recorded results only when given.
QJsonObject caseJson(const Case& c, const std::vector<RecordedResults>* recorded) {
    QJsonObject root;
    root[key::format] = QString::fromLatin1(kFormatName);
    root[key::version] = formatVersionFor(c);
    root[key::metadata] = metadataJson(c.metadata);
    QJsonArray calculations;
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        const Calculation& calc = c.calculations[i];
        QJsonObject o;
        o[key::form] = calc.formId;
        o[key::label] = calc.label;
        o[key::notes] = calc.notes;
        QJsonObject inputs;
        for (const auto& e : calc.inputs) {
            inputs[e.parameter] = inputJson(e);
        }
        o[key::inputs] = inputs;
        if (calc.uncertainty) {
            o[key::uncertainty] = uncertaintyJson(*calc.uncertainty);
        }
        if (recorded != nullptr && i < recorded->size()) {
            o[key::recorded] = recordedJson((*recorded)[i]);
        }
        calculations.append(o);
    }
    root[key::calculations] = calculations;
    QJsonArray attachments;
    for (const auto& a : c.attachments) {
        QJsonObject o;
        o[key::name] = a.name;
        o[key::role] = roleId(a.role);
        o[key::mime] = a.mimeType;
        o[key::description] = a.description;
        o[key::data] = QString::fromLatin1(a.data.toBase64());
        attachments.append(o);
    }
    root[key::attachments] = attachments;
    return root;
}

QString savedText(const QDateTime& t) { return t.toUTC().toString(Qt::ISODate); }

} // namespace

QByteArray serializeCase(const Case& c, const WriterInfo& writer, const std::optional<RecoveryInfo>& recovery) {
    std::vector<RecordedResults> recorded;
    for (const auto& outcome : evaluateCase(c)) {
        recorded.push_back(recordResults(outcome, writer.version, writer.commit));
    }
    QJsonObject root = caseJson(c, &recorded);
    QJsonObject w;
    w[key::software] = writer.software;
    w[key::version] = writer.version;
    w[key::commit] = writer.commit;
    if (writer.saved.isValid()) {
        w[key::saved] = savedText(writer.saved);
    }
    root[key::writtenBy] = w;
    if (recovery) {
        QJsonObject r;
        r[key::originalPath] = recovery->originalPath;
        root[key::recovery] = r;
    }
    return prettyJson(root);
}

QByteArray canonicalContent(const Case& c) { return canonicalJson(caseJson(c, nullptr)); }

QString canonicalSha256(const Case& c) {
    return QString::fromLatin1(QCryptographicHash::hash(canonicalContent(c), QCryptographicHash::Sha256).toHex());
}

} // namespace crashspeed::casefile
