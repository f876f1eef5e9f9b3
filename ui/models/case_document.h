// The open case as a document, apart from the widgets: the casefile::Case,
// its file, the undo stack every edit goes through, whether it has unsaved
// changes, the autosave (recovery) file; and the state of each form's panel
// with the case calculation the panel edits.
//
// Panels and the case: a panel shows one state of its form. It is either a
// scratch state (not in the case) or bound to one calculation of the case, and
// then every edit of the panel is also an edit of that calculation. "Add to
// case" stores the panel's state as a new calculation and binds the panel to
// it; opening a calculation puts it in its form's panel and binds it. Every
// change of a panel or of the case is a command on the one undo stack, so
// that undo and redo always find the panels and the case as they were.
#pragma once

#include "models/case_file_guard.h"
#include "casefile/case_io.h"
#include "casefile/case_model.h"
#include "models/form_model.h"
#include "models/uncertainty_model.h"

#include <QLockFile>
#include <QObject>
#include <QStringList>

#include <map>
#include <memory>
#include <vector>

class QTimer;
class QUndoStack;

namespace crashspeed::ui {

class CaseDocument : public QObject {
    Q_OBJECT

public:
    // One form's panel: what it shows, and the calculation it edits (0: none).
    struct Panel {
        explicit Panel(const FormSpec& form) : model(form), uncertainty(form) {}
        FormModel model;
        UncertaintyModel uncertainty;  // its uncertainty set-up (kept in the calculation when marked so)
        quint64 calculation = 0;
    };
    struct PanelState {
        std::vector<InputState> inputs;
        quint64 calculation = 0;
        UncertaintyModel::State uncertainty;
    };

    explicit CaseDocument(QObject* parent = nullptr);
    ~CaseDocument() override;

    const casefile::Case& caseData() const { return case_; }
    QString filePath() const { return path_; }
    QString displayName() const;  // the file's name, or "Untitled"; "(read-only)" after it when so
    bool isModified() const { return modified_; }
    // Opened read-only (another CrashSpeed has the file open): saving to its
    // own file is refused; Save As takes another file.
    bool isReadOnly() const { return readOnly_; }
    QUndoStack* undoStack() const { return stack_; }

    // ---- Files (the window asks about unsaved changes first)
    void newCase();
    // On success the case replaces the current one (the undo history is cleared).
    casefile::ReadResult open(const QString& path);
    // A case read already (loadCase) replaces the current one, as saved at
    // path. The document takes the file's lock unless `readOnly`; when
    // another holds it (the user chose "open anyway"), it goes on without.
    void setCase(casefile::Case c, const QString& path, bool readOnly = false);
    // Who else has `path` open (its lock), if anyone.
    std::optional<CaseFileGuard::Holder> otherHolder(const QString& path) const { return guard_.otherHolder(path); }
    // The case's file on the disk is no longer the one opened or last saved
    // here (another program or CrashSpeed wrote it).
    bool fileChangedOnDisk() const { return guard_.changedOnDisk(); }
    // The recovery file holds the case as it is now (the last autosave
    // succeeded and nothing changed since).
    bool recoveryIsCurrent() const { return recoveryCurrent_ && !recoveryPath_.isEmpty(); }
    casefile::SaveResult save() { return saveAs(path_); }
    // Atomic: on failure the file at path is intact and nothing changes here.
    casefile::SaveResult saveAs(const QString& path);
    // Closing without saving: the recovery file goes too.
    void discard();

    // ---- Calculations
    int calculationCount() const { return static_cast<int>(case_.calculations.size()); }
    const casefile::Calculation& calculation(int index) const { return case_.calculations[static_cast<std::size_t>(index)]; }
    quint64 calculationId(int index) const { return ids_[static_cast<std::size_t>(index)]; }
    int indexOfCalculation(quint64 id) const;
    // Stores the panel's current state as a new calculation and binds the
    // panel to it; returns its index, -1 for an unknown form or a full case.
    int addToCase(const QString& formId);
    // Removes it as one undo step; the inputs of other calculations linked
    // to it become fixed values (their value or band), and links to later
    // calculations are renumbered (models/case_links.h). Undo restores the
    // calculation, every link and every panel exactly.
    void removeCalculation(int index);
    // Puts the calculation back in its form's panel (which then edits it).
    void openCalculation(int index);
    void setCalculationText(int index, const QString& label, const QString& notes);
    void setCaseInfo(const casefile::Metadata& metadata, const std::vector<casefile::Attachment>& attachments);

