// The case-file commands of crashspeed-cli: `case` (every calculation's
// results as JSON, in the eval shapes) and `report` (the PDF speed
// identification report). INTERFACE.md exit codes: 2 for a bad case file or
// command line, 3 when a calculation of the case has no result (`case`).
#pragma once

#include <QCoreApplication>
#include <QStringList>

#include <memory>

namespace crashspeed::cli {

// crashspeed-cli case CASE.json
// stdout: {"file", "format", "version", "case_number", "sha256",
//          "calculations": [eval document + "index", "label" | eval error document],
//          "warnings": [sentences from opening the file]}
int runCaseCommand(const QStringList& args);

// crashspeed-cli report CASE.json -o OUT.pdf [--lang en|zh_CN]
// Needs a QGuiApplication (see makeCliApplication).
int runReportCommand(const QStringList& args);

// The application object for a command line: a QGuiApplication on the
// offscreen platform (unless QT_QPA_PLATFORM says otherwise) for `report`,
// which needs fonts, else a QCoreApplication. Call before anything else in main().
std::unique_ptr<QCoreApplication> makeCliApplication(int& argc, char** argv);

} // namespace crashspeed::cli
