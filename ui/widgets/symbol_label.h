// A quantity's symbol typeset from its LaTeX (InputSpec::texSymbol(),
// OutputSpec::texSymbol()): v_C0 as v with the subscript C0, μ_p, φ₁ — the
// one notation of the formula box, the derivation and the report (issue #14
// item 4). A symbol is tiny and fixed: it is laid out once per font (the
// typesetter's cache) and painted from that layout; its accessible name is
// the symbol as plain text (v_C0, φ₁).
#pragma once

#include <QWidget>

#include <memory>

namespace crashspeed::typeset {
struct FormulaLayout;
}

namespace crashspeed::ui {

class SymbolLabel : public QWidget {
    Q_OBJECT

public:
    explicit SymbolLabel(QWidget* parent = nullptr);
    explicit SymbolLabel(const QString& tex, QWidget* parent = nullptr);

    // Empty: nothing is shown (a choice has no symbol).
    void setTex(const QString& tex);
    QString tex() const { return tex_; }
    // The symbol as one line of plain text (v_C0, φ₁), for tooltips and screen readers.
    QString text() const { return text_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    const typeset::FormulaLayout* layout() const;

    QString tex_;
    QString text_;
    mutable std::shared_ptr<const typeset::FormulaLayout> layout_;  // for the current font
};

} // namespace crashspeed::ui
