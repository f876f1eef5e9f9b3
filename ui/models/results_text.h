// The inputs, results, bands, bases and warnings of a panel as plain text,
// for the clipboard (Edit ▸ Copy results) and for checking in tests.
#pragma once

#include "models/form_model.h"

#include <QString>

namespace crashspeed::ui {

QString resultsText(const FormModel& model);

} // namespace crashspeed::ui
