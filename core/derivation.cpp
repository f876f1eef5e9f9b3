// Derivations (derivation.h): the builder, the renderings of a cell, and
// derive(), which validates the inputs as evaluate() does.
#include "derivation.h"

#include "find_by.h"
#include "tr.h"

#include <cctype>

namespace crashspeed {

namespace {

bool validId(std::string_view id) {
    if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) != 0 || id[0] == '_')) {
        return false;
    }
    for (const char c : id) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') {
            return false;
        }
    }
    return !expr::isReserved(id);
}

// A value for plain text: "0.4", "−3.2", "1.5×10^-5".
std::string plainValue(double value, int digits) {
    std::string s = expr::texNumber(value, digits);
    const auto times = s.find(" \\times 10^{");
    if (times != std::string::npos) {
        s = s.substr(0, times) + "\u00d710^" + s.substr(times + 12, s.size() - times - 13);
    }
    return s[0] == '-' ? "\u2212" + s.substr(1) : s;
}

// A reference written as its cell's symbol; a symbol that is a sum ("s + h")
// is bracketed where a sum would be.
expr::TexAtom symbolAtom(const DerivationCell* cell, std::string_view id) {
    const std::string symbol = cell != nullptr ? cell->symbol : std::string(id);
    int depth = 0;
    bool sum = false;
    for (std::size_t i = 0; i < symbol.size(); ++i) {
        depth += symbol[i] == '{' ? 1 : symbol[i] == '}' ? -1 : 0;
        sum = sum || (depth == 0 && i > 0 && (symbol[i] == '+' || symbol[i] == '-' ||
                                              symbol.compare(i, 3, "\\pm") == 0));
    }
    return {symbol, false, sum, sum};
}

} // namespace

std::string texUnit(std::string_view unit) {
    if (unit == "m/s²") {
        return "\\mathrm{m/s}^{2}";
    }
    if (unit == "deg") {
        return "\\text{°}";
    }
    if (unit.empty() || unit == "%") {
        return {};
    }
    for (const char c : unit) {
        if (std::isalpha(static_cast<unsigned char>(c)) == 0 && c != '/') {
            return {};
        }
    }
    return "\\mathrm{" + std::string(unit) + "}";
}

expr::TexAtom texValue(double value, std::string_view unit, int digits) {
    std::string tex = expr::texNumber(value, digits);
    const std::string u = texUnit(unit);
    bool compound = tex.find("\\times") != std::string::npos;
    if (!u.empty()) {
        tex += (unit == "deg" ? "" : "\\,") + u;
        compound = true;
    }
    if (value < 0) {
        tex = "\\left(" + tex + "\\right)";
    }
    return {tex, true, compound || value < 0, false};
}

// ---- Derivation ----------------------------------------------------------------

const DerivationCell* Derivation::find(std::string_view id) const { return findBy(cells, &DerivationCell::id, id); }

std::optional<double> Derivation::value(std::string_view id) const {
    const DerivationCell* cell = find(id);
    return cell != nullptr ? cell->value : std::nullopt;
}

std::string Derivation::exprText(const DerivationCell& cell) const { return expr::toText(cell.expr); }

std::string Derivation::tex(const DerivationCell& cell) const {
    return expr::toTex(cell.expr, [this](std::string_view id) { return symbolAtom(find(id), id); });
}

std::string Derivation::substitutedTex(const DerivationCell& cell, bool withUnits, int digits) const {
    return expr::toTex(cell.expr, [this, withUnits, digits](std::string_view id) {
        const DerivationCell* c = find(id);
        if (c == nullptr || !c->value) {
            return symbolAtom(c, id);
        }
        return texValue(*c->value, withUnits ? c->unit : std::string(), digits);
    });
}

std::string Derivation::plainText(const DerivationCell& cell, int digits) const {
    std::string text = expr::plainSymbol(cell.symbol) + " = ";
    if (!cell.isInput()) {
        text += expr::toPlain(cell.expr, [this](std::string_view id) {
            const DerivationCell* c = find(id);
            const std::string symbol = expr::plainSymbol(c != nullptr ? c->symbol : id);
            return symbolAtom(c, id).sum ? "(" + symbol + ")" : symbol;
        });
        text += " = ";
    }
    if (!cell.value) {
        return text + "\u2014";
    }
    text += plainValue(*cell.value, digits);
    if (cell.unit == "deg") {
        return text + "\u00b0";
    }
    return cell.unit.empty() ? text : text + " " + cell.unit;
}

// ---- DerivationBuilder -----------------------------------------------------------

DerivationBuilder::DerivationBuilder(const FormSpec& form, const std::vector<double>& displayValues)
    : form_(form), values_(displayValues) {
    values_.resize(form.inputs.size(), 0.0);
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const InputSpec& input = form.inputs[i];
        if (input.isChoice()) {
            continue;
        }
        index_[input.id] = result_.cells.size();
        result_.cells.push_back({input.id, input.texSymbol(), input.unit, input.name, input.source,
                                 expr::Expr(), values_[i]});
    }
}

