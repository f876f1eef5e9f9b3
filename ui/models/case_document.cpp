#include "models/case_document.h"

#include "models/case_commands.h"

#include "models/case_bridge.h"
#include "casefile/case_chain.h"
#include "casefile/case_eval.h"
#include "models/core_text.h"
#include "registry.h"
#include "models/uncertainty_case.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>

#include <algorithm>
#include <functional>

namespace crashspeed::ui {
namespace {

constexpr int kAutosaveMs = 30000;
const QString kRecoverySuffix = QStringLiteral(".crashspeed-recovery.json");

QString& recoveryDirOverride() {
    static QString dir;  // test hook only (setRecoveryDirectory)
    return dir;
}


// Attachments are compared by their shared data first: a case's images are
// not compared byte by byte on every keystroke.
bool sameAttachments(const std::vector<casefile::Attachment>& a, const std::vector<casefile::Attachment>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto& x = a[i];
        const auto& y = b[i];
        if (x.role != y.role || x.name != y.name || x.mimeType != y.mimeType || x.description != y.description) {
            return false;
        }
        if (x.data.constData() != y.data.constData() && x.data != y.data) {
            return false;
        }
    }
    return true;
}

bool sameCase(const casefile::Case& a, const casefile::Case& b) {
    return a.metadata == b.metadata && a.calculations == b.calculations && sameAttachments(a.attachments, b.attachments);
}

} // namespace

CaseDocument::CaseDocument(QObject* parent)
    : QObject(parent), stack_(new QUndoStack(this)), autosave_(new QTimer(this)) {
    autosave_->setSingleShot(true);
    autosave_->setInterval(kAutosaveMs);
    connect(autosave_, &QTimer::timeout, this, [this] { autosaveNow(); });
}

CaseDocument::~CaseDocument() {
    // Not closed through the window (which asks, then saves or discards):
    // unsaved changes stay in the recovery file for the next start.
    if (modified_ && !discarded_) {
        autosaveNow();
    } else {
        removeOwnRecovery();
    }
    stack_->blockSignals(true);  // its teardown is nobody's business
}

QString CaseDocument::displayName() const {
    if (path_.isEmpty()) {
        return tr("Untitled");
    }
    return readOnly_ ? tr("%1 (read-only)").arg(QFileInfo(path_).fileName()) : QFileInfo(path_).fileName();
}

int CaseDocument::indexOfCalculation(quint64 id) const {
    const auto it = std::find(ids_.begin(), ids_.end(), id);
    return it == ids_.end() ? -1 : static_cast<int>(it - ids_.begin());
}

// ---- Files ---------------------------------------------------------------------------------------

void CaseDocument::replaceCase(casefile::Case c, const QString& path, bool modified) {
    stack_->clear();
    discarded_ = false;
    case_ = std::move(c);
    casefile::resolveLinks(case_);  // a read case has them already; a restored or new one too
    saved_ = modified ? casefile::Case{} : case_;
    forceModified_ = modified;
    ids_.clear();
    for (std::size_t i = 0; i < case_.calculations.size(); ++i) {
        ids_.push_back(nextId_++);
    }
    // The panel of every form the case has calculations of shows its first
    // one (and edits it), so that panel and case agree; the other panels
    // keep what they show, as scratch states, until one is opened.
    for (auto& [id, panel] : panels_) {
        if (panel->calculation != 0) {
            panel->calculation = 0;
            emit bindingChanged(id);
        }
    }
    for (std::size_t i = 0; i < case_.calculations.size(); ++i) {
        const casefile::Calculation& calc = case_.calculations[i];
        Panel* p = panel(calc.formId);
        if (p != nullptr && p->calculation == 0) {
            applyPanelState(calc.formId, openedState(*p, calc, ids_[i]));
        }
    }
    dropScratchLinks();
    path_ = path;
    readOnly_ = false;
    guard_.release();
    guard_.forget();
    removeOwnRecovery();
    emit fileChanged(path_);
    emit caseReplaced();
    emit calculationsChanged();
    emit caseInfoChanged();
    changed();
    stack_->setClean();
}

void CaseDocument::newCase() { replaceCase({}, QString(), false); }

