#include "models/uncertainty_case.h"

#include <algorithm>

namespace crashspeed::ui {
namespace {

bool sameDistribution(const Distribution& x, const Distribution& y) {
    return x.kind == y.kind && x.a == y.a && x.b == y.b && x.c == y.c;
}

} // namespace

std::optional<casefile::Uncertainty> keptUncertainty(const UncertaintyModel& model, const std::vector<InputValue>& values) {
    if (!model.kept || values.size() != model.form().inputs.size()) {
        return std::nullopt;
    }
    const FormSpec& form = model.form();
    casefile::Uncertainty u;
    u.samples = static_cast<int>(std::clamp<std::uint64_t>(model.samples, casefile::limits::kMinSamples, casefile::limits::kMaxSamples));
    u.seed = static_cast<int>(std::clamp<std::uint64_t>(model.seed, 1, casefile::limits::kMaxSeed));
    u.percentiles = model.percentiles;
    std::vector<bool> normal(form.inputs.size(), false);
    for (int i : model.eligibleInputs()) {
        const Distribution d = model.distribution(i, values[static_cast<std::size_t>(i)]);
        if (d.kind == DistributionKind::Fixed) {
            continue;
        }
        normal[static_cast<std::size_t>(i)] = d.kind == DistributionKind::Normal;
        u.inputs.push_back({QString::fromStdString(form.inputs[static_cast<std::size_t>(i)].id), d.kind, d.a, d.b, d.c});
    }
    for (const auto& pair : model.correlations) {
        const auto id = [&](int i) { return QString::fromStdString(form.inputs[static_cast<std::size_t>(i)].id); };
        const bool usable = pair.first >= 0 && pair.second >= 0 && pair.first != pair.second &&
                            normal[static_cast<std::size_t>(pair.first)] && normal[static_cast<std::size_t>(pair.second)] &&
                            pair.r != 0 && pair.r > -1 && pair.r < 1;
        const bool repeated = std::any_of(u.correlations.begin(), u.correlations.end(), [&](const casefile::UncertainCorrelation& c) {
            return (c.first == id(pair.first) && c.second == id(pair.second)) || (c.first == id(pair.second) && c.second == id(pair.first));
        });
        if (usable && !repeated) {
            u.correlations.push_back({id(pair.first), id(pair.second), pair.r});
        }
    }
    return u;
}

UncertaintyModel::State uncertaintyState(const FormSpec& form, const std::optional<casefile::Uncertainty>& kept,
                                         const std::vector<InputValue>& values) {
    UncertaintyModel model(form);
    if (!kept || values.size() != form.inputs.size()) {
        return model.state();
    }
    for (int i : model.eligibleInputs()) {
        const InputSpec& spec = form.inputs[static_cast<std::size_t>(i)];
        const InputValue& value = values[static_cast<std::size_t>(i)];
        const casefile::UncertainInput* listed = kept->input(QString::fromStdString(spec.id));
        if (listed == nullptr) {
            if (value.ranged()) {
                model.setKind(i, DistributionKind::Fixed);  // a range the set-up keeps fixed
            }
            continue;
        }
        const Distribution d = listed->distribution();
        if (value.ranged() && d.kind == DistributionKind::Uniform && d.a == *value.lo && d.b == *value.hi) {
            continue;  // the panel's own default: uniform on its range
        }
        if (sameDistribution(d, UncertaintyModel::suggested(d.kind, spec, value))) {
            model.setKind(i, d.kind);
        } else {
            model.setCustom(i, d);
        }
    }
    for (const auto& c : kept->correlations) {
        model.correlations.push_back({form.inputIndex(c.first.toStdString()), form.inputIndex(c.second.toStdString()), c.r});
    }
    model.samples = static_cast<std::uint64_t>(kept->samples);
    model.seed = static_cast<std::uint64_t>(kept->seed);
    model.percentiles = kept->percentiles;  // as the file says, also when they are not the panel's usual ones
    model.kept = true;
    return model.state();
}

} // namespace crashspeed::ui
