#include "help/help_pages.h"

#include "help/action_text.h"

#include "derivation.h"
#include "casefile/derivation_text.h"
#include "models/core_text.h"
#include "models/number_format.h"
#include "registry.h"
#include "typeset/plain_text.h"

#include <QAction>
#include <QCoreApplication>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QWidget>

namespace crashspeed::ui {

namespace {

struct Help {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::Help)
};

QString esc(const QString& text) { return text.toHtmlEscaped(); }
QString esc(const char* coreString) { return coreText(coreString).toHtmlEscaped(); }

QString heading(int level, const QString& text) {
    return QStringLiteral("<h%1>%2</h%1>").arg(level).arg(esc(text));
}

QString link(const QUrl& url, const QString& text) {
    return QStringLiteral("<a href=\"%1\">%2</a>").arg(url.toString(QUrl::FullyEncoded), esc(text));
}

// A table with a header row; cells are HTML already.
QString table(const QStringList& header, const QList<QStringList>& rows) {
    QString html = QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\" width=\"100%\"><tr>");
    for (const QString& h : header) {
        html += QStringLiteral("<th align=\"left\">%1</th>").arg(esc(h));
    }
    html += QStringLiteral("</tr>");
    for (const QStringList& row : rows) {
        html += QStringLiteral("<tr>");
        for (const QString& cell : row) {
            html += QStringLiteral("<td valign=\"top\">%1</td>").arg(cell);
        }
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

QString inputValueCell(const InputSpec& input) {
    if (input.isChoice()) {
        const auto index = static_cast<std::size_t>(input.defaultValue);
        return index < input.choices.size() ? esc(input.choices[index].label) : QString();
    }
    const QString unit = input.unit.empty() ? QString() : QLatin1Char(' ') + unitText(input.unit);
    return esc(formatInput(input.defaultValue) + unit);
}

QString allowedCell(const InputSpec& input) {
    if (!input.isChoice()) {
        return esc(allowedRangeText(input));
    }
    QStringList labels;
    for (const Choice& choice : input.choices) {
        labels << QStringLiteral("<li>%1</li>").arg(esc(choice.label));
    }
    return QStringLiteral("<ul style=\"margin-left: 0; -qt-list-indent: 1\">%1</ul>").arg(labels.join(QString()));
}

QString quantityCell(const char* name, const char* description) {
    const QString n = coreText(name);
    const QString d = coreText(description);
    return d.isEmpty() || d == n ? esc(n) : QStringLiteral("%1<br><small>%2</small>").arg(esc(n), esc(d));
}

QString inputsTable(const FormSpec& form) {
    QList<QStringList> rows;
    for (const InputSpec& input : form.inputs) {
        if (!input.used) {
            continue;
        }
        const QString annex = input.annexTable.empty()
                                  ? QString()
                                  : link(help_url::guide(QStringLiteral("bases")),
                                         Help::tr("Table %1").arg(QString::fromStdString(input.annexTable)));
        rows << QStringList{esc(inputShortName(input)), quantityCell(input.name, input.description), allowedCell(input),
                            inputValueCell(input), annex};
    }
    return table({Help::tr("Symbol"), Help::tr("Quantity"), Help::tr("Allowed values"), Help::tr("Default"),
                  Help::tr("Values from")},
                 rows);
}

QString outputsTable(const FormSpec& form) {
    QList<QStringList> rows;
    for (const OutputSpec& output : form.outputs) {
        rows << QStringList{esc(displaySymbol(output)), quantityCell(output.name, output.description),
                            esc(unitText(output.unit))};
    }
    return table({Help::tr("Symbol"), Help::tr("Quantity"), Help::tr("Unit")}, rows);
}

QString formulasSection(const FormSpec& form) {
    const QString id = QString::fromStdString(form.id);
    const QList<HelpFormula> formulas = formFormulas(id);
    QString html = heading(3, Help::tr("Formulas"));
    if (!formulas.isEmpty()) {
        html += QStringLiteral("<p>%1</p><table cellpadding=\"6\">")
                    .arg(esc(Help::tr("For the default inputs (a choice of another option takes its own branch, "
                                      "as the formula in words below says):")));
        for (qsizetype i = 0; i < formulas.size(); ++i) {
            // alt: the formula as text, for copying and for a reader of the HTML.
            html += QStringLiteral("<tr><td><img src=\"%1:%2/%3\" alt=\"%4\"></td><td valign=\"middle\">%5</td></tr>")
                        .arg(QLatin1String(help_url::formulaScheme), id)
                        .arg(i)
                        .arg(esc(typeset::texToPlainText(formulas[i].tex)), esc(formulas[i].label));
        }
        html += QStringLiteral("</table>");
    }
    if (*form.formula != '\0') {
        html += QStringLiteral("<p>%1</p>").arg(esc(form.formula));
    }
    return html;
}

QString notesSection(const FormSpec& form) {
    QString html;
    if (!form.notes.empty()) {
        html += heading(3, Help::tr("Notes")) + QStringLiteral("<ul>");
        for (const char* note : form.notes) {
            html += QStringLiteral("<li>%1</li>").arg(esc(note));
        }
        html += QStringLiteral("</ul>");
    }
    if (!form.errata.empty()) {
        html += heading(3, Help::tr("Errata applied")) + QStringLiteral("<ul>");
        for (const std::string& id : form.errata) {
            if (const Erratum* e = findErratum(id)) {
                html += QStringLiteral("<li>%1</li>").arg(esc(erratumText(*e)));
            }
        }
        html += QStringLiteral("</ul>");
    }
    return html;
}

QString htmlPage(const QString& title, const QString& body) {
    return QStringLiteral("<html><head><title>%1</title></head><body>%2</body></html>").arg(esc(title), body);
}

} // namespace

namespace help_url {
QUrl contents() { return QUrl(QStringLiteral("help:contents")); }
QUrl guide(const QString& anchor) {
    QUrl url(QStringLiteral("help:guide"));
    if (!anchor.isEmpty()) {
        url.setFragment(anchor);
    }
    return url;
}
QUrl form(const QString& formId) { return QUrl(QStringLiteral("help:form/") + formId); }
QUrl shortcuts() { return QUrl(QStringLiteral("help:shortcuts")); }
QUrl forEntry(const QString& entryId) {
    if (findForm(entryId.toStdString()) != nullptr) {
        return form(entryId);
    }
    if (entryId.startsWith(QLatin1String("annex:"))) {
        return guide(QStringLiteral("annex"));
    }
    if (entryId.startsWith(QLatin1String("teaching:"))) {
        return guide(QStringLiteral("teaching"));
    }
    return contents();
}
} // namespace help_url

QList<HelpFormula> formFormulas(const QString& formId) {
    const FormSpec* form = findForm(formId.toStdString());
    if (form == nullptr || form->derive == nullptr) {
        return {};
    }
    const Derivation d = derive(*form, form->defaults());
    QList<HelpFormula> out;
    for (const DerivationCell& cell : d.cells) {
        if (cell.output && cell.value) {
            out.push_back({casefile::formulaBoxTex(d, cell), casefile::equationLabel(*form, cell.source)});
        }
    }
    return out;
}

QList<ShortcutGroup> shortcutGroups(const QMenuBar* menuBar, const QWidget* panel) {
    QList<ShortcutGroup> groups;
    QSet<const QAction*> listed;
    auto entryOf = [](const QAction* a) {
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts()) {
            keys << k.toString(QKeySequence::NativeText);
        }
        const QVariant name = a->property(kCommandNameProperty);
        return ShortcutEntry{plainActionText(name.isValid() ? name.toString() : a->text()), keys.join(QStringLiteral(", "))};
    };
    for (const QAction* top : menuBar->actions()) {
        if (top->menu() == nullptr) {
            continue;
        }
        ShortcutGroup group{plainActionText(top->menu()->title()), {}};
        QList<const QMenu*> menus{top->menu()};
        while (!menus.isEmpty()) {
            for (const QAction* a : menus.takeFirst()->actions()) {
                if (a->menu() != nullptr) {
                    menus << a->menu();
                } else if (!a->shortcuts().isEmpty() && !listed.contains(a)) {
                    listed.insert(a);
                    group.entries << entryOf(a);
                }
            }
        }
        if (!group.entries.isEmpty()) {
            groups << group;
        }
    }
    if (panel != nullptr) {
        ShortcutGroup group{Help::tr("In the panel"), {}};
        for (const QAction* a : panel->findChildren<QAction*>()) {
            if (!a->shortcuts().isEmpty() && !listed.contains(a)) {
                listed.insert(a);
                group.entries << entryOf(a);
            }
        }
        if (!group.entries.isEmpty()) {
            groups << group;
        }
    }
    return groups;
}

