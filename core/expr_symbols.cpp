// The symbol rules of expr.h: a descriptor's plain symbol as LaTeX
// (texSymbol) and a LaTeX symbol as plain Unicode (plainSymbol).
#include "expr.h"

#include <array>
#include <cctype>
#include <utility>

namespace crashspeed::expr {

namespace {

struct Greek {
    std::string_view utf8;
    std::string_view tex;
};

// The letters the sources use; φ and ϕ are both the standard's \varphi.
constexpr std::array<Greek, 23> kGreek{{
    {"\u03b1", "\\alpha"},   {"\u03b2", "\\beta"},  {"\u03b3", "\\gamma"}, {"\u03b4", "\\delta"},
    {"\u0394", "\\Delta"},   {"\u03b5", "\\varepsilon"}, {"\u03b7", "\\eta"}, {"\u03b8", "\\theta"},
    {"\u03bb", "\\lambda"},  {"\u03bc", "\\mu"},    {"\u03bd", "\\nu"},    {"\u03c0", "\\pi"},
    {"\u03c1", "\\rho"},     {"\u03c3", "\\sigma"}, {"\u03c4", "\\tau"},   {"\u03c6", "\\varphi"},
    {"\u03d5", "\\varphi"},  {"\u03c7", "\\chi"},   {"\u03c8", "\\psi"},   {"\u03c9", "\\omega"},
    {"\u03a9", "\\Omega"},   {"\u03c6", "\\phi"},   {"\u03b5", "\\epsilon"},
}};

// Unicode subscripts of the characters that have one.
constexpr std::array<std::pair<char, std::string_view>, 29> kSubscripts{{
    {'0', "\u2080"}, {'1', "\u2081"}, {'2', "\u2082"}, {'3', "\u2083"}, {'4', "\u2084"},
    {'5', "\u2085"}, {'6', "\u2086"}, {'7', "\u2087"}, {'8', "\u2088"}, {'9', "\u2089"},
    {'a', "\u2090"}, {'e', "\u2091"}, {'h', "\u2095"}, {'i', "\u1d62"}, {'j', "\u2c7c"},
    {'k', "\u2096"}, {'l', "\u2097"}, {'m', "\u2098"}, {'n', "\u2099"}, {'o', "\u2092"},
    {'p', "\u209a"}, {'r', "\u1d63"}, {'s', "\u209b"}, {'t', "\u209c"}, {'u', "\u1d64"},
    {'v', "\u1d65"}, {'x', "\u2093"}, {'+', "\u208a"}, {'-', "\u208b"},
}};

// The plain symbol as tokens: each an ASCII character or a Greek letter's
// LaTeX command; false when it holds anything else.
bool tokenise(std::string_view plain, std::vector<std::string>& tokens) {
    std::size_t i = 0;
    while (i < plain.size()) {
        const auto c = static_cast<unsigned char>(plain[i]);
        if (std::isalnum(c) != 0 || c == '_') {
            tokens.emplace_back(1, plain[i]);
            ++i;
            continue;
        }
        bool found = false;
        for (const Greek& g : kGreek) {
            if (plain.substr(i, g.utf8.size()) == g.utf8) {
                tokens.emplace_back(g.tex);
                i += g.utf8.size();
                found = true;
                break;
            }
        }
        if (!found) {
            return false;
        }
    }
    return true;
}

bool lowerLetter(const std::string& token) {
    return token.size() == 1 && std::islower(static_cast<unsigned char>(token[0])) != 0;
}

// The subscript of a plain symbol in Unicode: every character mapped, or
// "_" + the text when one has no subscript form.
std::string subscript(const std::string& text) {
    std::string out;
    for (const char c : text) {
        bool found = false;
        for (const auto& [plain, sub] : kSubscripts) {
            if (plain == c) {
                out += sub;
                found = true;
                break;
            }
        }
        if (!found) {
            return "_" + text;
        }
    }
    return out;
}

// Reads a {group} at tex[i] (or a single character), moving i past it.
std::string group(std::string_view tex, std::size_t& i) {
    if (i >= tex.size()) {
        return {};
    }
    if (tex[i] != '{') {
        return std::string(1, tex[i++]);
    }
    int depth = 0;
    const std::size_t start = i + 1;
    for (; i < tex.size(); ++i) {
        depth += tex[i] == '{' ? 1 : tex[i] == '}' ? -1 : 0;
        if (depth == 0) {
            break;
        }
    }
    std::string inner(tex.substr(start, i - start));
    if (i < tex.size()) {
        ++i;
    }
    return inner;
}

} // namespace

std::string texSymbol(std::string_view plain) {
    std::vector<std::string> tokens;
    if (plain.empty() || !tokenise(plain, tokens) || tokens[0] == "_" ||
        std::isdigit(static_cast<unsigned char>(tokens[0][0])) != 0) {
        return plain.empty() ? std::string() : "\\text{" + std::string(plain) + "}";
    }
    std::size_t first = 1;
    if (first < tokens.size() && tokens[first] == "_") {
        ++first;
    }
    if (first >= tokens.size()) {
        return tokens[0];
    }
    std::string rest;
    bool allLower = tokens.size() - first >= 2;
    for (std::size_t i = first; i < tokens.size(); ++i) {
        if (tokens[i] == "_") {
            return "\\text{" + std::string(plain) + "}";
        }
        allLower = allLower && lowerLetter(tokens[i]);
        rest += tokens[i];
    }
    return tokens[0] + "_{" + (allLower ? "\\mathrm{" + rest + "}" : rest) + "}";
}

std::string plainSymbol(std::string_view tex) {
    std::string out;
    std::size_t i = 0;
    while (i < tex.size()) {
        const char c = tex[i];
        if (c == '\\') {
            std::size_t end = i + 1;
            while (end < tex.size() && std::isalpha(static_cast<unsigned char>(tex[end])) != 0) {
                ++end;
            }
            const std::string_view name = tex.substr(i, end - i);
            i = end;
            if (name == "\\mathrm" || name == "\\text" || name == "\\operatorname") {
                out += plainSymbol(group(tex, i));
                continue;
            }
            if (name == "\\frac") {
                const std::string top = plainSymbol(group(tex, i));
                const std::string bottom = plainSymbol(group(tex, i));
                const auto simple = [](const std::string& t) { return t.find_first_of(" +-/") == std::string::npos; };
                out += (simple(top) ? top : "(" + top + ")") + "/" + (simple(bottom) ? bottom : "(" + bottom + ")");
                continue;
            }
            if (name == "\\sqrt") {
                out += "\u221a(" + plainSymbol(group(tex, i)) + ")";
                continue;
            }
            bool found = false;
            for (const Greek& g : kGreek) {
                if (g.tex == name) {
                    out += g.utf8;
                    found = true;
                    break;
                }
            }
            if (!found && name.size() > 1) {
                out += name.substr(1);
            }
            // The space that ends a command goes, unless an operator follows ("\\mu + i").
            std::size_t next = i;
            while (next < tex.size() && tex[next] == ' ') {
                ++next;
            }
            const bool word = next < tex.size() && (std::isalnum(static_cast<unsigned char>(tex[next])) != 0 || tex[next] == '\\');
            i = word || next == i ? next : next - 1;
        } else if (c == '_') {
            ++i;
            out += subscript(plainSymbol(group(tex, i)));
        } else if (c == '^') {
            ++i;
            out += "^" + plainSymbol(group(tex, i));
        } else if (c == '{' || c == '}') {
            ++i;
        } else {
            out += c;
            ++i;
        }
    }
    return out;
}

} // namespace crashspeed::expr
