// The case file format (docs/case-format.md): the case as JSON, its canonical
// content and SHA-256, and the validating reader.
#pragma once

#include "casefile/case_model.h"

#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <optional>

namespace crashspeed::casefile {

// The first problem found in a file or in a case: where and what.
struct CaseError {
    QString pointer;  // JSON Pointer (RFC 6901) of the offending value, e.g. "/calculations/1/inputs/mu/value"
    QString where;    // human-readable: "calculation 2 (gbt-frontal), input mu, field \"value\""
    QString what;     // what was expected and what was found
    bool isError() const { return !what.isEmpty(); }
    // "where: what" (or "what" when there is no location).
    QString text() const;
};

// The result of reading a file.
struct ReadResult {
    std::optional<Case> value;     // set when the file is valid
    CaseError error;               // the first problem, when value is empty
    QStringList warnings;          // e.g. today's results differ from the recorded ones
    std::optional<WriterInfo> writtenBy;
    std::optional<RecoveryInfo> recovery;  // set for a recovery file
    bool ok() const { return value.has_value(); }
};

// Parses and validates a whole file's bytes (size, depth, syntax, every type,
// every form, parameter, choice and Annex B cell), then recomputes every
// calculation and compares it with the recorded results.
ReadResult readCase(const QByteArray& bytes);

// Checks a case against the format (forms, parameters, choices, finite
// numbers, Annex B cells, texts, attachments, limits). Saving refuses an
// invalid case; the reader applies the same checks.
CaseError validateCase(const Case& c);

// The file's bytes: indented UTF-8 JSON (keys in a fixed, readable order),
// with fresh recorded results computed now.
QByteArray serializeCase(const Case& c, const WriterInfo& writer,
                         const std::optional<RecoveryInfo>& recovery = std::nullopt);

// The canonical content: the case without the hash-irrelevant fields
// ("written_by", "recovery", each calculation's "recorded"), serialised as
// RFC 8785 (JSON Canonicalization Scheme): keys sorted, no whitespace,
// numbers as ECMAScript prints them, strings minimally escaped, UTF-8.
QByteArray canonicalContent(const Case& c);
// Lowercase hex SHA-256 of canonicalContent().
QString canonicalSha256(const Case& c);

// JSON number text of a finite double in the ECMAScript / RFC 8785 form: the
// shortest digits that read back to the same double ("0.1", "1500", "1e+21",
// "5e-7"); -0 is "0".
QByteArray jsonNumber(double value);
// RFC 8785 compact serialisation of any JSON value.
QByteArray canonicalJson(const QJsonValue& value);

} // namespace crashspeed::casefile