// The sections of resources/help/*/guide.html, in its order.
QList<HelpSection> HelpPages::guideSections() {
    return {{QStringLiteral("case"), Help::tr("Opening and starting a case")},
            {QStringLiteral("inputs"), Help::tr("Entering inputs")},
            {QStringLiteral("ranges"), Help::tr("Ranges of values")},
            {QStringLiteral("bases"), Help::tr("Bases from Annex B")},
            {QStringLiteral("uncertainty"), Help::tr("Uncertainty")},
            {QStringLiteral("report"), Help::tr("The speed identification report")},
            {QStringLiteral("export"), Help::tr("Exports and copies")},
            {QStringLiteral("annex"), Help::tr("The Annex B tables")},
            {QStringLiteral("teaching"), Help::tr("Teaching and verification")}};
}

QString HelpPages::groupTitle(const std::string& group) {
    return group == "batista" ? Help::tr("Pedestrian throw (Batista 2008)")
                              : Help::tr("GB/T 33195-2016 Table A.1: typical accident forms");
}

QString HelpPages::contentsTitle() { return Help::tr("User Guide"); }
QString HelpPages::guideTitle() { return Help::tr("How to work a case"); }
QString HelpPages::shortcutsTitle() { return Help::tr("Keyboard shortcuts"); }

