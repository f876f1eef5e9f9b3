// --screenshot-dir: renders every panel with its default case and each chart
// to PNG files (DIR/<form-id>.png, DIR/solutions-<form-id>.png, DIR/chart-<name>.png,
// DIR/annex-<table>.png).
#pragma once

#include <QString>
#include <QStringList>

namespace crashspeed::ui {

class MainWindow;

// Renders into dir (created when missing); returns the files written, or an
// empty list with error set.
QStringList renderScreenshots(MainWindow& window, const QString& dir, QString* error = nullptr);

} // namespace crashspeed::ui
