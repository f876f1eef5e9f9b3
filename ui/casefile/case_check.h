// Internal to the case file's reader (case_json_read.cpp, case_json_scan.cpp)
// and validator (case_validate.cpp): where in a document a problem lies (a
// JSON Pointer and its description), the first problem, thrown, and the
// checks both apply. Not part of the API (case_json.h).
#pragma once

#include "casefile/case_json.h"

#include <QCoreApplication>
#include <QJsonParseError>
#include <QString>

#include <optional>
#include <string>

namespace crashspeed::casefile::detail {

// The texts of the reader and the validator (translation context "casefile").
struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};

inline QString qs(const std::string& s) { return QString::fromStdString(s); }

// The first problem found, thrown from where it is found.
struct Failure {
    CaseError error;
};

// A location in the document: the JSON pointer and its human description.
struct Loc {
    QString pointer;
    QString where;

    Loc child(const QString& key, const QString& human) const;
    // The field `key` of this object: "…, field \"key\"".
    Loc field(const QString& key) const;
    // An element of an array: its description replaces the array's.
    Loc item(int index, const QString& human) const;
    [[noreturn]] void fail(const QString& what) const;
};

// A text quoted in a message: at most 40 characters, control characters as spaces.
QString shortQuote(const QString& s);
// Refuses a text that is not valid UTF-16 or is longer than maxChars.
void checkText(const QString& s, const Loc& loc, int maxChars);
// A number as the file writes it (jsonNumber).
QString numberText(double x);

// The raw bytes, before QJsonDocument sees them (case_json_scan.cpp): the
// nesting depth and keys given twice in one object; "line 3, column 7" of
// an offset; what a parse error means.
struct StructureProblem {
    CaseError error;
    bool duplicateKey = false;  // else the document is nested too deeply
};
std::optional<StructureProblem> scanStructure(const QByteArray& bytes);
QString atOffset(const QByteArray& bytes, qsizetype offset);
QString parseErrorText(QJsonParseError::ParseError e);

} // namespace crashspeed::casefile::detail
