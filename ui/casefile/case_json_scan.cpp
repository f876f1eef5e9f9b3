// The case file's raw bytes, before QJsonDocument sees them: the nesting
// depth, keys given twice in one object, where an offset is, and what a
// parse error means.
#include "casefile/case_check.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <vector>

namespace crashspeed::casefile::detail {

namespace {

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

} // namespace

QString atOffset(const QByteArray& bytes, qsizetype offset) {
    const LineColumn lc = lineColumn(bytes, offset);
    return Text::tr("line %1, column %2").arg(lc.line).arg(lc.column);
}

// One pass over the text, before QJsonDocument sees it: the nesting depth
// (a deep document is refused here, not recursed into) and keys given twice
// in one object (QJsonDocument would silently keep the last one).
std::optional<StructureProblem> scanStructure(const QByteArray& bytes) {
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
                        return StructureProblem{CaseError{QString(), atOffset(bytes, stringStart - 1),
                                                          Text::tr("the field %1 is given twice in the same object")
                                                              .arg(shortQuote(QString::fromUtf8(key)))},
                                                true};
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
                return StructureProblem{CaseError{QString(), atOffset(bytes, i),
                                                  Text::tr("the document is nested more than %1 levels deep").arg(limits::kMaxDepth)},
                                        false};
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

} // namespace crashspeed::casefile::detail
