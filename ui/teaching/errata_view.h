// The navigator's "Errata" entry (group "Teaching and verification"): every
// erratum of the two references that CrashSpeed applies, with the printed and
// the applied formula (core/errata.h), the forms it touches and, where a
// number shows it, its computation done live by the core (errata_demo.h).
#pragma once

#include "widgets/retranslating.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QTextBrowser;

namespace crashspeed::ui {

class PanelTitle;

class ErrataView : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit ErrataView(QWidget* parent = nullptr);

    QListWidget* list() const { return list_; }
    QTextBrowser* browser() const { return browser_; }
    // Scrolls to an erratum ("B1"); false when unknown.
    bool showErratum(const QString& id);
    // The HTML of one erratum as the view shows it (empty when unknown).
    static QString erratumHtml(const QString& id);

private:
    void retranslate() override;  // the list and the page, built anew in the current language

    PanelTitle* title_;
    QLabel* intro_;
    QListWidget* list_;
    QTextBrowser* browser_;
};

} // namespace crashspeed::ui
