// The About text: version, git commit, and the references the forms follow.
#pragma once

#include <QString>

namespace crashspeed::ui {

QString aboutText();
QString versionText();  // "0.1.0 (commit 81b2418…)"

} // namespace crashspeed::ui
