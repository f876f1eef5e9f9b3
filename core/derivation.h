// Derivations: a form's calculation written a second time, as an ordered
// list of cells like the rows of the paper's spreadsheets (INTERFACE.md
// "Derivation: eval FORM ... --derivation"). The forms' evaluate functions
// stay the fast path; a derivation is the readable statement of the same
// calculation, and tests/test_derivation.cpp proves that the two agree.
//
// How a form writes its cells (a DeriveFn, FormSpec::derive): the input
// cells are there already (ids and values of the form's numeric inputs, in
// display units); each further cell has an id, a LaTeX symbol, a display
// unit, an English name (CS_TR), a source and an expression over earlier
// cells. The builder evaluates each cell as it is appended, so the function
// can read earlier values to take a branch. An output's cell has the
// output's id; d.output() takes its symbol, unit and name from the form.
//
//     void derive(DerivationBuilder& d) {
//         using namespace expr;
//         const std::string row = rowRef(1);
//         const bool figA1 = d.choose("shape", {CS_TR("Fig. A.1 selected: x1 = y10/y11 · (x10 + x11)/2"),
//                                               CS_TR("Fig. A.2 selected: x1 = (x10 + x11)/2")}) == 0;
//         const Expr mean = (ref("x10") + ref("x11")) / 2;
//         const Expr x1 = d.output("x1", row, figA1 ? ref("y10") / ref("y11") * mean : mean);
//         const Expr u1 = d.cell("u1", "u_{1}", "m/s", CS_TR("post-impact speed of car 1"), row,
//                                sqrt(2 * ref("phi1") * ref("g") * ref("s1") * ref("k1")));
//         const Expr th = d.radians("theta", row);           // theta_rad = theta * pi / 180
//         d.output("v1", row, (105.3 * x1 + u1 * cos(th)) * 3.6);
//         if (d.value("v1") > 100) { ... }                  // branch on an earlier value
//     }
//
// Conversions are cells of their own (radians(), fraction(), a "× 3.6"
// cell). A root chosen among several is written as the branch taken for
// these inputs. A cell whose expression needs a null cell, evaluates to a
// non-finite number, or has a posroot with no positive root is null.
#pragma once

#include "expr.h"
#include "form.h"
#include "message.h"

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace crashspeed {

struct DerivationCell {
    std::string id;          // unique in the derivation; an output's cell has the output's id
    std::string symbol;      // LaTeX, e.g. "v_{1}", "\varphi_{1}", "x_{10}"
    std::string unit;        // display unit: "km/h", "m", "m/s", "rad", "", ...
    const char* name = "";   // English, CS_TR-marked
    std::string source;      // equation, "GB/T 33195-2016 Table A.1 row 1", note
    expr::Expr expr;         // null for an input
    std::optional<double> value;  // null: undefined for these inputs
    bool conversion = false;      // a unit conversion of an input (<id>_rad, <id>_frac)
    bool output = false;          // the cell of one of the form's outputs

    bool isInput() const { return expr.isNull(); }
};

// A choice input is no cell: it selects the cells that follow. This records
// the option taken and why, in one sentence.
struct DerivationChoice {
    std::string input;       // the choice input's id
    std::string choice;      // the id of the option taken
    const char* reason = ""; // English, CS_TR-marked
};

struct Derivation {
    std::vector<DerivationCell> cells;
    std::vector<DerivationChoice> choices;
    // The error evaluate() gives for these inputs (out of range, no solution):
    // then there are no cells.
    std::optional<Message> error;
    // Mistakes of a derive function (a duplicate id, a reference to an unknown
    // or later cell, an unknown choice or output): empty in a correct form.
    std::vector<std::string> defects;

    bool ok() const { return !error.has_value(); }
    const DerivationCell* find(std::string_view id) const;
    std::optional<double> value(std::string_view id) const;

    // The renderings of a cell's expression ("" for an input cell).
    // exprText: the INTERFACE.md grammar; tex: LaTeX in the source's notation
    // (the right-hand side, after "symbol ="); substitutedTex: the same with
    // each reference replaced by its cell's value (`digits` significant
    // digits, negative values in brackets, with `\,\mathrm{m}` units when
    // withUnits); plainText: "x₁ = (x₁₀ + x₁₁)/2 = 0.4 m" for copy as text
    // (an input: "x₁₀ = 0.3 m").
    std::string exprText(const DerivationCell& cell) const;
    std::string tex(const DerivationCell& cell) const;
    std::string substitutedTex(const DerivationCell& cell, bool withUnits = false, int digits = 4) const;
    std::string plainText(const DerivationCell& cell, int digits = 4) const;

    // The cell's formula over the inputs (derivation_formula.cpp): every
    // reference to a computed cell replaced by that cell's expression, down
    // to the input cells, the conversions of inputs (which keep the input's
    // symbol) and the other outputs (named quantities the sources write in
    // their formulas, as x1 in Table A.1 row 1). It evaluates, from those cells' values, to the cell's
    // value. formulaTex is its LaTeX, or the cell's own expression's when the
    // formula over the inputs is longer than maxChars.
    expr::Expr formula(const DerivationCell& cell) const;
    std::string formulaTex(const DerivationCell& cell, std::size_t maxChars = 240) const;
};

// A display unit in LaTeX ("\mathrm{km/h}", "\mathrm{m/s}^{2}", "\text{°}";
// "" for "%" and dimensionless values).
std::string texUnit(std::string_view unit);

// A value for a derivation's LaTeX: `digits` significant digits, trailing
// zeros dropped, a negative value in \left( \right), and its unit as
// \,\mathrm{...} when given (km/h, m, m/s, m/s², kg, s, rad; ° for degrees;
// no unit for "%" and dimensionless values).
expr::TexAtom texValue(double value, std::string_view unit, int digits = 4);

// Builds a derivation: made by derive() with the input cells, filled by the
// form's DeriveFn.
class DerivationBuilder {
public:
    DerivationBuilder(const FormSpec& form, const std::vector<double>& displayValues);

    const FormSpec& form() const { return form_; }

    // Appends a cell, evaluates it, and returns a reference to it.
    expr::Expr cell(std::string id, std::string symbol, std::string unit, const char* name,
                    std::string source, expr::Expr e);
    // An output's cell: symbol, unit and name from the form's OutputSpec.
    expr::Expr output(std::string_view outputId, std::string source, expr::Expr e);
    // Conversions: <id>_rad = <id> * pi / 180 (degrees to radians) and
    // <id>_frac = <id> * 0.01 (percent to a fraction, as the forms receive
    // it: InputSpec::toEvaluation), with the input's symbol.
    expr::Expr radians(std::string_view inputId, std::string source);
    expr::Expr fraction(std::string_view inputId, std::string source);

    // The option taken for a choice input (its index), recorded with
    // reasons[index]: one sentence per option, in the order of the choices.
    int choose(std::string_view inputId, std::initializer_list<const char*> reasons);

    // The value of an earlier cell (null, or unknown: nullopt).
    std::optional<double> value(std::string_view id) const;
    // The display value of an input (numeric or choice index).
    double input(std::string_view inputId) const;

    Derivation take() { return std::move(result_); }

private:
    const FormSpec& form_;
    std::vector<double> values_;
    Derivation result_;
    std::unordered_map<std::string, std::size_t> index_;
};

// The derivation of a form at these inputs (display units, choices as
// indices): validates them as evaluate() does and returns its error (then no
// cells), else the input cells and the form's cells. A form without a derive
// function gives its input cells and a defect.
Derivation derive(const FormSpec& form, const std::vector<double>& displayValues);

} // namespace crashspeed
