// RFC 8785 (JSON Canonicalization Scheme) serialisation, and the indented
// writer of case files, which uses the same numbers and strings.
#include "casefile/case_json.h"
#include "casefile/case_keys.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

namespace crashspeed::casefile {

QByteArray jsonNumber(double value) {
    if (!std::isfinite(value)) {
        return QByteArrayLiteral("null");  // never reached: the writer validates first
    }
    if (value == 0) {
        return QByteArrayLiteral("0");
    }
    // The shortest round-trip digits, as d.ddde±x, rearranged as ECMAScript's
    // Number::toString does (ECMA-262 7.1.12.1, used by RFC 8785 3.2.2.3).
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
    std::string sci(buffer, r.ptr);
    std::string out;
    std::size_t pos = 0;
    if (sci[0] == '-') {
        out += '-';
        pos = 1;
    }
    const std::size_t e = sci.find('e');
    std::string digits;
    for (std::size_t i = pos; i < e; ++i) {
        if (sci[i] != '.') {
            digits += sci[i];
        }
    }
    while (digits.size() > 1 && digits.back() == '0') {
        digits.pop_back();
    }
    const int exponent = std::atoi(sci.c_str() + e + 1);
    const int k = static_cast<int>(digits.size());
    const int n = exponent + 1;  // value = 0.digits × 10^n
    if (k <= n && n <= 21) {
        out += digits;
        out.append(static_cast<std::size_t>(n - k), '0');
    } else if (0 < n && n <= 21) {
        out += digits.substr(0, static_cast<std::size_t>(n));
        out += '.';
        out += digits.substr(static_cast<std::size_t>(n));
    } else if (-6 < n && n <= 0) {
        out += "0.";
        out.append(static_cast<std::size_t>(-n), '0');
        out += digits;
    } else {
        out += digits[0];
        if (k > 1) {
            out += '.';
            out += digits.substr(1);
        }
        out += 'e';
        out += (n - 1 >= 0) ? '+' : '-';
        out += std::to_string(std::abs(n - 1));
    }
    return QByteArray(out.data(), static_cast<qsizetype>(out.size()));
}

namespace {

void appendString(QByteArray& out, const QString& text) {
    static const char* const hex = "0123456789abcdef";
    out += '"';
    const QByteArray utf8 = text.toUtf8();
    for (const char ch : utf8) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\b': out += "\\b"; break;
        case '\f': out += "\\f"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (c < 0x20) {
                out += "\\u00";
                out += hex[c >> 4];
                out += hex[c & 0xF];
            } else {
                out += ch;
            }
        }
    }
    out += '"';
}

// Keys in UTF-16 code-unit order (RFC 8785 3.2.3).
QStringList sortedKeys(const QJsonObject& o) {
    QStringList keys = o.keys();
    std::sort(keys.begin(), keys.end(), [](const QString& a, const QString& b) {
        return QString::compare(a, b, Qt::CaseSensitive) < 0;
    });
    return keys;
}

void appendCanonical(QByteArray& out, const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
    case QJsonValue::Undefined: out += "null"; break;
    case QJsonValue::Bool: out += v.toBool() ? "true" : "false"; break;
    case QJsonValue::Double: out += jsonNumber(v.toDouble()); break;
    case QJsonValue::String: appendString(out, v.toString()); break;
    case QJsonValue::Array: {
        out += '[';
        bool first = true;
        for (const auto& item : v.toArray()) {
            if (!first) {
                out += ',';
            }
            first = false;
            appendCanonical(out, item);
        }
        out += ']';
        break;
    }
    case QJsonValue::Object: {
        const QJsonObject o = v.toObject();
        out += '{';
        bool first = true;
        for (const auto& key : sortedKeys(o)) {
            if (!first) {
                out += ',';
            }
            first = false;
            appendString(out, key);
            out += ':';
            appendCanonical(out, o.value(key));
        }
        out += '}';
        break;
    }
    }
}

// The readable order of the fields of a case file (case_keys.h); other keys
// (parameter and output ids) follow in alphabetical order.
int keyRank(const QString& name) {
    const auto& order = key::writeOrder;
    return static_cast<int>(std::find(order.begin(), order.end(), name) - order.begin());
}

void appendPretty(QByteArray& out, const QJsonValue& v, int indent);

QByteArray prettyOneLine(const QJsonValue& v) {
    QByteArray line;
    appendPretty(line, v, -1);
    return line;
}

// indent < 0: everything on one line, with ", " and ": " separators.
void appendPretty(QByteArray& out, const QJsonValue& v, int indent) {
    const bool container = v.isArray() || v.isObject();
    if (!container) {
        appendCanonical(out, v);
        return;
    }
    const bool empty = v.isArray() ? v.toArray().isEmpty() : v.toObject().isEmpty();
    if (empty) {
        out += v.isArray() ? "[]" : "{}";
        return;
    }
    if (indent >= 0) {
        const QByteArray line = prettyOneLine(v);
        if (line.size() + indent <= 100) {
            out += line;
            return;
        }
    }
    const QByteArray pad = indent >= 0 ? QByteArray(indent + 2, ' ') : QByteArray();
    const QByteArray close = indent >= 0 ? QByteArray(indent, ' ') : QByteArray();
    const char* separator = indent >= 0 ? ",\n" : ", ";
    const int childIndent = indent >= 0 ? indent + 2 : -1;
    if (v.isArray()) {
        out += indent >= 0 ? "[\n" : "[";
        bool first = true;
        for (const auto& item : v.toArray()) {
            if (!first) {
                out += separator;
            }
            first = false;
            out += pad;
            appendPretty(out, item, childIndent);
        }
        out += indent >= 0 ? "\n" + close + "]" : QByteArray("]");
        return;
    }
    const QJsonObject o = v.toObject();
    QStringList keys = sortedKeys(o);
    std::stable_sort(keys.begin(), keys.end(),
                     [](const QString& a, const QString& b) { return keyRank(a) < keyRank(b); });
    out += indent >= 0 ? "{\n" : "{";
    bool first = true;
    for (const auto& key : keys) {
        if (!first) {
            out += separator;
        }
        first = false;
        out += pad;
        appendString(out, key);
        out += ": ";
        appendPretty(out, o.value(key), childIndent);
    }
    out += indent >= 0 ? "\n" + close + "}" : QByteArray("}");
}

} // namespace

QByteArray canonicalJson(const QJsonValue& value) {
    QByteArray out;
    appendCanonical(out, value);
    return out;
}

// Used by case_json_write.cpp.
QByteArray prettyJson(const QJsonValue& value) {
    QByteArray out;
    appendPretty(out, value, 0);
    out += '\n';
    return out;
}

} // namespace crashspeed::casefile
