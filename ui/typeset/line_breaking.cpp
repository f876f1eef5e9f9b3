// The whole formula: its top-level atoms set into lines no wider than the
// maximum width. A line may break before a top-level relation (= ≈ < > ≤ ≥)
// or binary operator (+ − × · ± ∓; not a unary minus), never inside a
// fraction, a radical, brackets or a group; the operator starts the new
// line (as in displayed equations broken by hand), and the line is indented:
// a relation under the first line's first relation, a binary operator a quad
// further (amsmath's split: "&= ..." and "&\quad + ..."), else by a quad or
// two. A piece between two break points wider than the width overflows.
#include "typeset/layout_engine.h"
#include "typeset/tex_parser.h"

#include <algorithm>
#include <cmath>

namespace crashspeed::typeset {
namespace {

// The distance between baselines: at least 1.2 em plus amsmath's \jot
// (3pt at 10pt), and at least 0.45 em between one line's bottom and the
// next one's top (TeX's \baselineskip and \lineskip, display sized).
constexpr qreal kBaselineSkip = 1.5;  // em
constexpr qreal kLineSkip = 0.45;     // em

struct Line {
    std::size_t first = 0;  // atoms [first, last)
    std::size_t last = 0;
    qreal indent = 0;
};

bool isBreakPoint(const TexTree& tree, const LaidOutAtom& atom) {
    return !atom.glue && (atom.atom == AtomClass::bin || atom.atom == AtomClass::rel) &&
           tree.node(atom.node).kind == NodeKind::symbol;
}

// The width of atoms [first, last) set side by side, without the first's
// space before it.
qreal widthOf(const std::vector<LaidOutAtom>& atoms, std::size_t first, std::size_t last) {
    qreal width = 0;
    for (std::size_t i = first; i < last; ++i) {
        width += (i == first ? 0 : atoms[i].spaceBefore) + atoms[i].fragment.width;
    }
    return width;
}

class LineBreaker {
public:
    LineBreaker(const TexTree& tree, const std::vector<LaidOutAtom>& atoms, qreal maxWidth, qreal em)
        : atoms_(atoms), maxWidth_(maxWidth), em_(em) {
        for (std::size_t i = 1; i < atoms.size(); ++i) {
            if (isBreakPoint(tree, atoms[i])) {
                starts_.push_back(i);
                if (relationX_ < 0 && atoms[i].atom == AtomClass::rel) {
                    relationX_ = widthOf(atoms, 0, i) + atoms[i].spaceBefore;
                }
            }
        }
        starts_.push_back(atoms.size());
        if (relationX_ + em_ > maxWidth_ / 2) {
            relationX_ = -1;  // too far right to align under: a fixed indent
        }
    }

    std::vector<Line> lines(bool& overflow) {
        std::vector<Line> result;
        overflow = false;
        if (atoms_.empty()) {
            return result;
        }
        Line line{0, starts_.front(), 0};
        qreal width = widthOf(atoms_, 0, line.last);
        overflow = width > maxWidth_;
        for (std::size_t s = 0; s + 1 < starts_.size(); ++s) {
            const std::size_t first = starts_[s];
            const std::size_t last = starts_[s + 1];
            const qreal piece = widthOf(atoms_, first, last);
            if (line.indent + width + atoms_[first].spaceBefore + piece <= maxWidth_) {
                width += atoms_[first].spaceBefore + piece;
                line.last = last;
                continue;
            }
            result.push_back(line);
            line = {first, last, std::clamp(indentFor(atoms_[first]), 0.0, std::max(0.0, maxWidth_ - piece))};
            width = piece;
            overflow = overflow || line.indent + piece > maxWidth_;
        }
        result.push_back(line);
        alignIndents(result);
        return result;
    }

private:
    // Continuation lines that start alike start at the same place: where one
    // of them moved left to fit, the others move with it.
    void alignIndents(std::vector<Line>& lines) const {
        qreal relation = kNoLineBreaking;
        qreal binary = kNoLineBreaking;
        for (std::size_t l = 1; l < lines.size(); ++l) {
            qreal& indent = atoms_[lines[l].first].atom == AtomClass::rel ? relation : binary;
            indent = std::min(indent, lines[l].indent);
        }
        for (std::size_t l = 1; l < lines.size(); ++l) {
            lines[l].indent = atoms_[lines[l].first].atom == AtomClass::rel ? relation : binary;
        }
    }