QString HelpPages::page(const QUrl& url, const QList<ShortcutGroup>& shortcuts) {
    if (url.scheme() != QLatin1String(help_url::scheme)) {
        return {};
    }
    const QString path = url.path();
    if (path == QLatin1String("contents")) {
        return contentsPage();
    }
    if (path == QLatin1String("guide")) {
        return guidePage();
    }
    if (path == QLatin1String("shortcuts")) {
        return shortcutsPage(shortcuts);
    }
    if (path.startsWith(QLatin1String("form/"))) {
        return formPage(path.mid(5));
    }
    return {};
}

QString HelpPages::contentsPage() {
    QString body = heading(2, contentsTitle());
    body += heading(3, guideTitle()) + QStringLiteral("<ul>");
    for (const HelpSection& section : guideSections()) {
        body += QStringLiteral("<li>%1</li>").arg(link(help_url::guide(section.anchor), section.title));
    }
    body += QStringLiteral("</ul>");
    std::string group;
    for (const FormSpec& form : forms()) {
        if (form.group != group) {
            body += (group.empty() ? QString() : QStringLiteral("</ul>")) + heading(3, HelpPages::groupTitle(form.group)) +
                    QStringLiteral("<ul>");
            group = form.group;
        }
        body += QStringLiteral("<li>%1 <small>(%2)</small></li>")
                    .arg(link(help_url::form(QString::fromStdString(form.id)), formTitle(form)), esc(formReference(form)));
    }
    body += QStringLiteral("</ul>") + heading(3, shortcutsTitle()) +
            QStringLiteral("<p>%1</p>").arg(link(help_url::shortcuts(), shortcutsTitle()));
    return htmlPage(contentsTitle(), body);
}

QString HelpPages::formPage(const QString& formId) {
    const FormSpec* form = findForm(formId.toStdString());
    if (form == nullptr) {
        return {};
    }
    QString body = heading(2, formTitle(*form));
    body += QStringLiteral("<p><i>%1</i></p>").arg(esc(Help::tr("Source: %1").arg(formReference(*form))));
    body += formulasSection(*form);
    body += heading(3, Help::tr("Inputs")) + inputsTable(*form);
    body += heading(3, Help::tr("Results")) + outputsTable(*form);
    body += notesSection(*form);
    body += QStringLiteral("<p>%1 · %2 · %3</p>")
                .arg(link(help_url::guide(QStringLiteral("inputs")), Help::tr("Entering inputs")),
                     link(help_url::guide(QStringLiteral("ranges")), Help::tr("Ranges of values")),
                     link(help_url::contents(), contentsTitle()));
    return htmlPage(formTitle(*form), body);
}

QString HelpPages::shortcutsPage(const QList<ShortcutGroup>& groups) {
    QString body = heading(2, shortcutsTitle());
    body += QStringLiteral("<p>%1</p>").arg(esc(Help::tr("Read from the program's own commands: what the menus show is what the keys do.")));
    for (const ShortcutGroup& group : groups) {
        QList<QStringList> rows;
        for (const ShortcutEntry& entry : group.entries) {
            rows << QStringList{esc(entry.command), QStringLiteral("<b>%1</b>").arg(esc(entry.keys))};
        }
        body += heading(3, group.title) + table({Help::tr("Command"), Help::tr("Keys")}, rows);
    }
    return htmlPage(shortcutsTitle(), body);
}

QString HelpPages::guidePage() {
    QFile file(chineseActive() ? QStringLiteral(":/help/zh_CN/guide.html") : QStringLiteral(":/help/en/guide.html"));
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QString::fromUtf8(file.readAll());
}

} // namespace crashspeed::ui
