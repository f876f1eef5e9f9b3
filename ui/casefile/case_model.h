// The case model: a forensic case's metadata, its calculations (form, inputs,
// the basis of every input) and its attachments, as plain values (no QObject),
// so that the GUI can copy, compare and undo edits of it.
#pragma once

#include <QByteArray>
#include <QDate>
#include <QDateTime>
#include <QString>

#include "montecarlo.h"

#include <optional>
#include <vector>

namespace crashspeed {
struct FormSpec;
}

namespace crashspeed::casefile {

inline constexpr const char* kFormatName = "crashspeed-case";
// The newest format version this program reads and writes. A case is written
// with the lowest version that holds it: 1; 2 when a calculation keeps an
// uncertainty set-up; 3 when an input is linked to another calculation's
// output (older programs then refuse it with a clear message instead of
// failing on an unknown field).
inline constexpr int kFormatVersion = 3;

// The limits a case file must respect (docs/case-format.md "Limits"). Opening
// refuses a file beyond any of them; saving refuses a case beyond them.
namespace limits {
inline constexpr qint64 kMebibyte = 1024LL * 1024;                  // MiB, for messages
inline constexpr qint64 kMaxFileBytes = 32 * kMebibyte;              // the whole file
inline constexpr int kMaxDepth = 16;                                  // nesting of [ and {
inline constexpr int kMaxShortText = 500;                             // names, numbers, labels (characters)
inline constexpr int kMaxLongText = 100000;                           // summary, notes, opinion (characters)
inline constexpr int kMaxCalculations = 100;
inline constexpr int kMaxChain = 8;  // calculations in one chain (a calculation and those upstream of it)
inline constexpr int kMaxExaminers = 20;
inline constexpr int kMaxAttachments = 32;
inline constexpr qint64 kMaxAttachmentBytes = 16 * kMebibyte;       // one attachment, decoded
inline constexpr int kMinSamples = 100;                               // Monte Carlo N (the GUI's range)
inline constexpr int kMaxSamples = 1000000;
inline constexpr int kMaxSeed = 999999999;                            // Monte Carlo seed, 1 … this
inline constexpr int kMaxPercentiles = 20;
inline constexpr int kMaxCorrelations = 50;
} // namespace limits

// Where the value of an input comes from (取值依据).
struct Basis {
    enum class Kind { None, Text, Annex, Measured };
    Kind kind = Kind::None;
    QString text;     // Text: the basis itself; Measured: the note (may be empty)
    QString table;    // Annex: "B.1" … "B.5"
    int row = -1;     // Annex: 0-based row of the table (as `crashspeed-cli tables` lists them)
    int column = -1;  // Annex: 0-based column

    static Basis none() { return {}; }
    static Basis fromText(QString text) { return {Kind::Text, std::move(text), {}, -1, -1}; }
    static Basis measured(QString note) { return {Kind::Measured, std::move(note), {}, -1, -1}; }
    static Basis annex(QString table, int row, int column) {
        return {Kind::Annex, {}, std::move(table), row, column};
    }
    friend bool operator==(const Basis&, const Basis&) = default;
};

// Where a linked input takes its value (format version 3, issue #17): output
// `output` of calculation `calculation` (0-based in the case; the file and
// the CLI count from 1).
struct InputLink {
    int calculation = -1;
    QString output;  // an output id of that calculation's form
    friend bool operator==(const InputLink&, const InputLink&) = default;
};

// One input of a calculation: a number, a range LO..HI or a choice, with its
// basis; or a link to an output of another calculation of the case. A linked
// input's entry is kind Value at the upstream output's nominal value, with
// min and max its band, filled in by resolveLinks (case_chain.h); the file
// keeps only the link.
struct InputEntry {
    enum class Kind { Value, Range, Choice };
    QString parameter;  // parameter id (INTERFACE.md)
    Kind kind = Kind::Value;
    double value = 0;   // Kind::Value (display units, INTERFACE.md "Units")
    double min = 0;     // Kind::Range
    double max = 0;     // Kind::Range
    QString choice;     // Kind::Choice: the choice id, e.g. "a2"
    Basis basis;
    std::optional<InputLink> link;  // set: the value comes from another calculation

