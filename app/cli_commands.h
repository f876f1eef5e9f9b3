// The subcommands of crashspeed-cli (INTERFACE.md "crashspeed-cli").
#pragma once

#include "cli_montecarlo.h"

#include <QString>
#include <QStringList>

#include <string>

namespace crashspeed::cli {

enum Exit : int {
    kExitOk = 0,
    kExitUsage = 2,   // unknown form/parameter, malformed value, unreadable file, bad command line
    kExitDomain = 3,  // out-of-range input, no physical solution (batch: a row failed)
};

// Extra error code (besides message.h's) for a malformed command line.
inline constexpr const char* kUsageCode = "usage";

// Exit status for an error code: 2 for usage errors, 3 for domain errors.
int exitCodeFor(const std::string& errorCode);

int runList();
int runTables();

struct EvalRequest {
    QString form;             // empty: not given
    QStringList assignments;  // NAME=VALUE
    bool steps = false;
    bool derivation = false;  // --derivation: add the cells (INTERFACE.md "Derivation")
    McOptions mc;  // mc.samples > 0: Monte Carlo (--mc N)
};
int runEval(const EvalRequest& request);

// Prints the eval error document on stdout and the sentence on stderr.
int evalUsageError(const QString& form, const std::string& message);

struct BatchRequest {
    QString form;
    QString inPath;   // empty: standard input
    QString outPath;  // empty: standard output
};
int runBatch(const BatchRequest& request);

// Whether two paths name one file: the same inode (through a symbolic or a
// hard link), else the same canonical path. False when either does not exist.
bool sameFile(const QString& a, const QString& b);

// Writes one line to stderr (control characters removed).
void printError(const std::string& message);

} // namespace crashspeed::cli
