// JSON documents printed by crashspeed-cli (INTERFACE.md "crashspeed-cli").
// Numbers go through QJsonValue(double), which Qt 6 prints in the shortest
// form that reads back to the same double; non-finite values never reach it.
#pragma once

#include "band.h"
#include "derivation.h"
#include "form.h"
#include "message.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::cli {

QString qs(std::string_view text);
QString qs(const char* text);

// A human-readable, one-line version of a message: valid UTF-8, control
// characters replaced by spaces.
std::string oneLine(std::string_view text);

// `list`: every form of the registry.
QJsonArray formsJson();
QJsonObject formJson(const FormSpec& form);
// `tables`: every Annex B table.
QJsonArray tablesJson();

// `eval`: the result of one evaluation.
QJsonObject evalJson(const FormSpec& form, const std::vector<InputValue>& values,
                     const BandedResult& result, bool withSteps);

// `eval --derivation`: the cells ("derivation") and the choices taken
// ("derivation_choices") added to an eval document (INTERFACE.md
// "Derivation"); "derivation": null, with a warning, for a form that has
// none yet.
void addDerivation(const FormSpec& form, const Derivation& derivation, QJsonObject& document);

// `eval` failure: {"form": ..., "error": {"code", "parameter", "message"}}.
// formId empty gives "form": null.
QJsonObject errorJson(std::string_view formId, const Message& error);

// Prints a document (indented) on stdout; false on a write error.
bool printJson(const QJsonDocument& document);

} // namespace crashspeed::cli
