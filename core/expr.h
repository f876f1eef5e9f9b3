// Expression trees for the derivations (derivation.h): one tree per cell,
// evaluated from the earlier cells' values and rendered three ways: the
// `expr` grammar of INTERFACE.md ("Derivation"), LaTeX in the source's
// notation (also with the values substituted), and plain Unicode text.
// Pure C++20: no Qt.
//
// A tree reads like the formula it states:
//
//     using namespace crashspeed::expr;
//     Expr u1 = sqrt(2 * ref("phi1") * ref("g") * ref("s1") * ref("k1"));
//     Expr x1 = (ref("x10") + ref("x11")) / 2;
//     Expr th = ref("theta") * pi() / 180;
//
// A double converts to a number node, so 2 * ref("g") and ref("x") / 2 need
// no num(); ints convert too. The functions below are found by argument-
// dependent lookup when an argument is an Expr (sqrt(ref("h"))); write
// sqrt(num(2)) for the root of a bare number.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::expr {

// The node kinds: a number, a reference to an earlier cell by its id, π, the
// binary operators, unary minus, the one-argument functions (angles in
// radians), atan2(y, x), n-ary min and max, and posroot(a_n, ..., a_0): the
// smallest positive real root of a_n xⁿ + ... + a_0 (degree 1 to 4).
enum class Op : std::uint8_t {
    number, ref, pi,
    add, sub, mul, div, pow, neg,
    sqrt, abs, sin, cos, tan, asin, acos, atan, exp, ln,
    atan2, min, max, posroot,
};

// An immutable node of a shared tree; copying an Expr copies a pointer.
// The default Expr is the null expression (an input cell has no expr).
class Expr {
public:
    Expr() = default;
    Expr(double value);  // NOLINT(google-explicit-constructor): 2 * ref("g") reads as the formula
    Expr(int value) : Expr(static_cast<double>(value)) {}  // NOLINT(google-explicit-constructor)

    static Expr reference(std::string id);
    static Expr pi();
    // A node of an operator or function over its arguments (no checks: the
    // builders below give every node its right number of arguments).
    static Expr apply(Op op, std::vector<Expr> args);

    bool isNull() const { return node_ == nullptr; }
    Op op() const;                         // Op::number for the null expression
    double number() const;                 // the value of an Op::number node
    const std::string& id() const;         // the id of an Op::ref node ("" otherwise)
    const std::vector<Expr>& args() const; // the operands (empty for leaves)