void CaseDocument::setCase(casefile::Case c, const QString& path, bool readOnly) {
    const QString absolute = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    replaceCase(std::move(c), absolute, false);
    if (!absolute.isEmpty()) {
        readOnly_ = readOnly;
        if (!readOnly) {
            guard_.lock(absolute);  // held by another: opened anyway, without it
        }
        guard_.remember(absolute);
        emit fileChanged(path_);
    }
}

casefile::ReadResult CaseDocument::open(const QString& path) {
    casefile::ReadResult r = casefile::loadCase(path);
    if (r.ok()) {
        setCase(*r.value, path, otherHolder(path).has_value());
    }
    return r;
}

casefile::SaveResult CaseDocument::saveAs(const QString& path) {
    if (path.isEmpty()) {
        return {false, tr("no file name given")};
    }
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool renamed = absolute != path_;
    if (!renamed && readOnly_) {
        return {false, tr("%1 was opened read-only, because another CrashSpeed has it open; save the case under another name")
                           .arg(QDir::toNativeSeparators(absolute))};
    }
    if (const auto holder = guard_.otherHolder(absolute); renamed && holder) {
        return {false, tr("%1 is open in another CrashSpeed (process %2 on %3); save the case under another name")
                           .arg(QDir::toNativeSeparators(absolute)).arg(holder->pid).arg(holder->host)};
    }
    casefile::SaveResult r = casefile::saveCase(case_, path);
    if (!r.ok) {
        // The previous file is intact; the changes stay unsaved here and,
        // when it can be written, in the recovery file.
        autosaveNow();
        return r;
    }
    if (renamed || !guard_.holdsLockOf(absolute)) {
        guard_.lock(absolute);
    }
    guard_.remember(absolute);
    const bool wasReadOnly = readOnly_;
    readOnly_ = false;
    path_ = absolute;
    saved_ = case_;
    forceModified_ = false;
    stack_->setClean();
    changed();
    removeOwnRecovery();
    if (renamed || wasReadOnly) {
        emit fileChanged(path_);
    }
    return r;
}

void CaseDocument::discard() {
    discarded_ = true;
    autosave_->stop();
    removeOwnRecovery();
}

// ---- Calculations --------------------------------------------------------------------------------

int CaseDocument::addToCase(const QString& formId) {
    Panel* p = panel(formId);
    if (p == nullptr || calculationCount() >= casefile::limits::kMaxCalculations) {
        return -1;
    }
    casefile::Calculation calc = calculationFromModel(p->model);
    calc.uncertainty = keptSetup(*p);
    const int index = calculationCount();
    const quint64 id = nextId_++;
    const quint64 previous = p->calculation;
    stack_->push(new DocumentCommand(
        this, tr("Add %1 to the case").arg(formTitle(p->model.form())),
        [this, formId, calc, index, id] {
            case_.calculations.insert(case_.calculations.begin() + index, calc);
            ids_.insert(ids_.begin() + index, id);
            panel(formId)->calculation = id;
            emit calculationsChanged();
            emit bindingChanged(formId);
        },
        [this, formId, index, previous] {
            case_.calculations.erase(case_.calculations.begin() + index);
            ids_.erase(ids_.begin() + index);
            panel(formId)->calculation = previous;
            emit calculationsChanged();
            emit bindingChanged(formId);
        }));
    autosaveNow();  // an important edit: on disk at once
    return index;
}

void CaseDocument::openCalculation(int index) {
    if (index < 0 || index >= calculationCount()) {
        return;
    }
    const casefile::Calculation& calc = calculation(index);
    Panel* p = panel(calc.formId);
    if (p == nullptr) {
        return;
    }
    const PanelState before = panelState(*p);
    const PanelState after = openedState(*p, calc, calculationId(index));
    bool same = before.calculation == after.calculation && before.inputs.size() == after.inputs.size() &&
                before.uncertainty == after.uncertainty;
    for (std::size_t i = 0; same && i < before.inputs.size(); ++i) {
        same = sameUserState(before.inputs[i], after.inputs[i]);
    }
    const QString formId = calc.formId;
    if (same) {
        emit bindingChanged(formId);  // shown as it is
        return;
    }
    // Undoable: the panel's previous state (perhaps scratch values) comes back.
    stack_->push(new DocumentCommand(
        this, tr("Open calculation %1").arg(index + 1), [this, formId, after] { applyPanelState(formId, after); },
        [this, formId, before] { applyPanelState(formId, before); }));
}

