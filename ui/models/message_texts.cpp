#include "models/message_texts.h"

#include "models/annex_format.h"
#include "models/core_text.h"

#include "errata.h"

#include <QCoreApplication>

namespace crashspeed::ui {

QStringList warningTexts(const FormModel& model) {
    QStringList out;
    const auto& evaluation = model.evaluation();
    if (!evaluation.ok()) {
        return out;
    }
    for (const auto& w : evaluation.result.nominal.warnings) {
        out << messageText(w, &model.form());
    }
    if (evaluation.result.failedSamples > 0) {
        out << QCoreApplication::translate("crashspeed::ui::MessageView", "Part of the ranges has no physical solution (%1 of %2 sampled points); the band covers the rest.")
                   .arg(evaluation.result.failedSamples)
                   .arg(evaluation.result.samples);
    }
    if (evaluation.result.hasBands()) {
        // A linked calculation's bands are joint over its chain (casefile/case_chain.h).
        out << (anyLinked(model.inputs()) ? QCoreApplication::translate("crashspeed::ui::MessageView",
                                                     "Values are at the midpoint of each range, this calculation's and those of the calculations it takes inputs from; the band is the smallest and largest value over all of them.")
                       : QCoreApplication::translate("crashspeed::ui::MessageView", "Values are at the midpoint of each range; the band is the smallest and largest value over all the ranges."));
    }
    return out;
}

QStringList noteTexts(const FormSpec& form) {
    QStringList out;
    for (const char* note : form.notes) {
        out << coreText(note);
    }
    return out;
}

QStringList errataTexts(const FormSpec& form) {
    QStringList out;
    for (const auto& id : form.errata) {
        if (const Erratum* e = findErratum(id)) {
            out << erratumText(*e);
        }
    }
    return out;
}

QStringList basisTexts(const FormModel& model) {
    QStringList out;
    for (int i = 0; i < model.inputCount(); ++i) {
        if (model.input(i).basis.valid()) {
            out << QStringLiteral("%1: %2").arg(displaySymbol(model.spec(i)), inputBasisText(model.input(i)));
        }
    }
    return out;
}

QString inputBasisText(const InputState& state) {
    if (state.basis.valid()) {
        return annexBasisText(state.basis, !state.valid() || annexValueModified(state.basis, state.value));
    }
    const QString note = state.basisNote.trimmed();
    if (state.measured) {
        return note.isEmpty() ? QCoreApplication::translate("crashspeed::ui::InputRow", "measured")
                              : QCoreApplication::translate("crashspeed::ui::InputRow", "measured: %1").arg(note);
    }
    return note;
}

} // namespace crashspeed::ui
