// The user guide's pages, in the interface's language. The pages about the
// forms are generated from the registry (core/registry.h: title, reference,
// inputs, outputs, notes, errata) and from each form's derivation (the
// formulas, typeset as images by HelpBrowser); the keyboard shortcuts page
// from the window's actions, so that neither drifts from the program. The
// guide's prose ("how to work a case") is bundled as one page per language
// (resources/help/<language>/guide.html, in the resources under :/help).
//
// Addresses (QUrl, scheme "help"): help:contents, help:guide (with an
// anchor: help:guide#annex), help:form/<form id>, help:shortcuts. Formula
// images: formula:<form id>/<index>.
#pragma once

#include <QList>
#include <QString>
#include <QUrl>

#include <string>

class QMenuBar;
class QWidget;

namespace crashspeed::ui {

namespace help_url {
inline constexpr const char* scheme = "help";
inline constexpr const char* formulaScheme = "formula";
QUrl contents();
QUrl guide(const QString& anchor = {});
QUrl form(const QString& formId);
QUrl shortcuts();
// The page about a navigator entry: a form's own page, the guide's section
// on Annex B or on teaching, else the contents.
QUrl forEntry(const QString& entryId);
} // namespace help_url

// One command of the shortcuts page and its keys as the platform writes them.
struct ShortcutEntry {
    QString command;
    QString keys;
};
struct ShortcutGroup {
    QString title;
    QList<ShortcutEntry> entries;
};

// The dynamic property of a QAction that holds its command's stable name
// (its menu text may change, as Undo's does); else the text is listed.
inline constexpr const char* kCommandNameProperty = "commandName";

// The commands that have a key sequence: each menu of the bar in order (its
// title without the accelerator), then the actions of `panel` (the current
// panel, its field commands) that are in no menu.
QList<ShortcutGroup> shortcutGroups(const QMenuBar* menuBar, const QWidget* panel);

// One formula of a form's page: LaTeX and the equation it is ("(24)", "note 1").
struct HelpFormula {
    QString tex;
    QString label;
};
// Every output's formula over the inputs, from the derivation at the
// form's default inputs (Derivation::formulaTex); empty for an unknown form.
QList<HelpFormula> formFormulas(const QString& formId);

// A section of the bundled guide: its anchor in guide.html and its title.
struct HelpSection {
    QString anchor;
    QString title;
};

class HelpPages {
public:
    // The HTML of a help: page; empty for an unknown address. `shortcuts`
    // fills the shortcuts page.
    static QString page(const QUrl& url, const QList<ShortcutGroup>& shortcuts);
    static QString contentsPage();
    static QString formPage(const QString& formId);  // empty for an unknown form
    static QString shortcutsPage(const QList<ShortcutGroup>& groups);
    static QString guidePage();  // the bundled guide in the interface's language
    // The pages' titles, for the contents tree and the window title.
    static QString guideTitle();
    static QString shortcutsTitle();
    static QString contentsTitle();
    static QList<HelpSection> guideSections();  // in the guide's order
    static QString groupTitle(const std::string& group);  // FormSpec::group: "batista", "gbt"
};

} // namespace crashspeed::ui