void CaseDocument::setCalculationText(int index, const QString& label, const QString& notes) {
    if (index < 0 || index >= calculationCount()) {
        return;
    }
    const casefile::Calculation& calc = calculation(index);
    if (calc.label == label && calc.notes == notes) {
        return;
    }
    const quint64 id = calculationId(index);
    auto set = [this, id](const QString& l, const QString& n) {
        const int i = indexOfCalculation(id);
        if (i >= 0) {
            case_.calculations[static_cast<std::size_t>(i)].label = l;
            case_.calculations[static_cast<std::size_t>(i)].notes = n;
            emit calculationsChanged();
        }
    };
    const QString oldLabel = calc.label;
    const QString oldNotes = calc.notes;
    stack_->push(new DocumentCommand(
        this, tr("Rename calculation %1").arg(index + 1), [set, label, notes] { set(label, notes); },
        [set, oldLabel, oldNotes] { set(oldLabel, oldNotes); }));
}

void CaseDocument::setCaseInfo(const casefile::Metadata& metadata, const std::vector<casefile::Attachment>& attachments) {
    if (metadata == case_.metadata && sameAttachments(attachments, case_.attachments)) {
        return;
    }
    auto set = [this](const casefile::Metadata& m, const std::vector<casefile::Attachment>& a) {
        case_.metadata = m;
        case_.attachments = a;
        emit caseInfoChanged();
    };
    const casefile::Metadata oldMetadata = case_.metadata;
    const std::vector<casefile::Attachment> oldAttachments = case_.attachments;
    stack_->push(new DocumentCommand(
        this, tr("Edit the case information"), [set, metadata, attachments] { set(metadata, attachments); },
        [set, oldMetadata, oldAttachments] { set(oldMetadata, oldAttachments); }));
    autosaveNow();
}

// ---- Panels --------------------------------------------------------------------------------------

CaseDocument::Panel* CaseDocument::panel(const QString& formId) {
    if (const auto it = panels_.find(formId); it != panels_.end()) {
        return it->second.get();
    }
    const FormSpec* form = findForm(formId.toStdString());
    if (form == nullptr) {
        return nullptr;
    }
    Panel* p = panels_.emplace(formId, std::make_unique<Panel>(*form)).first->second.get();
    p->model.setEvaluator([this, p](const FormModel&) { return jointEvaluation(*p); });
    return p;
}

const CaseDocument::Panel* CaseDocument::findPanel(const QString& formId) const {
    const auto it = panels_.find(formId);
    return it == panels_.end() ? nullptr : it->second.get();
}

int CaseDocument::panelCalculation(const QString& formId) const {
    const Panel* p = findPanel(formId);
    return p == nullptr || p->calculation == 0 ? -1 : indexOfCalculation(p->calculation);
}

CaseDocument::PanelState CaseDocument::openedState(const Panel& panel, const casefile::Calculation& calc, quint64 id) {
    const FormSpec& form = panel.model.form();
    return PanelState{statesFromCalculation(form, calc), id,
                      uncertaintyState(form, calc.uncertainty, casefile::inputValues(calc, form))};
}

QString CaseDocument::calculationProblem(int index) const {
    const quint64 id = index >= 0 && index < calculationCount() ? calculationId(index) : 0;
    for (const auto& [formId, p] : panels_) {
        if (id != 0 && p->calculation == id && p->model.firstInvalid() >= 0) {
            return p->model.evaluationProblem();
        }
    }
    return {};
}

CaseDocument::PanelState CaseDocument::panelState(const Panel& panel) const {
    return PanelState{panel.model.inputs(), panel.calculation, panel.uncertainty.state()};
}

void CaseDocument::applyPanelState(const QString& formId, const PanelState& state) {
    Panel* p = panel(formId);
    // Bound first: the evaluation of a linked calculation is its chain's.
    const bool rebound = p->calculation != state.calculation;
    p->calculation = state.calculation;
    p->model.setInputs(state.inputs);
    p->uncertainty.setState(state.uncertainty);
    syncCalculation(*p);
    followLinks(p->calculation == 0 ? -1 : indexOfCalculation(p->calculation));
    emit uncertaintyChanged(formId);
    emit panelEdited(formId);
    if (rebound) {
        emit bindingChanged(formId);
        emit calculationsChanged();
    }
}

