// Renderings of an expression tree (expr.h): the INTERFACE.md grammar,
// LaTeX and plain text. The symbol rules are in expr_symbols.cpp.
#include "expr.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace crashspeed::expr {

namespace {

// Binding strength, as the parser reads it: sums, products, unary minus,
// powers, atoms (numbers, references, pi, function calls).
enum Prec { kSum = 1, kProduct = 2, kUnary = 3, kPower = 4, kAtom = 5 };

int precedence(const Expr& e) {
    switch (e.op()) {
    case Op::add:
    case Op::sub: return kSum;
    case Op::mul:
    case Op::div: return kProduct;
    case Op::neg: return kUnary;
    case Op::pow: return kPower;
    case Op::number: return e.number() < 0 || std::signbit(e.number()) ? kUnary : kAtom;
    default: return kAtom;
    }
}

bool negLike(const Expr& e) { return precedence(e) == kUnary; }

const char* functionName(Op op) {
    switch (op) {
    case Op::sqrt: return "sqrt";
    case Op::abs: return "abs";
    case Op::sin: return "sin";
    case Op::cos: return "cos";
    case Op::tan: return "tan";
    case Op::asin: return "asin";
    case Op::acos: return "acos";
    case Op::atan: return "atan";
    case Op::exp: return "exp";
    case Op::ln: return "ln";
    case Op::atan2: return "atan2";
    case Op::min: return "min";
    case Op::max: return "max";
    case Op::posroot: return "posroot";
    default: return "";
    }
}

std::string shortest(double value) {
    std::array<char, 64> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return ec == std::errc() ? std::string(buffer.data(), end) : std::string("0");
}

std::string paren(const std::string& s, bool wrap) { return wrap ? "(" + s + ")" : s; }

const char* binaryText(Op op) {
    switch (op) {
    case Op::add: return " + ";
    case Op::sub: return " - ";
    case Op::mul: return " * ";
    case Op::div: return " / ";
    default: return "^";
    }
}

} // namespace

std::string toText(const Expr& e) {
    const auto& a = e.args();
    switch (e.op()) {
    case Op::number: return e.isNull() ? std::string() : shortest(e.number());
    case Op::ref: return e.id();
    case Op::pi: return "pi";
    case Op::add:
    case Op::sub:
    case Op::mul:
    case Op::div: {
        // The right operand of the same binding strength keeps its brackets:
        // the text parses back to this very tree.
        const int p = precedence(e);
        return paren(toText(a[0]), precedence(a[0]) < p) + binaryText(e.op()) +
               paren(toText(a[1]), precedence(a[1]) <= p || negLike(a[1]));
    }
    case Op::pow:
        return paren(toText(a[0]), precedence(a[0]) <= kPower) + "^" +
               paren(toText(a[1]), precedence(a[1]) < kPower);
    case Op::neg: return "-" + paren(toText(a[0]), precedence(a[0]) <= kUnary);
    default: break;
    }
    std::string out = std::string(functionName(e.op())) + "(";
    for (std::size_t i = 0; i < a.size(); ++i) {
        out += (i > 0 ? ", " : "") + toText(a[i]);
    }
    return out + ")";
}

// ---- LaTeX -----------------------------------------------------------------------

std::string texNumber(double value, int significant) {
    if (value == 0) {
        return "0";
    }
    std::string digits;
    const double magnitude = std::abs(value);
    if (significant > 0 && magnitude >= 1e-4 && magnitude < 1e6) {
        const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
        const int decimals = std::max(0, significant - 1 - exponent);
        std::array<char, 64> buffer{};
        const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                             std::chars_format::fixed, decimals);
        digits = ec == std::errc() ? std::string(buffer.data(), end) : shortest(value);
        if (digits.find('.') != std::string::npos) {
            digits.erase(digits.find_last_not_of('0') + 1);
            if (digits.back() == '.') {
                digits.pop_back();
            }
        }
        return digits == "-0" ? "0" : digits;
    }
    if (significant > 0) {
        std::array<char, 64> buffer{};
        const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                             std::chars_format::scientific, significant - 1);
        digits = ec == std::errc() ? std::string(buffer.data(), end) : shortest(value);
    } else {
        digits = shortest(value);
    }
    const auto e = digits.find('e');
    if (e == std::string::npos) {
        return digits;
    }
    std::string mantissa = digits.substr(0, e);
    if (mantissa.find('.') != std::string::npos) {
        mantissa.erase(mantissa.find_last_not_of('0') + 1);
        if (mantissa.back() == '.') {
            mantissa.pop_back();
        }
    }
    const int exponent = std::atoi(digits.c_str() + e + 1);
    return mantissa + " \\times 10^{" + std::to_string(exponent) + "}";
}