    // ---- Panels
    Panel* panel(const QString& formId);  // created when needed; null for an unknown form
    const Panel* findPanel(const QString& formId) const;
    // The index of the calculation the form's panel edits, or -1.
    int panelCalculation(const QString& formId) const;
    // Edits go one way: a panel asks for an edit here; the undo command sets
    // it in the panel's model (whose signals the panel follows) and in the
    // calculation the panel is bound to. Keystrokes of one typing `session`
    // of one field merge into one undo step (-1: a step of its own).
    void editInput(const QString& formId, int input, const InputState& after, InputEdit kind, int session = -1);
    // Every input of the panel back to its default, as one undo step.
    void resetInputs(const QString& formId);
    // Input `input` of the panel's calculation takes `link`'s output (of the
    // same unit, no cycle: casefile::mayLink), one undo step; its value and
    // band then follow that output without undo steps of their own (derived
    // state). False when the panel is not bound or the link cannot be.
    bool linkInput(const QString& formId, int input, const casefile::InputLink& link);
    // The linked input keeps its current value as a typed value (its band
    // as a range), one undo step.
    void unlinkInput(const QString& formId, int input);
    // The panel's uncertainty set-up becomes `after`, one way as editInput.
    // Consecutive edits of the same `what` (a field, N, the seed) merge into
    // one undo step.
    void editUncertainty(const QString& formId, const UncertaintyModel::State& after, const QString& what);
    // A Monte Carlo run of the panel's calculation through its chain
    // (casefile::runUncertainty(case, index)): the case with that
    // calculation as the panel has it and its uncertainty set-up `draft`,
    // and the calculation's index. nullopt: the panel is not bound, or its
    // calculation takes no linked input (the form's own run does).
    struct ChainRun {
        casefile::Case c;
        int index = -1;
    };
    std::optional<ChainRun> chainRun(const QString& formId, const UncertaintyModel& draft) const;
    // What a chained run of the panel's calculation takes from upstream: the
    // canonical content of every calculation it takes inputs from, directly
    // or not (their inputs and kept set-ups); empty when it takes none. A
    // run made at another upstream state is stale.
    QByteArray upstreamState(const QString& formId) const;
    // Inputs of bound panels that hold invalid text (the case keeps their
    // last valid value), as "calculation 2, μ".
    QStringList invalidInputs() const;
    // Why calculation `index` is not current: the panel bound to it holds an
    // input its formula uses that is invalid (the case keeps the last valid
    // value, which the panel no longer shows); empty when it is current.
    QString calculationProblem(int index) const;

    // ---- Recovery (autosave)
    // Where recovery files go: QStandardPaths::AppDataLocation/recovery, or
    // the folder set here (tests).
    static void setRecoveryDirectory(const QString& dir);
    static QString recoveryDirectory();
    // Recovery files that no running CrashSpeed owns (left by a crash), newest first.
    static QStringList orphanedRecoveryFiles();
    static bool removeRecoveryFile(const QString& file);
    // Replaces the case with a recovery file's (modified, named after the
    // file it recovers); the recovery file is removed once this document has
    // its own. False with error set when it cannot be read.
    bool restoreRecovery(const QString& file, QString* error);
    QString recoveryFile() const { return recoveryPath_; }
    // Autosave after a change: every interval ms while there are unsaved changes.
    void setAutosaveInterval(int ms);
    // Writes the recovery file now (when modified; removes it when not).
    bool autosaveNow();

signals:
    void modifiedChanged(bool modified);
    void fileChanged(const QString& path);
    void caseReplaced();                       // new, open, restore
    void calculationsChanged();                // added, removed, relabelled, or a panel (un)bound
    void calculationEdited(int index);         // an input of it changed
    void caseInfoChanged();
    // The calculation a panel is bound to changed (add, remove, open, new case).
    void bindingChanged(const QString& formId);
    // A command changed a panel's state (an edit, its undo or redo).
    void panelEdited(const QString& formId);
    // A panel's uncertainty set-up changed (an edit, undo, redo, open).
    void uncertaintyChanged(const QString& formId);
    void autosaveFailed(const QString& error);

private:
    friend class InputCommand;
    friend class UncertaintyCommand;
    friend class DocumentCommand;

    // The calculations, their ids and the panels' states: what a removal
    // changes, restored whole by its undo.
    struct Snapshot {
        std::vector<casefile::Calculation> calculations;
        std::vector<quint64> ids;
        std::map<QString, PanelState> panels;
    };
    Snapshot snapshot() const;
    void restore(const Snapshot& s);
    // The evaluation of a panel whose calculation takes linked inputs: the
    // calculation in its case (joint bands, casefile::evaluateInCase);
    // nullopt for a panel without links or not bound.
    std::optional<BandedResult> jointEvaluation(const Panel& panel) const;
    // Linked inputs follow their upstream outputs: the case's entries, and
    // the panels bound to calculations downstream of `changed` (-1: all).
    void followLinks(int changed);
    // A panel bound to no calculation takes from none: its links become
    // typed values (after a new case, an open; not an undo step).
    void dropScratchLinks();
    // The uncertainty set-up the panel's calculation keeps: none for a
    // linked input (it follows its upstream sample by sample).
    static std::optional<casefile::Uncertainty> keptSetup(const UncertaintyModel& u, const FormModel& m);
    static std::optional<casefile::Uncertainty> keptSetup(const Panel& p) { return keptSetup(p.uncertainty, p.model); }

    void replaceCase(casefile::Case c, const QString& path, bool modified);
    void applyInput(const QString& formId, int input, const InputState& state);
    PanelState panelState(const Panel& panel) const;
    // The state of `panel` showing calculation `calc` (id `id`).
    static PanelState openedState(const Panel& panel, const casefile::Calculation& calc, quint64 id);
    void applyPanelState(const QString& formId, const PanelState& state);
    void syncCalculation(const Panel& panel);
    void applyUncertainty(const QString& formId, const UncertaintyModel::State& state);
    void changed();
    bool ensureRecoveryFile();
    void removeOwnRecovery();

    casefile::Case case_;
    casefile::Case saved_;
    std::vector<quint64> ids_;  // parallel to case_.calculations
    quint64 nextId_ = 1;
    QString path_;
    bool modified_ = false;
    bool forceModified_ = false;  // restored from recovery: unsaved until saved
    bool discarded_ = false;      // the user chose not to save: no recovery file
    bool readOnly_ = false;
    bool recoveryCurrent_ = false;
    CaseFileGuard guard_;
    QUndoStack* stack_;
    std::map<QString, std::unique_ptr<Panel>> panels_;
    QTimer* autosave_;
    QString recoveryPath_;
    std::unique_ptr<QLockFile> recoveryLock_;
};

} // namespace crashspeed::ui
