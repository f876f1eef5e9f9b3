// The navigator group "Teaching and verification": its entries (the paper
// verification and the errata), their titles and their views, for the
// navigator and the main window.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <QStringList>

class QWidget;

namespace crashspeed::ui {

class TeachingEntries {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::TeachingEntries)

public:
    static QString verification() { return QStringLiteral("teaching:verification"); }
    static QString errata() { return QStringLiteral("teaching:errata"); }
    static QStringList all() { return {verification(), errata()}; }
    static bool contains(const QString& id) { return id.startsWith(QStringLiteral("teaching:")); }
    static QString groupTitle();          // "Teaching and verification", translated
    static QString title(const QString& id);  // translated; empty when unknown
    // A new view for the entry, or nullptr when unknown.
    static QWidget* create(const QString& id, QWidget* parent);
};

} // namespace crashspeed::ui
