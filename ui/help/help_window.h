// The user guide's window (Help ▸ User Guide, F1): the contents on the left
// (the guide's sections, every form, the keyboard shortcuts), the page on
// the right (HelpBrowser), Back, Forward and Contents above. It follows the
// interface's language and the presentation zoom: the page is generated
// again in the new language or font.
#pragma once

#include "help/help_browser.h"
#include "widgets/retranslating.h"

#include <QWidget>

class QAction;
class QTreeWidget;
class QTreeWidgetItem;

namespace crashspeed::ui {

class HelpWindow : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit HelpWindow(HelpBrowser::ShortcutSource shortcuts, QWidget* parent = nullptr);

    // Shows the page (help_url) and raises the window.
    void showPage(const QUrl& url);
    QUrl currentPage() const;
    HelpBrowser* browser() const { return browser_; }
    QTreeWidget* contents() const { return contents_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildContents();
    void retranslate() override;
    void selectContentsItem(const QUrl& url);
    QTreeWidgetItem* addItem(QTreeWidgetItem* parent, const QString& text, const QUrl& url);

    QTreeWidget* contents_;
    HelpBrowser* browser_;
    QAction* back_;
    QAction* forward_;
    QAction* home_;
};

} // namespace crashspeed::ui
