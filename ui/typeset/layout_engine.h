// Inside the typesetter: lays the nodes of a TexTree out as fragments,
// following The TeXbook's Appendix G (simplified): rules 5, 6 and 20 for
// the atoms of a list and the spaces between them (layout_engine.cpp), 11
// for radicals, 15 for fractions and 19 for \left..\right
// (layout_structures.cpp), 17 and 18 for scripts.
#pragma once

#include "typeset/fragment.h"
#include "typeset/math_style.h"

namespace crashspeed::typeset {

// One atom of a list, laid out, with the space TeX puts before it.
struct LaidOutAtom {
    Fragment fragment;
    AtomClass atom = AtomClass::ord;  // after rules 5 and 6 (a unary minus is ord)
    qreal spaceBefore = 0;
    int node = -1;
    bool glue = false;  // \, or \quad: not an atom, spaced by its own width only
};

class Layouter {
public:
    Layouter(const TexTree& tree, const MathFonts& fonts) : tree_(tree), fonts_(fonts) {}

    Fragment layout(int node, StyleState style);
    // The atoms of a sequence node with the spaces between them, for the
    // line breaker; join() sets them side by side.
    std::vector<LaidOutAtom> layoutAtoms(int sequence, StyleState style);
    static Fragment join(std::vector<LaidOutAtom>&& atoms);

    const MathFonts& fonts() const { return fonts_; }

private:
    Fragment glyphRun(const QString& text, int face, int node, bool italic);
    Fragment symbol(int node, StyleState style);
    Fragment space(int node, StyleState style);
    Fragment scripts(int node, StyleState style);
    Fragment fraction(int node, StyleState style);
    Fragment radical(int node, StyleState style);
    Fragment fenced(int node, StyleState style);
    Fragment delimiter(QChar which, bool left, qreal content, int node, StyleState style);

    const TexTree& tree_;
    const MathFonts& fonts_;
};

} // namespace crashspeed::typeset
