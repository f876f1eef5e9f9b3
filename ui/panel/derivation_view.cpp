#include "panel/derivation_view.h"

#include "casefile/derivation_text.h"
#include "models/number_format.h"
#include "widgets/cached_label.h"
#include "widgets/formula_view.h"

#include <QApplication>
#include <QClipboard>
#include <QEvent>
#include <QHBoxLayout>
#include <QPainter>
#include <QPixmap>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

namespace crashspeed::ui {
namespace {

// A word-wrapped label whose sizes are remembered per text (CachedLabel):
// a keystroke changes the inputs' line, and the layout then asks every
// label of the tab for its height again.
template <class Label = CachedLabel>
CachedLabel* wrappingLabel(QWidget* parent) {
    auto* label = new Label(parent);
    label->setTextFormat(Qt::PlainText);
    label->setWordWrap(true);
    label->setSelectableOnHover();
    return label;
}

// A row's caption: drawn once into a picture, which its later paints copy.
// When a row's formula takes a line more or less (a number a digit longer),
// every row below moves and is painted again, and a word-wrapped label lays
// its text out at every paint. The picture is drawn when the caption moves
// in sight (render() may not run inside a paint); while the mouse selects in
// it, it paints as any label.
class CaptionLabel : public CachedLabel {
public:
    using CachedLabel::CachedLabel;

protected:
    void paintEvent(QPaintEvent* event) override {
        if (rendering_ || textInteractionFlags() != Qt::NoTextInteraction || look() != pictured_) {
            CachedLabel::paintEvent(event);
            return;
        }
        QPainter painter(this);
        painter.drawPixmap(0, 0, picture_);
    }
    void moveEvent(QMoveEvent* event) override {
        CachedLabel::moveEvent(event);
        // Drawn over the tab's own plain background, so that copying the
        // picture gives the very pixels a paint would.
        const QWidget* tab = parentWidget();
        const QBrush background = tab != nullptr ? tab->palette().brush(tab->backgroundRole()) : QBrush();
        if (look() == pictured_ || visibleRegion().isEmpty() || tab == nullptr || !tab->autoFillBackground() ||
            background.style() != Qt::SolidPattern || !background.isOpaque()) {
            return;
        }
        const qreal ratio = devicePixelRatioF();
        picture_ = QPixmap((QSizeF(QWidget::size()) * ratio).toSize());
        picture_.setDevicePixelRatio(ratio);
        picture_.fill(background.color());
        rendering_ = true;
        render(&picture_, QPoint(), QRegion(), RenderFlags());  // the label alone
        rendering_ = false;
        pictured_ = look();
    }
    void changeEvent(QEvent* event) override {
        pictured_ = {};  // a font, palette, style or state: drawn anew
        CachedLabel::changeEvent(event);
    }

private:
    struct Look {
        QString text;
        QSize size;
        qreal ratio = 0;
        QPalette::ColorRole role = QPalette::NoRole;
        bool operator==(const Look&) const = default;
    };
    Look look() const { return {text(), QWidget::size(), devicePixelRatioF(), foregroundRole()}; }