    static InputEntry number(QString parameter, double value, Basis basis = {}) {
        InputEntry e;
        e.parameter = std::move(parameter);
        e.value = value;
        e.basis = std::move(basis);
        return e;
    }
    static InputEntry range(QString parameter, double lo, double hi, Basis basis = {}) {
        InputEntry e;
        e.parameter = std::move(parameter);
        e.kind = Kind::Range;
        e.min = lo;
        e.max = hi;
        e.basis = std::move(basis);
        return e;
    }
    static InputEntry choiceOf(QString parameter, QString choice, Basis basis = {}) {
        InputEntry e;
        e.parameter = std::move(parameter);
        e.kind = Kind::Choice;
        e.choice = std::move(choice);
        e.basis = std::move(basis);
        return e;
    }
    static InputEntry linked(QString parameter, int calculation, QString output, Basis basis = {}) {
        InputEntry e = number(std::move(parameter), 0, std::move(basis));
        e.link = InputLink{calculation, std::move(output)};
        return e;
    }
    friend bool operator==(const InputEntry&, const InputEntry&) = default;
};

// The results a file says it showed when it was saved (informational: results
// are always recomputed from the inputs; opening warns when they differ).
struct RecordedOutput {
    QString id;
    std::optional<double> value;  // nullopt: undefined (null)
    std::optional<double> min;    // present when the calculation had bands
    std::optional<double> max;
    friend bool operator==(const RecordedOutput&, const RecordedOutput&) = default;
};

struct RecordedResults {
    QString version;  // CrashSpeed version that computed them
    QString commit;
    std::vector<RecordedOutput> outputs;  // empty when the calculation failed
    QString errorCode;                    // non-empty when the calculation failed
    QString errorMessage;
    friend bool operator==(const RecordedResults&, const RecordedResults&) = default;
};

// The Monte Carlo set-up kept with a calculation (format version 2): the
// distribution of every uncertain input, the correlations between normal
// inputs, N, the seed and the percentiles to report. An input it does not
// list is fixed at its nominal value (its value, or the midpoint of its range).
struct UncertainInput {
    QString parameter;  // a numeric input of the form
    Distribution::Kind kind = Distribution::Kind::Uniform;  // never Fixed
    double a = 0;  // uniform: low; normal: mean; triangular: min (display units)
    double b = 0;  // uniform: high; normal: standard deviation; triangular: mode
    double c = 0;  // triangular: max
    Distribution distribution() const { return {kind, a, b, c}; }
    friend bool operator==(const UncertainInput&, const UncertainInput&) = default;
};

struct UncertainCorrelation {
    QString first, second;  // two listed normal inputs
    double r = 0;           // in (−1, 1)
    friend bool operator==(const UncertainCorrelation&, const UncertainCorrelation&) = default;
};

struct Uncertainty {
    std::vector<UncertainInput> inputs;  // in the form's input order
    std::vector<UncertainCorrelation> correlations;
    int samples = 20000;
    int seed = 1;
    std::vector<double> percentiles = {2.5, 5, 25, 50, 75, 95, 97.5};  // in percent
    const UncertainInput* input(const QString& parameter) const;
    friend bool operator==(const Uncertainty&, const Uncertainty&) = default;
};

struct Calculation {
    QString formId;
    QString label;  // the examiner's short title, e.g. "Car A, braking"; may be empty
    QString notes;
    std::vector<InputEntry> inputs;  // exactly one per input of the form, in the form's order
    std::optional<RecordedResults> recorded;  // as read from a file; saving records fresh ones
    std::optional<Uncertainty> uncertainty;   // the Monte Carlo set-up the examiner kept, if any

    const InputEntry* input(const QString& parameter) const;
    InputEntry* input(const QString& parameter);
    friend bool operator==(const Calculation&, const Calculation&) = default;
};

// A new calculation of the form with every input at its default and no basis.
Calculation newCalculation(const FormSpec& form);

struct Examiner {
    QString name;         // 鉴定人
    QString certificate;  // practising certificate number; may be empty
    friend bool operator==(const Examiner&, const Examiner&) = default;
};

struct Metadata {
    QString caseNumber;          // 案件编号 / 鉴定编号
    QString commissioningParty;  // 委托方
    QDate accepted;              // 受理时间; null when not given
    QString institution;         // 鉴定机构
    std::vector<Examiner> examiners;
    QString summary;      // 简要案情
    QString materials;    // 检材
    QString vehicleData;  // 车辆相关技术参数
    QString damage;       // 损坏状况
    QString opinion;      // 鉴定意见
    QString notes;        // free notes
    friend bool operator==(const Metadata&, const Metadata&) = default;
};

struct Attachment {
    enum class Role { SceneDiagram, Supplementary, Other };  // 道路交通事故现场图, 补充勘验信息, other
    Role role = Role::Other;
    QString name;         // a file name for display and export (no path)
    QString mimeType;     // image/png, image/jpeg or text/plain (UTF-8)
    QString description;
    QByteArray data;
    friend bool operator==(const Attachment&, const Attachment&) = default;
};

struct Case {
    Metadata metadata;
    std::vector<Calculation> calculations;
    std::vector<Attachment> attachments;
    friend bool operator==(const Case&, const Case&) = default;
};

// Who wrote a file (hash-irrelevant).
struct WriterInfo {
    QString software = QStringLiteral("CrashSpeed");
    QString version;
    QString commit;
    QDateTime saved;  // UTC, whole seconds
    friend bool operator==(const WriterInfo&, const WriterInfo&) = default;
};
// This build of CrashSpeed, saving now.
WriterInfo currentWriter();
// The version of this build (git_version.h).
QString softwareVersion();
QString softwareCommit();

// What a recovery (autosave) file adds to a case file (hash-irrelevant).
struct RecoveryInfo {
    QString originalPath;  // the case file it recovers; empty for an unsaved case
    friend bool operator==(const RecoveryInfo&, const RecoveryInfo&) = default;
};

// The format version a case needs (1; 2 with an uncertainty set-up; 3 with a
// linked input).
int formatVersionFor(const Case& c);

// Stable ids of the enumerations, as written in the file.
QString basisKindId(Basis::Kind kind);
QString distributionId(Distribution::Kind kind);  // "fixed", "uniform", "normal", "triangular"
QString roleId(Attachment::Role role);

} // namespace crashspeed::casefile
