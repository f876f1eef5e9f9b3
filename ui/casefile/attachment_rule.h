// What an attachment may be: one rule for the dialog that adds it, the
// validator of a case, the writer and the recovery file (docs/case-format.md,
// "attachments"), so that a case in memory is always one that can be saved.
#pragma once

#include "casefile/case_model.h"

#include <QByteArray>
#include <QString>

namespace crashspeed::casefile {

// A character no attachment name may hold: / and \, control characters
// (C0, DEL, C1 such as U+0085 and U+009B), format and bidirectional controls
// (U+200B, U+202E …) and line or paragraph separators.
bool isForbiddenInName(QChar c);
// Why `name` is not an attachment name, or empty.
QString attachmentNameProblem(const QString& name);
// A name the rule takes, made from a file's name: each forbidden character
// becomes "_" ("a\b.txt" → "a_b.txt"), cut to 255 characters.
QString attachmentNameFor(const QString& fileName);
// The type of the data, sniffed: image/png, image/jpeg, text/plain (UTF-8),
// or empty when it is none of them.
QString attachmentMimeOf(const QByteArray& data);
// Why the data is not an attachment of this type and role, or empty.
QString attachmentDataProblem(const QByteArray& data, const QString& mimeType, Attachment::Role role);

} // namespace crashspeed::casefile