namespace {

// A piece of LaTeX and what its neighbours need to know of it.
struct Tex {
    enum Kind { atom, group, frac, func, power, unary, product, sum };
    std::string tex;
    Kind kind = atom;
    bool startsNumeric = false;  // a factor after it is joined with \times
    bool endsNumeric = false;    // a \frac after it is joined with \cdot
    bool endsCompound = false;   // ends with a value's unit: a symbol after it is joined with \cdot
};

Tex bracket(const Tex& t) { return {"\\left(" + t.tex + "\\right)", Tex::group, false, false}; }

class TexWriter {
public:
    explicit TexWriter(const TexLookup& lookup) : lookup_(lookup) {}

    Tex write(const Expr& e) const {
        const auto& a = e.args();
        switch (e.op()) {
        case Op::number: return number(e.number());
        case Op::ref: {
            const TexAtom atom = lookup_ ? lookup_(e.id()) : TexAtom{e.id(), false, false, false};
            const Tex::Kind kind = atom.sum ? Tex::sum : atom.compound ? Tex::product : Tex::atom;
            return {atom.tex, kind, atom.numeric, atom.numeric, atom.compound};
        }
        case Op::pi: return {"\\pi", Tex::atom};
        case Op::add: return sumOf(write(a[0]), " + ", write(a[1]), false);
        case Op::sub: return sumOf(write(a[0]), " - ", write(a[1]), true);
        case Op::mul: return productOf(write(a[0]), write(a[1]));
        case Op::div: return {"\\frac{" + write(a[0]).tex + "}{" + write(a[1]).tex + "}", Tex::frac};
        case Op::pow: {
            Tex base = write(a[0]);
            if (base.kind != Tex::atom && base.kind != Tex::group) {
                base = bracket(base);
            }
            return {base.tex + "^{" + write(a[1]).tex + "}", Tex::power, base.startsNumeric, false};
        }
        case Op::neg: {
            Tex inner = write(a[0]);
            if (inner.kind == Tex::sum || inner.kind == Tex::unary) {
                inner = bracket(inner);
            }
            return {"-" + inner.tex, Tex::unary, false, inner.endsNumeric};
        }
        case Op::sqrt: return {"\\sqrt{" + write(a[0]).tex + "}", Tex::frac};
        case Op::abs: return {"\\left|" + write(a[0]).tex + "\\right|", Tex::group};
        case Op::sin: return function("\\sin", a[0]);
        case Op::cos: return function("\\cos", a[0]);
        case Op::tan: return function("\\tan", a[0]);
        case Op::asin: return function("\\arcsin", a[0]);
        case Op::acos: return function("\\arccos", a[0]);
        case Op::atan: return function("\\arctan", a[0]);
        case Op::exp: return function("\\exp", a[0]);
        case Op::ln: return function("\\ln", a[0]);
        case Op::atan2: return list("\\operatorname{atan2}", a);
        case Op::min: return list("\\min", a);
        case Op::max: return list("\\max", a);
        case Op::posroot: return list("\\operatorname{posroot}", a);
        }
        return {};
    }

private:
    static Tex number(double value) {
        const std::string digits = texNumber(value);
        if (value < 0 || std::signbit(value)) {
            return {digits, Tex::unary, false, true};
        }
        const bool scientific = digits.find("\\times") != std::string::npos;
        return {digits, scientific ? Tex::product : Tex::atom, true, true};
    }

    static Tex sumOf(const Tex& left, const char* op, Tex right, bool minus) {
        if (right.kind == Tex::unary || (minus && right.kind == Tex::sum)) {
            right = bracket(right);
        }
        return {left.tex + op + right.tex, Tex::sum, left.startsNumeric, right.endsNumeric};
    }

