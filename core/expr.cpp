// Expression trees: the nodes, their builders and their evaluation (expr.h).
// The parser is in expr_parse.cpp, the renderings in expr_render.cpp.
#include "expr.h"

#include "polynomial.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crashspeed::expr {

struct Expr::Node {
    Op op = Op::number;
    double number = 0;
    std::string id;
    std::vector<Expr> args;
};

Expr::Expr(double value) : node_(std::make_shared<const Node>(Node{Op::number, value, {}, {}})) {}

Expr Expr::reference(std::string id) {
    return Expr(std::make_shared<const Node>(Node{Op::ref, 0, std::move(id), {}}));
}

Expr Expr::pi() { return Expr(std::make_shared<const Node>(Node{Op::pi, 0, {}, {}})); }

Expr Expr::apply(Op op, std::vector<Expr> args) {
    return Expr(std::make_shared<const Node>(Node{op, 0, {}, std::move(args)}));
}

Op Expr::op() const { return node_ ? node_->op : Op::number; }

double Expr::number() const { return node_ ? node_->number : 0.0; }

const std::string& Expr::id() const {
    static const std::string none;
    return node_ ? node_->id : none;
}

const std::vector<Expr>& Expr::args() const {
    static const std::vector<Expr> none;
    return node_ ? node_->args : none;
}

namespace {

void collect(const Expr& e, std::vector<std::string>& ids) {
    if (e.op() == Op::ref) {
        if (std::find(ids.begin(), ids.end(), e.id()) == ids.end()) {
            ids.push_back(e.id());
        }
        return;
    }
    for (const Expr& arg : e.args()) {
        collect(arg, ids);
    }
}

} // namespace

std::vector<std::string> Expr::references() const {
    std::vector<std::string> ids;
    collect(*this, ids);
    return ids;
}

Expr operator+(const Expr& a, const Expr& b) { return Expr::apply(Op::add, {a, b}); }
Expr operator-(const Expr& a, const Expr& b) { return Expr::apply(Op::sub, {a, b}); }
Expr operator*(const Expr& a, const Expr& b) { return Expr::apply(Op::mul, {a, b}); }
Expr operator/(const Expr& a, const Expr& b) { return Expr::apply(Op::div, {a, b}); }
Expr operator-(const Expr& a) { return Expr::apply(Op::neg, {a}); }
Expr pow(const Expr& base, const Expr& exponent) { return Expr::apply(Op::pow, {base, exponent}); }
Expr sqrt(const Expr& a) { return Expr::apply(Op::sqrt, {a}); }
Expr abs(const Expr& a) { return Expr::apply(Op::abs, {a}); }
Expr sin(const Expr& a) { return Expr::apply(Op::sin, {a}); }
Expr cos(const Expr& a) { return Expr::apply(Op::cos, {a}); }
Expr tan(const Expr& a) { return Expr::apply(Op::tan, {a}); }
Expr asin(const Expr& a) { return Expr::apply(Op::asin, {a}); }
Expr acos(const Expr& a) { return Expr::apply(Op::acos, {a}); }
Expr atan(const Expr& a) { return Expr::apply(Op::atan, {a}); }
Expr exp(const Expr& a) { return Expr::apply(Op::exp, {a}); }
Expr ln(const Expr& a) { return Expr::apply(Op::ln, {a}); }
Expr atan2(const Expr& y, const Expr& x) { return Expr::apply(Op::atan2, {y, x}); }

std::optional<double> smallestPositiveRoot(const std::vector<double>& descending) {
    std::optional<double> best;
    for (const double root : realPolynomialRoots(descending)) {
        if (root > 0 && std::isfinite(root) && (!best || root < *best)) {
            best = root;
        }
    }
    return best;
}

namespace {

double unary(Op op, double a) {
    switch (op) {
    case Op::neg: return -a;
    case Op::sqrt: return std::sqrt(a);
    case Op::abs: return std::abs(a);
    case Op::sin: return std::sin(a);
    case Op::cos: return std::cos(a);
    case Op::tan: return std::tan(a);
    case Op::asin: return std::asin(a);
    case Op::acos: return std::acos(a);
    case Op::atan: return std::atan(a);
    case Op::exp: return std::exp(a);
    case Op::ln: return std::log(a);
    default: return std::nan("");
    }
}

double binary(Op op, double a, double b) {
    switch (op) {
    case Op::add: return a + b;
    case Op::sub: return a - b;
    case Op::mul: return a * b;
    case Op::div: return a / b;
    case Op::pow: return std::pow(a, b);
    case Op::atan2: return std::atan2(a, b);
    default: return std::nan("");
    }
}

std::optional<double> finite(double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; }

} // namespace

std::optional<double> evaluate(const Expr& e, const Lookup& lookup) {
    if (e.isNull()) {
        return std::nullopt;
    }
    switch (e.op()) {
    case Op::number: return finite(e.number());
    case Op::pi: return std::numbers::pi;
    case Op::ref: {
        const auto v = lookup ? lookup(e.id()) : std::nullopt;
        return v ? finite(*v) : std::nullopt;
    }
    default: break;
    }
    std::vector<double> args;
    args.reserve(e.args().size());
    for (const Expr& arg : e.args()) {
        const auto v = evaluate(arg, lookup);
        if (!v) {
            return std::nullopt;
        }
        args.push_back(*v);
    }
    if (args.empty()) {
        return std::nullopt;
    }
    switch (e.op()) {
    case Op::min: return *std::min_element(args.begin(), args.end());
    case Op::max: return *std::max_element(args.begin(), args.end());
    case Op::posroot: return args.size() >= 2 && args.size() <= 5 ? smallestPositiveRoot(args) : std::nullopt;
    default: break;
    }
    if (args.size() == 1) {
        return finite(unary(e.op(), args[0]));
    }
    return args.size() == 2 ? finite(binary(e.op(), args[0], args[1])) : std::nullopt;
}

} // namespace crashspeed::expr