expr::Expr DerivationBuilder::cell(std::string id, std::string symbol, std::string unit, const char* name,
                                   std::string source, expr::Expr e) {
    if (!validId(id)) {
        result_.defects.push_back("cell \"" + id + "\": not a valid identifier of the grammar");
    }
    if (index_.count(id) != 0) {
        result_.defects.push_back("cell \"" + id + "\": the id is used twice");
    }
    if (e.isNull()) {
        result_.defects.push_back("cell \"" + id + "\": no expression");
    }
    for (const std::string& used : e.references()) {
        if (index_.count(used) == 0) {
            std::string defect = "cell \"" + id + "\": references \"";
            defect += used + "\", no earlier cell";
            result_.defects.push_back(std::move(defect));
        }
    }
    const auto value = expr::evaluate(e, [this](std::string_view used) { return this->value(used); });
    index_[id] = result_.cells.size();
    result_.cells.push_back({id, std::move(symbol), std::move(unit), name, std::move(source), std::move(e), value});
    return expr::ref(std::move(id));
}

expr::Expr DerivationBuilder::output(std::string_view outputId, std::string source, expr::Expr e) {
    const int index = form_.outputIndex(outputId);
    if (index < 0) {
        result_.defects.push_back("output \"" + std::string(outputId) + "\": not an output of " + form_.id);
        return cell(std::string(outputId), std::string(outputId), "", "", std::move(source), std::move(e));
    }
    const OutputSpec& spec = form_.outputs[static_cast<std::size_t>(index)];
    expr::Expr made = cell(spec.id, spec.texSymbol(), spec.unit, spec.name, std::move(source), std::move(e));
    result_.cells.back().output = true;
    return made;
}

expr::Expr DerivationBuilder::radians(std::string_view inputId, std::string source) {
    const int index = form_.inputIndex(inputId);
    const std::string symbol = index < 0 ? std::string(inputId) : form_.inputs[static_cast<std::size_t>(index)].texSymbol();
    expr::Expr e = cell(std::string(inputId) + "_rad", symbol, "rad", CS_TR("angle in radians"), std::move(source),
                        expr::ref(std::string(inputId)) * expr::pi() / 180);
    result_.cells.back().conversion = true;
    return e;
}

expr::Expr DerivationBuilder::fraction(std::string_view inputId, std::string source) {
    const int index = form_.inputIndex(inputId);
    const std::string symbol = index < 0 ? std::string(inputId) : form_.inputs[static_cast<std::size_t>(index)].texSymbol();
    expr::Expr e = cell(std::string(inputId) + "_frac", symbol, "", CS_TR("the percentage as a fraction"),
                        std::move(source), expr::ref(std::string(inputId)) * 0.01);
    result_.cells.back().conversion = true;
    return e;
}

int DerivationBuilder::choose(std::string_view inputId, std::initializer_list<const char*> reasons) {
    const int index = form_.inputIndex(inputId);
    if (index < 0 || !form_.inputs[static_cast<std::size_t>(index)].isChoice()) {
        result_.defects.push_back("choice \"" + std::string(inputId) + "\": not a choice input of " + form_.id);
        return -1;
    }
    const InputSpec& spec = form_.inputs[static_cast<std::size_t>(index)];
    if (reasons.size() != spec.choices.size()) {
        result_.defects.push_back("choice \"" + spec.id + "\": one reason per option expected");
    }
    const auto option = static_cast<std::size_t>(values_[static_cast<std::size_t>(index)]);
    if (option >= spec.choices.size()) {
        result_.defects.push_back("choice \"" + spec.id + "\": no such option");
        return -1;
    }
    const char* reason = option < reasons.size() ? *(reasons.begin() + option) : "";
    result_.choices.push_back({spec.id, spec.choices[option].id, reason});
    return static_cast<int>(option);
}

std::optional<double> DerivationBuilder::value(std::string_view id) const {
    const auto it = index_.find(std::string(id));
    return it == index_.end() ? std::nullopt : result_.cells[it->second].value;
}

double DerivationBuilder::input(std::string_view inputId) const {
    const int index = form_.inputIndex(inputId);
    return index < 0 ? 0.0 : values_[static_cast<std::size_t>(index)];
}

// ---- derive ------------------------------------------------------------------------

Derivation derive(const FormSpec& form, const std::vector<double>& displayValues) {
    const EvalResult check = evaluate(form, displayValues, false, true);
    if (!check.ok()) {
        Derivation failed;
        failed.error = check.error;
        return failed;
    }
    DerivationBuilder builder(form, displayValues);
    if (form.derive != nullptr) {
        form.derive(builder);
    }
    Derivation result = builder.take();
    if (form.derive == nullptr) {
        result.defects.push_back(form.id + " has no derivation");
    }
    for (const auto& output : form.outputs) {
        if (result.find(output.id) == nullptr) {
            result.defects.push_back("output \"" + output.id + "\" has no cell");
        }
    }
    return result;
}

} // namespace crashspeed