    QPixmap picture_;
    Look pictured_;
    bool rendering_ = false;
};

casefile::Language language() { return casefile::interfaceLanguage(); }

// The same expression: the same operators, numbers and references.
bool sameTree(const expr::Expr& a, const expr::Expr& b) {
    if (a.isNull() != b.isNull() || a.op() != b.op() || a.args().size() != b.args().size()) {
        return false;
    }
    if (a.op() == expr::Op::number &&
        (a.number() != b.number() || std::signbit(a.number()) != std::signbit(b.number()))) {
        return false;
    }
    if (a.op() == expr::Op::ref && a.id() != b.id()) {
        return false;
    }
    for (std::size_t k = 0; k < a.args().size(); ++k) {
        if (!sameTree(a.args()[k], b.args()[k])) {
            return false;
        }
    }
    return true;
}

// The same cells with the same symbols, in the same order: a cell's
// symbolic formula then depends on its expression alone.
bool sameCellsAndSymbols(const Derivation& a, const Derivation& b) {
    return std::equal(a.cells.begin(), a.cells.end(), b.cells.begin(), b.cells.end(),
                      [](const DerivationCell& x, const DerivationCell& y) { return x.id == y.id && x.symbol == y.symbol; });
}

// The holder of the inputs' line, which is new at every keystroke. It tells
// the tab's layout only of what sets the line's place: its minimum and its
// height at its width. A word-wrapped label's size hint (the shape it would
// like, three or four lines of some width) moves with the digits typed and
// sets no geometry here (the rows take the tab's width; the scroll area
// remembered the tab's hint once), and telling the layout each time made the
// scroll area lay out its scroll bars, and so repaint both, at every keystroke.
class InputsHolder : public LabelHolder {
public:
    using LabelHolder::LabelHolder;

protected:
    bool event(QEvent* event) override {
        if (event->type() != QEvent::LayoutRequest) {
            return LabelHolder::event(event);
        }
        const Place now = place();
        if (!told_.covers(now) || !isVisible()) {
            told_ = now;
            updateGeometry();
        }
        label()->setGeometry(rect());
        return true;
    }
    void resizeEvent(QResizeEvent* event) override {
        LabelHolder::resizeEvent(event);
        told_ = place();
    }

private:
    struct Place {
        QSize minimum;
        int height = -1;  // at the holder's width
        // The layout told of this place need not hear of `now`: the same
        // height, and a minimum no larger (the longest word a digit shorter;
        // the rows' minimum widths are far larger than any word's).
        bool covers(const Place& now) const {
            return now.height == height && now.minimum.width() <= minimum.width() &&
                   now.minimum.height() <= minimum.height();
        }
    };
    Place place() const { return {minimumSizeHint(), width() > 0 ? heightForWidth(width()) : -1}; }

