#include "models/core_text.h"

#include "casefile/case_text.h"

#include <QCoreApplication>
#include <QLocale>

namespace crashspeed::ui {

bool chineseActive() { return QLocale().language() == QLocale::Chinese; }

QString coreText(const char* text) {
    if (text == nullptr || *text == '\0') {
        return {};
    }
    return QCoreApplication::translate("core", text);
}

QString formTitle(const FormSpec& form) {
    const QString translated = coreText(form.title);
    if (chineseActive() && !form.titleZh.empty() && translated == QString::fromUtf8(form.title)) {
        return QString::fromStdString(form.titleZh);
    }
    return translated;
}

QString formReference(const FormSpec& form) {
    return casefile::formReference(form, chineseActive() ? casefile::Language::Chinese : casefile::Language::English);
}

QString messageText(const Message& message, const FormSpec* form) { return casefile::messageText(message, form); }

QString unitText(const std::string& unit) { return casefile::unitText(unit); }

QString symbolText(const std::string& symbol) { return QString::fromStdString(symbol); }

QString inputShortName(const InputSpec& spec) { return spec.isChoice() ? coreText(spec.name) : symbolText(spec.symbol); }

QString erratumText(const Erratum& erratum) {
    //: An erratum of a reference: %1 erratum id, %2 where, %3 what is printed, %4 what is used.
    return QCoreApplication::translate("crashspeed::ui", "Erratum %1, %2: printed %3; used: %4")
        .arg(QString::fromUtf8(erratum.id), coreText(erratum.where), coreText(erratum.printed),
             coreText(erratum.applied));
}

} // namespace crashspeed::ui
