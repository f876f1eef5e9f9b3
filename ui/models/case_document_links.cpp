// CaseDocument: linked inputs (issue #17): linking and unlinking as undo
// steps, the panels' joint evaluation, following the upstream outputs, and
// the removal of a calculation others take inputs from.
#include "models/case_document.h"

#include "models/case_bridge.h"
#include "models/case_commands.h"
#include "models/case_links.h"
#include "models/core_text.h"
#include "models/uncertainty_case.h"
#include "casefile/case_chain.h"
#include "casefile/case_json.h"
#include "registry.h"

#include <QUndoStack>

#include <algorithm>

namespace crashspeed::ui {
namespace {

// A linked input as a typed one: its value, or its band as a range.
InputState unlinkedState(const InputSpec& spec, const InputState& state) {
    return stateFromEntry(spec, unlinkedEntry(entryFromState(spec, state)));
}

// The state of a linked input from its resolved entry, with the basis the
// panel has.
InputState resolvedState(const InputSpec& spec, const InputState& now, const casefile::InputEntry& entry) {
    InputState s = stateFromEntry(spec, entry);
    s.basis = now.basis;
    s.measured = now.measured;
    s.basisNote = now.basisNote;
    return s;
}

} // namespace

std::optional<BandedResult> CaseDocument::jointEvaluation(const Panel& p) const {
    const int index = p.calculation == 0 ? -1 : indexOfCalculation(p.calculation);
    if (index < 0 || !anyLinked(p.model.inputs())) {
        return std::nullopt;
    }
    // The case with this calculation as the panel has it (evaluate runs
    // before the document writes the edit into the case).
    casefile::Case c = case_;
    casefile::Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    for (int i = 0; i < p.model.inputCount(); ++i) {
        if (casefile::InputEntry* entry = calc.input(QString::fromStdString(p.model.spec(i).id))) {
            *entry = entryFromState(p.model.spec(i), p.model.input(i));
        }
    }
    return casefile::evaluateInCase(c, index).result;
}

void CaseDocument::followLinks(int changed) {
    casefile::resolveLinks(case_);
    for (auto& [formId, p] : panels_) {
        const int index = p->calculation == 0 ? -1 : indexOfCalculation(p->calculation);
        if (index < 0 || index == changed || !anyLinked(p->model.inputs())) {
            continue;
        }
        if (changed >= 0) {
            const std::vector<int> upstream = casefile::upstreamOf(case_, index);
            if (std::find(upstream.begin(), upstream.end(), changed) == upstream.end()) {
                continue;
            }
        }
        const casefile::Calculation& calc = case_.calculations[static_cast<std::size_t>(index)];
        std::vector<InputState> states = p->model.inputs();
        for (int i = 0; i < p->model.inputCount(); ++i) {
            const InputSpec& spec = p->model.spec(i);
            const casefile::InputEntry* entry = calc.input(QString::fromStdString(spec.id));
            if (states[static_cast<std::size_t>(i)].link && entry != nullptr && entry->link) {
                states[static_cast<std::size_t>(i)] = resolvedState(spec, states[static_cast<std::size_t>(i)], *entry);
            }
        }
        p->model.setInputs(states);  // derived state: no undo step of its own
        emit panelEdited(formId);
    }
}

std::optional<casefile::Uncertainty> CaseDocument::keptSetup(const UncertaintyModel& u, const FormModel& m) {
    std::optional<casefile::Uncertainty> kept = keptUncertainty(u, m.values());
    if (kept) {
        std::erase_if(kept->inputs, [&m](const casefile::UncertainInput& in) {
            const int i = m.indexOf(in.parameter.toStdString());
            return i >= 0 && m.input(i).link.has_value();
        });
        std::erase_if(kept->correlations, [&kept](const casefile::UncertainCorrelation& r) {
            return kept->input(r.first) == nullptr || kept->input(r.second) == nullptr;
        });
    }
    return kept;
}

std::optional<CaseDocument::ChainRun> CaseDocument::chainRun(const QString& formId, const UncertaintyModel& draft) const {
    const Panel* p = findPanel(formId);
    const int index = panelCalculation(formId);
    if (p == nullptr || index < 0 || !anyLinked(p->model.inputs())) {
        return std::nullopt;
    }
    ChainRun run{case_, index};
    casefile::Calculation& calc = run.c.calculations[static_cast<std::size_t>(index)];
    for (int i = 0; i < p->model.inputCount(); ++i) {
        if (casefile::InputEntry* entry = calc.input(QString::fromStdString(p->model.spec(i).id))) {
            *entry = entryFromState(p->model.spec(i), p->model.input(i));
        }
    }
    // The draft as if kept: a run uses the set-up on the screen.
    UncertaintyModel shown = draft;
    shown.kept = true;
    calc.uncertainty = keptSetup(shown, p->model);
    return run;
}

QByteArray CaseDocument::upstreamState(const QString& formId) const {
    const int index = panelCalculation(formId);
    if (index < 0) {
        return {};
    }
    casefile::Case upstream;
    for (const int k : casefile::upstreamOf(case_, index)) {
        if (k != index) {
            upstream.calculations.push_back(case_.calculations[static_cast<std::size_t>(k)]);
        }
    }
    return upstream.calculations.empty() ? QByteArray() : casefile::canonicalContent(upstream);
}

void CaseDocument::dropScratchLinks() {
    for (auto& [formId, p] : panels_) {
        if (p->calculation != 0 || !anyLinked(p->model.inputs())) {
            continue;
        }
        std::vector<InputState> states = p->model.inputs();
        for (std::size_t i = 0; i < states.size(); ++i) {
            if (states[i].link) {
                states[i] = unlinkedState(p->model.form().inputs[i], states[i]);
            }
        }
        p->model.setInputs(states);
        emit panelEdited(formId);
    }
}

bool CaseDocument::linkInput(const QString& formId, int input, const casefile::InputLink& link) {
    Panel* p = panel(formId);
    const int index = panelCalculation(formId);
    if (p == nullptr || index < 0 || input < 0 || input >= p->model.inputCount() ||
        link.calculation < 0 || link.calculation >= calculationCount() || !casefile::mayLink(case_, index, link.calculation)) {
        return false;
    }
    const InputSpec& spec = p->model.spec(input);
    const auto candidates = linkCandidates(case_, index, spec);
    if (std::none_of(candidates.begin(), candidates.end(), [&](const LinkCandidate& c) { return c.link == link; })) {
        return false;  // another unit, a choice, or an unknown output
    }
    // Its value and band now; followLinks keeps them current.
    casefile::Case c = case_;
    casefile::Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    casefile::InputEntry* entry = calc.input(QString::fromStdString(spec.id));
    if (entry == nullptr) {
        return false;
    }
    *entry = casefile::InputEntry::linked(entry->parameter, link.calculation, link.output, entry->basis);
    casefile::resolveLinks(c);
    const InputState& before = p->model.input(input);
    const InputState after = resolvedState(spec, before, *entry);
    editInput(formId, input, after, InputEdit::link);
    return true;
}

void CaseDocument::unlinkInput(const QString& formId, int input) {
    Panel* p = panel(formId);
    if (p == nullptr || input < 0 || input >= p->model.inputCount() || !p->model.input(input).link) {
        return;
    }
    editInput(formId, input, unlinkedState(p->model.spec(input), p->model.input(input)), InputEdit::link);
}

CaseDocument::Snapshot CaseDocument::snapshot() const {
    Snapshot s{case_.calculations, ids_, {}};
    for (const auto& [formId, p] : panels_) {
        s.panels.emplace(formId, panelState(*p));
    }
    return s;
}

void CaseDocument::restore(const Snapshot& s) {
    case_.calculations = s.calculations;
    ids_ = s.ids;
    casefile::resolveLinks(case_);
    QStringList rebound;
    for (const auto& [formId, state] : s.panels) {
        Panel* p = panel(formId);
        if (p->calculation != state.calculation) {
            rebound << formId;
        }
        p->calculation = state.calculation;
        p->model.setInputs(state.inputs);
        p->uncertainty.setState(state.uncertainty);
        emit uncertaintyChanged(formId);
        emit panelEdited(formId);
    }
    followLinks(-1);  // the linked values of the calculations as they now are
    for (const QString& formId : rebound) {
        emit bindingChanged(formId);
    }
    emit calculationsChanged();
}

void CaseDocument::removeCalculation(int index) {
    if (index < 0 || index >= calculationCount()) {
        return;
    }
    const Snapshot before = snapshot();
    Snapshot after = before;
    after.calculations = calculationsWithout(case_, index);
    after.ids.erase(after.ids.begin() + index);
    const quint64 removed = calculationId(index);
    for (auto& [formId, state] : after.panels) {
        const FormSpec& form = panel(formId)->model.form();
        const bool unbound = state.calculation == removed;
        if (unbound) {
            state.calculation = 0;  // it keeps what it shows, as a scratch state
        }
        for (std::size_t i = 0; i < state.inputs.size(); ++i) {
            InputState& in = state.inputs[i];
            if (!in.link) {
                continue;
            }
            const auto link = unbound ? std::nullopt : linkAfterRemoval(*in.link, index);
            if (link) {
                in.link = link;
            } else {
                in = unlinkedState(form.inputs[i], in);  // a scratch state takes from no calculation
            }
        }
    }
    const casefile::Calculation& calc = calculation(index);
    const FormSpec* form = findForm(calc.formId.toStdString());
    stack_->push(new DocumentCommand(
        this, tr("Remove calculation %1 (%2)").arg(index + 1).arg(form != nullptr ? formTitle(*form) : calc.formId),
        [this, after] { restore(after); }, [this, before] { restore(before); }));
    autosaveNow();
}

} // namespace crashspeed::ui