    static Tex productOf(Tex left, Tex right) {
        if (left.kind == Tex::sum) {
            left = bracket(left);
        }
        if (right.kind == Tex::sum || right.kind == Tex::unary) {
            right = bracket(right);
        }
        const bool fracAfterNumber = left.endsNumeric && right.tex.rfind("\\frac", 0) == 0;
        const bool cdot = left.kind == Tex::func || fracAfterNumber || left.endsCompound;
        const char* joint = right.startsNumeric ? " \\times " : cdot ? " \\cdot " : " ";
        return {left.tex + joint + right.tex, Tex::product, left.startsNumeric, right.endsNumeric, right.endsCompound};
    }

    Tex function(const char* name, const Expr& arg) const {
        const Tex inner = write(arg);
        if (inner.kind == Tex::atom) {
            return {std::string(name) + " " + inner.tex, Tex::func, false, inner.endsNumeric};
        }
        return {std::string(name) + bracket(inner).tex, Tex::group};
    }

    Tex list(const char* name, const std::vector<Expr>& args) const {
        std::string out = std::string(name) + "\\left(";
        for (std::size_t i = 0; i < args.size(); ++i) {
            out += (i > 0 ? ", " : "") + write(args[i]).tex;
        }
        return {out + "\\right)", Tex::group};
    }

    const TexLookup& lookup_;
};

} // namespace

std::string toTex(const Expr& e, const TexLookup& lookup) {
    return e.isNull() ? std::string() : TexWriter(lookup).write(e).tex;
}

// ---- plain text ------------------------------------------------------------------

namespace {

std::string plainNumber(double value) {
    const std::string digits = shortest(value);
    return digits[0] == '-' ? "−" + digits.substr(1) : digits;
}

// A small whole exponent as superscript digits ("²", "⁻¹"); empty otherwise.
std::string superscript(const Expr& e) {
    static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴",
                                          "⁵", "⁶", "⁷", "⁸", "⁹"};
    if (e.op() != Op::number || e.isNull() || e.number() != std::floor(e.number()) || std::abs(e.number()) > 99) {
        return {};
    }
    const int n = static_cast<int>(e.number());
    std::string out = n < 0 ? "⁻" : "";
    for (const char c : std::to_string(std::abs(n))) {
        out += kDigits[c - '0'];
    }
    return out;
}

const char* plainFunction(Op op) {
    switch (op) {
    case Op::asin: return "arcsin";
    case Op::acos: return "arccos";
    case Op::atan: return "arctan";
    default: return functionName(op);
    }
}

} // namespace

std::string toPlain(const Expr& e, const PlainLookup& lookup) {
    const auto& a = e.args();
    const auto sub = [&lookup](const Expr& x, bool wrap) { return paren(toPlain(x, lookup), wrap); };
    switch (e.op()) {
    case Op::number: return e.isNull() ? std::string() : plainNumber(e.number());
    case Op::ref: return lookup ? lookup(e.id()) : e.id();
    case Op::pi: return "π";
    case Op::add: return sub(a[0], false) + " + " + sub(a[1], negLike(a[1]));
    case Op::sub: return sub(a[0], false) + " − " + sub(a[1], precedence(a[1]) <= kSum || negLike(a[1]));
    case Op::mul:
        return sub(a[0], precedence(a[0]) < kProduct) + "·" +
               sub(a[1], precedence(a[1]) < kProduct || negLike(a[1]));
    case Op::div:
        return sub(a[0], precedence(a[0]) < kProduct) + "/" +
               sub(a[1], precedence(a[1]) <= kProduct || negLike(a[1]));
    case Op::pow: {
        const std::string base = sub(a[0], precedence(a[0]) <= kPower);
        const std::string small = superscript(a[1]);
        return small.empty() ? base + "^" + sub(a[1], precedence(a[1]) < kAtom) : base + small;
    }
    case Op::neg: return "−" + sub(a[0], precedence(a[0]) <= kSum || negLike(a[0]));
    case Op::sqrt: return "√" + sub(a[0], precedence(a[0]) < kAtom);
    case Op::abs: return "|" + toPlain(a[0], lookup) + "|";
    default: break;
    }
    // Functions always with brackets: "cos θ·u" would not say what cos takes.
    std::string out = std::string(plainFunction(e.op())) + "(";
    for (std::size_t i = 0; i < a.size(); ++i) {
        out += (i > 0 ? ", " : "") + toPlain(a[i], lookup);
    }
    return out + ")";
}

} // namespace crashspeed::expr
