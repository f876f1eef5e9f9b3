#include "verification.h"

#include "registry.h"
#include "tr.h"

namespace crashspeed {

namespace {

using Printed = std::vector<std::optional<double>>;

PaperTable table1() {
    // Searle method on Eubanks & Haight's field tests; caption corrected by B9.
    PaperTable t{"table1", CS_TR("Table 1 – field tests [4], Searle method"), "throw-searle",
                 {{"mc", 1542}, {"mp", 80}, {"s0", 1}, {"eta", 1.0}, {"h", 1.0}, {"mu", 0.6}, {"p", 0}},
                 {"B9"},
                 {{"vc0_min", CS_TR("v_C0 min")}, {"vc0_max", CS_TR("v_C0 max")}},
                 {},
                 CS_TR("measured")};
    const struct { const char* test; double vc0, sp, lo, hi; } rows[] = {
        {"65", 32.2, 7.9, 27.96, 32.61}, {"67", 48.3, 13.4, 38.27, 44.63}, {"68", 48.3, 17.4, 44.28, 51.64},
        {"69*", 64.4, 61.9, 86.51, 100.89}, {"72", 48.3, 20.7, 48.69, 56.78}};
    for (const auto& r : rows) {
        t.rows.push_back({r.test, r.vc0, {{"sp", r.sp}}, Printed{r.lo, r.hi}, {}, nullptr});
    }
    t.rows[3].note = CS_TR("brake off");
    return t;
}

PaperTable table2() {
    // Randles et al.'s real collisions, known throw and ground-contact distance; B10.
    PaperTable t{"table2", CS_TR("Table 2 – real collisions [12], Searle method with known flying distance"),
                 "throw-flight-searle",
                 {{"mc", 1460}, {"mp", 80}, {"eta", 1.0}, {"h", 1}, {"s0", 1}, {"p", 0}},
                 {"B10"},
                 {{"mu_min", CS_TR("μ min")}, {"mu_horizontal", CS_TR("μ max")}, {"vc0_min", CS_TR("v_C0 min")},
                  {"vc0_max_horizontal", CS_TR("v_C0 max")}},
                 {},
                 CS_TR("measured")};
    const struct { const char* trial; double vc0, sg, sp, muMin, muMax, lo, hi; bool starred; } rows[] = {
        {"1", 26.99, 8.23, 10.38, 0.50, 1.70, 31.67, 35.38, true},
        {"3", 25.13, 2.59, 5.42, 0.13, 0.15, 12.30, 13.37, false},
        {"4", 20.19, 3.53, 7.41, 0.19, 0.26, 17.83, 21.28, false},
        {"10", 20.28, 3.65, 4.73, 0.34, 0.55, 17.08, 22.29, false},
        {"11", 27.85, 5.52, 8.52, 0.35, 0.76, 25.09, 38.01, false},
        {"14", 32.13, 8.24, 8.51, 0.71, 2.76, 30.13, 36.96, true}};
    for (const auto& r : rows) {
        PaperRow row{r.trial, r.vc0, {{"s_ground", r.sg}, {"sp", r.sp}}, Printed{r.muMin, r.muMax, r.lo, r.hi}, {}, nullptr};
        if (r.starred) {
            // "Values marked with * are not included in calculation of v_C0max":
            // those rows take (30) with the quartic's μ.
            row.outputOverrides.emplace_back(3, "vc0_max");
            row.note = CS_TR("μ max marked * in the paper: v_C0 max from eq. (30) with μ min");
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

PaperTable table6() {
    PaperTable t{"table6", CS_TR("Table 6 – PC-Crash simulations, Searle method"), "throw-searle",
                 {{"mc", 1460}, {"mp", 80}, {"s0", 2}, {"eta", 0.95}, {"h", 1.1}, {"mu", 0.6}, {"p", 0}},
                 {"B11"},
                 {{"vc0_min", CS_TR("v_C0 min")}, {"vc0_max", CS_TR("v_C0 max")}},
                 {},
                 CS_TR("simulated")};
    const struct { double vc0, sp, lo, hi; } rows[] = {
        {30, 7.56, 26.03, 30.36}, {40, 11.85, 35.65, 41.57}, {50, 16.87, 44.33, 51.70},
        {60, 23.20, 53.30, 62.15}, {70, 34.25, 66.10, 77.08}};
    for (const auto& r : rows) {
        t.rows.push_back({std::to_string(static_cast<int>(r.vc0)), r.vc0, {{"sp", r.sp}}, Printed{r.lo, r.hi}, {}, nullptr});
    }
    return t;
}

PaperTable table7() {
    PaperTable t{"table7", CS_TR("Table 7 – PC-Crash simulations, known impact-to-ground distance"), "throw-flight",
                 {{"mc", 1460}, {"mp", 80}, {"s0", 2}, {"eta", 0.95}, {"h", 1.0}, {"mu", 0.6}, {"p", 0}},
                 {"B12"},
                 {{"vc0", CS_TR("v_C0")}},
                 {},
                 CS_TR("simulated")};
    const struct { double vc0, sg, sp, out; } rows[] = {
        {30, 5.78, 7.56, 29.14}, {40, 8.62, 11.85, 37.51}, {50, 11.76, 16.87, 45.94},
        {60, 15.20, 23.20, 55.16}, {70, 20.71, 34.25, 68.53}};
    for (const auto& r : rows) {
        t.rows.push_back({std::to_string(static_cast<int>(r.vc0)), r.vc0, {{"s_ground", r.sg}, {"sp", r.sp}}, Printed{r.out}, {}, nullptr});
    }
    return t;
}

PaperTable table8() {
    PaperTable t{"table8", CS_TR("Table 8 – PC-Crash simulations, Searle method with known flying distance"),
                 "throw-flight-searle",
                 {{"mc", 1460}, {"mp", 80}, {"s0", 2}, {"eta", 0.95}, {"h", 1.1}, {"p", 0}},
                 {"B13"},
                 {{"mu_min", CS_TR("μ")}, {"vc0_min", CS_TR("v_C0 min")}, {"vc0_max", CS_TR("v_C0 max")}},
                 {},
                 CS_TR("simulated")};
    const struct { double vc0, sg, sp, mu, lo, hi; } rows[] = {
        {30, 5.78, 7.56, 0.37, 22.95, 24.48}, {40, 8.62, 11.85, 0.42, 32.32, 35.02},
        {50, 11.76, 16.87, 0.44, 40.70, 44.42}, {60, 15.20, 23.20, 0.43, 48.73, 53.13},
        {70, 20.71, 34.25, 0.42, 59.85, 65.01}};
    for (const auto& r : rows) {
        t.rows.push_back({std::to_string(static_cast<int>(r.vc0)), r.vc0, {{"s_ground", r.sg}, {"sp", r.sp}},
                          Printed{r.mu, r.lo, r.hi}, {}, nullptr});
    }
    t.rows[0].note = CS_TR("erratum B13: the smallest positive quartic root is μ = 0.359, giving 22.68 / 24.10 km/h");
    return t;
}

} // namespace

const std::vector<PaperTable>& paperTables() {
    static const std::vector<PaperTable> all = {table1(), table2(), table6(), table7(), table8()};
    return all;
}

ComputedRow computePaperRow(const PaperTable& table, const PaperRow& row) {
    ComputedRow out;
    const FormSpec* form = findForm(table.formId);
    if (form == nullptr) {
        out.error = "unknown form " + table.formId;
        return out;
    }
    std::vector<double> values = form->defaults();
    for (const auto* list : {&table.common, &row.inputs}) {
        for (const auto& [id, value] : *list) {
            const int i = form->inputIndex(id);
            if (i >= 0) {
                values[static_cast<std::size_t>(i)] = value;
            }
        }
    }
    const EvalResult r = evaluate(*form, values);
    if (!r.ok()) {
        out.error = r.error->english();
        out.values.assign(table.columns.size(), std::nullopt);
        return out;
    }
    std::vector<double> speeds;
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
        std::string id = table.columns[c].output;
        for (const auto& [column, other] : row.outputOverrides) {
            if (column == c) {
                id = other;
            }
        }
        const auto value = r.output(form->outputIndex(id));
        out.values.push_back(value);
        if (value && id.rfind("vc0", 0) == 0) {
            speeds.push_back(*value);
        }
    }
    if (!speeds.empty()) {
        double sum = 0;
        for (double s : speeds) {
            sum += s;
        }
        out.mean = sum / static_cast<double>(speeds.size());
        out.errorPercent = (row.reference - *out.mean) / row.reference * 100.0;
    }
    return out;
}

} // namespace crashspeed
