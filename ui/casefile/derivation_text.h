// A derivation (core/derivation.h) as the panel and the report show it: one
// line a cell, "symbol = formula = the numbers put in = value unit", with
// the cell's name and source in the language; the formula box's formulas;
// the whole derivation as LaTeX or as plain text for the clipboard. The
// LaTeX is in the typesetter's subset (docs/typesetting.md).
#pragma once

#include "casefile/case_text.h"

#include "band.h"
#include "derivation.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace crashspeed::casefile {

// A band "a–b" (English) or "a～b" (Chinese), each end rounded by the
// results' rule, with its unit.
QString bandText(const Band& band, const std::string& unit, Language lang = interfaceLanguage());

// The line of a computed cell: symbol = formula = substituted values =
// value unit; a cell that is a single reference or number skips the
// substituted part. An output with a band gets it after the value.
QString derivationLineTex(const FormSpec& form, const Derivation& d, const DerivationCell& cell,
                          const std::optional<Band>& band, Language lang = interfaceLanguage());
// The same with the cell's symbolic formula given (fromStd(d.tex(cell))):
// a view that keeps it while the cell's expression and the symbols stay the
// same writes only the numbers anew.
QString derivationLineTex(const FormSpec& form, const Derivation& d, const DerivationCell& cell,
                          const std::optional<Band>& band, Language lang, const QString& symbolic);

// The cell's name and its source, in the language: "post-impact speed of
// car 1 · GB/T 33195-2016 表 A.1 序号 1".
QString derivationCaption(const DerivationCell& cell, Language lang = interfaceLanguage());

// The input cells as one line of plain text: "m₁ = 1500 kg; m₂ = 1300 kg; …".
QString derivationInputsText(const Derivation& d, Language lang = interfaceLanguage());

// The choices taken, one sentence each.
QStringList derivationChoicesText(const Derivation& d, Language lang = interfaceLanguage());

// The cells the formula box shows: the defined outputs in km/h (the speeds
// both sources are about), else every defined output; at most `most`.
std::vector<const DerivationCell*> formulaBoxCells(const FormSpec& form, const Derivation& d, int most = 4);
// "symbol = its formula over the inputs" (Derivation::formulaTex).
QString formulaBoxTex(const Derivation& d, const DerivationCell& cell);
// The equation a source names, for the label beside a formula: "(24)" for
// "eq. (24)", else the source without the form's own reference ("note 1"),
// in the language; empty when the source is the form's reference.
QString equationLabel(const FormSpec& form, const std::string& source, Language lang = interfaceLanguage());

// The whole derivation for the clipboard: LaTeX (an align* environment, one
// row a cell, the inputs and choices as comments) or plain text (the
// inputs, the choices, one line a cell with its name and source).
QString derivationLatex(const FormSpec& form, const Derivation& d, const std::vector<std::optional<Band>>& bands,
                        Language lang = interfaceLanguage());
QString derivationPlainText(const FormSpec& form, const Derivation& d, const std::vector<std::optional<Band>>& bands,
                            Language lang = interfaceLanguage());

// The band of the output `cell` is (nullopt when it is no output or has none).
std::optional<Band> outputBand(const FormSpec& form, const DerivationCell& cell,
                               const std::vector<std::optional<Band>>& bands);

} // namespace crashspeed::casefile
