// A cell's formula over the inputs (Derivation::formula): what the panel's
// formula box shows, the formula of the standard's Table A.1 or of the
// paper written out, from the same trees the derivation evaluates.
#include "derivation.h"

#include <set>

namespace crashspeed {

namespace {

// e with every reference to a computed cell (not an input, a conversion of
// one or another output, nor a cell written with an output's symbol: v_P0 in
// m/s before the output v_P0 in km/h) replaced by that cell's expression,
// recursively.
expr::Expr inlined(const Derivation& d, const expr::Expr& e, const std::set<std::string>& named) {
    if (e.isNull()) {
        return e;
    }
    if (e.op() == expr::Op::ref) {
        const DerivationCell* cell = d.find(e.id());
        if (cell == nullptr || cell->isInput() || cell->conversion || cell->output || named.count(cell->symbol) != 0) {
            return e;
        }
        return inlined(d, cell->expr, named);
    }
    if (e.args().empty()) {
        return e;
    }
    std::vector<expr::Expr> args;
    args.reserve(e.args().size());
    for (const expr::Expr& a : e.args()) {
        args.push_back(inlined(d, a, named));
    }
    return expr::Expr::apply(e.op(), std::move(args));
}

} // namespace

// The cell's own expression is expanded; the outputs it references are not.
expr::Expr Derivation::formula(const DerivationCell& cell) const {
    std::set<std::string> named;
    for (const DerivationCell& c : cells) {
        if (c.output) {
            named.insert(c.symbol);
        }
    }
    named.erase(cell.symbol);  // v_P0 in km/h is written out through v_P0 in m/s
    return inlined(*this, cell.expr, named);
}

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