    // The ids this expression references, each once, in order of first use.
    std::vector<std::string> references() const;

private:
    struct Node;
    explicit Expr(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
    std::shared_ptr<const Node> node_;
};

// ---- building --------------------------------------------------------------

inline Expr num(double value) { return Expr(value); }
inline Expr ref(std::string id) { return Expr::reference(std::move(id)); }
inline Expr pi() { return Expr::pi(); }

Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
Expr pow(const Expr& base, const Expr& exponent);

Expr sqrt(const Expr& a);
Expr abs(const Expr& a);
Expr sin(const Expr& a);
Expr cos(const Expr& a);
Expr tan(const Expr& a);
Expr asin(const Expr& a);
Expr acos(const Expr& a);
Expr atan(const Expr& a);
Expr exp(const Expr& a);
Expr ln(const Expr& a);
Expr atan2(const Expr& y, const Expr& x);

// min(a, b, ...), max(a, b, ...) and posroot(a_n, ..., a_0) take two or more
// Exprs (posroot two to five: degree 1 to 4).
template <class... Rest>
Expr min(const Expr& a, const Expr& b, const Rest&... rest) {
    return Expr::apply(Op::min, {a, b, Expr(rest)...});
}
template <class... Rest>
Expr max(const Expr& a, const Expr& b, const Rest&... rest) {
    return Expr::apply(Op::max, {a, b, Expr(rest)...});
}
template <class... Rest>
Expr posroot(const Expr& a, const Expr& b, const Rest&... rest) {
    static_assert(sizeof...(Rest) <= 3, "posroot: degree 1 to 4");
    return Expr::apply(Op::posroot, {a, b, Expr(rest)...});
}

// ---- evaluation --------------------------------------------------------------

// The value of a referenced cell; nullopt when it is null (or unknown).
using Lookup = std::function<std::optional<double>(std::string_view id)>;

// The value of the tree, or nullopt when it needs a null reference, when any
// node's value is not finite (sqrt of a negative number, a division by 0,
// an overflow), or when a posroot has no positive real root. The null
// expression evaluates to nullopt.
std::optional<double> evaluate(const Expr& e, const Lookup& lookup);

// The smallest positive real root of c[0] xⁿ + ... + c[n] (leading zeros
// dropped; degree 1 to 4), nullopt when there is none.
std::optional<double> smallestPositiveRoot(const std::vector<double>& descending);

// ---- the INTERFACE.md grammar ----------------------------------------------

// The tree in the grammar of INTERFACE.md: ids, `pi`, numbers in shortest
// round-trip C syntax, + - * / with spaces, ^ (right-associative, binding
// tightest), unary -, functions with their arguments separated by ", ". The
// parentheses are the fewest that make parse() give back this very tree (so
// a + (b + c) keeps its parentheses: evaluating the text gives the value to
// the last bit).
std::string toText(const Expr& e);

struct ParseResult {
    Expr expr;              // null when the text does not parse
    std::string error;      // what is wrong, empty on success
    std::size_t position = 0;  // where (byte offset) on error
    bool ok() const { return error.empty(); }
};
// Parses the grammar of INTERFACE.md (identifiers become references, `pi`
// is π; the function names and `pi` are not identifiers).
ParseResult parse(std::string_view text);

// Whether a name is reserved by the grammar (pi and the function names).
bool isReserved(std::string_view name);

// ---- LaTeX and plain text --------------------------------------------------------

// How a reference is written in LaTeX: its text, and what the layout needs
// to know of it.
struct TexAtom {
    std::string tex;
    bool numeric = false;  // starts with a digit: a product writes \times before it
    bool compound = false; // not a single symbol or number (a value with a unit, a
                           // negative value): it takes brackets under ^ and a function
    bool sum = false;      // a sum (a cell whose symbol is "s + h"): bracketed where a
                           // sum would be (in a product, after a minus, under ^)
};
using TexLookup = std::function<TexAtom(std::string_view id)>;

// LaTeX of the tree in the typesetter's subset: \frac{}{} for /, \sqrt{},
// \left( \right) brackets, \cdot or juxtaposition in products and \times
// before a number, ^{}, \sin \cos \tan \arcsin \arccos \arctan \exp \ln,
// \min \max, \left| \right|, \operatorname{atan2} and \operatorname{posroot},
// \pi. References are written as the lookup says.
std::string toTex(const Expr& e, const TexLookup& lookup);

// A number for LaTeX: the shortest round-trip digits (significant = 0) or
// that many significant digits, trailing zeros dropped; an exponent as
// \times 10^{n}. A negative number keeps its minus sign (no brackets).
std::string texNumber(double value, int significant = 0);

// Plain Unicode text of the tree (copy as text): "(x₁₀ + x₁₁)/2",
// "√(2·φ₁·g·s₁·k₁)", "v₀·3.6". References as the lookup says.
using PlainLookup = std::function<std::string(std::string_view id)>;
std::string toPlain(const Expr& e, const PlainLookup& lookup);

// A LaTeX symbol as plain Unicode: "\varphi_{1}" → "φ₁", "x_{10}" → "x₁₀",
// "v_{C0}" → "v_C0", "\mu_{p}" → "μₚ".
std::string plainSymbol(std::string_view tex);

// The default LaTeX of a plain symbol (InputSpec::symbol, OutputSpec::symbol)
// when the descriptor gives none: "φ1" → "\varphi_{1}", "x10" → "x_{10}",
// "v_C0" → "v_{C0}", "μ" → "\mu", "m_p" → "m_{p}", "θp" → "\theta_{p}",
// a subscript of two or more lower-case letters upright ("θ_min" →
// "\theta_{\mathrm{min}}"); a symbol outside that rule (spaces, signs)
// becomes \text{...}.
std::string texSymbol(std::string_view plain);

} // namespace crashspeed::expr