    qreal indentFor(const LaidOutAtom& atom) const {
        const bool relation = atom.atom == AtomClass::rel;
        if (relationX_ >= 0) {
            return relation ? relationX_ : relationX_ + em_;
        }
        return relation ? em_ : 2 * em_;
    }

    const std::vector<LaidOutAtom>& atoms_;
    qreal maxWidth_;
    qreal em_;
    std::vector<std::size_t> starts_;  // the atoms a line may start with, and the end
    qreal relationX_ = -1;
};

void moveInto(FormulaLayout& layout, Fragment&& fragment, qreal dy) {
    Fragment target;
    target.place(std::move(fragment), 0, dy);
    const int ruleBase = static_cast<int>(layout.rules.size());
    layout.boxes.insert(layout.boxes.end(), target.boxes.begin(), target.boxes.end());
    std::move(target.glyphs.begin(), target.glyphs.end(), std::back_inserter(layout.glyphs));
    layout.rules.insert(layout.rules.end(), target.rules.begin(), target.rules.end());
    for (PathItem& item : target.paths) {
        if (item.rule >= 0) {
            item.rule += ruleBase;
        }
        layout.paths.push_back(std::move(item));
    }
}

} // namespace

std::vector<const Box*> FormulaLayout::boxesOfKind(Box::Kind kind) const {
    std::vector<const Box*> found;
    for (const Box& box : boxes) {
        if (box.kind == kind) {
            found.push_back(&box);
        }
    }
    return found;
}

FormulaLayout layoutFormula(const QString& tex, const QFont& font, qreal maxWidth, const QPaintDevice* device) {
    FormulaLayout result;
    ParseResult parsed = parseTex(tex);
    if (!parsed.ok()) {
        result.error = parsed.error;
        return result;
    }
    const MathFonts fonts(font, device);
    Layouter layouter(parsed.tree, fonts);
    std::vector<LaidOutAtom> atoms = layouter.layoutAtoms(parsed.tree.root, {Style::display, false});
    const qreal em = fonts.em(Style::display);
    if (std::isnan(maxWidth)) {
        maxWidth = kNoLineBreaking;
    }
    LineBreaker breaker(parsed.tree, atoms, maxWidth, em);
    const std::vector<Line> lines = breaker.lines(result.overflow);

    qreal baseline = 0;
    qreal previousDescent = 0;
    for (std::size_t l = 0; l < lines.size(); ++l) {
        const Line& line = lines[l];
        std::vector<LaidOutAtom> lineAtoms;
        for (std::size_t i = line.first; i < line.last; ++i) {
            lineAtoms.push_back(std::move(atoms[i]));
        }
        lineAtoms.front().spaceBefore = 0;
        Fragment content = Layouter::join(std::move(lineAtoms));
        if (l == 0) {
            baseline = content.ascent;
            result.ascent = baseline;
        } else {
            baseline += std::max(previousDescent + kLineSkip * em + content.ascent, kBaselineSkip * em);
        }
        previousDescent = content.descent;
        result.size.setWidth(std::max(result.size.width(), line.indent + content.width));
        result.size.setHeight(baseline + content.descent);
        Fragment placed;
        placed.addBox(Box::Kind::line, content.rectAt(line.indent, 0), -1, 0, em);
        placed.place(std::move(content), line.indent, 0);
        moveInto(result, std::move(placed), baseline);
    }
    result.lineCount = static_cast<int>(lines.size());
    result.fonts = fonts.fonts();
    result.tree = std::move(parsed.tree);
    return result;
}

} // namespace crashspeed::typeset
