// A cell's formula over the inputs (Derivation::formula): what the panel's
// formula box shows, the formula of the standard's Table A.1 or of the
// paper written out, from the same trees the derivation evaluates.
#include "derivation.h"

namespace crashspeed {

namespace {

// e with every reference to a computed cell (not an input, a conversion of
// one or another output) replaced by that cell's expression, recursively.
expr::Expr inlined(const Derivation& d, const expr::Expr& e) {
    if (e.isNull()) {
        return e;
    }
    if (e.op() == expr::Op::ref) {
        const DerivationCell* cell = d.find(e.id());
        if (cell == nullptr || cell->isInput() || cell->conversion || cell->output) {
            return e;
        }
        return inlined(d, cell->expr);
    }
    if (e.args().empty()) {
        return e;
    }
    std::vector<expr::Expr> args;
    args.reserve(e.args().size());
    for (const expr::Expr& a : e.args()) {
        args.push_back(inlined(d, a));
    }
    return expr::Expr::apply(e.op(), std::move(args));
}

} // namespace

// The cell's own expression is expanded; the outputs it references are not.
expr::Expr Derivation::formula(const DerivationCell& cell) const { return inlined(*this, cell.expr); }

std::string Derivation::formulaTex(const DerivationCell& cell, std::size_t maxChars) const {
    if (cell.isInput()) {
        return {};
    }
    DerivationCell written = cell;
    written.expr = formula(cell);
    std::string tex = this->tex(written);
    return tex.size() <= maxChars ? tex : this->tex(cell);
}

} // namespace crashspeed
