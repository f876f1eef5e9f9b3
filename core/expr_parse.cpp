// The parser of the `expr` grammar of INTERFACE.md ("Derivation"):
//
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := '-' unary | power
//   power   := primary ('^' unary)?        (right-associative, binds tightest)
//   primary := number | 'pi' | identifier | function '(' args ')' | '(' sum ')'
//
// Numbers in C syntax (std::from_chars: digits, '.', an exponent), so that
// the shortest round-trip digits of toText() read back to the same double.
#include "expr.h"
#include "find_by.h"

#include <array>
#include <cctype>
#include <charconv>
#include <utility>

namespace crashspeed::expr {

namespace {

struct Function {
    std::string_view name;
    Op op;
    std::size_t minArgs;
    std::size_t maxArgs;
};

constexpr std::array<Function, 14> kFunctions{{
    {"sqrt", Op::sqrt, 1, 1}, {"abs", Op::abs, 1, 1}, {"sin", Op::sin, 1, 1},
    {"cos", Op::cos, 1, 1},   {"tan", Op::tan, 1, 1}, {"asin", Op::asin, 1, 1},
    {"acos", Op::acos, 1, 1}, {"atan", Op::atan, 1, 1}, {"exp", Op::exp, 1, 1},
    {"ln", Op::ln, 1, 1},     {"atan2", Op::atan2, 2, 2}, {"min", Op::min, 2, 64},
    {"max", Op::max, 2, 64},  {"posroot", Op::posroot, 2, 5},
}};

const Function* findFunction(std::string_view name) { return findBy(kFunctions, &Function::name, name); }

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool identChar(char c) { return identStart(c) || std::isdigit(static_cast<unsigned char>(c)) != 0; }

class Parser {
public:
    explicit Parser(std::string_view text) : text_(text) {}

    ParseResult run() {
        Expr e = sum();
        skip();
        if (error_.empty() && pos_ < text_.size()) {
            fail("unexpected character");
        }
        if (!error_.empty()) {
            return {Expr(), error_, errorPos_};
        }
        return {e, {}, 0};
    }

private:
    void skip() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])) != 0) {
            ++pos_;
        }
    }
    bool accept(char c) {
        skip();
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    char peek() {
        skip();
        return pos_ < text_.size() ? text_[pos_] : '\0';
    }
    Expr fail(std::string what) {
        if (error_.empty()) {
            error_ = std::move(what);
            errorPos_ = pos_;
        }
        pos_ = text_.size();
        return Expr();
    }

    Expr sum() {
        Expr left = product();
        while (error_.empty()) {
            if (accept('+')) {
                left = left + product();
            } else if (accept('-')) {
                left = left - product();
            } else {
                break;
            }
        }
        return left;
    }
    Expr product() {
        Expr left = unaryTerm();
        while (error_.empty()) {
            if (accept('*')) {
                left = left * unaryTerm();
            } else if (accept('/')) {
                left = left / unaryTerm();
            } else {
                break;
            }
        }
        return left;
    }
    Expr unaryTerm() {
        if (accept('-')) {
            return -unaryTerm();
        }
        return power();
    }
    Expr power() {
        Expr base = primary();
        if (error_.empty() && accept('^')) {
            return pow(base, unaryTerm());
        }
        return base;
    }
    Expr primary() {
        const char c = peek();
        if (c == '(') {
            ++pos_;
            Expr inner = sum();
            return accept(')') ? inner : fail("missing )");
        }
        if (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.') {
            return numberLiteral();
        }
        if (!identStart(c)) {
            return fail(c == '\0' ? "unexpected end" : "unexpected character");
        }
        const std::size_t start = pos_;
        while (pos_ < text_.size() && identChar(text_[pos_])) {
            ++pos_;
        }
        const std::string_view name = text_.substr(start, pos_ - start);
        if (name == "pi") {
            return Expr::pi();
        }
        const Function* f = findFunction(name);
        if (f == nullptr) {
            return ref(std::string(name));
        }
        if (!accept('(')) {
            return fail("function " + std::string(name) + " needs (");
        }
        std::vector<Expr> args{sum()};
        while (error_.empty() && accept(',')) {
            args.push_back(sum());
        }
        if (error_.empty() && !accept(')')) {
            return fail("missing ) after the arguments of " + std::string(name));
        }
        if (error_.empty() && (args.size() < f->minArgs || args.size() > f->maxArgs)) {
            return fail(std::string(name) + ": wrong number of arguments");
        }
        return Expr::apply(f->op, std::move(args));
    }
    Expr numberLiteral() {
        double value = 0;
        const char* begin = text_.data() + pos_;
        const auto [end, ec] = std::from_chars(begin, text_.data() + text_.size(), value);
        if (ec != std::errc() || end == begin) {
            return fail("malformed number");
        }
        pos_ += static_cast<std::size_t>(end - begin);
        return Expr(value);
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::string error_;
    std::size_t errorPos_ = 0;
};

} // namespace

ParseResult parse(std::string_view text) { return Parser(text).run(); }

bool isReserved(std::string_view name) { return name == "pi" || findFunction(name) != nullptr; }

} // namespace crashspeed::expr
