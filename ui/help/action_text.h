// A command's text without its accelerator, as a sentence or a list shows it:
// "Save &As…" → "Save As…", "另存为(&A)…" → "另存为…", "&&" → "&".
#pragma once

#include <QChar>
#include <QString>

namespace crashspeed::ui {

QString plainActionText(const QString& text);
// The accelerator letter of a text ("Save &As…" → 'a', lower case); a null
// QChar when it has none.
QChar acceleratorOf(const QString& text);

} // namespace crashspeed::ui