void CaseDocument::syncCalculation(const Panel& p) {
    const int index = p.calculation == 0 ? -1 : indexOfCalculation(p.calculation);
    if (index < 0) {
        return;
    }
    casefile::Calculation& calc = case_.calculations[static_cast<std::size_t>(index)];
    for (int i = 0; i < p.model.inputCount(); ++i) {
        const InputSpec& spec = p.model.spec(i);
        if (casefile::InputEntry* entry = calc.input(QString::fromStdString(spec.id))) {
            *entry = entryFromState(spec, p.model.input(i));
        }
    }
    calc.uncertainty = keptSetup(p);
    emit calculationEdited(index);
}

void CaseDocument::applyUncertainty(const QString& formId, const UncertaintyModel::State& state) {
    Panel* p = panel(formId);
    if (p == nullptr) {
        return;
    }
    p->uncertainty.setState(state);
    syncCalculation(*p);
    emit uncertaintyChanged(formId);  // its views follow
    emit panelEdited(formId);
    changed();
}

void CaseDocument::editUncertainty(const QString& formId, const UncertaintyModel::State& after, const QString& what) {
    Panel* p = panel(formId);
    if (p == nullptr || after == p->uncertainty.state()) {
        return;
    }
    const UncertaintyModel::State before = p->uncertainty.state();
    const QString text = after.kept != before.kept
                             ? (after.kept ? tr("Keep the uncertainty set-up of %1") : tr("Drop the uncertainty set-up of %1"))
                                   .arg(formTitle(p->model.form()))
                             : tr("Edit the uncertainty set-up of %1").arg(formTitle(p->model.form()));
    stack_->push(new UncertaintyCommand(this, formId, before, after, what, text));
}

void CaseDocument::applyInput(const QString& formId, int input, const InputState& state) {
    Panel* p = panel(formId);
    if (p == nullptr || input < 0 || input >= p->model.inputCount()) {
        return;
    }
    p->model.setInput(input, state);  // the panel follows the model
    if (const int index = p->calculation == 0 ? -1 : indexOfCalculation(p->calculation); index >= 0) {
        const InputSpec& spec = p->model.spec(input);
        casefile::Calculation& calc = case_.calculations[static_cast<std::size_t>(index)];
        if (casefile::InputEntry* entry = calc.input(QString::fromStdString(spec.id))) {
            *entry = entryFromState(spec, p->model.input(input));
        }
        calc.uncertainty = keptSetup(*p);  // its parameters may follow the input
        followLinks(index);
        emit calculationEdited(index);
    }
    emit panelEdited(formId);
    changed();
}

void CaseDocument::editInput(const QString& formId, int input, const InputState& after, InputEdit kind, int session) {
    Panel* p = panel(formId);
    if (p == nullptr || input < 0 || input >= p->model.inputCount()) {
        return;
    }
    const InputState& before = p->model.input(input);
    if (sameUserState(before, after)) {
        return;
    }
    const QString symbol = inputShortName(p->model.spec(input));
    QString text;
    switch (kind) {
    case InputEdit::text:
    case InputEdit::low:
    case InputEdit::high: text = tr("Edit %1").arg(symbol); break;
    case InputEdit::range: text = after.ranged ? tr("Make %1 a range").arg(symbol) : tr("Make %1 a single value").arg(symbol); break;
    case InputEdit::choice: text = tr("Choose %1").arg(symbol); break;
    case InputEdit::annex: text = tr("Take %1 from Annex B").arg(symbol); break;
    case InputEdit::basis: text = tr("Change the basis of %1").arg(symbol); break;
    case InputEdit::link:
        text = after.link ? tr("Take %1 from calculation %2").arg(symbol).arg(after.link->calculation + 1)
                          : tr("Unlink %1").arg(symbol);
        break;
    }
    stack_->push(new InputCommand(this, formId, input, before, after, kind, session, text));
}

void CaseDocument::resetInputs(const QString& formId) {
    Panel* p = panel(formId);
    if (p == nullptr) {
        return;
    }
    const PanelState before = panelState(*p);
    const PanelState after{p->model.defaultInputs(), p->calculation, p->uncertainty.state()};
    stack_->push(new DocumentCommand(
        this, tr("Reset the inputs of %1").arg(formTitle(p->model.form())),
        [this, formId, after] { applyPanelState(formId, after); },
        [this, formId, before] { applyPanelState(formId, before); }));
}

