// Application identity (organisation and application names for QSettings),
// the settings keys, and the start-up language choice.
#pragma once

#include <QString>

class QApplication;

namespace crashspeed::ui {

namespace settings_key {
inline constexpr const char* geometry = "window/geometry";
inline constexpr const char* state = "window/state";
inline constexpr const char* splitter = "window/splitter";
inline constexpr const char* language = "ui/language";
inline constexpr const char* zoom = "ui/zoom";
inline constexpr const char* lastEntry = "ui/lastEntry";
inline constexpr const char* recentFiles = "files/recent";
inline constexpr const char* lastFolder = "files/lastFolder";
} // namespace settings_key

// Sets organisation, domain, application name and version.
void setupApplication(QApplication& app);
// Sets the window icon. Decoding its PNGs costs a millisecond or two:
// main() calls it once the first frame is complete.
void setApplicationIcon(QApplication& app);

// The language to start with: the --lang value when given, else the saved
// choice, else Chinese when the system locale is Chinese, else English.
QString startupLanguage(const QString& commandLine);

} // namespace crashspeed::ui
