// A QLabel whose size hints are remembered, for the labels that change on
// every keystroke (results, solutions, warnings): a rich-text, word-wrapped
// QLabel lays its whole text document out again for every size question
// the layouts ask (five or six times per change), which made a keystroke's
// repaint cost ten times its evaluation.
#pragma once

#include <QHash>
#include <QLabel>

namespace crashspeed::ui {

class CachedLabel : public QLabel {
    Q_OBJECT

public:
    explicit CachedLabel(QWidget* parent = nullptr);
    explicit CachedLabel(const QString& text, QWidget* parent = nullptr);

    // Sets the text; nothing happens when it is unchanged.
    void setTextCached(const QString& text);

    // Grow-only fixed size (one-line labels in a grid): a new text that fits
    // changes nothing but the label's own pixels; a longer one widens it.
    // The size starts afresh with a font or language change.
    void setGrowOnly(bool on, int minimumWidth = 0);

    // Text selectable with the mouse while the mouse is over the label (or
    // a selection is kept): a selectable QLabel draws through a text
    // document, which it lays out three times for every new text, while a
    // plain one draws its text directly. For the numbers that change on
    // every keystroke.
    void setSelectableOnHover();

    // A word-wrapped label that asks for the width of its text on one line
    // (a word-wrapped QLabel asks for a narrow, several-line shape): it
    // stays on one line while there is room and wraps when there is not.
    // For headings.
    void setOneLineFirst();

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    int heightForWidth(int width) const override;

protected:
    void changeEvent(QEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    // Texts that differ in their digits only have the same size when the
    // font's digits are all as wide (tabular figures, as in every font the
    // application ships with); the key then replaces every digit by 0.
    QString key() const;
    enum Kind : int { size = -3, minimum = -2 };
    QSize remembered(int kindOrWidth) const;

    void fit(bool afresh);

    mutable QHash<QString, QSize> sizes_;
    bool growOnly_ = false;
    bool selectableOnHover_ = false;
    bool oneLineFirst_ = false;
    int floor_ = 0;
    mutable int tabular_ = -1;  // -1: not checked for this font yet
};

// Holds one label without a layout, so that a new text of the label reaches
// the layouts above only when it changes the label's size hints (a
// rich-text label's text changes its hints rarely: the number of lines).
// Otherwise the whole panel was laid out again on every keystroke.
class LabelHolder : public QWidget {
    Q_OBJECT

public:
    explicit LabelHolder(CachedLabel* label, QWidget* parent = nullptr);
    CachedLabel* label() const { return label_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    // After a text change: tell the layouts above if the hints changed.
    void checkHints();

protected:
    bool event(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    struct Hints {
        QSize size, minimum;
        int width = -1, height = -1;
        bool operator==(const Hints&) const = default;
    };
    Hints hints() const;

    CachedLabel* label_;
    Hints last_;
};

// Plain-text emphasis, instead of a rich-text label's <b> and colour spans
// (a rich-text label lays out a text document for every size question):
// the weight alone is set, so the label keeps following the application
// font (the presentation zoom); the colour is the label's text colour.
void setBold(QWidget* widget, bool bold);
void setItalic(QWidget* widget, bool italic);
void setTextColor(QWidget* widget, const QColor& color);

} // namespace crashspeed::ui
