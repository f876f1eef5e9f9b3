#include "casefile/case_text.h"

#include "casefile/case_json.h"
#include "expr.h"

#include "annex_b.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QTranslator>

#include <cmath>

namespace crashspeed::casefile {

namespace {
bool zh(Language lang) { return lang == Language::Chinese; }
QString pick(Language lang, const char* en, const char* zhText) {
    return QString::fromUtf8(zh(lang) ? zhText : en);
}

thread_local const QTranslator* threadCatalogue = nullptr;

// A core text through this thread's catalogue, else the application's.
QString translateCore(const char* text) {
    if (threadCatalogue != nullptr) {
        QString translated = threadCatalogue->translate("core", text);
        if (!translated.isEmpty()) {
            return translated;
        }
    }
    return QCoreApplication::translate("core", text);
}
} // namespace

const QTranslator* setThreadCoreCatalogue(const QTranslator* catalogue) {
    const QTranslator* previous = threadCatalogue;
    threadCatalogue = catalogue;
    return previous;
}

const QTranslator* threadCoreCatalogue() { return threadCatalogue; }

Language interfaceLanguage() {
    return QLocale().language() == QLocale::Chinese ? Language::Chinese : Language::English;
}

std::optional<Language> languageFromCode(const QString& code) {
    if (code == QLatin1String("en")) {
        return Language::English;
    }
    if (code == QLatin1String("zh_CN") || code == QLatin1String("zh") || code == QLatin1String("zh-CN")) {
        return Language::Chinese;
    }
    return std::nullopt;
}

QString coreText(const char* text, Language lang) {
    if (text == nullptr || *text == '\0') {
        return {};
    }
    return zh(lang) ? translateCore(text) : QString::fromUtf8(text);
}

QString formTitle(const FormSpec& form, Language lang) {
    if (!zh(lang)) {
        return QString::fromUtf8(form.title);
    }
    QString translated = translateCore(form.title);
    if (translated != QString::fromUtf8(form.title) || form.titleZh.empty()) {
        return translated;
    }
    return QString::fromStdString(form.titleZh);
}

QString formShortTitle(const FormSpec& form, Language lang) {
    return QString::fromStdString(zh(lang) ? form.shortTitleZh : form.shortTitle);
}

QString referenceText(const std::string& reference, Language lang) {
    QString text = QString::fromStdString(reference);
    if (!zh(lang)) {
        return text;
    }
    // The references are fixed data (InputSpec::source, FormSpec::reference,
    // derivation cells): their few words follow the standard's own, in one
    // rule ("Table A.1 row 1" → "表 A.1 序号 1", as its 6.1.4 writes
    // "表 A.1 中序号 1"; "eq. (21)" → "式 (21)"; "Annex A" → "附录 A").
    struct Rule {
        QRegularExpression pattern;
        QString replacement;
    };
    static const std::vector<Rule> rules = [] {
        std::vector<Rule> r;
        const auto add = [&r](const char* pattern, const char* replacement) {
            r.push_back({QRegularExpression(QString::fromUtf8(pattern)), QString::fromUtf8(replacement)});
        };
        add("\\bnote (\\d+) of row (\\d+)", "序号 \\2 注 \\1");
        add("\\bTables? ", "表 ");
        add("\\brows? (\\d+)", "序号 \\1");
        add("\\b(?:Appendix|App\\.|Annex) ([AB])\\b", "附录 \\1");
        add("\\bFigs?\\. ", "图 ");
        add("\\beqs?\\. ", "式 ");
        add("\\bnotes? (\\d+)", "注 \\1");
        // The derivations' own notes (core/forms_gbt_*.cpp derive): "note
        // (empirical)", "note: a launch from the height h, then a slide".
        add("\\bnote \\(empirical\\)", "注（经验公式）");
        add("\\bnote\\b", "注");
        add("\\ba launch from the height h, then a slide", "自高度 h 抛出后滑移");
        add("\\ba launch from the height h, then a roll", "自高度 h 抛出后翻滚");
        add("\\bas printed\\b", "按原文");
        add(": ", "：");
        add("\\b(?:erratum|errata|ERRATA) ", "勘误 ");
        add(", ", "，");
        return r;
    }();
    for (const Rule& rule : rules) {
        text.replace(rule.pattern, rule.replacement);
    }
    return text;
}

QString formReference(const FormSpec& form, Language lang) { return referenceText(form.reference, lang); }

namespace {
// The message's pattern filled in, parameter and output ids shown as their symbols.
QString filledIn(const Message& message, const FormSpec* form, const QString& pattern) {
    std::vector<std::string> args = message.args;
    if (form != nullptr) {
        for (auto& arg : args) {
            if (const int i = form->inputIndex(arg); i >= 0) {
                arg = displaySymbol(form->inputs[static_cast<std::size_t>(i)]).toStdString();
            } else if (const int o = form->outputIndex(arg); o >= 0) {
                arg = displaySymbol(form->outputs[static_cast<std::size_t>(o)]).toStdString();
            }
        }
    }
    return QString::fromStdString(substitute(pattern.toStdString(), args));
}
} // namespace

QString messageText(const Message& message, const FormSpec* form, Language lang) {
    return filledIn(message, form, coreText(message.text, lang));
}

QString erratumText(const Erratum& erratum, Language lang) {
    return pick(lang, "%1 %2: printed %3; applied: %4", "%1 %2：原文 %3；本软件采用：%4")
        .arg(QString::fromUtf8(erratum.id), coreText(erratum.where, lang), coreText(erratum.printed, lang),
             coreText(erratum.applied, lang));
}

QString displaySymbol(const InputSpec& spec) { return QString::fromStdString(expr::plainSymbol(spec.texSymbol())); }
QString displaySymbol(const OutputSpec& spec) { return QString::fromStdString(expr::plainSymbol(spec.texSymbol())); }

QString inputSymbol(const InputSpec& spec) { return spec.isChoice() ? QString() : displaySymbol(spec); }

QString unitText(const std::string& unit) {
    if (unit == "deg") {
        return QStringLiteral("°");
    }
    return QString::fromStdString(unit);
}

QString exactNumber(double value) {
    if (!std::isfinite(value)) {
        return QStringLiteral("—");
    }
    return QString::fromLatin1(jsonNumber(value));
}

int resultDecimals(double value, const std::string& unit) {
    if (unit == "kg") {
        return 0;
    }
    if (unit.empty() || unit == "m²" || unit == "m⁴") {
        return (value != 0 && std::abs(value) < 0.1) ? 4 : 3;
    }
    return 2;  // km/h, m, s, deg, %, m/s²
}

QString roundedResult(double value, const std::string& unit, const QLocale& locale) {
    if (!std::isfinite(value)) {
        return QStringLiteral("—");
    }
    const int decimals = resultDecimals(value, unit);
    double shown = value;
    if (std::round(std::abs(shown) * std::pow(10.0, decimals)) == 0) {
        shown = 0;  // never "-0.00"
    }
    return locale.toString(shown, 'f', decimals);
}

QString rangeText(const QString& lo, const QString& hi, Language lang) {
    const bool negative = lo.startsWith(QLatin1Char('-')) || hi.startsWith(QLatin1Char('-')) ||
                          lo.startsWith(QChar(u'\u2212')) || hi.startsWith(QChar(u'\u2212'));
    QString separator = zh(lang) ? QStringLiteral("\uFF5E") : QStringLiteral("\u2013");  // ～ or –
    if (negative) {
        separator = QLatin1Char(' ') + separator + QLatin1Char(' ');
    }
    return lo + separator + hi;
}

QString rangeText(double lo, double hi, Language lang) { return rangeText(exactNumber(lo), exactNumber(hi), lang); }

QString inputValueText(const InputEntry& entry, const InputSpec* spec, Language lang, bool withUnit) {
    QString text;
    switch (entry.kind) {
    case InputEntry::Kind::Value: text = exactNumber(entry.value); break;
    case InputEntry::Kind::Range: text = rangeText(entry.min, entry.max, lang); break;
    case InputEntry::Kind::Choice: {
        if (spec != nullptr) {
            const int i = spec->choiceIndex(entry.choice.toStdString());
            if (i >= 0) {
                return entry.choice + QStringLiteral(" (") +
                       coreText(spec->choices[static_cast<std::size_t>(i)].label, lang) + QLatin1Char(')');
            }
        }
        return entry.choice;
    }
    }
    if (withUnit && spec != nullptr && !spec->unit.empty()) {
        text += QLatin1Char(' ') + unitText(spec->unit);
    }
    return text;
}

QString annexCellText(const QString& tableId, int row, int column, Language lang) {
    const AnnexTable* table = findAnnexTable(tableId.toStdString());
    if (table == nullptr || row < 0 || row >= static_cast<int>(table->rows.size()) || column < 0 ||
        column >= static_cast<int>(table->rows[static_cast<std::size_t>(row)].cells.size())) {
        return {};
    }
    const auto& cell = table->rows[static_cast<std::size_t>(row)].cells[static_cast<std::size_t>(column)];
    if (!cell) {
        return {};
    }
    const QString lo = annexNumber(cell->min, table->id);
    QString text = cell->max != cell->min ? rangeText(lo, annexNumber(cell->max, table->id), lang) : lo;
    if (cell->approximate) {
        text = pick(lang, "about ", "约 ") + text;
    }
    return text;
}

int annexDecimals(const std::string& table) { return table == "B.1" || table == "B.3" ? 2 : -1; }

QString annexNumber(double value, const std::string& table) {
    const int decimals = annexDecimals(table);
    return decimals < 0 ? exactNumber(value) : QLocale::c().toString(value, 'f', decimals);
}

namespace {
// The cell an Annex B basis cites, when it exists and holds a value.
const std::optional<AnnexValue>* citedCell(const Basis& basis) {
    const AnnexTable* table = basis.kind == Basis::Kind::Annex ? findAnnexTable(basis.table.toStdString()) : nullptr;
    if (table == nullptr || basis.row < 0 || basis.row >= static_cast<int>(table->rows.size())) {
        return nullptr;
    }
    const auto& cells = table->rows[static_cast<std::size_t>(basis.row)].cells;
    if (basis.column < 0 || basis.column >= static_cast<int>(cells.size()) || !cells[static_cast<std::size_t>(basis.column)]) {
        return nullptr;
    }
    return &cells[static_cast<std::size_t>(basis.column)];
}
} // namespace

bool annexBasisModified(const Basis& basis, double lo, double hi) {
    const auto* cell = citedCell(basis);
    return cell != nullptr && (lo != (*cell)->min || hi != (*cell)->max);
}

bool annexBasisModified(const InputEntry& entry) {
    if (entry.kind == InputEntry::Kind::Choice) {
        return false;
    }
    const bool range = entry.kind == InputEntry::Kind::Range;
    return annexBasisModified(entry.basis, range ? entry.min : entry.value, range ? entry.max : entry.value);
}

QString basisText(const InputEntry& entry, Language lang) {
    const QString basis = basisText(entry.basis, lang);
    if (!annexBasisModified(entry)) {
        return basis;
    }
    return pick(lang, "modified from %1", "由 %1 修改").arg(basis);
}

QString basisText(const Basis& basis, Language lang) {
    switch (basis.kind) {
    case Basis::Kind::None: return pick(lang, "not given", "未注明");
    case Basis::Kind::Text: return basis.text;
    case Basis::Kind::Measured:
        return basis.text.isEmpty() ? pick(lang, "measured", "实测")
                                    : pick(lang, "measured: %1", "实测：%1").arg(basis.text);
    case Basis::Kind::Annex: {
        const AnnexTable* table = findAnnexTable(basis.table.toStdString());
        if (table == nullptr || basis.row < 0 || basis.row >= static_cast<int>(table->rows.size()) ||
            basis.column < 0 || basis.column >= static_cast<int>(table->columns.size())) {
            return pick(lang, "GB/T 33195-2016 Table %1", "GB/T 33195-2016 表 %1").arg(basis.table);
        }
        const AnnexRow& row = table->rows[static_cast<std::size_t>(basis.row)];
        const AnnexColumn& column = table->columns[static_cast<std::size_t>(basis.column)];
        QStringList where;
        const auto add = [&](const std::string& en, const std::string& zhText) {
            const std::string& s = zh(lang) ? zhText : en;
            if (!s.empty()) {
                where << QString::fromStdString(s);
            }
        };
        add(row.group, row.groupZh);
        add(row.label, row.labelZh);
        add(column.label, column.labelZh);
        const QString title = QString::fromStdString(zh(lang) ? table->titleZh : table->title);
        return pick(lang, "GB/T 33195-2016 Table %1 (%2): %3: %4", "GB/T 33195-2016 表 %1（%2）：%3：%4")
            .arg(basis.table, title, where.join(zh(lang) ? QStringLiteral("，") : QStringLiteral(", ")),
                 annexCellText(basis.table, basis.row, basis.column, lang));
    }
    }
    return {};
}

} // namespace crashspeed::casefile