QStringList CaseDocument::invalidInputs() const {
    QStringList out;
    for (const auto& [formId, p] : panels_) {
        const int index = p->calculation == 0 ? -1 : indexOfCalculation(p->calculation);
        for (int i = 0; index >= 0 && i < p->model.inputCount(); ++i) {
            if (!p->model.input(i).valid()) {
                out << tr("calculation %1, %2").arg(index + 1).arg(displaySymbol(p->model.spec(i)));
            }
        }
    }
    return out;
}

void CaseDocument::changed() {
    discarded_ = false;  // a new edit after "don't save" is kept again
    recoveryCurrent_ = false;
    const bool modified = forceModified_ || !sameCase(case_, saved_);
    if (modified && !autosave_->isActive()) {
        autosave_->start();  // not restarted by every keystroke: at most one interval late
    }
    if (modified != modified_) {
        modified_ = modified;
        emit modifiedChanged(modified_);
    }
}

// ---- Recovery ------------------------------------------------------------------------------------

void CaseDocument::setRecoveryDirectory(const QString& dir) { recoveryDirOverride() = dir; }

QString CaseDocument::recoveryDirectory() {
    if (!recoveryDirOverride().isEmpty()) {
        return recoveryDirOverride();
    }
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

QStringList CaseDocument::orphanedRecoveryFiles() {
    const QDir dir(recoveryDirectory());
    if (!dir.exists()) {
        return {};
    }
    QStringList out;
    const QFileInfoList files =
        dir.entryInfoList({QLatin1Char('*') + kRecoverySuffix}, QDir::Files, QDir::Time);
    for (const QFileInfo& info : files) {
        // A live CrashSpeed holds the lock of its recovery file; a crashed
        // one's lock is stale (its process is gone) and is taken here.
        QLockFile lock(info.absoluteFilePath() + QStringLiteral(".lock"));
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) {
            out << info.absoluteFilePath();
        }
    }
    return out;
}

bool CaseDocument::removeRecoveryFile(const QString& file) {
    return QFile::remove(file) || !QFile::exists(file);
}

bool CaseDocument::restoreRecovery(const QString& file, QString* error) {
    const casefile::ReadResult r = casefile::loadRecovery(file);
    if (!r.ok()) {
        if (error != nullptr) {
            *error = r.error.text();
        }
        return false;
    }
    const QString original = r.recovery ? r.recovery->originalPath : QString();
    replaceCase(*r.value, original, true);
    // Ours first, then the old one goes: the edits are never only in memory.
    if (autosaveNow()) {
        removeRecoveryFile(file);
    }
    return true;
}

void CaseDocument::setAutosaveInterval(int ms) { autosave_->setInterval(ms); }

bool CaseDocument::ensureRecoveryFile() {
    if (!recoveryPath_.isEmpty()) {
        return true;
    }
    const QString dir = recoveryDirectory();
    if (!QDir().mkpath(dir)) {
        return false;
    }
    const QString name = QStringLiteral("%1-%2")
                             .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMddHHmmss")))
                             .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'));
    const QString path = QDir(dir).filePath(name + kRecoverySuffix);
    auto lock = std::make_unique<QLockFile>(path + QStringLiteral(".lock"));
    lock->setStaleLockTime(0);  // ours as long as this process lives
    if (!lock->tryLock(0)) {
        return false;
    }
    recoveryLock_ = std::move(lock);
    recoveryPath_ = path;
    return true;
}

bool CaseDocument::autosaveNow() {
    autosave_->stop();
    if (!modified_) {
        removeOwnRecovery();
        return true;
    }
    if (!ensureRecoveryFile()) {
        emit autosaveFailed(tr("cannot create a recovery file in %1").arg(QDir::toNativeSeparators(recoveryDirectory())));
        return false;
    }
    const casefile::SaveResult r = casefile::saveRecovery(case_, recoveryPath_, casefile::RecoveryInfo{path_});
    recoveryCurrent_ = r.ok;
    if (!r.ok) {
        emit autosaveFailed(r.error);
        autosave_->start();  // try again later
    }
    return r.ok;
}

void CaseDocument::removeOwnRecovery() {
    if (!recoveryPath_.isEmpty()) {
        QFile::remove(recoveryPath_);
        recoveryPath_.clear();
    }
    recoveryCurrent_ = false;
    recoveryLock_.reset();  // unlocks and removes the lock file
}

} // namespace crashspeed::ui
