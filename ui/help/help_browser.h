// The user guide's page view: a QTextBrowser that reads the help: pages from
// HelpPages (generated in the interface's language when shown) and paints
// the formula: images with the formula typesetter (ui/typeset) in its own
// font and text colour, at the screen's pixel ratio.
#pragma once

#include "help/help_pages.h"

#include <QTextBrowser>

#include <functional>

namespace crashspeed::ui {

class HelpBrowser : public QTextBrowser {
    Q_OBJECT

public:
    using ShortcutSource = std::function<QList<ShortcutGroup>()>;
    explicit HelpBrowser(ShortcutSource shortcuts, QWidget* parent = nullptr);

    QVariant loadResource(int type, const QUrl& url) override;
    // A formula's image as this view paints it; a null image for an unknown one.
    QImage formulaImage(const QString& formId, int index) const;

private:
    ShortcutSource shortcuts_;
};

} // namespace crashspeed::ui
