// Checks of derivations shared by test_derivation, test_derivation_batista and
// test_cli: the LaTeX subset of the typesetter, a cell's expr evaluated from
// earlier cells, and every check of a derivation at one point.
#pragma once

#include "derivation.h"
#include "expr.h"
#include "form.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::testing {

inline std::string digits17(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

// 1e-12 relative, 1e-12 absolute near zero.
inline bool closeTo(double a, double b, double tolerance = 1e-12) {
    const double diff = std::abs(a - b);
    return diff <= tolerance * std::max(std::abs(a), std::abs(b)) || diff <= tolerance;
}

// What the typesetter draws (issue #14): the commands, \left and \right with
// ( [ |, \mathrm{} \text{} \operatorname{} around plain text, _{} and ^{},
// digits, letters, + - = < > , ; ( ) . and spaces. Empty when the text
// keeps to it, else what leaves it.
inline std::string texProblem(std::string_view tex) {
    static const std::set<std::string, std::less<>> commands = {
        "frac", "sqrt", "left", "right", "cdot", "times", "pm", "mp", "le", "ge", "approx",
        "mathrm", "text", "operatorname", "sin", "cos", "tan", "arcsin", "arccos", "arctan", "ln",
        "exp", "min", "max", "alpha", "beta", "gamma", "delta", "epsilon", "varepsilon", "zeta", "eta",
        "theta", "vartheta", "iota", "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau",
        "upsilon", "phi", "varphi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi",
        "Pi", "Sigma", "Phi", "Psi", "Omega"};
    int depth = 0;
    int lefts = 0;
    std::size_t i = 0;
    const auto nextIsGroup = [&tex](std::size_t at) { return at < tex.size() && tex[at] == '{'; };
    while (i < tex.size()) {
        const char c = tex[i];
        if (c == '\\') {
            if (i + 1 < tex.size() && tex[i + 1] == ',') {
                i += 2;
                continue;
            }
            std::size_t end = i + 1;
            while (end < tex.size() && std::isalpha(static_cast<unsigned char>(tex[end])) != 0) {
                ++end;
            }
            const std::string name(tex.substr(i + 1, end - i - 1));
            if (commands.count(name) == 0) {
                return "command \\" + name + " at " + std::to_string(i);
            }
            i = end;
            if (name == "left" || name == "right") {
                const std::string_view allowed = name == "left" ? "([|" : ")]|";
                if (i >= tex.size() || allowed.find(tex[i]) == std::string_view::npos) {
                    return "\\" + name + " without a bracket at " + std::to_string(i);
                }
                lefts += name == "left" ? 1 : -1;
                ++i;
            } else if (name == "mathrm" || name == "text" || name == "operatorname") {
                const auto close = tex.find('}', i);
                if (!nextIsGroup(i) || close == std::string_view::npos) {
                    return "\\" + name + " without {text}";
                }
                for (const char t : tex.substr(i + 1, close - i - 1)) {
                    const bool plain = std::isalnum(static_cast<unsigned char>(t)) != 0 || t == ' ' ||
                                       (name == "mathrm" && t == '/') ||
                                       (name == "text" && t != '\\' && t != '{' && t != '%');
                    if (!plain) {
                        return "\\" + name + "{} holds '" + std::string(1, t) + "'";
                    }
                }
                i = close + 1;
            } else if ((name == "frac" || name == "sqrt") && !nextIsGroup(i)) {
                return "\\" + name + " without {";
            }
            continue;
        }
        if (c == '_' || c == '^') {
            if (!nextIsGroup(i + 1)) {
                return std::string(1, c) + " without { at " + std::to_string(i);
            }
        } else if (c == '{') {
            ++depth;
        } else if (c == '}') {
            if (--depth < 0) {
                return "unbalanced } at " + std::to_string(i);
            }
        } else if (std::isalnum(static_cast<unsigned char>(c)) == 0 &&
                   std::string_view(" +-=<>,;().").find(c) == std::string_view::npos) {
            return "character '" + std::string(1, c) + "' at " + std::to_string(i);
        }
        ++i;
    }
    if (depth != 0) {
        return "unbalanced {";
    }
    return lefts != 0 ? "unbalanced \\left/\\right" : std::string();
}

// A cell's expr text parsed and evaluated from the values of the earlier
// cells only (`earlier`: id → value, null for a null cell). Empty when it
// gives `value` (both null, or within 1e-12), else the problem.
inline std::string exprProblem(const std::string& text, const std::optional<double>& value,
                               const std::map<std::string, std::optional<double>>& earlier) {
    const expr::ParseResult parsed = expr::parse(text);
    if (!parsed.ok()) {
        return "does not parse: " + parsed.error + " at " + std::to_string(parsed.position);
    }
    for (const std::string& id : parsed.expr.references()) {
        if (earlier.count(id) == 0) {
            return "references " + id + ", no earlier cell";
        }
    }
    const auto got = expr::evaluate(parsed.expr, [&earlier](std::string_view id) {
        const auto it = earlier.find(std::string(id));
        return it == earlier.end() ? std::nullopt : it->second;
    });
    if (got.has_value() != value.has_value()) {
        return got ? "evaluates to " + digits17(*got) + ", the cell is null" : "evaluates to null";
    }
    if (got && !closeTo(*got, *value)) {
        return "evaluates to " + digits17(*got) + ", the cell holds " + digits17(*value);
    }
    return {};
}

// Every check of one derivation at one point (test_derivation,
// test_derivation_batista); empty when all hold: evaluate()'s error and no
// cells where it fails; else no defect, the input cells first as entered,
// ids unique, the LaTeX within the subset, each cell's expr text evaluating
// from the earlier cells to its value, a name and a source, every output a
// cell with evaluate()'s value (null exactly where it is undefined), every
// choice recorded once with its reason.
inline std::string derivationProblem(const FormSpec& form, const std::vector<double>& values) {
    const EvalResult result = evaluate(form, values, false, true);
    const Derivation d = derive(form, values);
    if (!result.ok()) {
        const bool same = d.error && d.error->code == result.error->code &&
                          d.error->parameter == result.error->parameter && d.error->english() == result.error->english();
        return same && d.cells.empty() ? std::string() : "the derivation does not give evaluate()'s error";
    }
    if (d.error) {
        return "error " + d.error->english() + " where evaluate() succeeds";
    }
    for (const auto& defect : d.defects) {
        return "defect: " + defect;
    }
    std::map<std::string, std::optional<double>> earlier;
    std::size_t inputCell = 0;
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        if (form.inputs[i].isChoice()) {
            continue;
        }
        const DerivationCell& cell = d.cells.at(inputCell++);
        if (cell.id != form.inputs[i].id || !cell.isInput() || cell.value != values[i]) {
            return "input cell " + cell.id + " is not input " + form.inputs[i].id + " as entered";
        }
    }
    for (std::size_t j = 0; j < d.cells.size(); ++j) {
        const DerivationCell& cell = d.cells[j];
        if (cell.isInput() != (j < inputCell)) {
            return "cell " + cell.id + ": the input cells come first, and only they";
        }
        if (earlier.count(cell.id) != 0) {
            return "cell id " + cell.id + " twice";
        }
        for (const std::string& tex : {cell.symbol, d.tex(cell), d.substitutedTex(cell), d.substitutedTex(cell, true)}) {
            if (const std::string p = texProblem(tex); !p.empty()) {
                return "cell " + cell.id + ": LaTeX \"" + tex + "\": " + p;
            }
        }
        if (!cell.isInput()) {
            if (const std::string p = exprProblem(d.exprText(cell), cell.value, earlier); !p.empty()) {
                return "cell " + cell.id + " = " + d.exprText(cell) + ": " + p;
            }
            // The formula over the inputs (the formula box) gives the value too.
            const std::string formula = expr::toText(d.formula(cell));
            if (const std::string p = exprProblem(formula, cell.value, earlier); !p.empty()) {
                return "cell " + cell.id + ", formula " + formula + ": " + p;
            }
            if (const std::string p = texProblem(d.formulaTex(cell)); !p.empty()) {
                return "cell " + cell.id + ": formula LaTeX: " + p;
            }
            if (*cell.name == '\0' || cell.source.empty()) {
                return "cell " + cell.id + " has no name or no source";
            }
        }
        earlier[cell.id] = cell.value;
    }
    for (std::size_t k = 0; k < form.outputs.size(); ++k) {
        const auto expected = result.output(static_cast<int>(k));
        const auto got = d.value(form.outputs[k].id);
        if (expected.has_value() != got.has_value() || (got && !closeTo(*got, *expected))) {
            return "output " + form.outputs[k].id + " = " + (got ? digits17(*got) : "null") + ", evaluate() gives " +
                   (expected ? digits17(*expected) : "null");
        }
    }
    for (const auto& input : form.inputs) {
        const auto n = std::count_if(d.choices.begin(), d.choices.end(), [&input](const DerivationChoice& c) {
            return c.input == input.id && *c.reason != '\0';
        });
        if (input.isChoice() && n != 1) {
            return "choice " + input.id + " is not recorded once with its reason";
        }
    }
    return {};
}

} // namespace crashspeed::testing