    Place told_;
};

} // namespace

DerivationView::DerivationView(const FormModel& model, QWidget* parent)
    : QWidget(parent), model_(model), problem_(wrappingLabel(this)), choices_(wrappingLabel(this)),
      inputs_(wrappingLabel(this)), copyLatex_(new QToolButton(this)), copyText_(new QToolButton(this)),
      rowsLayout_(new QVBoxLayout), settle_(new QTimer(this)) {
    setObjectName(QStringLiteral("derivation"));
    settle_->setSingleShot(true);
    settle_->setInterval(kSettleMs);
    connect(settle_, &QTimer::timeout, this, &DerivationView::settleRows);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* buttons = new QHBoxLayout;
    copyLatex_->setObjectName(QStringLiteral("copy-derivation-latex"));
    copyText_->setObjectName(QStringLiteral("copy-derivation-text"));
    buttons->addWidget(copyLatex_);
    buttons->addWidget(copyText_);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    layout->addWidget(problem_);
    layout->addWidget(choices_);
    // The inputs' line is new at every keystroke: held, it lays the tab out
    // again only when its size changes.
    inputsHolder_ = new InputsHolder(inputs_, this);
    layout->addWidget(inputsHolder_);
    rowsLayout_->setSpacing(2);
    layout->addLayout(rowsLayout_);
    layout->addStretch(1);
    choices_->setObjectName(QStringLiteral("derivation-choices"));
    inputs_->setObjectName(QStringLiteral("derivation-inputs"));
    connect(copyLatex_, &QToolButton::clicked, this, [this] { QApplication::clipboard()->setText(latex()); });
    connect(copyText_, &QToolButton::clicked, this, [this] { QApplication::clipboard()->setText(text()); });
    retranslate();
}

void DerivationView::retranslate() {
    copyLatex_->setText(tr("Copy Derivation as LaTeX"));
    copyText_->setText(tr("Copy Derivation as Text"));
    copyLatex_->setToolTip(tr("Copy every step of this calculation as LaTeX (an align* environment)"));
    copyText_->setToolTip(tr("Copy every step of this calculation as plain text"));
}

void DerivationView::refresh() {
    const auto& evaluation = model_.evaluation();
    const bool ok = evaluation.ok();
    // Each widget shown or hidden once: showing a widget lays its parents
    // out at once, and a line shown and hidden again in one refresh moved
    // every row below it down and back up (and so repainted them all).
    problem_->setVisible(!ok);
    for (QWidget* w : {static_cast<QWidget*>(inputs_), static_cast<QWidget*>(inputsHolder_),
                       static_cast<QWidget*>(copyLatex_), static_cast<QWidget*>(copyText_)}) {
        w->setVisible(ok);
    }
    if (!ok) {
        // Never a stale derivation: the rows go with the results.
        choices_->setVisible(false);
        derivation_ = Derivation{};
        problem_->setTextCached(model_.evaluationProblem().isEmpty() ? missingValue() : model_.evaluationProblem());
        cellIds_.clear();  // an empty derivation is ok(): without this its rows stayed, with the old numbers
        rebuildRows();
        return;
    }
    const Derivation previous = std::exchange(derivation_, derive(model_.form(), model_.nominalValues()));
    const casefile::Language lang = language();
    const QStringList choices = casefile::derivationChoicesText(derivation_, lang);
    choices_->setTextCached(choices.join(QLatin1Char('\n')));
    choices_->setVisible(!choices.isEmpty());
    inputs_->setTextCached(casefile::derivationInputsText(derivation_, lang));
    std::vector<std::string> ids;
    for (const DerivationCell& cell : derivation_.cells) {
        if (!cell.isInput()) {
            ids.push_back(cell.id);
        }
    }
    if (ids != cellIds_) {
        cellIds_ = std::move(ids);
        rebuildRows();
    }
    const bool symbolsKept = symbolic_.size() == rows_.size() && sameCellsAndSymbols(previous, derivation_);
    symbolic_.resize(rows_.size());
    std::size_t row = 0;
    for (std::size_t k = 0; k < derivation_.cells.size(); ++k) {
        const DerivationCell& cell = derivation_.cells[k];
        if (cell.isInput()) {
            continue;
        }
        if (!symbolsKept || !sameTree(previous.cells[k].expr, cell.expr)) {
            symbolic_[row] = QString::fromStdString(derivation_.tex(cell));
            rows_[row]->settleHeight();  // another formula: no height kept from the last one
        }
        const auto band = casefile::outputBand(model_.form(), cell, evaluation.result.bands);
        const QString tex = casefile::derivationLineTex(model_.form(), derivation_, cell, band, lang, symbolic_[row]);
        FormulaView* view = rows_[row];
        if (view->formulas().size() != 1 || view->formulas().front().tex != tex) {
            view->setFormula(tex);
        }
        ++row;
    }
    settle_->start();
}

void DerivationView::settleRows() {
    for (FormulaView* view : rows_) {
        view->settleHeight();
    }
}

void DerivationView::rebuildRows() {
    symbolic_.clear();  // written anew for the new rows
    const std::size_t wanted = derivation_.ok() ? cellIds_.size() : 0;
    while (rows_.size() > wanted) {
        delete rows_.back();
        delete captions_.back();
        rows_.pop_back();
        captions_.pop_back();
    }
    while (rows_.size() < wanted) {
        auto* caption = wrappingLabel<CaptionLabel>(this);
        caption->setForegroundRole(QPalette::PlaceholderText);
        auto* view = new FormulaView(this);
        view->setObjectName(QStringLiteral("derivation-row"));
        view->setGrowOnlyHeight(true);
        rowsLayout_->addWidget(caption);
        rowsLayout_->addWidget(view);
        captions_.push_back(caption);
        rows_.push_back(view);
    }
    std::size_t row = 0;
    for (const DerivationCell& cell : derivation_.cells) {
        if (cell.isInput() || row >= captions_.size()) {
            continue;
        }
        setBold(captions_[row], model_.form().outputIndex(cell.id) >= 0);
        captions_[row]->setTextCached(casefile::derivationCaption(cell, language()));
        ++row;
    }
}

QString DerivationView::latex() const {
    return casefile::derivationLatex(model_.form(), derivation_, model_.evaluation().result.bands, language());
}

QString DerivationView::text() const {
    return casefile::derivationPlainText(model_.form(), derivation_, model_.evaluation().result.bands, language());
}

void DerivationView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        cellIds_.clear();  // the captions anew
    }
    QWidget::changeEvent(event);
}

} // namespace crashspeed::ui
