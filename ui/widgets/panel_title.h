// The heading of a panel: its title in bold, larger than the text, and its
// reference beside it in grey. Plain-text labels, not one rich-text label:
// a rich-text label lays out a text document for every size question, which
// cost the first panel's start-up a few milliseconds. The title's size is
// kept relative to the application font, so it follows the presentation zoom.
#pragma once

#include <QWidget>

class QLabel;

namespace crashspeed::ui {

class CachedLabel;

class PanelTitle : public QWidget {
    Q_OBJECT

public:
    // `scale`: the title's size against the text's.
    explicit PanelTitle(qreal scale = 1.2, QWidget* parent = nullptr);

    void setTexts(const QString& title, const QString& reference = {});
    QLabel* titleLabel() const;  // object name "title"
    QLabel* referenceLabel() const;  // object name "title-reference"

protected:
    void changeEvent(QEvent* event) override;

private:
    void fitFont();

    qreal scale_;
    CachedLabel* title_;
    CachedLabel* reference_;
};

} // namespace crashspeed::ui
