#include "models/core_text.h"

#include <QCoreApplication>

namespace crashspeed::ui {

bool chineseActive() { return casefile::interfaceLanguage() == casefile::Language::Chinese; }

QString symbolText(const std::string& symbol) { return QString::fromStdString(symbol); }

QString inputShortName(const InputSpec& spec) { return spec.isChoice() ? coreText(spec.name) : displaySymbol(spec); }

QString erratumText(const Erratum& erratum) {
    //: An erratum of a reference: %1 erratum id, %2 where, %3 what is printed, %4 what is used.
    return QCoreApplication::translate("crashspeed::ui", "Erratum %1, %2: printed %3; used: %4")
        .arg(QString::fromUtf8(erratum.id), coreText(erratum.where), coreText(erratum.printed),
             coreText(erratum.applied));
}

} // namespace crashspeed::ui
