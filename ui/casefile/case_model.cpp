#include "casefile/case_model.h"

#include "form.h"
#include "git_version.h"

#include <QTimeZone>

#include <algorithm>
#include <cmath>

namespace crashspeed::casefile {

const InputEntry* Calculation::input(const QString& parameter) const {
    for (const auto& entry : inputs) {
        if (entry.parameter == parameter) {
            return &entry;
        }
    }
    return nullptr;
}

InputEntry* Calculation::input(const QString& parameter) {
    for (auto& entry : inputs) {
        if (entry.parameter == parameter) {
            return &entry;
        }
    }
    return nullptr;
}

const UncertainInput* Uncertainty::input(const QString& parameter) const {
    for (const auto& u : inputs) {
        if (u.parameter == parameter) {
            return &u;
        }
    }
    return nullptr;
}

int formatVersionFor(const Case& c) {
    const auto any = [&c](auto&& has) { return std::any_of(c.calculations.begin(), c.calculations.end(), has); };
    if (any([](const Calculation& calc) {
            return std::any_of(calc.inputs.begin(), calc.inputs.end(), [](const InputEntry& e) { return e.link.has_value(); });
        })) {
        return 3;
    }
    return any([](const Calculation& calc) { return calc.uncertainty.has_value(); }) ? 2 : 1;
}

Calculation newCalculation(const FormSpec& form) {
    Calculation c;
    c.formId = QString::fromStdString(form.id);
    for (const auto& spec : form.inputs) {
        const QString id = QString::fromStdString(spec.id);
        if (spec.isChoice()) {
            const auto index = static_cast<std::size_t>(std::lround(spec.defaultValue));
            c.inputs.push_back(InputEntry::choiceOf(
                id, index < spec.choices.size() ? QString::fromStdString(spec.choices[index].id) : QString()));
        } else {
            c.inputs.push_back(InputEntry::number(id, spec.defaultValue));
        }
    }
    return c;
}

QString softwareVersion() { return QStringLiteral(CRASHSPEED_VERSION); }
QString softwareCommit() { return QStringLiteral(CRASHSPEED_GIT_COMMIT); }

WriterInfo currentWriter() {
    WriterInfo w;
    w.version = softwareVersion();
    w.commit = softwareCommit();
    QDateTime now = QDateTime::currentDateTimeUtc();
    now.setTime(QTime(now.time().hour(), now.time().minute(), now.time().second()));
    w.saved = now;
    return w;
}

QString basisKindId(Basis::Kind kind) {
    switch (kind) {
    case Basis::Kind::None: return QStringLiteral("none");
    case Basis::Kind::Text: return QStringLiteral("text");
    case Basis::Kind::Annex: return QStringLiteral("annex");
    case Basis::Kind::Measured: return QStringLiteral("measured");
    }
    return QStringLiteral("none");
}

QString distributionId(Distribution::Kind kind) {
    switch (kind) {
    case Distribution::Kind::Fixed: return QStringLiteral("fixed");
    case Distribution::Kind::Uniform: return QStringLiteral("uniform");
    case Distribution::Kind::Normal: return QStringLiteral("normal");
    case Distribution::Kind::Triangular: return QStringLiteral("triangular");
    }
    return QStringLiteral("fixed");
}

QString roleId(Attachment::Role role) {
    switch (role) {
    case Attachment::Role::SceneDiagram: return QStringLiteral("scene-diagram");
    case Attachment::Role::Supplementary: return QStringLiteral("supplementary");
    case Attachment::Role::Other: return QStringLiteral("other");
    }
    return QStringLiteral("other");
}

} // namespace crashspeed::casefile
